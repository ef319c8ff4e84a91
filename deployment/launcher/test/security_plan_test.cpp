// What the launcher plans for DDS Security: the identities a descriptor
// needs, and the environment that hands each process its folder.
#include <gtest/gtest.h>

#include "mvip/deployment/identities.hpp"
#include "mvip/deployment/plan.hpp"

namespace mvip::deployment {
namespace {

const char* kDescriptor = R"(name: s
computers: [{name: sim}]
partitions: [{name: p, computer: sim, domain: 7}]
processes:
  - {name: health, partition: p, component: health}
  - {name: flight-loop, partition: p, components: [{component: sensing}, {component: control}]}
)";

std::string env_of(const ProcessPlan& p, const std::string& key) {
  for (const auto& [k, v] : p.env) {
    if (k == key) return v;
  }
  return "<unset>";
}

PlanOptions options() {
  return PlanOptions{std::nullopt, std::nullopt, 0.0, "/run", MVIP_DEPLOYMENT_DIR "/dds", [](const std::string& exe) { return exe; }};
}

TEST(SecurityPlan, OnByDefaultEveryProcessGetsTheRunsFolder) {
  const auto plan = build_plan(parse_descriptor(kDescriptor, "s.yaml"), options());
  EXPECT_EQ(plan.security_dir, "/run/security");
  for (const auto& p : plan.processes) {
    EXPECT_EQ(env_of(p, "MVIP_SECURITY"), "on") << p.name;
    EXPECT_EQ(env_of(p, "MVIP_SECURITY_DIR"), "/run/security") << p.name;
  }
  auto o = options();
  o.security_dir = "/srv/pki";
  EXPECT_EQ(env_of(build_plan(parse_descriptor(kDescriptor, "s.yaml"), o).processes[0], "MVIP_SECURITY_DIR"), "/srv/pki");
}

TEST(SecurityPlan, OffOnlyWhenTheDescriptorSaysSo) {
  const auto plan = build_plan(parse_descriptor(std::string(kDescriptor) + "security: off\n", "s.yaml"), options());
  EXPECT_TRUE(plan.security_dir.empty());
  EXPECT_EQ(env_of(plan.processes[0], "MVIP_SECURITY"), "off");
  EXPECT_EQ(env_of(plan.processes[0], "MVIP_SECURITY_DIR"), "<unset>");
  EXPECT_THROW(parse_descriptor(std::string(kDescriptor) + "security: maybe\n", "s.yaml"), DescriptorError);
}

TEST(SecurityPlan, LoopProtectionIsNoneUnlessTheDescriptorChoosesAndABadValueIsNamed) {
  EXPECT_EQ(identities_for(parse_descriptor(kDescriptor, "s.yaml"), std::nullopt).loop_protection, bus::Protection::kNone);
  const auto encrypted = parse_descriptor(std::string(kDescriptor) + "loop_protection: encrypt\n", "s.yaml");
  EXPECT_EQ(identities_for(encrypted, std::nullopt).loop_protection, bus::Protection::kEncrypt);
  EXPECT_EQ(parse_descriptor(std::string(kDescriptor) + "loop_protection: sign\n", "s.yaml").loop_protection,
            bus::Protection::kSign);
  try {
    parse_descriptor(std::string(kDescriptor) + "loop_protection: scramble\n", "s.yaml");
    FAIL() << "an unknown protection was accepted";
  } catch (const DescriptorError& e) {
    EXPECT_NE(std::string(e.what()).find("'scramble' is not none, sign or encrypt"), std::string::npos) << e.what();
  }
}

TEST(SecurityPlan, OneIdentityPerParticipantWithItsComponentsRoles) {
  const auto spec = identities_for(parse_descriptor(kDescriptor, "s.yaml"), std::nullopt);
  ASSERT_EQ(spec.identities.size(), 5u);  // health, flight-loop, console, recorder, replay
  EXPECT_EQ(spec.identities[0].name, "health");
  EXPECT_EQ(spec.identities[1].name, "flight-loop");  // co-located: the process's name
  EXPECT_EQ(spec.identities[1].roles, (std::vector<bus::Role>{bus::Role::kSensing, bus::Role::kControl}));
  EXPECT_EQ(spec.identities[1].domains, std::vector<std::uint32_t>{7});
  EXPECT_EQ(spec.identities[2].name, "console");
  EXPECT_EQ(spec.identities[2].roles, std::vector<bus::Role>{bus::Role::kGround});
  EXPECT_EQ(spec.identities[4].name, "replay");
  EXPECT_EQ(spec.identities[4].domains, std::vector<std::uint32_t>{8}) << "the replay identity: its own domain only";
  const auto moved = identities_for(parse_descriptor(std::string(kDescriptor) + "replay_domain: 40\n", "s.yaml"), 12);
  EXPECT_EQ(moved.identities[0].domains, std::vector<std::uint32_t>{12});
  EXPECT_EQ(moved.identities[4].domains, std::vector<std::uint32_t>{40});
}

}  // namespace
}  // namespace mvip::deployment
