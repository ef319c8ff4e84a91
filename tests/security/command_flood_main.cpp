// mvip-command-flood: sends junk ModeCommands at the flight system as fast
// as the bus takes them (command_flood.hpp says which), with a valid
// console identity: the flood of issue 14 item 5, for the RSS benchmark
// (tests/security/run-command-flood.sh). Not a test: it prints what it sent.
//
//   MVIP_SECURITY_DIR=RUN/security mvip-command-flood [--dds fast|cyclone] [--domain D]
//       [--name console] [--count 100000]
#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include <chrono>
#include <thread>

#include "command_flood.hpp"
#include "mvip/runtime/component_options.hpp"

int main(int argc, char** argv) {
  using namespace mvip;
  CLI::App app{"mvip-command-flood: junk ModeCommands at health (a benchmark's load, not a test)"};
  runtime::CommonOptions common;
  runtime::add_common_options(app, common, "console");
  std::uint64_t count = 100'000;
  app.add_option("--count", count, "junk commands to send")->capture_default_str();
  CLI11_PARSE(app, argc, argv);
  try {
    runtime::apply_log_level(common.log_level);
    auto participant = bus::create_participant(runtime::participant_config(common));
    auto writer = participant->create_writer(bus::topics::kModeCommand);
    if (!writer->wait_for_readers(1, std::chrono::seconds(10))) {
      fmt::print(stderr, "mvip-command-flood: no health reader matched within 10 s\n");
      return 3;
    }
    const auto r = security_test::flood(*writer, count, nullptr);
    fmt::print("mvip-command-flood: {} written, {} refused by the writer, in {:.1f} s\n", r.written, r.refused, r.seconds);
    std::this_thread::sleep_for(std::chrono::seconds(1));  // reliable: let the last ones go out
    return 0;
  } catch (const std::exception& e) {
    fmt::print(stderr, "mvip-command-flood: {}\n", e.what());
    return 1;
  }
}
