// Joins the three 2 kHz streams of one run into a RunRecord by sensor frame:
// the StateEstimate of frame n, the WrenchCommand that answered it and the
// CoilCurrents that answered that. DDS-free (the collector feeds it), so the
// joining is unit-tested. Samples may arrive in any order and some may be
// missing (best-effort loop topics): a frame without its estimate is left out,
// a missing command or current reads 0 and is counted.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "mvip/bus/messages.hpp"
#include "mvip/verification/run_record.hpp"

namespace mvip::verification {

struct AssemblyCounts {
  std::size_t frames = 0;             // frames with an estimate
  std::size_t missing_wrench = 0;     // of those, without a WrenchCommand
  std::size_t missing_currents = 0;   // of those, without CoilCurrents
  std::size_t refused = 0;            // samples before the first frame or past the capacity
};

class FrameAssembler {
 public:
  // Keeps at most max_frames frames from the first one it sees (memory bound).
  explicit FrameAssembler(std::size_t max_frames, double rate_hz = 2000.0);

  void add(const msg::StateEstimate& e);
  void add(const msg::WrenchCommand& w);
  void add(const msg::CoilCurrents& c);

  // Every frame with an estimate, in frame order.
  RunRecord record() const;
  AssemblyCounts counts() const;
  // The highest frame with an estimate so far (0 before any).
  std::uint64_t last_frame() const { return last_frame_; }

 private:
  enum Part : std::uint8_t { kEstimate = 1, kWrench = 2, kCurrents = 4 };
  FrameRecord* slot(std::uint64_t frame, Part part);

  std::size_t max_frames_;
  double rate_hz_;
  bool started_ = false;
  std::uint64_t first_frame_ = 0;
  std::uint64_t last_frame_ = 0;
  std::size_t refused_ = 0;
  std::vector<FrameRecord> frames_;
  std::vector<std::uint8_t> parts_;
};

}  // namespace mvip::verification
