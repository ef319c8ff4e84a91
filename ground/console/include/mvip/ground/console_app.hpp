// The whole of mvip-ground behind main(): options, participant, subcommand.
// Exit codes as in console_commands.hpp.
#pragma once

#include <ostream>

namespace mvip::ground {

int run_console(int argc, char** argv, std::ostream& out, std::ostream& err);

}  // namespace mvip::ground
