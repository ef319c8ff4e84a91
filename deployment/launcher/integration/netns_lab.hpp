// A small network of its own for the two-computer test: one network
// namespace per computer and one for the bus, a Linux bridge in the bus
// namespace, and one veth "cable" per computer (bus0 inside the computer,
// a bridge port named after the computer on the bus side). Cutting a
// computer's cable is one `ip link set <port> down` in the bus namespace.
// Names start with mvip-t<pid>- so parallel runs never collide; the
// destructor deletes every namespace (and with them the veths and the
// bridge) even when a test fails, and the constructor first deletes those
// left by runs whose process is gone.
#pragma once

#include <stdexcept>
#include <string>
#include <vector>

namespace mvip::deployment::testing {

// The machine does not let this process create namespaces (not root, no
// CAP_NET_ADMIN, no `ip`): the reason, for a GTEST_SKIP.
class NamespacesUnavailable : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class NetnsLab {
 public:
  // Computers get 10.77.0.1, .2, ... in order. Throws NamespacesUnavailable
  // if the first `ip netns add` is refused, std::runtime_error naming the
  // command if a later step fails (after deleting what it made).
  explicit NetnsLab(std::vector<std::string> computers);
  ~NetnsLab();
  NetnsLab(const NetnsLab&) = delete;
  NetnsLab& operator=(const NetnsLab&) = delete;

  static constexpr const char* kInterface = "bus0";  // every computer's cable, inside its namespace
  std::string ns(const std::string& computer) const;  // the namespace's full name
  std::string address(const std::string& computer) const;
  std::vector<std::string> exec_prefix(const std::string& computer) const;  // ip netns exec NS
  // Plugs (up) or cuts (down) the computer's cable at the bridge.
  void set_cable(const std::string& computer, bool up);

 private:
  std::size_t index(const std::string& computer) const;
  void ip(const std::vector<std::string>& args);  // throws naming the command and its output
  std::string prefix_;
  std::vector<std::string> computers_;
  std::vector<std::string> created_;
};

// Deletes namespaces named mvip-t<pid>-* whose pid is no longer running.
void delete_stale_namespaces();

}  // namespace mvip::deployment::testing
