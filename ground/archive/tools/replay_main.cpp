// mvip-replay: publishes an archive's samples again with their recorded timing.
#include <sys/prctl.h>

#include <iostream>

#include "mvip/archive/replayer.hpp"
#include "mvip/archive/tool_main.hpp"
#include "mvip/archive/typed_topics.hpp"
#include "mvip/runtime/component_options.hpp"
#include "mvip/runtime/shutdown.hpp"

using namespace mvip;

int main(int argc, char** argv) {
  CLI::App app("Replays an MVIP archive onto the bus (docs/archive.md)", "mvip-replay");
  runtime::CommonOptions common;
  runtime::add_common_options(app, common, "replay");
  std::string path, rate = "1", topic_list;
  archive::ReplayOptions options;
  double wait_s = 5;
  app.add_option("archive", path, "archive file")->required();
  app.add_option("--rate", rate, "speed factor F (> 0) or max")->capture_default_str();
  app.add_option("--topics", topic_list, "comma-separated topics (default: all in the archive)");
  app.add_option("--from", options.from_s, "start at S seconds after the first sample");
  app.add_option("--to", options.to_s, "stop at S seconds after the first sample");
  app.add_option("--loop", options.loops, "play the selection N times")->check(CLI::PositiveNumber)->capture_default_str();
  app.add_option("--wait-readers", wait_s, "wait at most S seconds for readers to match")->capture_default_str();
  bool paused = false;
  app.add_flag("--start-paused", paused, "once matched, start on a line from standard input (not after a guessed pause)");
  return archive::tool_main(app, argc, argv, [&] {
    if (rate != "max") {
      std::size_t used = 0;
      double f = 0;
      try {
        f = std::stod(rate, &used);
      } catch (const std::exception&) {
      }
      if (used != rate.size() || !(f > 0)) throw archive::ArchiveError("--rate " + rate + ": use a number > 0 or max");
      options.rate = f;
    }
    for (const auto& t : archive::select_topics(topic_list)) {
      if (!topic_list.empty()) options.topics.emplace_back(t.name);
    }
    options.reader_wait = std::chrono::milliseconds(static_cast<long>(wait_s * 1000));
    if (paused) options.start_gate = [] { archive::wait_for_start_line("mvip-replay"); };
    archive::ArchiveReader reader(path);
    // Sleeps end up to 50 us late by default (timer slack); the schedule wants them on time.
    prctl(PR_SET_TIMERSLACK, 1UL);
    runtime::install_shutdown_handlers();
    auto participant = bus::create_participant(runtime::participant_config(common));
    const auto report = archive::replay(reader, *participant, options);
    for (const auto& t : report.topics_without_readers) std::cout << "mvip-replay: warning: no reader matched " << t << "\n";
    std::cout << "mvip-replay: sent " << report.sent << " samples in " << report.seconds << " s ("
              << (report.seconds > 0 ? static_cast<double>(report.sent) / report.seconds : 0.0) << " samples/s)";
    if (options.rate) {
      std::cout << "; timing error (actual - scheduled): p50 " << report.timing.p50_us << " us, p99 "
                << report.timing.p99_us << " us, max " << report.timing.max_us << " us";
      if (report.slips > 0)
        std::cout << "; " << report.slips << " stall(s) shifted the rest of the schedule by " << report.slipped_ms
                  << " ms in all";
    }
    std::cout << std::endl;
    return 0;
  });
}
