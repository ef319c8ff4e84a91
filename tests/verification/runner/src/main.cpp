// mvip-verify: the verification campaign (issue #7). Only wiring: options,
// the campaign, the bounds, docs/results.md. See tests/verification/README.md.
#include <CLI/CLI.hpp>
#include <cstdio>
#include <filesystem>

#include "campaign.hpp"
#include "mvip/core/platform_config_loader.hpp"
#include "mvip/verification/plots.hpp"
#include "results_report.hpp"

namespace {

struct Options {
  std::string subset = "full", out = "docs", work = "build/verify", dds = "fast", tap_dds = "cyclone", bounds = MVIP_VERIFY_BOUNDS;
  std::uint32_t domain_base = 60;
};

void say(const std::string& line) {
  std::printf("%s\n", line.c_str());
  std::fflush(stdout);
}

std::string command_line(int argc, char** argv) {
  std::string c = "mvip-verify";
  for (int i = 1; i < argc; ++i) c += std::string(" ") + argv[i];
  return c;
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
  try {
    if (find_gnuplot().empty()) throw std::runtime_error("gnuplot is not on PATH (Debian package gnuplot-nox)");
    const Subset subset = o.subset == "ci" ? Subset::kCi : Subset::kFull;
    const std::string figures = o.out + "/results";
    std::filesystem::create_directories(figures);
    Campaign campaign(CampaignOptions{subset, figures, o.work, o.dds, o.domain_base, 20, o.tap_dds},
                      mvip::core::load_platform_config(MVIP_DEFAULT_PLATFORM_FILE));
    const CampaignResult result = campaign.run(scenarios_for(subset), say);
    const BoundVerdict verdict = check_headlines(bounds, result.headlines);
    for (const auto& line : verdict.lines) say(line);
    const ReportContext ctx{collect_provenance(MVIP_SOURCE_DIR, command_line(argc, argv)), o.subset, o.bounds};
    results_report(result, verdict, ctx).write(o.out + "/results.md");
    say("wrote " + o.out + "/results.md; campaign " + format_value(result.wall_s) + " s wall; bounds " +
        (verdict.all_pass ? "hold" : "FAIL"));
    return verdict.all_pass ? 0 : 1;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "mvip-verify: the campaign could not complete: %s\n", e.what());
    return 1;
  }
}
