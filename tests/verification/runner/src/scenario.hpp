// One figure group of the campaign (issue #7, items 1-8): which runs it reads,
// what it keeps of each (the records are large and dropped after each run),
// and the section of docs/results.md it writes. Runs are shared by name:
// scenarios that read the same RunPlan get the same run.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "mvip/core/platform_config.hpp"
#include "run_plans.hpp"
#include "system_run.hpp"

namespace mvip::verification {

// One line of a results table: the figure beside the paper's value.
struct FigureRow {
  std::string quantity;
  std::string paper;     // the paper's value as text, or "—"
  std::string measured;  // formatted from the run
  std::string unit;
  std::string met;       // "yes", "no" or "—" (no paper value to meet)
  std::string note;
};

struct Section {
  std::string title;
  std::string text;                 // how it was measured, and what differs and why
  std::vector<FigureRow> rows;
  std::vector<std::string> images;  // PNG file names in the figure directory
};

// A figure the bounds file can hold (name = its key in bounds.yaml).
struct Headline {
  std::string name;
  double value;
};

struct ScenarioContext {
  const RunPlans& plans;
  std::string figure_dir;             // where PNGs go (docs/results or the CI output)
  core::PlatformConfig platform;      // the nominal platform (flight software's model)
};

class Scenario {
 public:
  virtual ~Scenario() = default;
  virtual std::string name() const = 0;
  virtual std::vector<RunPlan> runs(const ScenarioContext& ctx) const = 0;
  // Called once per run this scenario listed, right after the run.
  virtual void observe(const ScenarioContext& ctx, const RunPlan& plan, const RunOutcome& run) = 0;
  // After every run: the section (plots written now).
  virtual Section section(const ScenarioContext& ctx) = 0;
  virtual std::vector<Headline> headlines() const { return {}; }
};

// Formatting shared by the scenarios: a number with `digits` decimals, "n/a" for NaN.
std::string fixed(double v, int digits);
// "yes"/"no" from a comparison, "—" when the value is NaN.
std::string met_if(bool ok, double v);
// A run that failed, as a row of its own (the figures it could not give are not faked).
FigureRow failed_run_row(const std::string& run, const RunOutcome& out);

}  // namespace mvip::verification
