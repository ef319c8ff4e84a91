// mvip-archive: inspects archives: info, export, verify, diff.
#include <iostream>

#include "mvip/archive/inspect.hpp"
#include "mvip/archive/mcap_export.hpp"
#include "mvip/archive/tool_main.hpp"

using namespace mvip;

int main(int argc, char** argv) {
  CLI::App app("Inspects MVIP archives (docs/archive.md); never modifies them", "mvip-archive");
  app.require_subcommand(1);
  std::string path, other, topic, format = "csv", mcap, csv_dir;
  auto* info = app.add_subcommand("info", "metadata, topics and sample counts");
  info->add_option("archive", path)->required();
  auto* exp = app.add_subcommand("export", "one topic as CSV or JSON on stdout, or everything as MCAP or CSV files");
  exp->add_option("archive", path)->required();
  auto* topic_opt = exp->add_option("--topic", topic, "one topic on stdout, e.g. mvip/event");
  exp->add_option("--format", format, "with --topic: csv or json")->capture_default_str()->needs(topic_opt);
  auto* mcap_opt = exp->add_option("--mcap", mcap, "every topic into this MCAP file (Foxglove, PlotJuggler)");
  auto* csv_opt = exp->add_option("--csv", csv_dir, "every topic into this folder, one CSV file each");
  topic_opt->excludes(mcap_opt, csv_opt);
  mcap_opt->excludes(csv_opt);
  exp->final_callback([&] {
    if (topic.empty() && mcap.empty() && csv_dir.empty()) throw CLI::RequiredError("one of --topic, --mcap, --csv");
  });
  auto* ver = app.add_subcommand("verify", "integrity, every sample decodes; exit 1 on problems");
  ver->add_option("archive", path)->required();
  auto* dif = app.add_subcommand("diff", "compare two archives sample by sample; exit 1 when they differ");
  dif->add_option("a", path)->required();
  dif->add_option("b", other)->required();
  return archive::tool_main(app, argc, argv, [&] {
    archive::ArchiveReader a(path);
    if (info->parsed()) archive::print_info(a, std::cout);
    if (exp->parsed() && !mcap.empty()) {
      std::cout << "wrote " << archive::export_mcap(a, mcap) << " messages to " << mcap << std::endl;
    } else if (exp->parsed() && !csv_dir.empty()) {
      std::cout << "wrote " << archive::export_csv_dir(a, csv_dir) << " CSV files to " << csv_dir << std::endl;
    } else if (exp->parsed()) {
      archive::export_topic(a, topic, archive::parse_export_format(format), std::cout);
    }
    if (ver->parsed()) {
      const auto report = archive::verify(a);
      for (const auto& p : report.problems) std::cout << "problem: " << p << "\n";
      for (const auto& n : report.notes) std::cout << "note: " << n << "\n";
      std::cout << "archive " << path << ": " << (report.problems.empty() ? "OK" : "PROBLEMS") << ", "
                << report.samples << " samples in " << a.topics().size() << " topics" << std::endl;
      return report.problems.empty() ? 0 : 1;
    }
    if (dif->parsed()) {
      archive::ArchiveReader b(other);
      const auto report = archive::diff(a, b);
      for (const auto& t : report.identical_topics) std::cout << "same: " << t << "\n";
      for (const auto& d : report.differences) std::cout << "DIFFERENT: " << d << "\n";
      std::cout << (report.identical() ? "archives are identical" : "archives differ") << std::endl;
      return report.identical() ? 0 : 1;
    }
    return 0;
  });
}
