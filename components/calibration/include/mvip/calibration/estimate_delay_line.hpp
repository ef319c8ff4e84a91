// Commands and estimates reach the calibration node on two topics whose
// relative order DDS does not keep: the estimate of frame k+1 may arrive
// before the command that answered frame k, and every such pair found
// missing restarted the filters (the closed loop never converged while the
// in-process chain did). The delay line holds estimates back by a few frames
// and hands them out in frame order, repeats dropped, so that the command
// of each pair is there first. A few frames (2 ms at 8) cost nothing to a
// run that lasts a minute.
#pragma once

#include <cstddef>
#include <vector>

#include "mvip/bus/messages.hpp"

namespace mvip::calibration {

class EstimateDelayLine {
 public:
  explicit EstimateDelayLine(std::size_t delay_frames = 8);
  // Adds one estimate and appends to `out`, oldest frame first, those now
  // `delay_frames` behind the newest. No allocation once warm.
  void push(const msg::StateEstimate& estimate, std::vector<msg::StateEstimate>& out);
  std::size_t held() const { return held_.size(); }
  void clear() { held_.clear(); }  // forget every held estimate (capacity kept)

 private:
  std::size_t delay_;
  std::vector<msg::StateEstimate> held_;  // sorted by sensor_seq
};

}  // namespace mvip::calibration
