#include "launch_harness.hpp"

#include <signal.h>
#include <stdlib.h>
#include <unistd.h>

#include <cerrno>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <thread>

#include "mvip/deployment/identities.hpp"

namespace mvip::deployment::testing {
namespace {

std::string read_all(const std::string& path) {
  std::ifstream in(path);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

std::vector<std::string> joined(std::vector<std::string> prefix, const std::vector<std::string>& argv) {
  prefix.insert(prefix.end(), argv.begin(), argv.end());
  return prefix;
}

}  // namespace

TempDir::TempDir(const std::string& tag) {
  std::string templ = "/tmp/mvip-" + tag + "-" + std::to_string(::getpid()) + ".XXXXXX";
  if (::mkdtemp(templ.data()) == nullptr) throw std::runtime_error("cannot create " + templ);
  path_ = templ;
}

TempDir::~TempDir() {
  std::error_code ignored;
  std::filesystem::remove_all(path_, ignored);
}

std::string TempDir::write(const std::string& name, const std::string& text) const {
  const std::string file = path_ + "/" + name;
  std::ofstream(file) << text;
  return file;
}

std::string build_executable(const std::string& name) { return runtime::find_executable(MVIP_BUILD_DIR, name); }

Launch::Launch(LaunchSpec spec) : spec_(std::move(spec)) {
  std::filesystem::create_directories(spec_.run_dir);
  std::vector<std::string> argv = {build_executable("mvip-launch"), spec_.descriptor, "--run-dir", spec_.run_dir,
                                   "--build-dir", MVIP_BUILD_DIR};
  argv.insert(argv.end(), spec_.args.begin(), spec_.args.end());
  child_ = std::make_unique<runtime::ChildProcess>(
      runtime::ChildSpec{joined(spec_.prefix, argv), spec_.env, spec_.run_dir + "/launcher.log"});
}

nlohmann::json Launch::status() const {
  const std::string text = read_all(spec_.run_dir + "/status.json");
  if (text.empty()) return nullptr;
  return nlohmann::json::parse(text, nullptr, false);  // written by rename: never half a file
}

std::optional<nlohmann::json> Launch::wait_for(const std::string& name,
                                               const std::function<bool(const nlohmann::json&)>& ready,
                                               std::chrono::milliseconds timeout) const {
  std::optional<nlohmann::json> found;
  eventually(
      [&] {
        const auto s = status();
        if (!s.is_object() || !s.contains("processes")) return false;
        for (const auto& p : s["processes"]) {
          if (p.value("name", "") == name && ready(p)) found = p;
        }
        return found.has_value();
      },
      timeout);
  return found;
}

std::string Launch::output() const { return read_all(spec_.run_dir + "/launcher.log"); }
std::string Launch::log_of(const std::string& process) const { return read_all(spec_.run_dir + "/" + process + ".log"); }

ToolResult run_tool(std::vector<std::string> argv, std::chrono::milliseconds timeout, const Env& env,
                    const std::vector<std::string>& prefix) {
  char templ[] = "/tmp/mvip-tool.XXXXXX";
  const int fd = ::mkstemp(templ);
  if (fd < 0) throw std::runtime_error("cannot create a temporary file for a tool's output");
  ::close(fd);
  ToolResult r;
  {
    runtime::ChildProcess child(runtime::ChildSpec{joined(prefix, argv), env, templ});
    r.exit = child.wait_for_exit(timeout);
  }  // killed here if still running
  r.output = read_all(templ);
  ::unlink(templ);
  return r;
}

bool pid_gone(pid_t pid) { return ::kill(pid, 0) != 0 && errno == ESRCH; }
bool group_gone(pid_t pgid) { return ::kill(-pgid, 0) != 0 && errno == ESRCH; }

bool eventually(const std::function<bool()>& done, std::chrono::milliseconds timeout) {
  const auto until = std::chrono::steady_clock::now() + timeout;
  while (!done()) {
    if (std::chrono::steady_clock::now() >= until) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  return true;
}

void secure_test_run(const std::string& dir, const std::string& descriptor, std::optional<std::uint32_t> domain) {
  auto spec = identities_for(load_descriptor(descriptor), domain);
  const auto probe_domains = spec.identities.front().domains;
  spec.identities.push_back({"it_probe", {bus::Role::kGround, bus::Role::kRecorder}, probe_domains});
  pki::ensure_pki(dir, spec);
  ::setenv("MVIP_SECURITY", "on", 1);
  ::setenv("MVIP_SECURITY_DIR", dir.c_str(), 1);
}

}  // namespace mvip::deployment::testing
