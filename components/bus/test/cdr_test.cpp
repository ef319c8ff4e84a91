// The DDS-free XCDR1 codec: byte layout against hand-computed CDR, round
// trips of every message type, and refusal of every truncation and of
// corrupt bytes. Byte equality with Fast DDS's own serializer is proved in
// ground/archive/test/cdr_fastdds_test.cpp (it needs the generated types).
#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <limits>

#include "mvip/bus/cdr.hpp"
#include "mvip/bus/detail/wire_copy.hpp"

namespace mvip::bus::cdr {
namespace {

using Bytes = std::vector<std::uint8_t>;

// Fills every field from a seed through the field walk, so a new field is
// covered with no change here. Strings and sequences stay within the
// smallest IDL bound (32 chars, 16 elements).
struct Filler {
  int seed;
  int k = 0;
  template <class F>
  void operator()(const char*, F& f) {
    ++k;
    if constexpr (std::is_same_v<F, bool>) {
      f = (seed + k) % 2 == 0;
    } else if constexpr (std::is_integral_v<F>) {
      const F table[] = {std::numeric_limits<F>::max(), 0, 1, static_cast<F>(0xA5A5A5A5A5A5A5A5ULL)};
      f = table[(seed + k) % 4];
    } else if constexpr (std::is_floating_point_v<F>) {
      f = edge(seed + k);
    } else if constexpr (std::is_enum_v<F>) {
      f = static_cast<F>((seed + k) % msg::enum_count<F>());
    } else if constexpr (std::is_same_v<F, std::string>) {
      f = std::string(static_cast<std::size_t>((seed * 7 + k) % 33), static_cast<char>('a' + k % 26));
    } else if constexpr (requires { f.push_back(f[0]); }) {
      f.resize(static_cast<std::size_t>((seed * 5 + k) % 17));
      for (std::size_t i = 0; i < f.size(); ++i) f[i] = static_cast<typename F::value_type>(i * 3 + seed);
    } else if constexpr (requires { f.size(); f(0); }) {
      for (Eigen::Index i = 0; i < f.size(); ++i) f(i) = edge(seed + k + static_cast<int>(i));
    } else {
      for_each_field(f, *this);
    }
  }
  static double edge(int i) {
    const double table[] = {std::bit_cast<double>(0x7ff8000000000123ULL), -0.0, std::numeric_limits<double>::denorm_min(),
                            -std::numeric_limits<double>::infinity(), 1.0 / 3.0, std::numeric_limits<double>::max()};
    return table[i % 6];
  }
};

template <class T>
T filled(int seed) {
  T m;
  Filler filler{seed};
  for_each_field(m, filler);
  return m;
}

template <class T>
class EveryType : public ::testing::Test {};
template <class T>
struct Tag {};
template <class First, class... Rest>
::testing::Types<Rest...> drop_first(Tag<First>, Tag<Rest>...);
#define MVIP_CDR_TEST_TYPE(T, FIELDS) , Tag<msg::T>{}
using MessageTypes = decltype(drop_first(Tag<void>{} MVIP_MESSAGE_TYPES(MVIP_CDR_TEST_TYPE)));
#undef MVIP_CDR_TEST_TYPE
TYPED_TEST_SUITE(EveryType, MessageTypes);

TYPED_TEST(EveryType, RoundTripIsBitExactForEdgeValues) {
  for (int seed = 0; seed < 12; ++seed) {
    const auto sample = filled<TypeParam>(seed);
    const Bytes bytes = serialize(sample);
    ASSERT_EQ(Bytes(bytes.begin(), bytes.begin() + 4), Bytes({0, 1, 0, 0}));
    // Re-encoding compares bits, so NaN payloads and -0.0 are checked too.
    EXPECT_EQ(serialize(deserialize<TypeParam>(bytes)), bytes) << kTypeName<TypeParam> << " seed " << seed;
  }
}

TYPED_TEST(EveryType, EveryTruncationIsRefusedWithTheTypeName) {
  const Bytes bytes = serialize(filled<TypeParam>(3));
  for (std::size_t n = 0; n < bytes.size(); ++n) {
    try {
      deserialize<TypeParam>(std::span(bytes.data(), n));
      ADD_FAILURE() << kTypeName<TypeParam> << " truncated to " << n << " bytes was accepted";
    } catch (const CdrError& e) {
      EXPECT_NE(std::string(e.what()).find(kTypeName<TypeParam>), std::string::npos) << e.what();
    }
  }
}

TEST(CdrLayout, ModeStateIsAlignedAsCdrSays) {
  msg::ModeState m;
  m.seq = 0x0102030405060708ULL;
  m.stamp_ns = 9;
  m.mode = msg::Mode::kIsolate;
  m.coil_health_mask = 0xfe;
  m.active_command_id = 7;
  m.epoch = 0x11;
  m.clock_ns = 0x12;
  m.commands_received = 1;
  m.commands_accepted = 2;
  m.commands_rejected = 3;
  m.commands_rate_limited = 4;
  m.commands_stale = 5;
  m.commands_duplicate = 6;
  const Bytes expected = {0, 1, 0, 0,                      // CDR_LE
                          8, 7, 6, 5, 4, 3, 2, 1,          // seq
                          9, 0, 0, 0, 0, 0, 0, 0,          // stamp_ns
                          2, 0, 0, 0,                      // mode: enum as uint32
                          0xfe, 0, 0, 0,                   // octet, then padding to 8
                          7, 0, 0, 0, 0, 0, 0, 0,          // active_command_id
                          0x11, 0, 0, 0, 0, 0, 0, 0,       // epoch
                          0x12, 0, 0, 0, 0, 0, 0, 0,       // clock_ns
                          1, 0, 0, 0, 0, 0, 0, 0,          // the command counters
                          2, 0, 0, 0, 0, 0, 0, 0,
                          3, 0, 0, 0, 0, 0, 0, 0,
                          4, 0, 0, 0, 0, 0, 0, 0,
                          5, 0, 0, 0, 0, 0, 0, 0,
                          6, 0, 0, 0, 0, 0, 0, 0};
  EXPECT_EQ(serialize(m), expected);
}

TEST(CdrLayout, StringCarriesLengthWithNulAndNextFieldIsAlignedAfterIt) {
  msg::HealthStatus h;
  h.component_name = "ab";
  h.stamp_ns = 1;
  const Bytes bytes = serialize(h);
  const Bytes head(bytes.begin(), bytes.begin() + 20);
  EXPECT_EQ(head, Bytes({0, 1, 0, 0, 3, 0, 0, 0, 'a', 'b', 0, 0, 1, 0, 0, 0, 0, 0, 0, 0}));
  // ...; fault_codes empty: count 0; detail "": length 1 and a NUL; nothing after.
  EXPECT_EQ(Bytes(bytes.end() - 9, bytes.end()), Bytes({0, 0, 0, 0, 1, 0, 0, 0, 0}));
}

std::string error_of(const Bytes& bytes) {
  try {
    deserialize<msg::ModeState>(bytes);
  } catch (const CdrError& e) {
    return e.what();
  }
  return "accepted";
}

TEST(CdrCorrupt, BadHeaderEnumAndTrailingBytesAreNamed) {
  Bytes good = serialize(msg::ModeState{});
  Bytes big_endian = good;
  big_endian[1] = 0x00;
  EXPECT_NE(error_of(big_endian).find("is not CDR_LE"), std::string::npos) << error_of(big_endian);
  Bytes bad_mode = good;
  bad_mode[20] = 6;
  EXPECT_NE(error_of(bad_mode).find("enumerator value 6 is outside the IDL enum at byte 24 in field mode"),
            std::string::npos)
      << error_of(bad_mode);
  Bytes trailing = good;
  trailing.push_back(0);
  EXPECT_NE(error_of(trailing).find("1 bytes after the end"), std::string::npos) << error_of(trailing);
  trailing[3] = 1;  // the options say one byte of padding follows: accepted
  EXPECT_EQ(error_of(trailing), "accepted");
}

// ModeCommand's enums travel as numbers (mode.idl): an out-of-range value
// decodes as it was sent, for the mode manager to reject with a reason.
TEST(CdrLayout, ModeCommandKeepsAnOutOfRangeModeAndKindAsSent) {
  msg::ModeCommand c;
  c.command_id = 5;
  c.requested_mode = static_cast<msg::Mode>(9);
  c.kind = static_cast<msg::CommandKind>(7);
  c.issuer = "console";
  const auto back = deserialize<msg::ModeCommand>(serialize(c));
  EXPECT_EQ(static_cast<std::uint32_t>(back.requested_mode), 9u);
  EXPECT_EQ(static_cast<std::uint32_t>(back.kind), 7u);
  EXPECT_EQ(back, c);
}

TEST(CdrCorrupt, HugeSequenceCountIsRefusedBeforeAllocating) {
  msg::CalibrationResult c;
  Bytes bytes = serialize(c);
  const std::size_t count_at = bytes.size() - 4;  // empty residual_history: the count is last
  bytes[count_at + 3] = 0x7f;
  try {
    deserialize<msg::CalibrationResult>(bytes);
    FAIL() << "accepted";
  } catch (const CdrError& e) {
    EXPECT_NE(std::string(e.what()).find("sequence count 2130706432 exceeds"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("residual_history"), std::string::npos) << e.what();
  }
}

TEST(CdrCorrupt, OverBoundStringAndBadBooleanAreRefused) {
  msg::HealthStatus h;
  h.component_name = std::string(33, 'x');
  EXPECT_THROW(serialize(h), wire::UnrepresentableSample);
  h.component_name = std::string(32, 'x');
  EXPECT_NO_THROW(serialize(h));
  msg::CalibrationResult c;
  Bytes bytes = serialize(c);
  bytes[4 + 16] = 2;  // converged: after run_id and stamp_ns
  EXPECT_THROW(deserialize<msg::CalibrationResult>(bytes), CdrError);
  h.component_name = std::string("a\0b", 3);
  EXPECT_THROW(serialize(h), wire::UnrepresentableSample);
}

}  // namespace
}  // namespace mvip::bus::cdr
