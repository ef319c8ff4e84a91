// The shared main() of the archive tools: parses the command line, runs the
// body, and turns errors into one clear line on stderr and an exit code:
// 0 success, 1 the body's "no" (archives differ, problems found), 2 bad
// input (options, files, archives), 3 unconfined network configuration.
#pragma once

#include <CLI/CLI.hpp>
#include <functional>

namespace mvip::archive {

int tool_main(CLI::App& app, int argc, char** argv, const std::function<int()>& body);

// --start-paused of the publishing tools: says on stderr that `tool`'s
// writers are matched, then waits for a line (or the end) of standard input.
// A writer sees a reader a moment before the reader sees the writer, and
// volatile samples sent in between are lost (docs/interop.md); only the
// reading side can tell when it is ready, so whoever watches it (an operator,
// a test reading mvip-record --progress) starts the publisher.
void wait_for_start_line(const std::string& tool);

}  // namespace mvip::archive
