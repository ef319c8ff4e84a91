// The interop fixtures and checks themselves: the samples really carry the
// edge values, and the comparison really catches a one-bit difference and
// names the field. Without these, a passing interop test could mean nothing.
#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <set>

#include "fixtures.hpp"
#include "matcher.hpp"
#include "mvip/bus/detail/wire_copy.hpp"

namespace mvip::interop {
namespace {

template <class T>
std::vector<T> values_of(Case c = Case::kValues) {
  std::vector<T> out;
  for (const auto& s : script_for<T>(c)) out.push_back(s.sample);
  return out;
}

template <class T, class Get>
std::set<std::uint32_t> enumerators_seen(Get get) {
  std::set<std::uint32_t> seen;
  for (const auto& s : values_of<T>()) seen.insert(static_cast<std::uint32_t>(get(s)));
  return seen;
}

TEST(InteropFixtures, ValuesCaseUsesEveryEnumerator) {
  EXPECT_EQ(enumerators_seen<msg::WrenchCommand>([](auto& s) { return s.mode; }).size(), msg::enum_count<msg::Mode>());
  EXPECT_EQ(enumerators_seen<msg::HealthStatus>([](auto& s) { return s.state; }).size(),
            msg::enum_count<msg::ComponentState>());
  EXPECT_EQ(enumerators_seen<msg::CommandAck>([](auto& s) { return s.stage; }).size(), msg::enum_count<msg::AckStage>());
  EXPECT_EQ(enumerators_seen<msg::Event>([](auto& s) { return s.severity; }).size(), msg::enum_count<msg::Severity>());
  EXPECT_EQ(enumerators_seen<msg::ModeCommand>([](auto& s) { return s.kind; }).size(),
            msg::enum_count<msg::CommandKind>());
  EXPECT_EQ(enumerators_seen<msg::CommandAck>([](auto& s) { return s.kind; }).size(),
            msg::enum_count<msg::CommandKind>());
}

TEST(InteropFixtures, ValuesCaseCarriesEdgeDoublesInEveryDoubleField) {
  std::set<std::uint64_t> bits;
  for (const auto& s : values_of<msg::SensorFrame>()) bits.insert(std::bit_cast<std::uint64_t>(s.psd[0]));
  EXPECT_EQ(bits.size(), static_cast<std::size_t>(kValueSamples));
  EXPECT_TRUE(bits.count(0x7ff8000000000123ULL)) << "NaN with payload";
  EXPECT_TRUE(bits.count(0x7ff0000000000001ULL)) << "signalling NaN";
  EXPECT_TRUE(bits.count(std::bit_cast<std::uint64_t>(-0.0))) << "negative zero";
  EXPECT_TRUE(bits.count(1)) << "smallest denormal";
  EXPECT_TRUE(bits.count(std::bit_cast<std::uint64_t>(1e300)));
  EXPECT_TRUE(bits.count(std::bit_cast<std::uint64_t>(-HUGE_VAL)));
}

TEST(InteropFixtures, ValuesCaseCarriesIntegerExtremes) {
  std::set<std::uint64_t> cycles;
  std::set<std::uint8_t> masks;
  for (const auto& s : values_of<msg::HealthStatus>()) {
    cycles.insert(s.loop.cycles);
    masks.insert(s.coil_health_mask);
  }
  EXPECT_TRUE(cycles.count(0) && cycles.count(UINT64_MAX));
  EXPECT_TRUE(masks.count(0) && masks.count(0xFF));
}

TEST(InteropFixtures, ValuesCaseHasEmptyAndFullLengthStringsAndSequencesWithinBounds) {
  std::set<std::size_t> reason_lengths, history_lengths;
  for (const auto& s : values_of<msg::CommandAck>()) {
    reason_lengths.insert(s.reason.size());
    EXPECT_NO_THROW(bus::wire::check_bounds(s));
  }
  for (const auto& s : values_of<msg::CalibrationResult>()) {
    history_lengths.insert(s.residual_history.size());
    EXPECT_NO_THROW(bus::wire::check_bounds(s));
  }
  for (const auto& s : values_of<msg::HealthStatus>()) EXPECT_NO_THROW(bus::wire::check_bounds(s));
  for (const auto& s : values_of<msg::Event>()) EXPECT_NO_THROW(bus::wire::check_bounds(s));
  EXPECT_TRUE(reason_lengths.count(0) && reason_lengths.count(msg::kReasonMax));
  EXPECT_TRUE(history_lengths.count(0) && history_lengths.count(msg::kResidualHistoryMax));
}

TEST(InteropFixtures, KeysAreUniquePerSampleInValuesCase) {
  std::set<std::string> names, ids;
  for (const auto& s : values_of<msg::HealthStatus>()) names.insert(key_of(s));
  for (const auto& s : values_of<msg::CommandAck>()) ids.insert(key_of(s));
  EXPECT_EQ(names.size(), static_cast<std::size_t>(kValueSamples));
  EXPECT_EQ(ids.size(), static_cast<std::size_t>(kValueSamples));
}

TEST(InteropFixtures, KeyedCasesRefuseKeylessTypes) {
  EXPECT_THROW(script_for<msg::SensorFrame>(Case::kKeyed), std::invalid_argument);
  EXPECT_THROW(script_for<msg::ModeState>(Case::kDispose), std::invalid_argument);
}

TEST(FirstMismatch, EqualSamplesMatchIncludingNaNs) {
  for (const auto& s : values_of<msg::PlatformTelemetry>()) EXPECT_EQ(first_mismatch(s, s), std::nullopt);
}

TEST(FirstMismatch, NamesTheFieldOfAOneBitNaNPayloadChange) {
  auto a = values_of<msg::SensorFrame>()[0];
  ASSERT_TRUE(std::isnan(a.psd[0]));
  auto b = a;
  b.psd[0] = std::bit_cast<double>(std::bit_cast<std::uint64_t>(a.psd[0]) ^ 1);
  const auto m = first_mismatch(a, b);
  ASSERT_TRUE(m.has_value());
  EXPECT_NE(m->find("SensorFrame.psd[0]"), std::string::npos) << *m;
}

TEST(FirstMismatch, TellsNegativeZeroFromZeroInNestedFields) {
  msg::HealthStatus a, b;
  a.loop.last_second_p99_us = 0.0;
  b.loop.last_second_p99_us = -0.0;
  const auto m = first_mismatch(a, b);
  ASSERT_TRUE(m.has_value());
  EXPECT_NE(m->find("HealthStatus.loop.last_second_p99_us"), std::string::npos) << *m;
}

TEST(FirstMismatch, NamesMatrixElementByRowAndColumn) {
  msg::CalibrationResult a, b;
  b.coupling(1, 4) = 0.5;
  const auto m = first_mismatch(a, b);
  ASSERT_TRUE(m.has_value());
  EXPECT_NE(m->find("CalibrationResult.coupling(1,4)"), std::string::npos) << *m;
}

TEST(FirstMismatch, ReportsATruncatedString) {
  msg::CommandAck a, b;
  a.reason = std::string(msg::kReasonMax, 'r');
  b.reason = a.reason.substr(0, msg::kReasonMax - 1);
  const auto m = first_mismatch(a, b);
  ASSERT_TRUE(m.has_value());
  EXPECT_NE(m->find("CommandAck.reason"), std::string::npos) << *m;
}

bus::Sample<msg::CommandAck> data(const msg::CommandAck& a) { return {a, {}}; }
bus::Sample<msg::CommandAck> disposal(const msg::CommandAck& a) {
  bus::SampleInfo info;
  info.valid_data = false;
  info.disposed = true;
  return {a, info};
}

TEST(Matcher, AcceptsInstancesInterleavedButNotReorderedWithinAnInstance) {
  const auto steps = script_for<msg::CommandAck>(Case::kKeyed);  // 4 instances x 3 rounds
  Matcher<msg::CommandAck> m(expected_for<msg::CommandAck>(Case::kKeyed, bus::qos_for(bus::QosProfile::kCommandStatus)),
                             DisposeCheck::kStrict);
  EXPECT_EQ(m.accept(data(steps[1].sample)), std::nullopt);  // instance 1 before instance 0: fine
  EXPECT_NE(m.accept(data(steps[4].sample)), std::nullopt);  // instance 0 round 1 before its round 0
}

TEST(Matcher, CompleteOnlyAfterEverySampleAndRefusesExtras) {
  const auto steps = script_for<msg::CommandAck>(Case::kKeyed);
  Matcher<msg::CommandAck> m(expected_for<msg::CommandAck>(Case::kKeyed, bus::qos_for(bus::QosProfile::kCommandStatus)),
                             DisposeCheck::kStrict);
  for (const auto& s : steps) {
    EXPECT_FALSE(m.complete());
    EXPECT_EQ(m.accept(data(s.sample)), std::nullopt);
  }
  EXPECT_TRUE(m.complete());
  EXPECT_NE(m.accept(data(steps[0].sample)), std::nullopt);
}

TEST(Matcher, StrictDisposalNeedsTheRightInstanceTolerantOnlyReports) {
  const auto steps = script_for<msg::CommandAck>(Case::kDispose);  // A B C, dispose B, D, B
  const auto qos = bus::qos_for(bus::QosProfile::kCommandStatus);
  for (auto check : {DisposeCheck::kStrict, DisposeCheck::kTolerant}) {
    Matcher<msg::CommandAck> m(expected_for<msg::CommandAck>(Case::kDispose, qos), check);
    for (int i : {0, 1, 2}) ASSERT_EQ(m.accept(data(steps[i].sample)), std::nullopt);
    const bool strict = check == DisposeCheck::kStrict;
    auto phantom = steps[0].sample;
    phantom.ack_slot = 40;  // an instance (ack slot) never written
    EXPECT_EQ(m.accept(disposal(phantom)).has_value(), strict) << "phantom disposal";
    EXPECT_TRUE(m.accept(disposal(steps[0].sample)).has_value()) << "live instance A reported disposed";
    EXPECT_EQ(m.accept(data(steps[5].sample)).has_value(), strict) << "B revived without its disposal";
  }
}

TEST(ExpectedFor, LateJoinerGetsTheLastSampleOfEachInstance) {
  auto qos = bus::qos_for(bus::QosProfile::kCommandStatus);
  qos.depth = 1;  // the calculation under test, not the shipped profile
  const auto acks = expected_for<msg::CommandAck>(Case::kLateJoin, qos);
  ASSERT_EQ(acks.size(), 4u);
  for (const auto& e : acks) EXPECT_EQ(e.sample.stage, msg::AckStage::kCompleted) << key_of(e.sample);
  const auto states = expected_for<msg::ModeState>(Case::kLateJoin, qos);
  ASSERT_EQ(states.size(), 1u);
  EXPECT_EQ(first_mismatch(states[0].sample, script_for<msg::ModeState>(Case::kLateJoin).back().sample), std::nullopt);
}

}  // namespace
}  // namespace mvip::interop
