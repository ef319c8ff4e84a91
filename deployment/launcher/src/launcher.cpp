#include "mvip/deployment/launcher.hpp"

#include <spdlog/spdlog.h>
#include <stdlib.h>

#include <filesystem>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>
#include <thread>

#include "mvip/deployment/identities.hpp"
#include "mvip/deployment/log_tail.hpp"
#include "mvip/deployment/process_limits.hpp"
#include "mvip/deployment/supervisor.hpp"
#include "mvip/runtime/child_process.hpp"
#include "mvip/runtime/clock.hpp"
#include "mvip/runtime/shutdown.hpp"

namespace mvip::deployment {
namespace {

void say(const std::string& line) { std::cout << "[launcher] " << line << std::endl; }

// A daemon is ready when it (re)creates its ready path: a file left by an
// earlier instance does not count.
void wait_until_ready(const ProcessPlan& p, runtime::ChildProcess& child,
                      std::filesystem::file_time_type started) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(15);
  std::error_code ec;
  while (std::chrono::steady_clock::now() < deadline && child.running()) {
    if (std::filesystem::exists(p.ready_path, ec) && std::filesystem::last_write_time(p.ready_path, ec) >= started) return;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  say(p.name + ": " + p.ready_path + " did not appear within 15 s; starting the next processes anyway");
}

class ChildHandle : public SupervisedProcess {
 public:
  explicit ChildHandle(const ProcessPlan& p)
      : started_(std::filesystem::file_time_type::clock::now()), child_(runtime::ChildSpec{p.argv, p.env, p.log_path}) {
    for (const auto& problem : apply_process_limits(child_.pid(), p)) say(problem);
    if (!p.ready_path.empty()) wait_until_ready(p, child_, started_ - std::chrono::seconds(1));
  }
  int pid() const override { return child_.pid(); }
  std::optional<int> exit_status() override { return child_.exit_status(); }
  int stop(std::chrono::milliseconds grace) override { return child_.stop(grace); }

 private:
  std::filesystem::file_time_type started_;
  runtime::ChildProcess child_;
};

std::string make_run_dir(const std::string& requested) {
  if (!requested.empty()) {
    std::filesystem::create_directories(requested);
    return std::filesystem::absolute(requested).string();
  }
  std::string templ = (std::filesystem::temp_directory_path() / "mvip-launch.XXXXXX").string();
  if (::mkdtemp(templ.data()) == nullptr) throw std::runtime_error("cannot create a run directory in /tmp");
  return templ;
}

void write_status(const std::string& path, const Supervisor& s) {
  nlohmann::json j;
  for (const auto& p : s.status()) {
    j["processes"].push_back({{"name", p.name}, {"state", to_string(p.state)}, {"restarts", p.restarts},
                              {"last_exit", p.last_exit ? nlohmann::json(*p.last_exit) : nlohmann::json()},
                              {"pid", p.pid}});
  }
  const std::string tmp = path + ".tmp";
  std::ofstream(tmp) << j.dump(2) << "\n";
  std::filesystem::rename(tmp, path);  // readers never see half a file
}

int supervise(LaunchPlan plan, const LaunchOptions& o, const std::string& run_dir) {
  for (const auto& f : plan.files) std::ofstream(f.path) << f.content;
  LogTail logs([](const std::string& line) { std::cout << line << std::endl; });
  for (const auto& p : plan.processes) logs.follow(p.name, p.log_path);
  runtime::install_shutdown_handlers();
  Supervisor supervisor(
      plan.processes, [](const ProcessPlan& p) { return std::make_unique<ChildHandle>(p); }, runtime::monotonic_ns, say);
  const std::string status_path = run_dir + "/status.json";
  supervisor.start();
  while (!runtime::shutdown_requested() && supervisor.anything_left()) {
    supervisor.poll();
    logs.poll();
    write_status(status_path, supervisor);
    runtime::wait_for_shutdown(std::chrono::milliseconds(100));
  }
  say(runtime::shutdown_requested() ? "shutting down (signal)" : "every process has ended");
  supervisor.shutdown(std::chrono::milliseconds(o.grace_ms));
  logs.poll();
  write_status(status_path, supervisor);
  for (const auto& s : supervisor.status()) {
    if (s.state == ProcessState::kGaveUp) return 1;
  }
  return 0;
}

// Only the computer's own files (a co-located process's are per process).
int write_dds_config(const LaunchPlan& plan, const LaunchOptions& o) {
  int written = 0;
  for (const auto& f : plan.files) {
    if (f.path.find("-colocated.xml") != std::string::npos) continue;
    std::ofstream(f.path) << f.content;
    std::cout << f.path << std::endl;
    ++written;
  }
  if (written == 0) {
    std::cerr << "mvip-launch: computer '" << o.computer.value_or("") << "' is on loopback: use " MVIP_DDS_CONFIG_DIR
              << "/fastdds-loopback.xml (the default)" << std::endl;
  }
  return 0;
}

}  // namespace

int launch(const LaunchOptions& o) {
  LaunchPlan plan;
  std::string run_dir;
  std::vector<std::string> pki_made;
  try {
    const auto descriptor = load_descriptor(o.descriptor);
    run_dir = o.dry_run ? (o.run_dir.empty() ? "RUN_DIR" : o.run_dir) : make_run_dir(o.run_dir);
    const bool only_plan = o.dry_run || o.dds_config_only;
    PlanOptions po{o.computer, o.domain, o.run_for_s, run_dir, MVIP_DDS_CONFIG_DIR,
                   [&](const std::string& exe) { return only_plan ? exe : runtime::find_executable(o.build_dir, exe); },
                   o.dds_config_only};
    po.security_dir = o.security_dir;
    plan = build_plan(descriptor, po);
    // Before any process: each refuses to start without its identity.
    if (!plan.security_dir.empty() && !o.dry_run) {
      pki_made = pki::ensure_pki(plan.security_dir, identities_for(descriptor, o.domain));
    }
  } catch (const std::exception& e) {
    std::cerr << "mvip-launch: " << e.what() << std::endl;
    return 2;
  }
  if (o.dry_run) {
    std::cout << describe(plan);
    return 0;
  }
  for (const auto& line : pki_made) say("mvip-pki: " + line);
  if (o.dds_config_only) return write_dds_config(plan, o);
  say("run directory " + run_dir + " (logs, DDS configuration, status.json)");
  say(plan.security_dir.empty() ? "DDS Security off (the descriptor says security: off)"
                                : "DDS Security on: identities in " + plan.security_dir);
  return supervise(std::move(plan), o, run_dir);
}

}  // namespace mvip::deployment
