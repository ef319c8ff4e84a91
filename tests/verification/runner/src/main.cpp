// mvip-verify: the verification campaign (issue #7). Only wiring: options,
// the campaign, the bounds, docs/results.md. See tests/verification/README.md.
#include <CLI/CLI.hpp>
#include <cstdio>
#include <filesystem>
#include <optional>

#include "build_stamp.hpp"
#include "campaign.hpp"
#include "mvip/core/platform_config_loader.hpp"
#include "mvip/verification/plots.hpp"
#include "provenance.hpp"
#include "results_report.hpp"

namespace {

struct Options {
  std::string subset = "full", out = "docs", work = "build/verify", dds = "fast", tap_dds = "cyclone", bounds = MVIP_VERIFY_BOUNDS;
  std::uint32_t domain_base = 60;
  bool allow_dirty = false;
};

void say(const std::string& line) {
  std::printf("%s\n", line.c_str());
  std::fflush(stdout);
}

std::string command_line(int argc, char** argv) {
  std::vector<std::string> args{"mvip-verify"};
  for (int i = 1; i < argc; ++i) args.emplace_back(argv[i]);
  return mvip::verification::portable_command(args, MVIP_SOURCE_DIR);
}

// The provenance line, or nothing if the tree is not the commit's and
// --allow-dirty was not given (then every reason is printed).
std::optional<mvip::verification::Provenance> provenance(const Options& o, int argc, char** argv) {
  using namespace mvip::verification;
  const TreeState tree = tree_state(MVIP_SOURCE_DIR, report_outputs(o.out, MVIP_SOURCE_DIR));
  const std::vector<std::string> problems = provenance_problems(tree, build_stamp());
  std::string dirty;
  for (const auto& p : problems) dirty += (dirty.empty() ? "" : "; ") + p;
  if (!problems.empty() && !o.allow_dirty) {
    std::fprintf(stderr, "mvip-verify: the report would not be reproducible from commit %s:\n", short_commit(tree).c_str());
    for (const auto& p : problems) std::fprintf(stderr, "  - %s\n", p.c_str());
    std::fprintf(stderr, "commit (or stash) and rebuild, or pass --allow-dirty to write a report marked DIRTY\n");
    return std::nullopt;
  }
  return describe_run(command_line(argc, argv), short_commit(tree), dirty);
}

}  // namespace

int main(int argc, char** argv) {
  using namespace mvip::verification;
  Options o;
  CLI::App app{"mvip-verify: runs the verification campaign and writes <out>/results.md and <out>/results/*.png"};
  app.add_option("--subset", o.subset, "full (every figure) or ci (the headline figures, ~2 min)")
      ->capture_default_str()->check(CLI::IsMember({"full", "ci"}));
  app.add_option("--out", o.out, "where results.md and results/ go")->capture_default_str();
  app.add_option("--work", o.work, "scratch directory (generated platform files)")->capture_default_str();
  app.add_option("--tap-dds", o.tap_dds, "DDS stack of the runner's own tap and commands")
      ->capture_default_str()->check(CLI::IsMember({"fast", "cyclone"}));
  app.add_option("--dds", o.dds, "DDS stack of every flight process")->capture_default_str()->check(CLI::IsMember({"fast", "cyclone"}));
  app.add_option("--domain-base", o.domain_base, "runs use DDS domains base .. base+19 in turn")
      ->capture_default_str()->check(CLI::Range(0, 213));
  app.add_option("--bounds", o.bounds, "regression bounds (YAML)")->capture_default_str();
  app.add_flag("--allow-dirty", o.allow_dirty,
               "run from a tree with uncommitted changes or a binary built at another commit; the report says DIRTY");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 2;
  }
  Bounds bounds;
  try {
    bounds = Bounds::load(o.bounds);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "mvip-verify: %s\n", e.what());
    return 2;
  }
  const auto made_from = provenance(o, argc, argv);
  if (!made_from) return 2;
  try {
    if (find_gnuplot().empty()) throw std::runtime_error("gnuplot is not on PATH (Debian package gnuplot-nox)");
    const Subset subset = o.subset == "ci" ? Subset::kCi : Subset::kFull;
    const std::string figures = o.out + "/results";
    std::filesystem::create_directories(figures);
    const auto platform = mvip::core::load_platform_config(MVIP_DEFAULT_PLATFORM_FILE);
    Campaign campaign(CampaignOptions{subset, figures, o.work, o.dds, o.domain_base, 20, o.tap_dds}, platform);
    const CampaignResult result = campaign.run(scenarios_for(subset), say);
    const BoundVerdict verdict = check_headlines(bounds, result.headlines);
    for (const auto& line : verdict.lines) say(line);
    const ReportContext ctx{*made_from, o.subset, portable_path(std::filesystem::path(o.bounds).lexically_normal().string(),
                                                                  MVIP_SOURCE_DIR), platform};
    results_report(result, verdict, ctx).write(o.out + "/results.md");
    say("wrote " + o.out + "/results.md; campaign " + format_value(result.wall_s) + " s wall; bounds " +
        (verdict.all_pass ? "hold" : "FAIL"));
    return verdict.all_pass ? 0 : 1;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "mvip-verify: the campaign could not complete: %s\n", e.what());
    return 1;
  }
}
