#include <arpa/inet.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <regex>
#include <set>
#include <sstream>

#include "mvip/deployment/descriptor.hpp"
#include "yaml_fields.hpp"

namespace mvip::deployment {
namespace {

using detail::Fields;

Computer read_computer(const Fields& f) {
  f.only({"name", "loopback", "interface", "address"});
  Computer c{f.text("name"), f.text("interface", ""), f.text("address", "")};
  const bool loopback = f.boolean("loopback", c.interface.empty() && c.address.empty());
  if (loopback && (!c.interface.empty() || !c.address.empty())) {
    f.fail("loopback", "a loopback computer names no interface or address");
  }
  if (!loopback && (c.interface.empty() || c.address.empty())) {
    f.fail(c.interface.empty() ? "interface" : "address", "a networked computer needs both interface and address");
  }
  in_addr parsed{};
  if (!loopback && ::inet_pton(AF_INET, c.address.c_str(), &parsed) != 1) f.fail("address", "'" + c.address + "' is not an IPv4 address");
  return c;
}

Partition read_partition(const Fields& f) {
  // DDS partitions were passed on and read by nothing: isolation is by domain
  // and by DDS Security's access control (docs/deployment.md, "Known limits").
  if (f.has("dds_partitions")) {
    f.fail("dds_partitions", "is not supported: separate systems by domain; who may read and write what is set by "
                             "the permissions (docs/security.md)");
  }
  f.only({"name", "computer", "cpus", "priority", "memory_limit_mb", "lock_memory", "realtime", "dds", "domain",
          "shared_memory"});
  Partition p;
  p.name = f.text("name");
  p.computer = f.text("computer");
  for (const auto& cpu : f.sequence("cpus", false)) {
    int v = -1;
    if (!cpu.IsScalar() || !YAML::convert<int>::decode(cpu, v) || v < 0 || v > 1023) {
      detail::fail_at(f.source(), cpu, "'cpus' of " + f.what() + ": '" + cpu.Scalar() + "' is not a CPU number (0..1023)");
    }
    p.cpus.push_back(v);
  }
  if (auto v = f.optional_integer("priority", 1, 99)) p.priority = static_cast<int>(*v);
  if (auto v = f.optional_integer("memory_limit_mb", 16, 1 << 20)) p.memory_limit_mb = static_cast<std::uint64_t>(*v);
  p.lock_memory = f.boolean("lock_memory", false);
  const auto realtime = f.text("realtime", "required");
  if (realtime != "required" && realtime != "optional") {
    f.fail("realtime", "'" + realtime + "' is not a real-time policy (required or optional)");
  }
  p.realtime_required = realtime == "required";
  p.dds = f.text("dds", "fast");
  if (p.dds != "fast" && p.dds != "cyclone") f.fail("dds", "'" + p.dds + "' is not a DDS stack (fast or cyclone)");
  p.domain = static_cast<std::uint32_t>(f.integer("domain", 0, 232, 0));
  p.shared_memory = f.boolean("shared_memory", false);
  return p;
}

RestartPolicy read_restart(const YAML::Node& node, const std::string& source, const std::string& what) {
  RestartPolicy r;
  const Fields f(node, source, "restart of " + what);
  f.only({"policy", "max_restarts", "backoff_ms"});
  const auto policy = f.text("policy");
  if (policy == "never") return r;
  if (policy != "on-failure") f.fail("policy", "'" + policy + "' is not a restart policy (never or on-failure)");
  r.kind = RestartPolicy::Kind::kOnFailure;
  r.max_restarts = static_cast<int>(f.integer("max_restarts", 0, 1000, 3));
  r.backoff_ms = static_cast<std::uint32_t>(f.integer("backoff_ms", 0, 600000, 1000));
  return r;
}

std::string known_component(const Fields& f, const std::string& key) {
  const auto name = f.text(key);
  const auto& known = known_components();
  if (std::find(known.begin(), known.end(), name) == known.end()) {
    std::string list;
    for (const auto& k : known) list += (list.empty() ? "" : ", ") + k;
    f.fail(key, "unknown component '" + name + "' (known: " + list + ")");
  }
  return name;
}

ComponentInstance read_instance(const Fields& f) {
  f.only({"component", "parameters"});
  ComponentInstance c{known_component(f, "component"), {}};
  static const std::regex option_name("[a-z][a-z0-9-]*");
  for (const auto& kv : f.mapping("parameters")) {
    const auto key = kv.first.Scalar();
    if (!std::regex_match(key, option_name) || key == "dds" || key == "domain" || key == "run-for") {
      detail::fail_at(f.source(), kv.first, "parameter '" + key + "' of " + f.what() +
                                                ": not a component option name (dds, domain, run-for come from the partition)");
    }
    std::vector<std::string> values;
    if (kv.second.IsScalar()) values.push_back(kv.second.Scalar());
    for (const auto& item : kv.second.IsSequence() ? kv.second : YAML::Node()) values.push_back(item.Scalar());
    if (values.empty()) detail::fail_at(f.source(), kv.second, "parameter '" + key + "' of " + f.what() + " has no value");
    c.parameters.emplace_back(key, std::move(values));
  }
  return c;
}

ProcessSpec read_process(const Fields& f) {
  f.only({"name", "partition", "restart", "component", "components"});
  ProcessSpec p;
  p.name = f.text("name");
  p.partition = f.text("partition");
  if (f.has("restart")) p.restart = read_restart(f.mapping("restart"), f.source(), f.what());
  if (f.has("component") == f.has("components")) f.fail("components", "give either 'component' (one) or 'components' (a list)");
  if (f.has("component")) p.components.push_back(ComponentInstance{known_component(f, "component"), {}});
  for (const auto& item : f.sequence("components", false)) {
    p.components.push_back(read_instance(Fields(item, f.source(), "a component of " + f.what())));
  }
  if (p.components.empty()) f.fail("components", "the list is empty");
  return p;
}

template <class T, class Read>
std::vector<T> read_list(const Fields& top, const std::string& key, const std::string& kind, Read read) {
  std::vector<T> out;
  std::set<std::string> names;
  for (const auto& item : top.sequence(key, true)) {
    const std::string name = item.IsMap() && item["name"] ? item["name"].Scalar() : "?";
    out.push_back(read(Fields(item, top.source(), kind + " '" + name + "'")));
    if (!names.insert(out.back().name).second) detail::fail_at(top.source(), item, "duplicate " + kind + " name '" + name + "'");
  }
  if (out.empty()) top.fail(key, "the list is empty");
  return out;
}

}  // namespace

void validate_references(const Descriptor& d, const YAML::Node& root);

Descriptor parse_descriptor(const std::string& yaml_text, const std::string& source) {
  YAML::Node root;
  try {
    root = YAML::Load(yaml_text);
  } catch (const YAML::Exception& e) {
    throw DescriptorError(source + ":" + std::to_string(e.mark.line + 1) + ": not valid YAML: " + e.msg);
  }
  const Fields top(root, source, "the descriptor");
  top.only({"name", "platform", "computers", "partitions", "processes", "security", "loop_protection", "replay_domain"});
  Descriptor d;
  d.source = source;
  d.name = top.text("name");
  d.platform_file = top.text("platform", "");
  d.computers = read_list<Computer>(top, "computers", "computer", read_computer);
  d.partitions = read_list<Partition>(top, "partitions", "partition", read_partition);
  d.processes = read_list<ProcessSpec>(top, "processes", "process", read_process);
  const auto security = top.text("security", "on");
  if (security != "on" && security != "off") top.fail("security", "'" + security + "' is not on or off");
  d.security = security == "on";
  const auto protection = top.text("loop_protection", "none");
  if (protection == "sign") d.loop_protection = bus::Protection::kSign;
  else if (protection == "encrypt") d.loop_protection = bus::Protection::kEncrypt;
  else if (protection != "none") top.fail("loop_protection", "'" + protection + "' is not none, sign or encrypt");
  if (auto v = top.optional_integer("replay_domain", 0, 232)) d.replay_domain = static_cast<std::uint32_t>(*v);
  validate_references(d, root);
  return d;
}

Descriptor load_descriptor(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw DescriptorError(path + ": cannot be read (missing file?)");
  std::ostringstream text;
  text << in.rdbuf();
  auto d = parse_descriptor(text.str(), path);
  // A relative platform file is relative to the descriptor, as a reader expects.
  if (!d.platform_file.empty() && std::filesystem::path(d.platform_file).is_relative()) {
    d.platform_file = (std::filesystem::path(path).parent_path() / d.platform_file).lexically_normal().string();
  }
  return d;
}

}  // namespace mvip::deployment
