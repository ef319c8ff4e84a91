#include <gtest/gtest.h>

#include "mvip/deployment/descriptor.hpp"

namespace mvip::deployment {
namespace {

const char* kGood = R"(name: t
computers:
  - {name: a, interface: eth0, address: 10.0.0.1}
  - {name: b}
partitions:
  - {name: flight, computer: a, cpus: [1], priority: 50, dds: cyclone, domain: 7}
  - {name: ops, computer: b}
processes:
  - name: loop
    partition: flight
    restart: {policy: on-failure, max_restarts: 2, backoff_ms: 10}
    components:
      - {component: sensing, parameters: {velocity-cutoff-hz: 200}}
      - {component: control}
  - {name: health, partition: ops, component: health}
)";

// The message of the DescriptorError `text` raises ("" if none).
std::string error_of(const std::string& text) {
  try {
    parse_descriptor(text, "d.yaml");
  } catch (const DescriptorError& e) {
    return e.what();
  }
  return "";
}

std::string with(const std::string& from, const std::string& to) {
  std::string s = kGood;
  const auto at = s.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return s.replace(at, from.size(), to);
}

TEST(Descriptor, ReadsEverySection) {
  const auto d = parse_descriptor(kGood, "d.yaml");
  ASSERT_EQ(d.computers.size(), 2u);
  EXPECT_FALSE(d.computers[0].loopback());
  EXPECT_TRUE(d.computers[1].loopback());
  EXPECT_EQ(d.partition("flight").cpus, std::vector<int>{1});
  EXPECT_EQ(*d.partition("flight").priority, 50);
  EXPECT_EQ(d.partition("flight").domain, 7u);
  EXPECT_EQ(d.partition("ops").dds, "fast");
  ASSERT_EQ(d.processes[0].components.size(), 2u);
  EXPECT_EQ(d.processes[0].components[0].parameters[0].first, "velocity-cutoff-hz");
  EXPECT_EQ(d.processes[0].restart.kind, RestartPolicy::Kind::kOnFailure);
  EXPECT_EQ(d.processes[0].restart.max_restarts, 2);
  EXPECT_EQ(d.processes[1].restart.kind, RestartPolicy::Kind::kNever);
}

TEST(Descriptor, ShippedDescriptorsLoad) {
  for (const char* f : {"sim-single-host.yaml", "sim-colocated.yaml", "two-computers.yaml", "mixed-stack.yaml"}) {
    EXPECT_NO_THROW(load_descriptor(std::string(MVIP_DEPLOYMENT_DIR) + "/" + f)) << f;
  }
}

TEST(Descriptor, ErrorsNameLineAndKey) {
  EXPECT_EQ(error_of(with("cpus: [1]", "cpu: [1]")).rfind("d.yaml:6: unknown key 'cpu'", 0), 0u);
  EXPECT_NE(error_of(with("priority: 50", "priority: 500")).find("d.yaml:6: 'priority' of partition 'flight'"), std::string::npos);
  EXPECT_NE(error_of(with("dds: cyclone", "dds: opendds")).find("'opendds' is not a DDS stack"), std::string::npos);
  EXPECT_NE(error_of(with("address: 10.0.0.1", "address: 10.0.0")).find("d.yaml:3: 'address'"), std::string::npos);
  EXPECT_NE(error_of(with("policy: on-failure", "policy: always")).find("d.yaml:11: 'policy'"), std::string::npos);
  EXPECT_NE(error_of(with("component: control", "component: thruster")).find("unknown component 'thruster'"), std::string::npos);
  EXPECT_NE(error_of(with("partition: ops", "partition: nowhere")).find("d.yaml:15: 'partition' of process 'health'"), std::string::npos);
  EXPECT_NE(error_of(with("computer: b", "computer: c")).find("no computer named 'c'"), std::string::npos);
  EXPECT_NE(error_of(with("velocity-cutoff-hz", "domain")).find("parameter 'domain'"), std::string::npos);
  EXPECT_NE(error_of(with("name: t\n", "")).find("has no 'name'"), std::string::npos);
  EXPECT_NE(error_of(with("{name: b}", "{name: a}")).find("duplicate computer name 'a'"), std::string::npos);
  EXPECT_NE(error_of("a: [").find("d.yaml:"), std::string::npos);
  EXPECT_NE(error_of(with("domain: 7}", "domain: 7, dds_partitions: [x]}")).find("'dds_partitions'"), std::string::npos)
      << "read by nothing: refused, not silently ignored";
}

// tests/fuzz/regressions/descriptor: a key that is a list or a mapping.
TEST(Descriptor, NonTextKeyIsADescriptorError) {
  EXPECT_EQ(error_of("{[a]: 1}"), "d.yaml:1: a key of the descriptor is not a plain text");
  EXPECT_NE(error_of(with("{name: b}", "{name: b, {x: 1}: 2}")).find("d.yaml:4: a key of computer 'b'"), std::string::npos);
}

TEST(Descriptor, SharedMemoryIsABooleanOffByDefault) {
  EXPECT_FALSE(parse_descriptor(kGood, "d.yaml").partition("flight").shared_memory);
  EXPECT_TRUE(parse_descriptor(with("domain: 7}", "domain: 7, shared_memory: true}"), "d.yaml").partition("flight").shared_memory);
  EXPECT_NE(error_of(with("domain: 7}", "domain: 7, shared_memory: iceoryx}")).find("d.yaml:6: 'shared_memory'"),
            std::string::npos)
      << error_of(with("domain: 7}", "domain: 7, shared_memory: iceoryx}"));
}

TEST(Descriptor, OneComponentTwiceOnADomainIsRefused) {
  const auto e = error_of(with("partition: ops, component: health", "partition: flight, component: sensing"));
  EXPECT_NE(e.find("component 'sensing' already runs in process 'loop' on domain 7"), std::string::npos) << e;
}

TEST(Descriptor, MissingFileIsNamed) {
  EXPECT_THROW(load_descriptor("/nonexistent/d.yaml"), DescriptorError);
}

}  // namespace
}  // namespace mvip::deployment
