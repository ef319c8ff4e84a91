// Bitwise comparison and one-line description of the messages, walking the
// MVIP_*_FIELDS lists. Doubles are compared by their bits: NaN payloads and
// the sign of zero must survive the trip, and NaN != NaN must not hide that.
#include <bit>
#include <cinttypes>
#include <concepts>
#include <cstdio>
#include <sstream>

#include "fixtures.hpp"

namespace mvip::interop {

namespace {

using Mismatch = std::optional<std::string>;

std::string hex(std::uint64_t bits) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "0x%016" PRIx64, bits);
  return buf;
}

std::string show(double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.17g (%s)", v, hex(std::bit_cast<std::uint64_t>(v)).c_str());
  return buf;
}

std::string quoted(const std::string& s) {
  std::string out = "\"";
  for (unsigned char ch : s) {
    if (ch >= 0x20 && ch < 0x7f && ch != '"' && ch != '\\') {
      out.push_back(static_cast<char>(ch));
    } else {
      char buf[8];
      std::snprintf(buf, sizeof buf, "\\x%02x", ch);
      out += buf;
    }
  }
  return out + "\" (" + std::to_string(s.size()) + " bytes)";
}

Mismatch differ(const std::string& path, const std::string& expected, const std::string& received) {
  return path + ": expected " + expected + ", received " + received;
}

// ---- compare, one overload per field representation
Mismatch compare(bool a, bool b, const std::string& path) {
  return a == b ? Mismatch{} : differ(path, a ? "true" : "false", b ? "true" : "false");
}

template <std::integral I>
Mismatch compare(I a, I b, const std::string& path) {
  return a == b ? Mismatch{} : differ(path, std::to_string(a), std::to_string(b));
}

Mismatch compare(double a, double b, const std::string& path) {
  if (std::bit_cast<std::uint64_t>(a) == std::bit_cast<std::uint64_t>(b)) return {};
  return differ(path, show(a), show(b));
}

template <class E>
  requires std::is_enum_v<E>
Mismatch compare(E a, E b, const std::string& path) {
  if (a == b) return {};
  return differ(path, msg::to_string(a), std::to_string(static_cast<std::uint32_t>(b)));
}

template <class D>
  requires std::is_base_of_v<Eigen::DenseBase<D>, D>
Mismatch compare(const D& a, const D& b, const std::string& path) {
  for (Eigen::Index r = 0; r < a.rows(); ++r)
    for (Eigen::Index c = 0; c < a.cols(); ++c) {
      const std::string at = a.cols() == 1 ? "[" + std::to_string(r) + "]"
                                           : "(" + std::to_string(r) + "," + std::to_string(c) + ")";
      if (auto m = compare(a(r, c), b(r, c), path + at)) return m;
    }
  return {};
}

Mismatch compare(const std::string& a, const std::string& b, const std::string& path) {
  return a == b ? Mismatch{} : differ(path, quoted(a), quoted(b));
}

template <class E>
Mismatch compare(const std::vector<E>& a, const std::vector<E>& b, const std::string& path) {
  if (a.size() != b.size())
    return differ(path, std::to_string(a.size()) + " elements", std::to_string(b.size()) + " elements");
  for (std::size_t i = 0; i < a.size(); ++i)
    if (auto m = compare(a[i], b[i], path + "[" + std::to_string(i) + "]")) return m;
  return {};
}

#define MVIP_COMPARE_FIELD(f) \
  if (auto m = compare(a.f, b.f, path + "." #f)) return m;
#define MVIP_DEFINE_COMPARE(T, FIELDS)                                           \
  Mismatch compare(const msg::T& a, const msg::T& b, const std::string& path) { \
    FIELDS(MVIP_COMPARE_FIELD)                                                   \
    return {};                                                                   \
  }
MVIP_NESTED_TYPES(MVIP_DEFINE_COMPARE)
MVIP_MESSAGE_TYPES(MVIP_DEFINE_COMPARE)
#undef MVIP_DEFINE_COMPARE
#undef MVIP_COMPARE_FIELD

// ---- describe: short and readable; long arrays show their first elements
constexpr int kShownElements = 4;

void put(std::ostream& os, bool v) { os << (v ? "true" : "false"); }
template <std::integral I>
void put(std::ostream& os, I v) {
  os << +v;  // + prints octets as numbers
}
void put(std::ostream& os, double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  os << buf;
}
template <class E>
  requires std::is_enum_v<E>
void put(std::ostream& os, E v) {
  os << msg::to_string(v);
}
void put(std::ostream& os, const std::string& v) {
  os << (v.size() > 40 ? quoted(v.substr(0, 37) + "...") : quoted(v));
}
template <class It>
void put_range(std::ostream& os, It begin, std::size_t n) {
  os << '[';
  for (std::size_t i = 0; i < n && i < kShownElements; ++i, ++begin) {
    if (i) os << ", ";
    put(os, *begin);
  }
  if (n > kShownElements) os << ", ... " << n << " in all";
  os << ']';
}
template <class D>
  requires std::is_base_of_v<Eigen::DenseBase<D>, D>
void put(std::ostream& os, const D& v) {
  put_range(os, v.data(), static_cast<std::size_t>(v.size()));
}
template <class E>
void put(std::ostream& os, const std::vector<E>& v) {
  put_range(os, v.begin(), v.size());
}

#define MVIP_PUT_FIELD(f)         \
  os << sep << #f "=";            \
  put(os, v.f);                   \
  sep = ", ";
#define MVIP_DEFINE_PUT(T, FIELDS)                   \
  void put(std::ostream& os, const msg::T& v) {      \
    const char* sep = "";                            \
    os << '{';                                       \
    FIELDS(MVIP_PUT_FIELD)                           \
    os << '}';                                       \
  }
MVIP_NESTED_TYPES(MVIP_DEFINE_PUT)
MVIP_MESSAGE_TYPES(MVIP_DEFINE_PUT)
#undef MVIP_DEFINE_PUT
#undef MVIP_PUT_FIELD

}  // namespace

#define MVIP_DEFINE_PUBLIC(T, FIELDS)                                                      \
  std::optional<std::string> first_mismatch(const msg::T& expected, const msg::T& received) { \
    return compare(expected, received, #T);                                                \
  }                                                                                        \
  std::string describe(const msg::T& sample) {                                             \
    std::ostringstream os;                                                                 \
    os << #T;                                                                              \
    put(os, sample);                                                                       \
    return os.str();                                                                       \
  }
MVIP_NESTED_TYPES(MVIP_DEFINE_PUBLIC)
MVIP_MESSAGE_TYPES(MVIP_DEFINE_PUBLIC)
#undef MVIP_DEFINE_PUBLIC

}  // namespace mvip::interop
