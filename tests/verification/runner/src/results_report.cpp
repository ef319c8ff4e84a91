#include "results_report.hpp"

#include <iomanip>
#include <sstream>

#include "mvip/core/actuation_matrix.hpp"
#include "mvip/core/actuator_model.hpp"
#include "mvip/core/coil_geometry.hpp"
#include "mvip/core/current_allocator.hpp"
#include "mvip/core/loop_analysis.hpp"
#include "mvip/core/true_force_field.hpp"

namespace mvip::verification {
namespace {

Met met_of(const std::string& text) {
  if (text == "yes") return Met::kYes;
  if (text == "no") return Met::kNo;
  return Met::kNotApplicable;
}

std::vector<ResultRow> rows_of(const Section& s) {
  std::vector<ResultRow> out;
  for (const auto& r : s.rows) out.push_back({r.quantity, r.paper, r.measured, r.unit, met_of(r.met), r.note});
  return out;
}

std::vector<std::string> run_lines(const CampaignResult& result) {
  std::vector<std::string> out;
  for (const auto& t : result.timings) {
    out.push_back("`" + t.run + "` (" + t.pacing + "): " + format_value(t.wall_s) + " s wall for " +
                  format_value(t.platform_s) + " s of platform time, " + std::to_string(t.frames) + " frames (" +
                  std::to_string(t.missing_wrench) + " without their WrenchCommand, " + std::to_string(t.missing_currents) +
                  " without their CoilCurrents in the recorder's best-effort tap), " + t.status);
  }
  return out;
}

std::string percent(double fraction) {
  std::ostringstream o;
  o << std::showpos << std::fixed << std::setprecision(1) << 100.0 * fraction << " %";
  return o.str();
}

// Every number in it comes from the platform file or the code, none from a past run.
std::string differences(const core::PlatformConfig& p) {
  const core::Vec3 e = force_scale_error(p);
  const int x = core::kX;
  return "Why figures differ from the paper. The paper's numbers are measured on the hardware in a ground test; these "
         "come from the simulated plant (docs/algorithms/plant.md) with its modelled sensor noise and quantisation, and "
         "from the flight software's own model. That model is the calibrated actuator fit, which carries the measured " +
         format_value(p.truth.force_scale) + " force scale; what it does not know is each coil's spread, by which a "
         "commanded force comes out " + percent(e.x()) + " along x, " + percent(e.y()) + " along y and " +
         percent(e.z()) + " along z at the centre until CALIBRATE's rectification corrects it, and the y^4 term of the "
         "true field, which grows away from the centre. The "
         "cable is the spring-damper of eq. 13 (" + format_value(p.cable.stiffness(x)) + " N/m, " +
         format_value(p.cable.damping(x)) + " N s/m along x) in the plant and in the feedback linearisation alike: the "
         "spring is cancelled on the measured pose, the damper on the velocity estimate, whose low-pass (" +
         format_value(core::kFlownVelocityCutoffHz) + " Hz) leaves a residual that grows towards 100 Hz. The plant "
         "has no mains interference (the paper's 55 Hz line), no unmodelled cable or actuator dynamics and no "
         "structural modes, so the high-frequency slope is set by the control law, the sampling (each period's currents, "
         "computed from that period's samples, are held until the next) and that residual (the paper attributes its "
         "flatter slope above 20 Hz to exactly such unmodelled dynamics); where the floater's response at a tone falls "
         "to the accelerometer noise, the lock-in magnitude flattens and the fitted 10-100 Hz slope is shallower than "
         "the loop's.\n\n"
         "Cut-off: the loops are tuned as the paper's section 4.3 says (crossover 0.6 Hz; 35 deg of phase margin where "
         "the paper asks 30), and the paper's own design figure for that tuning is a 1 Hz closed-loop cut-off (Fig. "
         "10b). The transmissibility table gives the measured cut-off beside the analysis of the loop as flown "
         "(mvip-analyze loop: the compensated cable, the velocity estimate, the plant's hold), read on the same tones; "
         "a test holds the two within 0.05 Hz and 1 dB/decade (tests/verification/flown_loop). The paper's 0.8 Hz is "
         "read off a measured curve without saying how; a lower crossover would lower it, at the price of the step "
         "response and the stroke used at the worst case.\n\n"
         "Contouring: the I-PD law of eq. 29 feeds the setpoint through the integral term only, so a moving setpoint is "
         "followed with a lag and a radius error that grow with its speed (the contour section's figures), far from the "
         "paper's 2 um. The paper does not give its circle's speed or say how its reference entered the loop; a "
         "reference feed-forward (the reference's acceleration times the inertia, plus the P and D terms on the "
         "reference) would remove the lag.\n\n"
         "Lock-step runs do not depend on the machine's speed: the plant waits for each frame's currents. The "
         "ground's commands still arrive on the wall clock, so the platform time at which ISOLATE completes moves by "
         "a few hundred ms from run to run and the figures by a few per cent; real-time runs depend on the machine's "
         "load and are reported beside them.";
}

}  // namespace

core::Vec3 force_scale_error(const core::PlatformConfig& p) {
  const core::CoilGeometry geometry(p.l1_m, p.l2_m);
  const core::Vec8 q = core::force_constants(p.actuators, geometry.coil_positions_in_yokes(core::Pose{}));
  const core::CurrentAllocator allocator(core::actuation_matrix(p.l1_m, p.l2_m), p.limits.current_limit_a);
  const core::TrueForceField truth(p);
  core::Vec3 error;
  for (int axis = 0; axis < 3; ++axis) {
    const core::Vec6 unit = core::Vec6::Unit(axis);  // 1 N: far inside the current limit
    const auto currents = allocator.allocate(unit, q, core::all_coils_healthy()).currents;
    error(axis) = truth.wrench(currents, core::Mat3::Identity(), core::Vec3::Zero(), core::Vec3::Zero()).force(axis) - 1.0;
  }
  return error;
}

BoundVerdict check_headlines(const Bounds& bounds, const std::vector<Headline>& headlines) {
  BoundVerdict v;
  for (const auto& h : headlines) {
    if (!bounds.has(h.name)) {
      v.lines.push_back("(no bound) " + h.name + " = " + format_value(h.value));
      continue;
    }
    const BoundCheck c = bounds.check(h.name, h.value);
    v.all_pass = v.all_pass && c.pass;
    v.lines.push_back(c.text);
  }
  for (const auto& b : bounds.all()) {
    bool measured = false;
    for (const auto& h : headlines) measured = measured || h.name == b.name;
    if (!measured) {
      v.all_pass = false;
      v.lines.push_back("FAIL " + b.name + ": not measured by this subset");
    }
  }
  return v;
}

ReportBuilder results_report(const CampaignResult& result, const BoundVerdict& verdict, const ReportContext& ctx) {
  ReportBuilder r("Verification results (issue #7)", ctx.provenance);
  r.paragraph("Subset `" + ctx.subset + "`: " + std::to_string(result.timings.size()) + " runs of the six flight "
              "processes, campaign wall time " + format_value(result.wall_s) + " s. Regression bounds (" +
              ctx.bounds_file + "): " + (verdict.all_pass ? "all hold." : "at least one FAILS."));
  r.section("Headline bounds (what CI enforces)");
  r.paragraph("mvip-verify exits 1 when one of these fails. Each bound is the paper's figure or, where the simulation "
              "differs from it, the measured value with a margin; the note in the bounds file says which.");
  r.bullets(verdict.lines);
  for (const auto& s : result.sections) {
    r.section(s.title);
    r.paragraph(s.text);
    r.table(rows_of(s));
    for (const auto& png : s.images) r.image(s.title, "results/" + png);
  }
  r.section("Differences from the paper");
  r.paragraph(differences(ctx.platform));
  r.section("Runs and wall times");
  r.paragraph("Each run starts the six processes on its own DDS domain (60-79 in turn), commands LEVITATE and "
              "ISOLATE once each and records every frame in-process. The machine is shared, so wall "
              "times are inflated by other work; lock-step results are not.");
  r.bullets(run_lines(result));
  return r;
}

}  // namespace mvip::verification
