#include "channels.hpp"

#include <cmath>
#include <numeric>
#include <stdexcept>

namespace mvip::verification::detail {

void require_frames(const RunRecord& rec, const std::string& who, std::size_t at_least) {
  if (!std::isfinite(rec.rate_hz) || !(rec.rate_hz > 0.0)) {
    throw std::invalid_argument(who + ": rate_hz must be finite and > 0, got " + std::to_string(rec.rate_hz));
  }
  if (rec.frames.empty()) throw std::invalid_argument(who + ": empty record (no frames in the window?)");
  if (rec.frames.size() < at_least) {
    throw std::invalid_argument(who + ": record has " + std::to_string(rec.frames.size()) +
                                " frames, needs at least " + std::to_string(at_least));
  }
}

void require_axis(int axis, int count, const std::string& who) {
  if (axis < 0 || axis >= count) {
    throw std::invalid_argument(who + ": axis " + std::to_string(axis) + " out of range 0.." +
                                std::to_string(count - 1));
  }
}

void require_below_nyquist(double f_hz, double rate_hz, const std::string& who) {
  if (!std::isfinite(f_hz) || !(f_hz > 0.0) || !(f_hz < 0.5 * rate_hz)) {
    throw std::invalid_argument(who + ": frequency " + std::to_string(f_hz) + " Hz is not in (0, Nyquist = " +
                                std::to_string(0.5 * rate_hz) + " Hz)");
  }
}

Channel floater_accel(int axis) {
  return [axis](const FrameRecord& f) { return f.floater_accel[static_cast<std::size_t>(axis)]; };
}
Channel stator_accel(int axis) {
  return [axis](const FrameRecord& f) { return f.stator_accel[static_cast<std::size_t>(axis)]; };
}
Channel pose(int axis) {
  return [axis](const FrameRecord& f) { return f.pose[static_cast<std::size_t>(axis)]; };
}

static double checked(const FrameRecord& f, const Channel& ch, const std::string& who, const std::string& what) {
  const double v = ch(f);
  if (!std::isfinite(v)) {
    throw std::invalid_argument(who + ": non-finite " + what + " sample at frame " + std::to_string(f.frame));
  }
  return v;
}

Samples samples(const RunRecord& rec, const Channel& ch, const std::string& who, const std::string& what) {
  Samples s;
  s.t.reserve(rec.frames.size());
  s.v.reserve(rec.frames.size());
  for (const auto& f : rec.frames) {
    s.v.push_back(checked(f, ch, who, what));
    s.t.push_back(rec.time_of(f));
  }
  return s;
}

std::vector<double> uniform(const RunRecord& rec, const Channel& ch, const std::string& who, const std::string& what) {
  std::vector<double> out;
  const FrameRecord* prev = nullptr;
  for (const auto& f : rec.frames) {
    const double v = checked(f, ch, who, what);
    if (prev != nullptr) {
      if (f.frame <= prev->frame) {
        throw std::invalid_argument(who + ": frames out of order at frame " + std::to_string(f.frame));
      }
      const double v0 = out.back();
      const auto gap = f.frame - prev->frame;
      for (std::uint64_t k = 1; k < gap; ++k) {
        out.push_back(v0 + (v - v0) * static_cast<double>(k) / static_cast<double>(gap));
      }
    }
    out.push_back(v);
    prev = &f;
  }
  return out;
}

double mean(const std::vector<double>& v) {
  return v.empty() ? 0.0 : std::accumulate(v.begin(), v.end(), 0.0) / static_cast<double>(v.size());
}

}  // namespace mvip::verification::detail
