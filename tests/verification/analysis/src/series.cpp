#include "mvip/verification/series.hpp"

#include <stdexcept>

namespace mvip::verification {

Series record_series(const RunRecord& rec, const std::string& label,
                     const std::function<double(const FrameRecord&)>& value, double scale, double t_origin_s) {
  if (!value) throw std::invalid_argument("record_series '" + label + "': no value function");
  Series s{label, {}, {}};
  s.xs.reserve(rec.frames.size());
  s.ys.reserve(rec.frames.size());
  for (const auto& f : rec.frames) {
    s.xs.push_back(rec.time_of(f) - t_origin_s);
    s.ys.push_back(scale * value(f));
  }
  return s;
}

Series record_xy(const RunRecord& rec, const std::string& label, const std::function<double(const FrameRecord&)>& x,
                 const std::function<double(const FrameRecord&)>& y, double scale) {
  if (!x || !y) throw std::invalid_argument("record_xy '" + label + "': no value function");
  Series s{label, {}, {}};
  for (const auto& f : rec.frames) {
    s.xs.push_back(scale * x(f));
    s.ys.push_back(scale * y(f));
  }
  return s;
}

Series spectrum_series(const std::vector<std::pair<double, double>>& spectrum, const std::string& label, double scale) {
  Series s{label, {}, {}};
  for (const auto& [hz, amplitude] : spectrum) {
    s.xs.push_back(hz);
    s.ys.push_back(scale * amplitude);
  }
  return s;
}

}  // namespace mvip::verification
