// Every message type crosses Fast DDS (writer participant -> reader
// participant in one process) with every field intact. Each sample has a
// non-default value in every field, so a field the backend forgot to copy
// arrives as its default and fails the comparison.
#include <numeric>
#include <tuple>

#include "bus_test_support.hpp"

namespace mvip::bus {
namespace {

using namespace bustest;

msg::LoopStatistics loop_stats(double base) {
  return {7001, 17, base + 0.25, base + 1.5, 7002, 1999, 3, base + 2.75, base + 3.125, base + 4.5, base + 5.0625, base - 1.0};
}
template <class V>
V ramp(double start, double step) {
  V v;
  for (Eigen::Index i = 0; i < v.size(); ++i) v(i) = start + step * static_cast<double>(i);
  return v;
}

msg::SensorFrame sample_of(TypeTag<msg::SensorFrame>) {
  return {101, 202, ramp<msg::Vec6>(-0.5, 0.125), ramp<msg::Vec3>(1.5, -0.5), ramp<msg::Vec3>(-9.75, 0.0625), 0x3f, 77};
}
msg::StateEstimate sample_of(TypeTag<msg::StateEstimate>) {
  return {11, 22, 33, ramp<msg::Vec6>(1e-3, 2e-4), ramp<msg::Vec6>(-0.1, 0.03), ramp<msg::Vec3>(0.2, 0.2),
          ramp<msg::Vec3>(-0.3, 0.1), 0x1ff};
}
msg::WrenchCommand sample_of(TypeTag<msg::WrenchCommand>) {
  return {5, 6, ramp<msg::Vec6>(-2.0, 0.75), ramp<msg::Vec6>(0.01, -0.002), msg::Mode::kIsolate, 7, 8};
}
msg::CoilCurrents sample_of(TypeTag<msg::CoilCurrents>) {
  return {9, 10, ramp<msg::Vec8>(-1.75, 0.5), 0xa5, 0x7e, ramp<msg::Vec6>(1e-6, -3e-7), 12, 13, 14};
}
msg::HealthStatus sample_of(TypeTag<msg::HealthStatus>) {
  return {"control", 15, msg::ComponentState::kDegraded, msg::Mode::kCalibrate, 16, 0xdeadbeef, 0xef,
          loop_stats(4.0), 37.5, 17, 18, 19, {3, 1, 4, 1, 5}, std::string(msg::kDetailMax, 'd')};  // detail exactly at its bound
}
msg::ModeCommand sample_of(TypeTag<msg::ModeCommand>) {
  return {42, msg::Mode::kLevitate, "ground", 43, 2.5, msg::CommandKind::kAckFault};
}
msg::CommandAck sample_of(TypeTag<msg::CommandAck>) {
  return {44, msg::AckStage::kFailed, msg::Mode::kIsolate, msg::Mode::kEmergencyLocked, 45, "console",
          "timeout: gap did not settle", msg::CommandKind::kAckFault, msg::ack_slot_of(44)};
}
msg::ModeState sample_of(TypeTag<msg::ModeState>) {
  return {46, 47, msg::Mode::kLocking, 0x5a, 48, 1'700'000'000'000'000'000ULL, 49, 50, 51, 52, 53, 54, 55};
}
msg::PlatformTelemetry sample_of(TypeTag<msg::PlatformTelemetry>) {
  return {49, 50, msg::Mode::kIsolate, ramp<msg::Vec6>(0.5, 0.5), ramp<msg::Vec6>(-0.5, 0.25),
          ramp<msg::Vec3>(3.0, 1.0), ramp<msg::Vec3>(-3.0, -1.0), ramp<msg::Vec6>(10.0, -2.5),
          ramp<msg::Vec8>(0.125, 0.125), 37.5, 0xfe, loop_stats(8.0)};
}
msg::Event sample_of(TypeTag<msg::Event>) {
  return {51, 52, msg::Severity::kCritical, "allocator", 53, "coil 3 open circuit"};
}
msg::CalibrationResult sample_of(TypeTag<msg::CalibrationResult>) {
  msg::CalibrationResult r{54, 55, true, msg::Mat6::Zero(), msg::Mat6::Zero(), ramp<msg::Coeffs80>(-4.0, 0.1), 1e-9, {}};
  // Non-symmetric matrices: a row/column-major mix-up changes them.
  for (int i = 0; i < 36; ++i) r.rectification(i / 6, i % 6) = 1.0 + i;
  for (int i = 0; i < 36; ++i) r.coupling(i / 6, i % 6) = -0.01 * i - 0.5;
  r.residual_history.resize(msg::kResidualHistoryMax);  // full sequence
  std::iota(r.residual_history.begin(), r.residual_history.end(), 0.5);
  return r;
}

template <class T>
constexpr const Topic<T>& topic_of();
#define MVIP_TOPIC_OF(T, FIELDS) \
  template <>                    \
  constexpr const Topic<msg::T>& topic_of<msg::T>() { return topics::k##T; }
MVIP_MESSAGE_TYPES(MVIP_TOPIC_OF)
#undef MVIP_TOPIC_OF

// The samples above really set every field away from its default.
#define MVIP_EXPECT_NOT_DEFAULT(f) EXPECT_FALSE(s.f == d.f) << "test sample leaves field " #f " at its default";
#define MVIP_CHECK_SAMPLE(T, FIELDS)                           \
  void expect_every_field_set(const msg::T& s) {               \
    const msg::T d{};                                          \
    FIELDS(MVIP_EXPECT_NOT_DEFAULT)                            \
  }
MVIP_MESSAGE_TYPES(MVIP_CHECK_SAMPLE)
#undef MVIP_CHECK_SAMPLE
#undef MVIP_EXPECT_NOT_DEFAULT

template <class T>
class FastRoundTrip : public ::testing::Test {};

template <class Tuple>
struct GtestTypes;
template <class... Ts>
struct GtestTypes<std::tuple<Ts...>> {
  using type = ::testing::Types<Ts...>;
};
#define MVIP_MSG_TUPLE(T, FIELDS) std::tuple<msg::T>{},
using AllMessages = GtestTypes<decltype(std::tuple_cat(MVIP_MESSAGE_TYPES(MVIP_MSG_TUPLE) std::tuple<>{}))>::type;
#undef MVIP_MSG_TUPLE
TYPED_TEST_SUITE(FastRoundTrip, AllMessages);

TYPED_TEST(FastRoundTrip, EveryFieldArrivesUnchanged) {
  using T = TypeParam;
  {
    const T sent = sample_of(TypeTag<T>{});
    expect_every_field_set(sent);
    auto pub = create_participant(fast_config("round_trip_pub"));
    auto sub = create_participant(fast_config("round_trip_sub"));
    auto reader = sub->create_reader(topic_of<T>());
    auto writer = pub->create_writer(topic_of<T>());
    ASSERT_TRUE(writer->wait_for_readers(1, 5000ms));
    ASSERT_TRUE(reader->wait_for_writers(1, 5000ms));
    std::vector<Sample<T>> got;
    // Control-loop topics are best effort: repeat until one arrives.
    for (int attempt = 0; attempt < 20 && got.empty(); ++attempt) {
      writer->write(sent);
      if (reader->wait(250ms)) reader->take(got);
    }
    ASSERT_FALSE(got.empty());
    EXPECT_TRUE(got.front().info.valid_data);
    EXPECT_GT(got.front().info.source_timestamp_ns, 0u);
    EXPECT_TRUE(got.front().data == sent);
  }
}

// ModeCommand's enums travel as numbers (mode.idl): a value outside the
// enum arrives as sent, for health to answer REJECTED, instead of being
// dropped on the way.
TEST(FastReader, ModeCommandWithOutOfRangeModeAndKindArrivesAsSent) {
  auto pub = create_participant(fast_config("bad_enum_pub"));
  auto sub = create_participant(fast_config("bad_enum_sub"));
  auto reader = sub->create_reader(topics::kModeCommand);
  auto writer = pub->create_writer(topics::kModeCommand);
  ASSERT_TRUE(writer->wait_for_readers(1, 5000ms));
  msg::ModeCommand bad{77, static_cast<msg::Mode>(9), "console", 78, 0.0, static_cast<msg::CommandKind>(7)};
  writer->write(bad);
  const auto got = take_at_least(*reader, 1);
  ASSERT_EQ(got.size(), 1u);
  EXPECT_EQ(static_cast<std::uint32_t>(got[0].data.requested_mode), 9u);
  EXPECT_EQ(static_cast<std::uint32_t>(got[0].data.kind), 7u);
  EXPECT_EQ(reader->status().samples_rejected, 0u);
}

}  // namespace
}  // namespace mvip::bus
