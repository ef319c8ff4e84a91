// Sample generation for the interop tests. Every field is filled by a
// generic rule driven by the MVIP_*_FIELDS lists: in the values case, sample
// i puts edge value (i + j) of its type's table into field j (and element e
// of an array gets entry i + j + e), so across kValueSamples samples every
// field carries every edge value once and every enumerator at least once.
#include <bit>
#include <cmath>
#include <concepts>
#include <cstdint>
#include <limits>
#include <map>
#include <stdexcept>

#include "fixtures.hpp"

namespace mvip::interop {

namespace {

enum class Style { kEdge, kDemo };

struct Ctx {
  Style style;
  int sample;
  std::string path;  // "HealthStatus.loop.cycles": names the field in errors
};

std::string last_segment(const std::string& path) { return path.substr(path.rfind('.') + 1); }

// ---- edge tables: kValueSamples distinct entries each
template <std::integral I>
I int_edge(int k) {
  using L = std::numeric_limits<I>;
  const I table[kValueSamples] = {
      L::min(), L::max(), static_cast<I>(L::min() + 1), static_cast<I>(L::max() - 1),
      2, static_cast<I>(L::max() / 2), static_cast<I>(L::max() / 2 + 1),
      static_cast<I>(0x5555555555555555ULL), static_cast<I>(0xAAAAAAAAAAAAAAAAULL),
      3, 42, 15, 100, 8, static_cast<I>(L::max() - 2), 7};
  return table[k % kValueSamples];
}

double double_edge(int k) {
  const double table[kValueSamples] = {
      std::bit_cast<double>(0x7ff8000000000123ULL),   // quiet NaN with a payload
      std::bit_cast<double>(0xfff80000deadbeefULL),   // negative quiet NaN, payload
      std::bit_cast<double>(0x7ff0000000000001ULL),   // signalling NaN
      std::numeric_limits<double>::infinity(),
      -std::numeric_limits<double>::infinity(),
      -0.0,
      0.0,
      std::numeric_limits<double>::denorm_min(),
      std::bit_cast<double>(0x800fffffffffffffULL),   // largest negative denormal
      std::numeric_limits<double>::min(),
      1e300,
      -1e300,
      std::numeric_limits<double>::max(),
      std::numeric_limits<double>::lowest(),
      1.0 / 3.0,
      std::numeric_limits<double>::epsilon()};
  return table[k % kValueSamples];
}

// IDL bounds of the bounded strings and sequences (idl/*.idl; the fixture
// test checks that full-length samples pass wire::check_bounds).
std::size_t bound_of(const std::string& path) {
  static const std::map<std::string, std::size_t> bounds = {
      {"HealthStatus.component_name", msg::kComponentNameMax},
      {"HealthStatus.detail", msg::kDetailMax},
      {"HealthStatus.fault_codes", msg::kFaultCodesMax},
      {"ModeCommand.issuer", msg::kIssuerMax},
      {"CommandAck.issuer", msg::kIssuerMax},
      {"CommandAck.reason", msg::kReasonMax},
      {"Event.source", msg::kEventSourceMax},
      {"Event.text", msg::kEventTextMax},
      {"CalibrationResult.residual_history", msg::kResidualHistoryMax}};
  const auto it = bounds.find(path);
  if (it == bounds.end()) throw std::logic_error("fixtures: no IDL bound known for " + path);
  return it->second;
}

// Length of a bounded string or sequence: empty, full, 1, bound-1, then
// lengths spread over the range (all distinct, so string keys are unique).
std::size_t edge_length(int k, std::size_t bound) {
  switch (k % kValueSamples) {
    case 0: return 0;
    case 1: return bound;
    case 2: return 1;
    case 3: return bound - 1;
    default: return 1 + static_cast<std::size_t>(k % kValueSamples) * 5 % bound;
  }
}

// ---- fill, one overload per field representation
void fill(bool& v, const Ctx& c, int k) { v = c.style == Style::kDemo ? c.sample % 2 == 0 : k % 2 == 1; }

template <std::integral I>
void fill(I& v, const Ctx& c, int k) {
  if (c.style == Style::kEdge) {
    v = int_edge<I>(k);
  } else if (c.path.ends_with("_ns")) {
    v = static_cast<I>(1'700'000'000'000'000'000ULL + static_cast<std::uint64_t>(c.sample) * 500'000ULL);
  } else if (c.path.ends_with("mask")) {
    v = static_cast<I>(0xFF);
  } else {
    v = static_cast<I>(c.sample + 1);
  }
}

void fill(double& v, const Ctx& c, int k) {
  v = c.style == Style::kEdge ? double_edge(k) : 1e-4 * (c.sample + 1) * (k % 7 + 1);
}

template <class E>
  requires std::is_enum_v<E>
void fill(E& v, const Ctx& c, int k) {
  const int value = c.style == Style::kEdge ? k : c.sample + 1;
  v = static_cast<E>(static_cast<std::uint32_t>(value) % msg::enum_count<E>());
}

template <class D>
  requires std::is_base_of_v<Eigen::DenseBase<D>, D>
void fill(D& v, const Ctx& c, int k) {
  for (Eigen::Index e = 0; e < v.size(); ++e) fill(v.data()[e], c, k + static_cast<int>(e));
}

void fill(std::string& v, const Ctx& c, int k) {
  if (c.style == Style::kDemo) {
    v = last_segment(c.path) + "-" + std::to_string(c.sample + 1);
    return;
  }
  if (k % kValueSamples == 4) {
    v = "\xC2\xB5m \xCE\x94 \xCE\xA9";  // UTF-8 "µm Δ Ω": bytes beyond ASCII
    return;
  }
  const std::size_t n = edge_length(k, bound_of(c.path));
  v.clear();
  for (std::size_t i = 0; i < n; ++i) v.push_back(static_cast<char>(' ' + (k * 7 + i) % 95));
}

template <class E>
void fill(std::vector<E>& v, const Ctx& c, int k) {
  const std::size_t n = c.style == Style::kDemo ? 3 : edge_length(k, bound_of(c.path));
  v.assign(n, E{});
  for (std::size_t i = 0; i < n; ++i) fill(v[i], c, k + static_cast<int>(i));
}

#define MVIP_FILL_FIELD(f) fill(v.f, Ctx{c.style, c.sample, c.path + "." #f}, k + j++);
#define MVIP_DEFINE_FILL(T, FIELDS)         \
  void fill(msg::T& v, const Ctx& c, int k) { \
    int j = 0;                              \
    FIELDS(MVIP_FILL_FIELD)                 \
  }
MVIP_NESTED_TYPES(MVIP_DEFINE_FILL)
MVIP_MESSAGE_TYPES(MVIP_DEFINE_FILL)
#undef MVIP_DEFINE_FILL
#undef MVIP_FILL_FIELD

template <class T>
T make(const char* type, Style style, int sample) {
  T v;
  fill(v, Ctx{style, sample, type}, sample);
  // The ack's key: one instance per sample, as health's slots give recent commands.
  if constexpr (std::is_same_v<T, msg::CommandAck>) v.ack_slot = static_cast<std::uint16_t>(sample % msg::kAckSlots);
  return v;
}

// ---- keys of the keyed types: instance n of the keyed and dispose cases
void set_instance(msg::HealthStatus& v, int n) {
  static const char* names[] = {"control", "sensing", "allocation", "health-manager"};
  v.component_name = names[n % 4];
}
void set_instance(msg::CommandAck& v, int n) {
  static const std::uint64_t ids[] = {1, 2, std::numeric_limits<std::uint64_t>::max(), 0};
  v.command_id = ids[n % 4];
  v.ack_slot = msg::ack_slot_of(v.command_id);  // the key (slots 1, 2, 63, 0)
}
template <class T>
void set_instance(T&, int) {}

// Round r of instance n: the values-case sample (r * 4 + n) with n's key and
// a stage / heartbeat that advances per round, as a real writer's would.
template <class T>
T instance_sample(const char* type, int n, int round) {
  T v = make<T>(type, Style::kEdge, round * 4 + n);
  set_instance(v, n);
  if constexpr (std::is_same_v<T, msg::HealthStatus>) v.heartbeat = static_cast<std::uint64_t>(round + 1);
  if constexpr (std::is_same_v<T, msg::CommandAck>) {
    constexpr msg::AckStage stages[] = {msg::AckStage::kAccepted, msg::AckStage::kExecuting, msg::AckStage::kCompleted};
    v.stage = stages[round % 3];
  }
  return v;
}

template <class T>
std::vector<Step<T>> make_script(const char* type, bool has_key, Case c) {
  using A = typename Step<T>::Action;
  std::vector<Step<T>> s;
  const auto needs_key = [&] {
    if (!has_key)
      throw std::invalid_argument(std::string("case '") + to_string(c) + "' needs a keyed type; " + type +
                                  " has no key");
  };
  switch (c) {
    case Case::kValues:
      for (int i = 0; i < kValueSamples; ++i) s.push_back({A::kWrite, make<T>(type, Style::kEdge, i)});
      break;
    case Case::kLateJoin:
      if (!has_key) return make_script<T>(type, has_key, Case::kValues);
      [[fallthrough]];
    case Case::kKeyed:
      needs_key();
      for (int r = 0; r < 3; ++r)
        for (int n = 0; n < 4; ++n) s.push_back({A::kWrite, instance_sample<T>(type, n, r)});
      break;
    case Case::kDispose:
      needs_key();
      // A, B, C; dispose B; D, then B again: the revived instance must arrive.
      for (int n = 0; n < 3; ++n) s.push_back({A::kWrite, instance_sample<T>(type, n, 0)});
      s.push_back({A::kDispose, instance_sample<T>(type, 1, 0)});
      s.push_back({A::kWrite, instance_sample<T>(type, 3, 1)});
      s.push_back({A::kWrite, instance_sample<T>(type, 1, 2)});
      break;
    case Case::kDemo:
      for (int i = 0; i < 3; ++i) s.push_back({A::kWrite, make<T>(type, Style::kDemo, i)});
      break;
  }
  return s;
}

}  // namespace

std::optional<Case> parse_case(std::string_view text) {
  for (Case c : {Case::kValues, Case::kKeyed, Case::kDispose, Case::kLateJoin, Case::kDemo})
    if (text == to_string(c)) return c;
  return std::nullopt;
}

const char* to_string(Case c) {
  switch (c) {
    case Case::kValues: return "values";
    case Case::kKeyed: return "keyed";
    case Case::kDispose: return "dispose";
    case Case::kLateJoin: return "late-join";
    case Case::kDemo: return "demo";
  }
  return "unknown";
}

std::string key_of(const msg::HealthStatus& s) { return s.component_name; }
std::string key_of(const msg::CommandAck& s) { return std::to_string(s.ack_slot); }
bool is_keyed(const msg::HealthStatus*) { return true; }
bool is_keyed(const msg::CommandAck*) { return true; }

#define MVIP_DEFINE_KEYLESS(T)                      \
  std::string key_of(const msg::T&) { return ""; } \
  bool is_keyed(const msg::T*) { return false; }
MVIP_DEFINE_KEYLESS(LoopStatistics)
MVIP_DEFINE_KEYLESS(SensorFrame)
MVIP_DEFINE_KEYLESS(StateEstimate)
MVIP_DEFINE_KEYLESS(WrenchCommand)
MVIP_DEFINE_KEYLESS(CoilCurrents)
MVIP_DEFINE_KEYLESS(ModeCommand)
MVIP_DEFINE_KEYLESS(ModeState)
MVIP_DEFINE_KEYLESS(PlatformTelemetry)
MVIP_DEFINE_KEYLESS(Event)
MVIP_DEFINE_KEYLESS(CalibrationResult)
#undef MVIP_DEFINE_KEYLESS

#define MVIP_DEFINE_SCRIPT(T, FIELDS)                                 \
  std::vector<Step<msg::T>> script(Case c, const msg::T* tag) {      \
    return make_script<msg::T>(#T, is_keyed(tag), c);                 \
  }
MVIP_MESSAGE_TYPES(MVIP_DEFINE_SCRIPT)
#undef MVIP_DEFINE_SCRIPT

std::vector<Step<msg::LoopStatistics>> script(Case, const msg::LoopStatistics*) {
  throw std::invalid_argument("LoopStatistics is nested, not a topic type");
}

}  // namespace mvip::interop
