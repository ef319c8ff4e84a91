#include "mvip/deployment/log_tail.hpp"

#include <fstream>

namespace mvip::deployment {

void LogTail::follow(const std::string& name, const std::string& path) { files_[name] = Followed{path, 0}; }

void LogTail::poll() {
  for (auto& [name, f] : files_) {
    std::ifstream in(f.path, std::ios::binary);
    if (!in) continue;
    in.seekg(static_cast<std::streamoff>(f.offset));
    std::string line;
    // Only complete lines: a half-written line is printed at the next poll.
    while (std::getline(in, line) && !in.eof()) {
      f.offset += line.size() + 1;
      print_("[" + name + "] " + line);
    }
  }
}

}  // namespace mvip::deployment
