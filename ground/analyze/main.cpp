// mvip-analyze: the flight core's numbers, checked from outside. Only
// option parsing and output here; the computations are in analyze_commands.
#include <CLI/CLI.hpp>
#include <iostream>

#include "analyze_commands.hpp"
#include "calibration_grid_tool.hpp"
#include "mvip/core/platform_config_loader.hpp"
#include "value_list.hpp"

namespace {

using namespace mvip::analyze;

struct Output {
  bool json = false;
  std::string config_file = MVIP_DEFAULT_PLATFORM_FILE;
};

void add_output_options(CLI::App* sub, Output& out) {
  sub->add_flag("--json", out.json, "print JSON instead of a table");
  sub->add_option("--config", out.config_file, "platform YAML")->capture_default_str();
}

template <class Compute, class Render>
void emit(const Output& out, Compute compute, Render render) {
  const auto result = compute();
  std::cout << (out.json ? result.dump(2) + "\n" : render(result));
}

// CLI11 would only say "A subcommand is required"; name the valid ones.
void reject_unknown_command(const CLI::App& app, int argc, char** argv) {
  if (argc < 2 || argv[1][0] == '-') return;
  std::string valid;
  for (const auto* sub : app.get_subcommands({})) {
    if (sub->get_name() == argv[1]) return;
    valid += (valid.empty() ? "" : ", ") + sub->get_name();
  }
  throw UsageError("unknown command '" + std::string(argv[1]) + "': valid commands are " + valid);
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"mvip-analyze: allocation, pose, failure and loop figures of the MVIP flight core"};
  app.require_subcommand(1);
  Output out;

  std::string wrench, force_constants, failed;
  std::optional<double> limit;
  auto* alloc = app.add_subcommand("allocate", "minimum-energy coil currents for a wrench");
  alloc->add_option("--wrench", wrench, "Fx,Fy,Fz,tx,ty,tz (N, N*m)")->required();
  alloc->add_option("--force-constants", force_constants, "q1,...,q8 (N/A) at the current pose");
  alloc->add_option("--failed", failed, "failed coils, e.g. 1,3");
  alloc->add_option("--current-limit", limit, "A (default: platform limit)");
  add_output_options(alloc, out);

  std::string psd, arms;
  auto* pose_cmd = app.add_subcommand("pose", "floater pose from the six PSD readings (eq. 9)");
  pose_cmd->add_option("--psd", psd, "p1y,p2y,p3y,p1z,p2z,p3z (m)")->required();
  pose_cmd->add_option("--psd-arms", arms, "d1,d2,d3 (m)");
  add_output_options(pose_cmd, out);

  auto* fail_cmd = app.add_subcommand("failures", "controllability of every single and double coil failure");
  add_output_options(fail_cmd, out);

  LoopArgs loop_args;
  std::string freqs;
  auto* loop_cmd = app.add_subcommand("loop", "linear figures of the configured loop as flown");
  loop_cmd->add_option("--axis", loop_args.axis, "x, y, z, rx, ry or rz")->capture_default_str();
  loop_cmd->add_option("--velocity-cutoff-hz", loop_args.velocity_cutoff_hz,
                       "corner of sensing's velocity estimate (its --velocity-cutoff-hz)")->capture_default_str();
  loop_cmd->add_option("--frequencies", freqs, "Hz list for the transmissibility table");
  add_output_options(loop_cmd, out);

  FitArgs fit_args;
  auto* fit_cmd = app.add_subcommand("fit", "fit eq. 11 to a calibration grid, orders 1..5");
  fit_cmd->add_option("--grid", fit_args.grid_file, "calibration grid CSV")->required();
  fit_cmd->add_option("--coil", fit_args.coil, "coil 1..8")->capture_default_str();
  fit_cmd->add_option("--max-order", fit_args.max_order, "1..5")->capture_default_str();
  add_output_options(fit_cmd, out);

  GridArgs grid_args;
  auto* grid_cmd = app.add_subcommand("grid", "write a simulated 10x10x10 calibration grid of the true field");
  grid_cmd->add_option("--out", grid_args.out_file, "CSV file to write")->required();
  grid_cmd->add_option("--noise", grid_args.noise_n, "force sensor noise, N (1 sigma)")->capture_default_str();
  add_output_options(grid_cmd, out);

  try {
    reject_unknown_command(app, argc, argv);
    app.parse(argc, argv);
    const auto config = mvip::core::load_platform_config(out.config_file);
    if (*alloc) {
      AllocateArgs a{parse_numbers(wrench, 6, "--wrench"), std::nullopt, {}, limit};
      if (!force_constants.empty()) a.force_constants = parse_numbers(force_constants, 8, "--force-constants");
      if (!failed.empty()) a.failed = parse_coil_numbers(failed, "--failed");
      emit(out, [&] { return allocate(a, config); }, render_allocate);
    } else if (*pose_cmd) {
      PoseArgs p{parse_numbers(psd, 6, "--psd"), std::nullopt};
      if (!arms.empty()) p.psd_arms = parse_numbers(arms, 3, "--psd-arms");
      emit(out, [&] { return pose(p, config); }, render_pose);
    } else if (*fail_cmd) {
      emit(out, [&] { return failures(config); }, render_failures);
    } else if (*loop_cmd) {
      if (!freqs.empty()) loop_args.frequencies_hz = parse_numbers(freqs, -1, "--frequencies");
      emit(out, [&] { return loop(loop_args, config); }, render_loop);
    } else if (*fit_cmd) {
      emit(out, [&] { return fit(fit_args); }, render_fit);
    } else if (*grid_cmd) {
      emit(out, [&] { return write_true_field_grid(grid_args, config); }, render_grid);
    }
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? 0 : 2;
  } catch (const UsageError& e) {
    std::cerr << "mvip-analyze: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    // Configuration or calibration files that cannot be read are bad input too.
    std::cerr << "mvip-analyze: " << e.what() << "\n";
    return 2;
  }
  return 0;
}
