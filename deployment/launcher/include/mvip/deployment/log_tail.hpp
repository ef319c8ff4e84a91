// Aggregates the processes' logs on the launcher's output: new complete
// lines of each log file, prefixed with the process name.
#pragma once

#include <cstdint>
#include <functional>
#include <map>
#include <string>

namespace mvip::deployment {

class LogTail {
 public:
  explicit LogTail(std::function<void(const std::string&)> print) : print_(std::move(print)) {}
  void follow(const std::string& name, const std::string& path);
  void poll();  // prints "[name] line" for every new complete line

 private:
  struct Followed {
    std::string path;
    std::uintmax_t offset = 0;
  };
  std::map<std::string, Followed> files_;
  std::function<void(const std::string&)> print_;
};

}  // namespace mvip::deployment
