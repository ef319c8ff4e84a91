// The shared main() of the archive tools: parses the command line, runs the
// body, and turns errors into one clear line on stderr and an exit code:
// 0 success, 1 the body's "no" (archives differ, problems found), 2 bad
// input (options, files, archives), 3 unconfined network configuration.
#pragma once

#include <CLI/CLI.hpp>
#include <functional>

namespace mvip::archive {

int tool_main(CLI::App& app, int argc, char** argv, const std::function<int()>& body);

}  // namespace mvip::archive
