#include "mvip/deployment/launcher.hpp"

#include <spdlog/spdlog.h>
#include <stdlib.h>

#include <filesystem>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>
#include <thread>

#include "mvip/bus/shm_files.hpp"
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

// The child's participants list their GUID prefixes in `manifest`
// (bus/shm_files.hpp); once the child has ended, however it ended, the
// launcher removes the /dev/shm files named after them: a child killed with
// -9 leaves its data-sharing segments, and only the child's own go.
runtime::ChildSpec child_spec(const ProcessPlan& p, const std::string& manifest) {
  std::error_code ec;
  std::filesystem::remove(manifest, ec);  // an earlier instance's, already cleaned
  runtime::ChildSpec spec{p.argv, p.env, p.log_path};
  spec.env.emplace_back(bus::shm::kManifestVariable, manifest);
  return spec;
}

class ChildHandle : public SupervisedProcess {
 public:
  ChildHandle(const ProcessPlan& p, std::string manifest)
      : name_(p.name),
        manifest_(std::move(manifest)),
        started_(std::filesystem::file_time_type::clock::now()),
        child_(child_spec(p, manifest_)) {
    for (const auto& problem : apply_process_limits(child_.pid(), p)) say(problem);
    if (!p.ready_path.empty()) wait_until_ready(p, child_, started_ - std::chrono::seconds(1));
  }
  ~ChildHandle() override {
    if (child_.running()) child_.stop();
    clean_shared_memory();
  }
  int pid() const override { return child_.pid(); }
  std::optional<int> exit_status() override {
    const auto code = child_.exit_status();
    if (code) clean_shared_memory();
    return code;
  }
  int stop(std::chrono::milliseconds grace) override {
    const int code = child_.stop(grace);
    clean_shared_memory();
    return code;
  }

 private:
  void clean_shared_memory() {
    if (cleaned_ || child_.running()) return;
    cleaned_ = true;
    const std::size_t removed = bus::shm::remove_files_listed_in(manifest_);
    if (removed > 0) {
      say(name_ + ": removed " + std::to_string(removed) + " shared-memory file(s) it left in " + bus::shm::kShmDir);
    }
  }

  std::string name_;
  std::string manifest_;
  std::filesystem::file_time_type started_;
  runtime::ChildProcess child_;
  bool cleaned_ = false;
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
  const std::string manifests = run_dir + "/shm";
  std::filesystem::create_directories(manifests);
  Supervisor supervisor(
      plan.processes,
      [&](const ProcessPlan& p) { return std::make_unique<ChildHandle>(p, manifests + "/" + p.name + ".prefixes"); },
      runtime::monotonic_ns, say);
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
