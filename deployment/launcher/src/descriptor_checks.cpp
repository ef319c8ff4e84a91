// What no single section can check alone: names that refer to other
// sections, and one component twice on one DDS domain (both would publish
// the same health identity and fight over the same topics).
#include <map>
#include <yaml-cpp/yaml.h>

#include "mvip/deployment/descriptor.hpp"
#include "yaml_fields.hpp"

namespace mvip::deployment {

const std::vector<std::string>& known_components() {
  static const std::vector<std::string> names = {"plant", "sensing", "control", "allocation", "health", "calibration"};
  return names;
}

const Computer& Descriptor::computer(const std::string& n) const {
  for (const auto& c : computers) {
    if (c.name == n) return c;
  }
  throw DescriptorError(source + ": no computer named '" + n + "'");
}

const Partition& Descriptor::partition(const std::string& n) const {
  for (const auto& p : partitions) {
    if (p.name == n) return p;
  }
  throw DescriptorError(source + ": no partition named '" + n + "'");
}

void validate_references(const Descriptor& d, const YAML::Node& root) {
  const auto partitions = root["partitions"];
  for (std::size_t i = 0; i < d.partitions.size(); ++i) {
    const auto& p = d.partitions[i];
    try {
      d.computer(p.computer);
    } catch (const DescriptorError&) {
      detail::fail_at(d.source, partitions[i]["computer"], "'computer' of partition '" + p.name + "': no computer named '" + p.computer + "'");
    }
  }
  const auto processes = root["processes"];
  std::map<std::pair<std::uint32_t, std::string>, std::string> placed;  // (domain, component) -> process
  for (std::size_t i = 0; i < d.processes.size(); ++i) {
    const auto& proc = d.processes[i];
    const Partition* partition = nullptr;
    try {
      partition = &d.partition(proc.partition);
    } catch (const DescriptorError&) {
      detail::fail_at(d.source, processes[i]["partition"], "'partition' of process '" + proc.name + "': no partition named '" + proc.partition + "'");
    }
    for (const auto& c : proc.components) {
      const auto [it, fresh] = placed.emplace(std::make_pair(partition->domain, c.component), proc.name);
      if (!fresh) {
        detail::fail_at(d.source, processes[i], "process '" + proc.name + "': component '" + c.component +
                                                    "' already runs in process '" + it->second + "' on domain " +
                                                    std::to_string(partition->domain));
      }
    }
  }
}

}  // namespace mvip::deployment
