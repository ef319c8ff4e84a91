#include "netns_lab.hpp"

#include <signal.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <regex>
#include <sstream>

#include "launch_harness.hpp"

namespace mvip::deployment::testing {
namespace {

constexpr const char* kIp = "/usr/sbin/ip";
constexpr const char* kBridge = "br0";

ToolResult run_ip(const std::vector<std::string>& args) {
  std::vector<std::string> argv = {kIp};
  argv.insert(argv.end(), args.begin(), args.end());
  return run_tool(argv, std::chrono::seconds(10));
}

std::string command_text(const std::vector<std::string>& args) {
  std::string out = "ip";
  for (const auto& a : args) out += " " + a;
  return out;
}

}  // namespace

void delete_stale_namespaces() {
  if (::access(kIp, X_OK) != 0) return;
  const auto listed = run_ip({"netns", "list"});
  static const std::regex ours(R"(^(mvip-t(\d+)-\S+))");
  std::istringstream lines(listed.output);
  for (std::string line; std::getline(lines, line);) {
    std::smatch m;
    if (!std::regex_search(line, m, ours)) continue;
    const pid_t owner = static_cast<pid_t>(std::stol(m[2]));
    if (::kill(owner, 0) != 0 && errno == ESRCH) run_ip({"netns", "delete", m[1]});
  }
}

NetnsLab::NetnsLab(std::vector<std::string> computers)
    : prefix_("mvip-t" + std::to_string(::getpid()) + "-"), computers_(std::move(computers)) {
  if (::access(kIp, X_OK) != 0) throw NamespacesUnavailable(std::string(kIp) + " is not installed (iproute2)");
  delete_stale_namespaces();
  const std::string bus = prefix_ + "bus";
  const auto first = run_ip({"netns", "add", bus});
  if (first.exit != 0) {
    throw NamespacesUnavailable("`ip netns add` refused (needs root: CAP_SYS_ADMIN and CAP_NET_ADMIN): " + first.output);
  }
  created_.push_back(bus);
  try {
    ip({"-n", bus, "link", "set", "lo", "up"});
    ip({"-n", bus, "link", "add", kBridge, "type", "bridge"});
    ip({"-n", bus, "link", "set", kBridge, "up"});
    for (const auto& c : computers_) {
      const std::string name = ns(c);
      ip({"netns", "add", name});
      created_.push_back(name);
      ip({"-n", name, "link", "set", "lo", "up"});
      ip({"-n", bus, "link", "add", c, "type", "veth", "peer", "name", kInterface, "netns", name});
      ip({"-n", bus, "link", "set", c, "master", kBridge, "up"});
      ip({"-n", name, "addr", "add", address(c) + "/24", "dev", kInterface});
      ip({"-n", name, "link", "set", kInterface, "up"});
    }
  } catch (...) {
    for (const auto& n : created_) run_ip({"netns", "delete", n});
    throw;
  }
}

NetnsLab::~NetnsLab() {
  for (auto it = created_.rbegin(); it != created_.rend(); ++it) run_ip({"netns", "delete", *it});
}

std::size_t NetnsLab::index(const std::string& computer) const {
  const auto it = std::find(computers_.begin(), computers_.end(), computer);
  if (it == computers_.end()) throw std::invalid_argument("NetnsLab: no computer '" + computer + "'");
  return static_cast<std::size_t>(it - computers_.begin());
}

std::string NetnsLab::ns(const std::string& computer) const { return prefix_ + computers_[index(computer)]; }

std::string NetnsLab::address(const std::string& computer) const {
  return "10.77.0." + std::to_string(index(computer) + 1);
}

std::vector<std::string> NetnsLab::exec_prefix(const std::string& computer) const {
  return {kIp, "netns", "exec", ns(computer)};
}

void NetnsLab::set_cable(const std::string& computer, bool up) {
  ip({"-n", prefix_ + "bus", "link", "set", computers_[index(computer)], up ? "up" : "down"});
}

void NetnsLab::ip(const std::vector<std::string>& args) {
  const auto r = run_ip(args);
  if (r.exit != 0) throw std::runtime_error("`" + command_text(args) + "` failed: " + r.output);
}

}  // namespace mvip::deployment::testing
