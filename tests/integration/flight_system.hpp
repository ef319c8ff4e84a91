// The whole flight component set as separate processes, for the integration
// tests: each component its own mvip-<component> process on a DDS stack of
// the test's choosing, on the test's own domain, every one bounded by
// --run-for and killed with the test (ChildProcess). Logs go to a directory
// per test, printed when a test fails.
#pragma once

#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "mvip/runtime/child_process.hpp"

namespace mvip::integration {

struct FlightSystemSpec {
  std::uint32_t domain = 30;
  std::string default_stack = "fast";
  std::map<std::string, std::string> stacks;  // component -> fast|cyclone, overriding the default
  std::string pacing = "lockstep";            // the plant's --pacing
  std::vector<std::string> plant_args;        // e.g. --excitation, --fault
  std::map<std::string, std::vector<std::string>> args;  // more arguments per component, e.g. control --setpoint
  std::vector<std::string> components = {"health", "allocation", "control", "sensing", "calibration", "plant"};
  double run_for_s = 150.0;                   // every process stops by itself after this
  // The only domain the replay identity may join (and the recorder besides
  // `domain`); empty: domain + 1.
  std::optional<std::uint32_t> replay_domain;
};

// The whole text of a (log) file; empty when it cannot be read.
std::string read_text(const std::string& path);

class FlightSystem {
 public:
  // Starts every component in spec.components order. Throws std::runtime_error
  // naming an executable that is missing.
  // DDS Security is on (docs/security.md): the constructor makes a CA and the
  // identities of every component, of the test's probe ("it_probe", which
  // also commands), the console, recorder and replay in the log folder, and
  // points this process's environment at them (MVIP_SECURITY_DIR), so that
  // the test's own participants and the tools it starts use them too.
  explicit FlightSystem(FlightSystemSpec spec);
  ~FlightSystem();  // stops them in reverse order (SIGTERM, then SIGKILL)

  const FlightSystemSpec& spec() const { return spec_; }
  const std::string& stack_of(const std::string& component) const;
  runtime::ChildProcess& process(const std::string& component);
  const std::string& security_dir() const { return security_dir_; }
  // Every component still running; the names of those that are not, else empty.
  std::string not_running();
  // The last `max_bytes` of every component's log, for a failure message.
  std::string logs(std::size_t max_bytes = 2000) const;

 private:
  FlightSystemSpec spec_;
  std::string log_dir_;
  std::string security_dir_;
  std::vector<std::pair<std::string, std::unique_ptr<runtime::ChildProcess>>> processes_;
};

}  // namespace mvip::integration
