#include <gtest/gtest.h>

#include "mvip/deployment/plan.hpp"

namespace mvip::deployment {
namespace {

Descriptor two_computers() {
  return parse_descriptor(R"(name: t
computers: [{name: a, interface: veth-a, address: 10.9.0.1}, {name: b, interface: veth-b, address: 10.9.0.2}]
partitions: [{name: pa, computer: a, domain: 4}, {name: pb, computer: b, dds: cyclone, domain: 4}]
processes:
  - {name: loop, partition: pa, components: [{component: sensing}, {component: control, parameters: {telemetry-rate-hz: 50}}]}
  - {name: health, partition: pb, component: health}
)",
                          "t.yaml");
}

PlanOptions options(std::optional<std::string> computer) {
  return PlanOptions{computer, std::nullopt, 30.0, "/run", MVIP_DEPLOYMENT_DIR "/dds",
                     [](const std::string& exe) { return "/bin/" + exe; }};
}

TEST(Plan, OneComputersProcessesWithItsOwnDdsFiles) {
  const auto plan = build_plan(two_computers(), options("a"));
  ASSERT_EQ(plan.processes.size(), 1u);
  const auto& loop = plan.processes[0];
  const std::vector<std::string> argv = {"/bin/mvip-host", "--dds", "fast", "--domain", "4", "--name", "loop",
                                         "--run-for", "30", "sensing", "control", "--telemetry-rate-hz", "50"};
  EXPECT_EQ(loop.argv, argv);
  ASSERT_GE(plan.files.size(), 2u);
  EXPECT_EQ(plan.files[0].path, "/run/a-fastdds.xml");
  EXPECT_NE(plan.files[0].content.find("<interfaceWhiteList><address>10.9.0.1</address>"), std::string::npos);
  EXPECT_NE(plan.files[0].content.find("<address>10.9.0.2</address>"), std::string::npos);  // peer b
  EXPECT_EQ(plan.files[0].content.find("10.9.0.2</address></interfaceWhiteList>"), std::string::npos);
  EXPECT_NE(plan.files[1].content.find("<NetworkInterface address=\"10.9.0.1\""), std::string::npos);
  EXPECT_NE(plan.files[1].content.find("<AllowMulticast>false</AllowMulticast>"), std::string::npos);
  // co-located on Fast DDS: its own profile without intra-process delivery
  EXPECT_EQ(loop.env[0].second, "/run/loop-fastdds-colocated.xml");
  EXPECT_NE(plan.files.back().content.find("<intraprocess_delivery>OFF"), std::string::npos);
}

TEST(Plan, SingleHostRunsEverythingAndLoopbackUsesShippedFiles) {
  auto d = parse_descriptor("name: s\ncomputers: [{name: sim}]\npartitions: [{name: p, computer: sim}]\n"
                            "processes: [{name: plant, partition: p, component: plant}]\n", "s.yaml");
  auto o = options(std::nullopt);
  o.domain = 51;
  const auto plan = build_plan(d, o);
  ASSERT_EQ(plan.processes.size(), 1u);
  EXPECT_TRUE(plan.files.empty());
  EXPECT_EQ(plan.processes[0].argv[0], "/bin/mvip-plant");
  EXPECT_EQ(plan.processes[0].argv[4], "51");
  EXPECT_EQ(plan.processes[0].env[0].second, MVIP_DEPLOYMENT_DIR "/dds/fastdds-loopback.xml");
  EXPECT_EQ(build_plan(two_computers(), options(std::nullopt)).processes.size(), 2u);
}

std::string env_of(const ProcessPlan& p, const std::string& key) {
  for (const auto& [k, v] : p.env) {
    if (k == key) return v;
  }
  return "<unset>";
}

TEST(Plan, RealTimeSettingsTravelInTheEnvironmentForTheLoopThreads) {
  auto d = parse_descriptor("name: s\ncomputers: [{name: sim}]\n"
                            "partitions: [{name: rt, computer: sim, cpus: [1], priority: 80, lock_memory: true},\n"
                            "             {name: soft, computer: sim, priority: 10, realtime: optional},\n"
                            "             {name: plain, computer: sim}]\n"
                            "processes: [{name: control, partition: rt, component: control},\n"
                            "            {name: sensing, partition: soft, component: sensing},\n"
                            "            {name: health, partition: plain, component: health}]\n", "s.yaml");
  const auto plan = build_plan(d, options(std::nullopt));
  ASSERT_EQ(plan.processes.size(), 3u);
  const auto& rt = plan.processes[0];
  EXPECT_EQ(env_of(rt, "MVIP_RT_PRIORITY"), "80");
  EXPECT_EQ(env_of(rt, "MVIP_RT_CPUS"), "1");
  EXPECT_EQ(env_of(rt, "MVIP_RT_MLOCK"), "1");
  EXPECT_EQ(env_of(rt, "MVIP_RT_REQUIRED"), "required");
  EXPECT_EQ(env_of(plan.processes[1], "MVIP_RT_PRIORITY"), "10");
  EXPECT_EQ(env_of(plan.processes[1], "MVIP_RT_CPUS"), "<unset>");
  EXPECT_EQ(env_of(plan.processes[1], "MVIP_RT_REQUIRED"), "optional");
  EXPECT_EQ(env_of(plan.processes[2], "MVIP_RT_REQUIRED"), "<unset>");  // nothing asked: nothing said
  EXPECT_NE(describe(plan).find("real-time required (loop threads)"), std::string::npos);
}

TEST(Plan, AnUnknownRealTimePolicyIsRefusedNamingTheField) {
  try {
    parse_descriptor("name: s\ncomputers: [{name: sim}]\npartitions: [{name: p, computer: sim, realtime: maybe}]\n"
                     "processes: [{name: plant, partition: p, component: plant}]\n", "s.yaml");
    FAIL() << "accepted realtime: maybe";
  } catch (const DescriptorError& e) {
    EXPECT_NE(std::string(e.what()).find("'maybe' is not a real-time policy (required or optional)"), std::string::npos)
        << e.what();
  }
}

TEST(Plan, AComputerWithoutProcessesGetsOnlyItsDdsFilesWhenAskedFor) {
  auto d = parse_descriptor(R"(name: g
computers: [{name: a, interface: veth-a, address: 10.9.0.1}, {name: ground, interface: veth-g, address: 10.9.0.3}]
partitions: [{name: pa, computer: a}]
processes: [{name: health, partition: pa, component: health}]
)", "g.yaml");
  try {
    build_plan(d, options("ground"));
    FAIL() << "a computer without processes was accepted";
  } catch (const DescriptorError& e) {
    EXPECT_NE(std::string(e.what()).find("computer 'ground' hosts no process"), std::string::npos) << e.what();
  }
  auto o = options("ground");
  o.dds_config_only = true;
  const auto plan = build_plan(d, o);
  EXPECT_TRUE(plan.processes.empty());
  ASSERT_EQ(plan.files.size(), 2u);
  EXPECT_EQ(plan.files[0].path, "/run/ground-fastdds.xml");
  EXPECT_NE(plan.files[0].content.find("<interfaceWhiteList><address>10.9.0.3</address>"), std::string::npos);
  EXPECT_NE(plan.files[0].content.find("<address>10.9.0.1</address>"), std::string::npos);  // peer a
  EXPECT_EQ(plan.files[1].path, "/run/ground-cyclonedds.xml");
}

Descriptor shared_memory_host(const std::string& loop_dds, const std::string& other_dds) {
  return parse_descriptor("name: s\ncomputers: [{name: sim}]\npartitions:\n"
                          "  - {name: loop, computer: sim, dds: " + loop_dds + ", shared_memory: true}\n"
                          "  - {name: rest, computer: sim, dds: " + other_dds + "}\n"
                          "processes:\n"
                          "  - {name: health, partition: rest, component: health}\n"
                          "  - {name: flight, partition: loop, components: [{component: sensing}, {component: control}]}\n"
                          "  - {name: plant, partition: loop, component: plant}\n",
                          "s.yaml");
}

TEST(Plan, SharedMemoryOnCycloneStartsASupervisedRoudiFirst) {
  const auto plan = build_plan(shared_memory_host("cyclone", "cyclone"), options(std::nullopt));
  ASSERT_EQ(plan.processes.size(), 4u);
  const auto& roudi = plan.processes[0];
  EXPECT_EQ(roudi.name, "iox-roudi");
  EXPECT_EQ(roudi.argv, std::vector<std::string>{"/usr/bin/iox-roudi"});
  EXPECT_EQ(roudi.restart.kind, RestartPolicy::Kind::kOnFailure);  // it aborts when a client vanished
  EXPECT_GE(roudi.restart.max_restarts, 10);
  EXPECT_EQ(roudi.ready_path, "/tmp/roudi");
  EXPECT_TRUE(roudi.daemon);
  EXPECT_FALSE(plan.processes[1].daemon);
  EXPECT_EQ(plan.processes[1].name, "health");
  // only the partition that asked gets iceoryx; the other keeps plain UDP
  EXPECT_EQ(env_of(plan.processes[1], "CYCLONEDDS_URI"), "file://" MVIP_DEPLOYMENT_DIR "/dds/cyclonedds-loopback.xml");
  EXPECT_EQ(env_of(plan.processes[3], "CYCLONEDDS_URI"), "file://" MVIP_DEPLOYMENT_DIR "/dds/cyclonedds-loopback-shm.xml");
  EXPECT_EQ(env_of(plan.processes[3], "MVIP_FASTDDS_PROFILE"), MVIP_DEPLOYMENT_DIR "/dds/fastdds-loopback.xml");
  EXPECT_NE(describe(plan).find("ready when /tmp/roudi appears"), std::string::npos);
}

TEST(Plan, SharedMemoryOnFastUsesTheShmProfileAndNoRoudi) {
  const auto plan = build_plan(shared_memory_host("fast", "cyclone"), options(std::nullopt));
  ASSERT_EQ(plan.processes.size(), 3u);
  for (const auto& p : plan.processes) EXPECT_NE(p.name, "iox-roudi");
  EXPECT_EQ(env_of(plan.processes[2], "MVIP_FASTDDS_PROFILE"), MVIP_DEPLOYMENT_DIR "/dds/fastdds-loopback-shm.xml");
  EXPECT_EQ(env_of(plan.processes[2], "CYCLONEDDS_URI"), "file://" MVIP_DEPLOYMENT_DIR "/dds/cyclonedds-loopback.xml");
  // the co-located process: the SHM profile without intra-process delivery
  ASSERT_EQ(plan.files.size(), 1u);
  EXPECT_NE(plan.files[0].content.find("<type>SHM</type>"), std::string::npos);
  EXPECT_NE(plan.files[0].content.find("<intraprocess_delivery>OFF"), std::string::npos);
}

TEST(Plan, NetworkedComputerWithSharedMemoryGetsShmVariantsNextToUdp) {
  auto d = parse_descriptor(R"(name: n
computers: [{name: a, interface: veth-a, address: 10.9.0.1}]
partitions: [{name: pa, computer: a, dds: cyclone, shared_memory: true}]
processes: [{name: health, partition: pa, component: health}]
)", "n.yaml");
  const auto plan = build_plan(d, options("a"));
  ASSERT_EQ(plan.files.size(), 4u);
  EXPECT_EQ(plan.files[2].path, "/run/a-fastdds-shm.xml");
  EXPECT_NE(plan.files[2].content.find("<type>SHM</type>"), std::string::npos);
  EXPECT_NE(plan.files[2].content.find("<interfaceWhiteList><address>10.9.0.1</address>"), std::string::npos);
  EXPECT_EQ(plan.files[3].path, "/run/a-cyclonedds-shm.xml");
  EXPECT_NE(plan.files[3].content.find("<SharedMemory><Enable>true</Enable>"), std::string::npos);
  EXPECT_NE(plan.files[3].content.find("<NetworkInterface address=\"10.9.0.1\""), std::string::npos);
  EXPECT_EQ(plan.files[1].content.find("SharedMemory"), std::string::npos);  // the plain file stays plain
  EXPECT_EQ(env_of(plan.processes[1], "CYCLONEDDS_URI"), "file:///run/a-cyclonedds-shm.xml");
}

TEST(Plan, UnknownComputerIsRefused) {
  EXPECT_THROW(build_plan(two_computers(), options("c")), DescriptorError);
}

}  // namespace
}  // namespace mvip::deployment
