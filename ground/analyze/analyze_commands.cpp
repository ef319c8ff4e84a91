#include "analyze_commands.hpp"

#include <fmt/format.h>

#include <cmath>

#include "mvip/core/actuation_matrix.hpp"
#include "mvip/core/actuator_model.hpp"
#include "mvip/core/actuator_model_fit.hpp"
#include "mvip/core/coil_geometry.hpp"
#include "mvip/core/current_allocator.hpp"
#include "mvip/core/failure_analysis.hpp"
#include "mvip/core/loop_analysis.hpp"
#include "mvip/core/platform_config_loader.hpp"
#include "mvip/core/psd_pose_solver.hpp"
#include "value_list.hpp"

namespace mvip::analyze {

using nlohmann::json;

namespace {

template <class V>
std::vector<double> to_std(const V& v) {
  return std::vector<double>(v.data(), v.data() + v.size());
}

std::vector<int> coil_numbers(const core::CoilMask& mask) {
  std::vector<int> coils;
  for (int i = 0; i < core::kCoils; ++i)
    if (mask.test(static_cast<std::size_t>(i))) coils.push_back(i + 1);
  return coils;
}

core::Vec8 model_force_constants(const core::PlatformConfig& config) {
  const core::CoilGeometry geometry(config.l1_m, config.l2_m);
  return core::force_constants(config.actuators, geometry.coil_positions_in_yokes(core::Pose{}));
}

int axis_index(const std::string& name) {
  for (int i = 0; i < core::kDof; ++i)
    if (name == core::kAxisNames[i]) return i;
  throw UsageError("--axis: unknown axis '" + name + "': valid axes are x, y, z, rx, ry, rz");
}

std::string join(const json& values, const char* format) {
  std::string out;
  for (const auto& v : values) out += fmt::format(fmt::runtime(format), v.get<double>());
  return out;
}

}  // namespace

json allocate(const AllocateArgs& args, const core::PlatformConfig& config) {
  const double limit = args.current_limit_a.value_or(config.limits.current_limit_a);
  if (!(limit > 0.0)) throw UsageError("--current-limit: must be > 0 A");
  core::Vec8 q = model_force_constants(config);
  if (args.force_constants) q = Eigen::Map<const core::Vec8>(args.force_constants->data());
  core::CoilMask healthy = core::all_coils_healthy();
  for (const int c : args.failed) healthy.reset(static_cast<std::size_t>(c - 1));

  const core::CurrentAllocator allocator(core::actuation_matrix(config.l1_m, config.l2_m), limit);
  const auto r = allocator.allocate(Eigen::Map<const core::Vec6>(args.wrench.data()), q, healthy);
  json saturated = json::array();
  for (int i = 0; i < core::kCoils; ++i) saturated.push_back(r.saturated.test(static_cast<std::size_t>(i)));
  return {{"wrench", args.wrench},
          {"force_constants", to_std(q)},
          {"current_limit", limit},
          {"failed", args.failed},
          {"currents", to_std(r.currents)},
          {"saturated", saturated},
          {"residual", to_std(r.residual)},
          {"controllable", r.controllable},
          {"feasible", r.feasible},
          {"power_w_per_ohm", r.currents.squaredNorm()}};
}

std::string render_allocate(const json& r) {
  std::string out = fmt::format("wrench [Fx Fy Fz tx ty tz]: {}\n", join(r["wrench"], " {:>10.4g}"));
  out += fmt::format("current limit {:.3g} A, failed coils: {}\n", r["current_limit"].get<double>(),
                     r["failed"].empty() ? "none" : r["failed"].dump());
  out += "coil    Q (N/A)   current (A)  saturated\n";
  for (int i = 0; i < core::kCoils; ++i) {
    out += fmt::format("{:>4} {:>10.4f} {:>13.6f}  {}\n", i + 1, r["force_constants"][i].get<double>(),
                       r["currents"][i].get<double>(), r["saturated"][i].get<bool>() ? "yes" : "no");
  }
  out += fmt::format("residual wrench: {}\n", join(r["residual"], " {:>10.4g}"));
  out += fmt::format("healthy coils controllable (rank 6): {}\n", r["controllable"].get<bool>() ? "yes" : "NO");
  out += fmt::format("wrench produced exactly: {}\n", r["feasible"].get<bool>() ? "yes" : "NO");
  return out;
}

json pose(const PoseArgs& args, const core::PlatformConfig& config) {
  std::array<double, 3> arms = config.psd_arms_m;
  if (args.psd_arms) {
    for (std::size_t i = 0; i < 3; ++i) {
      if (!((*args.psd_arms)[i] > 0.0)) throw UsageError("--psd-arms: every arm must be > 0 m");
      arms[i] = (*args.psd_arms)[i];
    }
  }
  const core::PsdPoseSolver solver(arms);
  const core::Vec6 p = solver.solve(Eigen::Map<const core::Vec6>(args.psd.data()));
  return {{"psd", args.psd}, {"psd_arms", arms}, {"order", {"dx", "dy", "dphi", "dz", "dpsi", "dtheta"}},
          {"pose", to_std(p)}};
}

std::string render_pose(const json& r) {
  std::string out = fmt::format("PSD arms d1 d2 d3 (m): {}\n", join(r["psd_arms"], " {:>8.4g}"));
  for (std::size_t i = 0; i < 6; ++i) {
    const bool angle = i == 2 || i == 4 || i == 5;
    out += fmt::format("{:>7} = {:>14.6e} {}\n", r["order"][i].get<std::string>(), r["pose"][i].get<double>(),
                       angle ? "rad" : "m");
  }
  return out;
}

json failures(const core::PlatformConfig& config) {
  json list = json::array();
  for (const auto& f : core::analyse_single_and_double_failures(core::actuation_matrix(config.l1_m, config.l2_m))) {
    json row = {{"failed", coil_numbers(f.failed)}, {"controllable", f.controllable}, {"rank", f.rank}};
    if (!f.controllable) {
      row["lost_direction"] = to_std(f.lost_direction);
      row["lost"] = f.lost_label;
    }
    list.push_back(row);
  }
  return list;
}

std::string render_failures(const json& list) {
  std::string out = "failed coils   controllable  rank  lost wrench direction\n";
  int survivable = 0;
  for (const auto& f : list) {
    survivable += f["controllable"].get<bool>();
    std::string coils;
    for (const auto& c : f["failed"]) coils += (coils.empty() ? "" : ",") + std::to_string(c.get<int>());
    out += fmt::format("{:<14} {:<13} {:>4}  {}\n", coils, f["controllable"].get<bool>() ? "yes" : "NO",
                       f["rank"].get<int>(), f.value("lost", ""));
  }
  out += fmt::format("{} of {} failure sets keep all six DOF controllable\n", survivable, list.size());
  return out;
}

json loop(const LoopArgs& args, const core::PlatformConfig& config) {
  const int axis = axis_index(args.axis);
  if (!(std::isfinite(args.velocity_cutoff_hz) && args.velocity_cutoff_hz > 0.0))
    throw UsageError("--velocity-cutoff-hz: must be > 0 Hz");
  const auto& gains = config.control.axes[static_cast<std::size_t>(axis)];
  const core::AxisPlant plant = core::flown_axis_plant(config, axis, args.velocity_cutoff_hz);
  const core::LoopAnalysis la(gains, plant, config.control.loop_rate_hz);
  using core::LoopModel;
  json trans = json::array();
  for (const double f : args.frequencies_hz) {
    if (!(f > 0.0)) throw UsageError("--frequencies: every frequency must be > 0 Hz");
    const double mag = std::abs(la.transmissibility(f, LoopModel::kDigital));
    trans.push_back({{"f_hz", f}, {"magnitude", mag}, {"db", 20.0 * std::log10(mag)}});
  }
  const double peak_hz = la.transmissibility_peak_hz(LoopModel::kDigital);
  return {{"axis", args.axis},
          {"inertia", plant.inertia},
          {"plant",
           {{"cable_stiffness", plant.cable_stiffness},
            {"cable_damping", plant.cable_damping},
            {"compensated_stiffness", plant.compensated_stiffness},
            {"compensated_damping", plant.compensated_damping},
            {"residual_stiffness", plant.cable_stiffness - plant.compensated_stiffness},
            {"velocity_cutoff_hz", plant.velocity_cutoff_hz},
            {"output_delay_samples", plant.output_delay_samples},
            {"accel_measured", plant.accel_measured}}},
          {"crossover_hz", la.crossover_hz(LoopModel::kDigital)},
          {"phase_margin_deg", la.phase_margin_deg(LoopModel::kDigital)},
          {"closed_loop_cutoff_hz", la.closed_loop_cutoff_hz(LoopModel::kDigital)},
          {"transmissibility_cutoff_hz", la.transmissibility_cutoff_hz(LoopModel::kDigital)},
          {"transmissibility_peak_hz", peak_hz},
          {"transmissibility_peak_db", 20.0 * std::log10(std::abs(la.transmissibility(peak_hz, LoopModel::kDigital)))},
          {"slope_db_per_decade_1_10hz", la.transmissibility_slope_db_per_decade(1.0, 10.0, LoopModel::kDigital)},
          {"slope_db_per_decade_10_100hz", la.transmissibility_slope_db_per_decade(10.0, 100.0, LoopModel::kDigital)},
          {"stable", la.spectral_radius() < 1.0},
          {"transmissibility", trans}};
}

std::string render_loop(const json& r) {
  const json& p = r["plant"];
  std::string out = fmt::format("axis {} (inertia {:.4g}), digital loop as flown: ZOH plant, u[k] held from t_k",
                                r["axis"].get<std::string>(), r["inertia"].get<double>());
  const int delay = p["output_delay_samples"].get<int>();
  out += delay == 0 ? "\n" : fmt::format(" plus {} sample(s) of output delay\n", delay);
  out += fmt::format("cable {:.4g} stiffness, {:.4g} damping; compensated {:.4g} on the measured pose, {:.4g} on the "
                     "velocity estimate ({:.4g} Hz low-pass); residual stiffness {:.4g}\n",
                     p["cable_stiffness"].get<double>(), p["cable_damping"].get<double>(),
                     p["compensated_stiffness"].get<double>(), p["compensated_damping"].get<double>(),
                     p["velocity_cutoff_hz"].get<double>(), p["residual_stiffness"].get<double>());
  if (!p["accel_measured"].get<bool>()) out += "no accelerometer on this axis: acceleration compensation input 0\n";
  out += fmt::format("crossover            {:8.3f} Hz\n", r["crossover_hz"].get<double>());
  out += fmt::format("phase margin         {:8.1f} deg\n", r["phase_margin_deg"].get<double>());
  out += fmt::format("closed-loop cut-off  {:8.3f} Hz (-3 dB of L/(1+L))\n", r["closed_loop_cutoff_hz"].get<double>());
  out += fmt::format("isolation cut-off    {:8.3f} Hz (-3 dB of x_f/x_b past its peak of {:.1f} dB at {:.3f} Hz)\n",
                     r["transmissibility_cutoff_hz"].get<double>(), r["transmissibility_peak_db"].get<double>(),
                     r["transmissibility_peak_hz"].get<double>());
  out += fmt::format("slope 1-10 Hz        {:8.1f} dB/decade\n", r["slope_db_per_decade_1_10hz"].get<double>());
  out += fmt::format("slope 10-100 Hz      {:8.1f} dB/decade\n", r["slope_db_per_decade_10_100hz"].get<double>());
  out += fmt::format("closed loop stable   {}\n", r["stable"].get<bool>() ? "yes" : "NO");
  out += "   f (Hz)   |x_f/x_b|      dB\n";
  for (const auto& t : r["transmissibility"]) {
    out += fmt::format("{:>9.3g} {:>11.4g} {:>7.1f}\n", t["f_hz"].get<double>(), t["magnitude"].get<double>(),
                       t["db"].get<double>());
  }
  return out;
}

json fit(const FitArgs& args) {
  if (args.coil < 1 || args.coil > 8) throw UsageError("--coil: coil numbers are 1..8");
  if (args.max_order < 1 || args.max_order > 5) throw UsageError("--max-order: 1..5");
  const auto grid = core::read_calibration_grid(args.grid_file);
  json orders = json::array();
  for (const auto& f : core::fit_orders(grid, args.coil, args.max_order)) {
    orders.push_back({{"order", f.order},
                      {"r_squared", f.r_squared},
                      {"rmse_npa", f.rmse_npa},
                      {"coefficients", std::vector<double>(f.coefficients.data(),
                                                           f.coefficients.data() + f.coefficients.size())}});
  }
  return {{"grid", args.grid_file}, {"coil", args.coil}, {"points", grid.size()}, {"fits", orders}};
}

std::string render_fit(const json& r) {
  std::string out = fmt::format("{}: coil {}, {} grid points\norder        R^2    RMSE (N/A)\n",
                                r["grid"].get<std::string>(), r["coil"].get<int>(), r["points"].get<std::size_t>());
  for (const auto& f : r["fits"]) {
    out += fmt::format("{:>5} {:>10.6f} {:>13.4e}\n", f["order"].get<int>(), f["r_squared"].get<double>(),
                       f["rmse_npa"].get<double>());
  }
  return out;
}

}  // namespace mvip::analyze
