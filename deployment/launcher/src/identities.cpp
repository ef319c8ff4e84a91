#include "mvip/deployment/identities.hpp"

#include <algorithm>

namespace mvip::deployment {

std::string participant_name(const ProcessSpec& spec) {
  return spec.components.size() > 1 ? spec.name : spec.components.front().component;
}

namespace {

std::vector<std::uint32_t> flight_domains(const Descriptor& d, std::optional<std::uint32_t> domain_override) {
  if (domain_override) return {*domain_override};
  std::vector<std::uint32_t> out;
  for (const auto& p : d.partitions) {
    if (std::find(out.begin(), out.end(), p.domain) == out.end()) out.push_back(p.domain);
  }
  return out;
}

}  // namespace

std::uint32_t replay_domain(const Descriptor& d, std::optional<std::uint32_t> domain_override) {
  if (d.replay_domain) return *d.replay_domain;
  const auto first = flight_domains(d, domain_override).front();
  return first < 232 ? first + 1 : first - 1;
}

pki::PkiSpec identities_for(const Descriptor& d, std::optional<std::uint32_t> domain_override) {
  pki::PkiSpec spec;
  spec.loop_protection = d.loop_protection;
  for (const auto& process : d.processes) {
    pki::IdentitySpec id{participant_name(process), {}, {domain_override.value_or(d.partition(process.partition).domain)}};
    for (const auto& c : process.components) {
      const auto role = bus::parse_role(c.component);
      if (!role) throw DescriptorError(d.source + ": component '" + c.component + "' has no bus role");
      id.roles.push_back(*role);
    }
    spec.identities.push_back(std::move(id));
  }
  const auto flight = flight_domains(d, domain_override);
  spec.identities.push_back({"console", {bus::Role::kGround}, flight});
  spec.identities.push_back({"recorder", {bus::Role::kRecorder}, flight});
  spec.identities.push_back({"replay", {bus::Role::kReplay}, {replay_domain(d, domain_override)}});
  return spec;
}

}  // namespace mvip::deployment
