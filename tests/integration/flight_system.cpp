#include "flight_system.hpp"

#include <unistd.h>

#include <cstdlib>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "mvip/pki/pki.hpp"

namespace mvip::integration {
namespace {

std::vector<std::string> component_args(const FlightSystemSpec& spec, const std::string& component,
                                        const std::string& stack) {
  std::vector<std::string> args = {"--dds", stack, "--domain", std::to_string(spec.domain),
                                   "--run-for", std::to_string(spec.run_for_s), "--log-level", "info"};
  if (component == "health" && spec.pacing == "lockstep") {
    args.insert(args.end(), {"--loop-silence-ms", "3000"});  // a loaded machine stalls the chain
  }
  if (component == "plant") {
    args.insert(args.end(), {"--pacing", spec.pacing});
    args.insert(args.end(), spec.plant_args.begin(), spec.plant_args.end());
  }
  if (const auto more = spec.args.find(component); more != spec.args.end()) {
    args.insert(args.end(), more->second.begin(), more->second.end());
  }
  return args;
}

std::string tail_of(const std::string& path, std::size_t max_bytes) {
  const std::string all = read_text(path);
  return all.size() > max_bytes ? "..." + all.substr(all.size() - max_bytes) : all;
}

pki::PkiSpec identities(const FlightSystemSpec& spec) {
  using bus::Role;
  pki::PkiSpec out;
  const std::vector<std::uint32_t> live = {spec.domain};
  const std::uint32_t replay = spec.replay_domain.value_or(spec.domain + 1);
  for (const auto& component : spec.components) {
    const auto role = bus::parse_role(component);
    if (!role) throw std::invalid_argument("component '" + component + "' has no bus role");
    out.identities.push_back({component, {*role}, live});
  }
  out.identities.push_back({"it_probe", {Role::kGround, Role::kRecorder}, live});
  out.identities.push_back({"console", {Role::kGround}, live});
  out.identities.push_back({"recorder", {Role::kRecorder}, {spec.domain, replay}});
  out.identities.push_back({"replay", {Role::kReplay}, {replay}});
  return out;
}

}  // namespace

std::string read_text(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

FlightSystem::FlightSystem(FlightSystemSpec spec) : spec_(std::move(spec)) {
  namespace fs = std::filesystem;
  log_dir_ = (fs::temp_directory_path() /
              ("mvip_it_" + std::to_string(::getpid()) + "_d" + std::to_string(spec_.domain)))
                 .string();
  fs::remove_all(log_dir_);
  fs::create_directories(log_dir_);
  security_dir_ = log_dir_ + "/security";
  pki::ensure_pki(security_dir_, identities(spec_));
  ::setenv("MVIP_SECURITY", "on", 1);
  ::setenv("MVIP_SECURITY_DIR", security_dir_.c_str(), 1);
  for (const auto& component : spec_.components) {
    runtime::ChildSpec child;
    child.env = {{"MVIP_SECURITY", "on"}, {"MVIP_SECURITY_DIR", security_dir_}};
    child.argv = {runtime::find_executable(MVIP_BUILD_DIR, "mvip-" + component)};
    for (auto& a : component_args(spec_, component, stack_of(component))) child.argv.push_back(std::move(a));
    child.log_path = log_dir_ + "/" + component + ".log";
    processes_.emplace_back(component, std::make_unique<runtime::ChildProcess>(std::move(child)));
  }
}

FlightSystem::~FlightSystem() {
  for (auto it = processes_.rbegin(); it != processes_.rend(); ++it) it->second->stop();
}

const std::string& FlightSystem::stack_of(const std::string& component) const {
  const auto it = spec_.stacks.find(component);
  return it == spec_.stacks.end() ? spec_.default_stack : it->second;
}

runtime::ChildProcess& FlightSystem::process(const std::string& component) {
  for (auto& [name, p] : processes_) {
    if (name == component) return *p;
  }
  throw std::invalid_argument("no component '" + component + "' in this flight system");
}

std::string FlightSystem::not_running() {
  std::string out;
  for (auto& [name, p] : processes_) {
    if (!p->running()) out += name + " (exit " + std::to_string(*p->exit_status()) + ") ";
  }
  return out;
}

std::string FlightSystem::logs(std::size_t max_bytes) const {
  std::string out;
  for (const auto& [name, p] : processes_) {
    out += "---- " + name + " (" + p->spec().log_path + ")\n" + tail_of(p->spec().log_path, max_bytes) + "\n";
  }
  return out;
}

}  // namespace mvip::integration
