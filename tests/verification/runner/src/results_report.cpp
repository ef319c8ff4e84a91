#include "results_report.hpp"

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

constexpr const char* kDifferences =
    "Why figures differ from the paper. The paper's numbers are measured on the hardware in a ground test; these "
    "come from the simulated plant (docs/algorithms/plant.md) with its modelled sensor noise, quantisation, 8 % force "
    "scale error and 12 % field variation, and from the flight software's own model. The cable is the spring-damper "
    "of eq. 13 with the same values in plant and model, so the feedback linearisation cancels it up to the loop's "
    "delay; the plant has no mains interference (the paper's 55 Hz line), no unmodelled cable or actuator dynamics "
    "and no structural modes, so the high-frequency slope is set by the control law, the 2 kHz loop delay and the "
    "sensor noise only (the paper attributes its flatter slope above 20 Hz to exactly those unmodelled dynamics); "
    "where the floater's response at a tone falls to the accelerometer noise (2e-5 g per sample), the lock-in "
    "magnitude flattens and the fitted 10-100 Hz slope is shallower than the loop's.\n\n"
    "Cut-off: the loops are tuned as the paper's section 4.3 says (crossover 0.6 Hz; 35 deg of phase margin where "
    "the paper asks 30), and the paper's own design figure for that tuning is a 1 Hz closed-loop cut-off (Fig. 10b); "
    "we measure 1.08 Hz (-3 dB), the design analysis gives 1.17 Hz (docs/algorithms/control.md). The paper's 0.8 Hz "
    "is read off a measured curve without saying how; a lower crossover would lower it, at the price of the step "
    "response and the stroke used at the worst case.\n\n"
    "Contouring: the I-PD law of eq. 29 feeds the setpoint through the integral term only, so a moving setpoint is "
    "followed with a lag and a radius error that grow with its speed: a 6 mm circle in 20 s is tracked to about "
    "1.2 mm, not the paper's 2 um. The paper does not give its circle's speed or say how its reference entered the "
    "loop; a reference feed-forward (the reference's acceleration times the inertia, plus the P and D terms on the "
    "reference) would remove the lag and is the next change to the control law, not made yet.\n\n"
    "Lock-step runs do not depend on the machine's speed: the plant waits for each frame's currents. The "
    "ground's commands still arrive on the wall clock, so the platform time at which ISOLATE completes moves by "
    "a few hundred ms from run to run and the figures by a few per cent (e.g. position noise 0.27-0.30 um); "
    "real-time runs depend on the machine's load and are reported beside them.";

}  // namespace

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
  r.paragraph(kDifferences);
  r.section("Runs and wall times");
  r.paragraph("Each run starts the six processes on its own DDS domain (60-79 in turn), commands LEVITATE and "
              "ISOLATE once each and records every frame in-process. The machine is shared, so wall "
              "times are inflated by other work; lock-step results are not.");
  r.bullets(run_lines(result));
  return r;
}

}  // namespace mvip::verification
