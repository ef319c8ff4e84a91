// Every message type goes through a Cyclone writer and reader in one process
// and comes out equal in every field. The samples use distinct non-default
// values everywhere (and full-length strings and sequences), so a field
// dropped, swapped or truncated by the conversion fails the comparison.
#include <numeric>

#include "bus_test_support.hpp"

namespace mvip::bus::bustest {
namespace {

template <class V>
V ramp(double start) {
  V v;
  for (Eigen::Index i = 0; i < v.size(); ++i) v(i) = start + 0.125 * static_cast<double>(i) - 1e-3 * static_cast<double>(i * i);
  return v;
}

msg::LoopStatistics loop_stats(std::uint64_t base) {
  return {base + 1, base + 2, 3.5, 4.25, base + 3, 2000, 7, 5.125, 6.0625, 7.75, 8.5, -1.0};
}

std::string filled(std::size_t n, char first) {
  std::string s(n, ' ');
  for (std::size_t i = 0; i < n; ++i) s[i] = static_cast<char>(first + static_cast<char>(i % 26));
  return s;
}

msg::SensorFrame sensor_frame() {
  return {11, 12, ramp<msg::Vec6>(0.1), ramp<msg::Vec3>(-9.8), ramp<msg::Vec3>(2.5), 0x2f, 0xdeadbeef};
}
msg::StateEstimate state_estimate() {
  return {21, 22, 23, ramp<msg::Vec6>(1e-3), ramp<msg::Vec6>(-2e-2), ramp<msg::Vec3>(0.7), ramp<msg::Vec3>(-0.3), 0x3e};
}
msg::WrenchCommand wrench_command() {
  return {31, 32, ramp<msg::Vec6>(-1.5), ramp<msg::Vec6>(4e-4), msg::Mode::kIsolate, 33, 34};
}
msg::CoilCurrents coil_currents() {
  return {41, 42, ramp<msg::Vec8>(-0.9), 0x81, 0x7e, ramp<msg::Vec6>(1e-6), 43, 44, 45};
}
msg::HealthStatus health_status() {
  std::vector<std::uint32_t> codes(msg::kFaultCodesMax);
  std::iota(codes.begin(), codes.end(), 1001u);
  return {filled(msg::kComponentNameMax, 'a'), 51, msg::ComponentState::kDegraded, msg::Mode::kCalibrate, 52, 0xa5a5,
          0x5a, loop_stats(53), 153.25, 54, 55, 56, codes, filled(msg::kDetailMax, 'K')};
}
msg::ModeCommand mode_command() { return {61, msg::Mode::kLevitate, filled(msg::kIssuerMax, 'g'), 62, 2.75, msg::CommandKind::kAckFault}; }
msg::CommandAck command_ack() {
  return {71, msg::AckStage::kExecuting, msg::Mode::kEmergencyLocked, msg::Mode::kLocking, 72, "ground-console",
          filled(msg::kReasonMax, 'R'), msg::CommandKind::kAckFault, msg::ack_slot_of(71)};
}
msg::ModeState mode_state() { return {81, 82, msg::Mode::kLocking, 0xf3, 83, 84, 85, 86, 87, 88, 89, 90, 91}; }
msg::PlatformTelemetry platform_telemetry() {
  return {91, 92, msg::Mode::kIsolate, ramp<msg::Vec6>(3e-4), ramp<msg::Vec6>(-5e-3), ramp<msg::Vec3>(0.2),
          ramp<msg::Vec3>(-0.4), ramp<msg::Vec6>(7.0), ramp<msg::Vec8>(-1.1), 17.5, 0xee, loop_stats(93)};
}
msg::Event event() { return {101, 102, msg::Severity::kCritical, filled(msg::kEventSourceMax, 'e'), 103, filled(msg::kEventTextMax, 'T')}; }
msg::CalibrationResult calibration_result() {
  msg::CalibrationResult c;
  c.run_id = 111;
  c.stamp_ns = 112;
  c.converged = true;
  for (int r = 0; r < 6; ++r)
    for (int k = 0; k < 6; ++k) {
      c.rectification(r, k) = 1.0 + r * 6 + k;   // not symmetric: a transposition would show
      c.coupling(r, k) = -0.5 * (r * 6 + k) - 0.01;
    }
  c.actuator_coefficients = ramp<msg::Coeffs80>(-4.0);
  c.convergence = 1.5e-9;
  c.residual_history.resize(msg::kResidualHistoryMax);
  for (std::size_t i = 0; i < c.residual_history.size(); ++i) c.residual_history[i] = 1.0 / (1.0 + static_cast<double>(i));
  return c;
}

template <class T>
void expect_round_trip(const Topic<T>& topic, const T& sent) {
  ASSERT_FALSE(sent == T{}) << "test sample must differ from the default";
  auto p = create_participant(cyclone_config("cyclone_round_trip"));
  auto reader = p->create_reader(topic);
  auto writer = p->create_writer(topic);
  ASSERT_TRUE(writer->wait_for_readers(1, 5s));
  ASSERT_TRUE(reader->wait_for_writers(1, 5s));
  writer->write(sent);
  const auto got = take_at_least(*reader, 1);
  ASSERT_EQ(got.size(), 1u) << topic.spec.name;
  EXPECT_TRUE(got[0].info.valid_data);
  EXPECT_FALSE(got[0].info.disposed);
  EXPECT_GT(got[0].info.source_timestamp_ns, 0u);
  EXPECT_TRUE(got[0].data == sent) << topic.spec.name << " changed on the way";
}

TEST(CycloneRoundTrip, SensorFrameArrivesUnchanged) { expect_round_trip(topics::kSensorFrame, sensor_frame()); }
TEST(CycloneRoundTrip, StateEstimateArrivesUnchanged) { expect_round_trip(topics::kStateEstimate, state_estimate()); }
TEST(CycloneRoundTrip, WrenchCommandArrivesUnchanged) { expect_round_trip(topics::kWrenchCommand, wrench_command()); }
TEST(CycloneRoundTrip, CoilCurrentsArriveUnchanged) { expect_round_trip(topics::kCoilCurrents, coil_currents()); }
TEST(CycloneRoundTrip, HealthStatusArrivesUnchanged) { expect_round_trip(topics::kHealthStatus, health_status()); }
TEST(CycloneRoundTrip, ModeCommandArrivesUnchanged) { expect_round_trip(topics::kModeCommand, mode_command()); }
TEST(CycloneRoundTrip, CommandAckArrivesUnchanged) { expect_round_trip(topics::kCommandAck, command_ack()); }
TEST(CycloneRoundTrip, ModeStateArrivesUnchanged) { expect_round_trip(topics::kModeState, mode_state()); }
TEST(CycloneRoundTrip, PlatformTelemetryArrivesUnchanged) { expect_round_trip(topics::kPlatformTelemetry, platform_telemetry()); }
TEST(CycloneRoundTrip, EventArrivesUnchanged) { expect_round_trip(topics::kEvent, event()); }
TEST(CycloneRoundTrip, CalibrationResultArrivesUnchanged) { expect_round_trip(topics::kCalibrationResult, calibration_result()); }

TEST(CycloneRoundTrip, EmptySequencesAndStringsArriveEmpty) {
  msg::HealthStatus h = health_status();
  h.fault_codes.clear();
  h.detail.clear();
  expect_round_trip(topics::kHealthStatus, h);
}

// ModeCommand's enums travel as numbers (mode.idl): Cyclone would drop a
// sample with an enumerator outside its enum before the application sees
// it; as a number it arrives as sent and health answers REJECTED.
TEST(CycloneRoundTrip, ModeCommandWithOutOfRangeModeAndKindArrivesAsSent) {
  msg::ModeCommand bad = mode_command();
  bad.requested_mode = static_cast<msg::Mode>(9);
  bad.kind = static_cast<msg::CommandKind>(7);
  expect_round_trip(topics::kModeCommand, bad);
}

TEST(CycloneRoundTrip, CommandAckEchoingAnOutOfRangeModeArrivesAsSent) {
  msg::CommandAck ack = command_ack();
  ack.stage = msg::AckStage::kRejected;
  ack.requested_mode = static_cast<msg::Mode>(9);
  expect_round_trip(topics::kCommandAck, ack);
}

TEST(CycloneRoundTrip, TopicWithWrongTypeNameIsRefused) {
  auto p = create_participant(cyclone_config("cyclone_type_name"));
  const Topic<msg::SensorFrame> wrong{{"mvip/sensor_frame", "mvip::dds_::SensorFrame_", QosProfile::kControlLoop}};
  try {
    p->create_writer(wrong);
    FAIL() << "expected BusError";
  } catch (const BusError& e) {
    EXPECT_NE(std::string(e.what()).find("mvip::SensorFrame"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace mvip::bus::bustest
