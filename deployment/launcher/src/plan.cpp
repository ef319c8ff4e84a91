#include "mvip/deployment/plan.hpp"

#include <fstream>
#include <sstream>

#include "mvip/deployment/dds_profiles.hpp"
#include "mvip/deployment/identities.hpp"

namespace mvip::deployment {
namespace {

std::string fixed(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

void append_parameters(std::vector<std::string>& argv, const ComponentInstance& c) {
  for (const auto& [key, values] : c.parameters) {
    for (const auto& v : values) argv.insert(argv.end(), {"--" + key, v});
  }
}

// The DDS configuration a process in `partition` on `computer` must use:
// the shipped loopback files, or the files this plan writes for a networked
// computer; the shared-memory variant for the partition's own stack when it
// asks for shared memory (the other stack's file stays the plain one, so
// nothing needs a RouDi that was not started).
std::vector<std::pair<std::string, std::string>> dds_environment(const Computer& computer, const Partition& partition,
                                                                  const PlanOptions& o) {
  const auto variant = [&](const char* stack) { return partition.shared_memory && partition.dds == stack ? "-shm" : ""; };
  if (computer.loopback()) {
    return {{"MVIP_FASTDDS_PROFILE", o.loopback_dds_dir + "/fastdds-loopback" + variant("fast") + ".xml"},
            {"CYCLONEDDS_URI", "file://" + o.loopback_dds_dir + "/cyclonedds-loopback" + variant("cyclone") + ".xml"}};
  }
  return {{"MVIP_FASTDDS_PROFILE", o.run_dir + "/" + computer.name + "-fastdds" + variant("fast") + ".xml"},
          {"CYCLONEDDS_URI", "file://" + o.run_dir + "/" + computer.name + "-cyclonedds" + variant("cyclone") + ".xml"}};
}

std::string read_text(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw DescriptorError("cannot read the DDS profile " + path);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// Co-located nodes on Fast DDS: intra-process delivery runs a reader's
// callback inside the writer's call, and nodes that publish while holding
// their own lock then deadlock each other (control <-> allocation, seen in
// mvip-host). With it off, local samples take the asynchronous path.
void use_colocation_profile(ProcessPlan& p, const Computer& computer, const Partition& partition,
                            const std::vector<std::string>& peers, const PlanOptions& o, LaunchPlan& plan) {
  const bool shm = partition.shared_memory && partition.dds == "fast";
  const std::string base_xml =
      computer.loopback() ? read_text(o.loopback_dds_dir + (shm ? "/fastdds-loopback-shm.xml" : "/fastdds-loopback.xml"))
                          : fastdds_profile_xml(computer, peers, shm);
  const std::string path = o.run_dir + "/" + p.name + "-fastdds-colocated.xml";
  plan.files.push_back({path, without_intraprocess_delivery(base_xml)});
  for (auto& [k, v] : p.env) {
    if (k == "MVIP_FASTDDS_PROFILE") v = path;
  }
}

// The partition's real-time settings, for the process to apply to its loop
// threads itself (docs/deployment.md, "Real-time settings"): applied by pid
// from here, they raced the process's own thread creation and reached only
// its main thread.
void append_realtime_environment(ProcessPlan& p) {
  if (p.priority) p.env.emplace_back("MVIP_RT_PRIORITY", std::to_string(*p.priority));
  if (!p.cpus.empty()) {
    std::string list;
    for (int c : p.cpus) list += (list.empty() ? "" : ",") + std::to_string(c);
    p.env.emplace_back("MVIP_RT_CPUS", list);
  }
  if (p.lock_memory) p.env.emplace_back("MVIP_RT_MLOCK", "1");
  if (!p.cpus.empty() || p.priority || p.lock_memory) {
    p.env.emplace_back("MVIP_RT_REQUIRED", p.realtime_required ? "required" : "optional");
  }
}

// One iceoryx RouDi per host serves every Cyclone process there. RouDi
// aborts (an assertion) when a client it is stopping has already gone, so it
// is restarted on every failure, quickly, with a generous limit; it is
// stopped last because it starts first.
ProcessPlan roudi_plan(const std::string& computer, const PlanOptions& o) {
  ProcessPlan p;
  p.name = "iox-roudi";
  p.computer = computer;
  p.argv = {o.roudi_executable};
  p.restart = RestartPolicy{RestartPolicy::Kind::kOnFailure, 100, 200};
  p.log_path = o.run_dir + "/iox-roudi.log";
  p.daemon = true;
  p.ready_path = "/tmp/roudi";  // iceoryx 2.0's RouDi socket
  return p;
}

bool wants_roudi(const Descriptor& d, const ProcessSpec& spec) {
  const Partition& partition = d.partition(spec.partition);
  return partition.shared_memory && partition.dds == "cyclone";
}

bool computer_wants_shared_memory(const Descriptor& d, const Computer& c) {
  for (const auto& p : d.partitions) {
    if (p.computer == c.name && p.shared_memory) return true;
  }
  return false;
}

ProcessPlan plan_process(const Descriptor& d, const ProcessSpec& spec, const PlanOptions& o) {
  const Partition& partition = d.partition(spec.partition);
  const Computer& computer = d.computer(partition.computer);
  ProcessPlan p;
  p.name = spec.name;
  p.computer = computer.name;
  const bool hosted = spec.components.size() > 1;
  p.argv = {o.locate(hosted ? "mvip-host" : "mvip-" + spec.components.front().component)};
  const auto domain = o.domain.value_or(partition.domain);
  p.argv.insert(p.argv.end(), {"--dds", partition.dds, "--domain", std::to_string(domain), "--name",
                               participant_name(spec)});
  if (!d.platform_file.empty()) p.argv.insert(p.argv.end(), {"--platform", d.platform_file});
  if (o.run_for_s > 0) p.argv.insert(p.argv.end(), {"--run-for", fixed(o.run_for_s)});
  for (const auto& c : spec.components) {
    p.components.push_back(c.component);
    if (hosted) p.argv.push_back(c.component);
    append_parameters(p.argv, c);
  }
  p.env = dds_environment(computer, partition, o);
  if (d.security) {
    p.env.emplace_back("MVIP_SECURITY", "on");
    p.env.emplace_back("MVIP_SECURITY_DIR", o.security_dir.empty() ? o.run_dir + "/security" : o.security_dir);
  } else {
    p.env.emplace_back("MVIP_SECURITY", "off");  // the descriptor's explicit choice
  }
  p.cpus = partition.cpus;
  p.priority = partition.priority;
  p.lock_memory = partition.lock_memory;
  p.realtime_required = partition.realtime_required;
  p.memory_limit_mb = partition.memory_limit_mb;
  append_realtime_environment(p);
  p.restart = spec.restart;
  p.log_path = o.run_dir + "/" + spec.name + ".log";
  return p;
}

}  // namespace

LaunchPlan build_plan(const Descriptor& d, const PlanOptions& o) {
  if (o.computer) d.computer(*o.computer);  // throws naming an unknown computer
  LaunchPlan plan;
  if (d.security) plan.security_dir = o.security_dir.empty() ? o.run_dir + "/security" : o.security_dir;
  const auto peers = peer_addresses(d);
  for (const auto& c : d.computers) {
    if (c.loopback() || (o.computer && *o.computer != c.name)) continue;
    plan.files.push_back({o.run_dir + "/" + c.name + "-fastdds.xml", fastdds_profile_xml(c, peers)});
    plan.files.push_back({o.run_dir + "/" + c.name + "-cyclonedds.xml", cyclone_config_xml(c, peers)});
    if (computer_wants_shared_memory(d, c)) {
      plan.files.push_back({o.run_dir + "/" + c.name + "-fastdds-shm.xml", fastdds_profile_xml(c, peers, true)});
      plan.files.push_back({o.run_dir + "/" + c.name + "-cyclonedds-shm.xml", cyclone_config_xml(c, peers, true)});
    }
  }
  bool roudi = false;
  for (const auto& spec : d.processes) {
    const Partition& partition = d.partition(spec.partition);
    if (o.computer && d.computer(partition.computer).name != *o.computer) continue;
    plan.processes.push_back(plan_process(d, spec, o));
    const auto& computer = d.computer(partition.computer);
    if (spec.components.size() > 1) use_colocation_profile(plan.processes.back(), computer, partition, peers, o, plan);
    if (wants_roudi(d, spec) && !roudi) {
      roudi = true;
      plan.processes.insert(plan.processes.begin(), roudi_plan(computer.name, o));
    }
  }
  if (plan.processes.empty() && !o.dds_config_only) {
    throw DescriptorError(d.source + ": computer '" + o.computer.value_or("") + "' hosts no process");
  }
  return plan;
}

std::string describe(const LaunchPlan& plan) {
  std::ostringstream s;
  s << (plan.security_dir.empty() ? std::string("security off\n")
                                  : "security on: identities in " + plan.security_dir + " (made or checked by mvip-pki)\n");
  for (const auto& f : plan.files) s << "write " << f.path << "\n";
  for (const auto& p : plan.processes) {
    s << "process " << p.name << " on " << p.computer << ":";
    for (const auto& a : p.argv) s << " " << a;
    s << "\n";
    for (const auto& [k, v] : p.env) s << "  env " << k << "=" << v << "\n";
    if (!p.cpus.empty()) {
      s << "  cpus";
      for (int c : p.cpus) s << " " << c;
      s << "\n";
    }
    if (p.priority) s << "  priority SCHED_FIFO " << *p.priority << "\n";
    if (p.lock_memory) s << "  mlockall\n";
    if (!p.cpus.empty() || p.priority || p.lock_memory) {
      s << "  real-time " << (p.realtime_required ? "required" : "optional") << " (loop threads)\n";
    }
    if (p.memory_limit_mb) s << "  memory limit " << *p.memory_limit_mb << " MiB\n";
    s << "  restart " << (p.restart.kind == RestartPolicy::Kind::kNever ? "never" : "on-failure");
    if (p.restart.kind == RestartPolicy::Kind::kOnFailure) {
      s << " (max " << p.restart.max_restarts << ", backoff " << p.restart.backoff_ms << " ms)";
    }
    s << "\n  log " << p.log_path << "\n";
    if (!p.ready_path.empty()) s << "  ready when " << p.ready_path << " appears\n";
  }
  return s.str();
}

}  // namespace mvip::deployment
