// Plot series made from a record or a spectrum, so the runner does not
// build (time, value) vectors by hand for every figure.
#pragma once

#include <functional>
#include <string>
#include <utility>
#include <vector>

#include "mvip/verification/plots.hpp"
#include "mvip/verification/run_record.hpp"

namespace mvip::verification {

// (platform time - t_origin_s, scale * value(frame)) for every frame.
Series record_series(const RunRecord& rec, const std::string& label,
                     const std::function<double(const FrameRecord&)>& value, double scale = 1.0,
                     double t_origin_s = 0.0);

// (x_scale * x(frame), y_scale * y(frame)): a trajectory for plot_xy.
Series record_xy(const RunRecord& rec, const std::string& label, const std::function<double(const FrameRecord&)>& x,
                 const std::function<double(const FrameRecord&)>& y, double scale = 1.0);

// A spectrum (Hz, amplitude) scaled, e.g. m/s^2 -> ug with scale 1e6 / 9.80665.
Series spectrum_series(const std::vector<std::pair<double, double>>& spectrum, const std::string& label,
                       double scale = 1.0);

}  // namespace mvip::verification
