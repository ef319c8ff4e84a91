// The campaign's tap on a running flight system: StateEstimate,
// WrenchCommand and CoilCurrents on the runner's participant, each taken in
// its data-available callback (a keep-last-1 loop topic replaces untaken
// samples, docs/interop.md) and joined by sensor frame.
#pragma once

#include <memory>
#include <mutex>
#include <vector>

#include "frame_assembler.hpp"
#include "mvip/bus/participant.hpp"

namespace mvip::verification {

class RunCollector {
 public:
  RunCollector(bus::Participant& participant, std::size_t max_frames);
  ~RunCollector();  // the readers go first, while what their callbacks use exists

  RunRecord record();
  AssemblyCounts counts();
  std::uint64_t last_frame();

 private:
  template <class T>
  void drain(bus::Reader<T>& reader, std::vector<T>& scratch);

  std::mutex mutex_;
  bool closing_ = false;  // under mutex_ in drain; set before the readers go
  FrameAssembler assembler_;
  std::vector<msg::StateEstimate> estimates_;
  std::vector<msg::WrenchCommand> wrenches_;
  std::vector<msg::CoilCurrents> currents_;
  std::unique_ptr<bus::Reader<msg::StateEstimate>> estimate_reader_;
  std::unique_ptr<bus::Reader<msg::WrenchCommand>> wrench_reader_;
  std::unique_ptr<bus::Reader<msg::CoilCurrents>> current_reader_;
};

}  // namespace mvip::verification
