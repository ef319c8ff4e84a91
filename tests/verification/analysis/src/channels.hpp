// Internal: the checks and channel extraction every metric shares, so each
// error names the metric, the channel and the frame the same way.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "mvip/verification/run_record.hpp"

namespace mvip::verification::detail {

using Channel = std::function<double(const FrameRecord&)>;

// Throws std::invalid_argument "<who>: empty record" / bad rate_hz.
void require_frames(const RunRecord& rec, const std::string& who, std::size_t at_least = 1);
// Throws unless 0 <= axis < count.
void require_axis(int axis, int count, const std::string& who);
// Throws unless 0 < f < rate/2 (and finite).
void require_below_nyquist(double f_hz, double rate_hz, const std::string& who);

Channel floater_accel(int axis);
Channel stator_accel(int axis);
Channel pose(int axis);

// (t, value) of a channel; throws naming `who`, `what` and the frame on a non-finite sample.
struct Samples {
  std::vector<double> t, v;
};
Samples samples(const RunRecord& rec, const Channel& ch, const std::string& who, const std::string& what);

// The channel on the uniform frame grid first..last frame: the spectral
// estimators need uniform sampling, so frames missing from the record are
// filled by linear interpolation between their neighbours.
std::vector<double> uniform(const RunRecord& rec, const Channel& ch, const std::string& who, const std::string& what);

double mean(const std::vector<double>& v);

}  // namespace mvip::verification::detail
