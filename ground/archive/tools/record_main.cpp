// mvip-record: subscribes to the bus and writes every sample into an archive.
#include <iostream>

#include "mvip/archive/recorder.hpp"
#include "mvip/archive/tool_main.hpp"
#include "mvip/archive/typed_topics.hpp"
#include "mvip/runtime/component_options.hpp"
#include "mvip/runtime/shutdown.hpp"

using namespace mvip;

namespace {
// Until shutdown or `until`; with `progress` the matched writers on stderr
// whenever their number changes: what a publisher started paused waits for.
void record_until(const archive::Recorder& recorder, std::chrono::steady_clock::time_point until, bool progress) {
  int matched = -1;
  while (std::chrono::steady_clock::now() < until) {
    if (progress && recorder.matched_writers() != matched) {
      matched = recorder.matched_writers();
      std::cerr << "matched writers " << matched << std::endl;
    }
    const auto step = std::min<std::chrono::nanoseconds>(std::chrono::milliseconds(50), until - std::chrono::steady_clock::now());
    if (runtime::wait_for_shutdown(step)) return;
  }
}
}  // namespace

int main(int argc, char** argv) {
  CLI::App app("Records MVIP bus topics into an archive (docs/archive.md)", "mvip-record");
  runtime::CommonOptions common;
  runtime::add_common_options(app, common, "recorder");
  std::string output, topic_list;
  double duration_s = 0;
  bool progress = false;
  app.add_option("-o,--output", output, "archive file to create (must not exist)")->required();
  app.add_option("--topics", topic_list, "comma-separated topics (default: all)");
  app.add_option("--duration", duration_s, "stop after S seconds (default: until SIGINT/SIGTERM)")->check(CLI::NonNegativeNumber);
  app.add_flag("--progress", progress,
               "print the committed sample count after every commit, and the matched writers when they change");
  return archive::tool_main(app, argc, argv, [&] {
    const auto topics = archive::select_topics(topic_list);
    runtime::install_shutdown_handlers();
    const auto config = runtime::participant_config(common);
    auto participant = bus::create_participant(config);
    archive::ArchiveWriter writer(output, {"mvip-record", bus::to_string(config.stack), config.domain_id});
    archive::RecorderOptions options;
    if (progress) options.on_commit = [](std::uint64_t n) { std::cerr << "committed " << n << std::endl; };
    options.on_failure = [](const std::string&) { runtime::request_shutdown(); };  // stop() throws it: exit 2
    archive::Recorder recorder(*participant, topics, writer, options);
    std::cout << "mvip-record: recording " << topics.size() << " topics on domain " << config.domain_id << " via "
              << bus::to_string(config.stack) << " into " << output << std::endl;
    const auto limit = duration_s > 0 ? std::chrono::duration<double>(duration_s) : std::chrono::hours(24 * 365);
    record_until(recorder, std::chrono::steady_clock::now() + std::chrono::duration_cast<std::chrono::nanoseconds>(limit),
                 progress);
    const auto stats = recorder.stop();
    std::cout << "mvip-record: recorded " << stats.recorded << " samples; dropped " << stats.dropped()
              << " (readers lost " << stats.samples_lost << ", queue overflow " << stats.queue_overflow << ")"
              << std::endl;
    return 0;
  });
}
