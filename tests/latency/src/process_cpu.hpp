// CPU time of the processes under test, from /proc/<pid>/stat (user +
// system time of all their threads), over the measured span only: the
// benchmark reports it per process next to the latency.
#pragma once

#include <sys/types.h>

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace mvip::latency {

// utime + stime in clock ticks from the text of /proc/<pid>/stat; nullopt
// when the text is not of that form. (The command name, field 2, may hold
// spaces and parentheses: fields are counted after its last ')'.)
std::optional<std::uint64_t> cpu_ticks_from_stat(std::string_view stat_text);

struct ProcessCpu {
  std::string name;
  pid_t pid = 0;
  double percent_of_one_core = 0.0;  // negative: the process was gone at the end
};

class ProcessCpuMeter {
 public:
  // "name=pid"; throws std::invalid_argument otherwise.
  void watch(const std::string& name_eq_pid);
  void start();  // reads every watched process now
  // CPU used since start() over `seconds` of wall time, one entry per process.
  std::vector<ProcessCpu> stop(double seconds) const;

 private:
  struct Watched {
    std::string name;
    pid_t pid = 0;
    std::optional<std::uint64_t> start_ticks;
  };
  std::vector<Watched> watched_;
};

}  // namespace mvip::latency
