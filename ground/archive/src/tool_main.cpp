#include "mvip/archive/tool_main.hpp"

#include <iostream>
#include <string>

#include "mvip/archive/sqlite.hpp"
#include "mvip/bus/participant_config.hpp"

namespace mvip::archive {

int tool_main(CLI::App& app, int argc, char** argv, const std::function<int()>& body) {
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int rc = app.exit(e);
    return rc == 0 ? 0 : 2;
  }
  const std::string tool = app.get_name();
  try {
    return body();
  } catch (const bus::ConfinementError& e) {
    std::cerr << tool << ": refused: " << e.what() << "\n";
    return 3;
  } catch (const std::exception& e) {  // ArchiveError, BusError, CdrError, bad values
    std::cerr << tool << ": error: " << e.what() << "\n";
    return 2;
  }
}

void wait_for_start_line(const std::string& tool) {
  std::cerr << tool << ": writers matched; waiting for a line on standard input to start" << std::endl;
  std::string line;
  std::getline(std::cin, line);
}

}  // namespace mvip::archive
