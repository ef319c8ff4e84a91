// XCDR1 encoder and bounds-checked decoder, one generic walk for every type.
#include "mvip/bus/cdr.hpp"

#include <Eigen/Core>
#include <bit>
#include <cstring>
#include <string>

#include "mvip/bus/detail/wire_copy.hpp"

namespace mvip::bus::cdr {

static_assert(std::endian::native == std::endian::little, "the codec copies little-endian memory as is");

namespace {

constexpr std::size_t kHeader = kEncapsulationHeader.size();

template <class T>
constexpr bool kIsVector = requires(T& t) { t.push_back(t[0]); };

template <class T>
constexpr bool kIsEigen = std::is_base_of_v<Eigen::DenseBase<T>, T>;

class Encoder {
 public:
  explicit Encoder(std::vector<std::uint8_t>& out) : out_(out) {
    out_.assign(kEncapsulationHeader.begin(), kEncapsulationHeader.end());
  }

  template <class F>
  void operator()(const char* name, const F& f) {
    if constexpr (std::is_same_v<F, bool>) {
      put<std::uint8_t>(f ? 1 : 0);
    } else if constexpr (std::is_arithmetic_v<F>) {
      put(f);
    } else if constexpr (std::is_enum_v<F>) {
      put(static_cast<std::uint32_t>(f));
    } else if constexpr (kIsEigen<F>) {
      for (Eigen::Index r = 0; r < f.rows(); ++r)
        for (Eigen::Index c = 0; c < f.cols(); ++c) put(f(r, c));
    } else if constexpr (std::is_same_v<F, std::string>) {
      put_string(name, f);
    } else if constexpr (kIsVector<F>) {
      put(static_cast<std::uint32_t>(f.size()));
      for (const auto& e : f) (*this)(name, e);
    } else {
      static_assert(Struct<F>, "field type the CDR codec does not know");
      for_each_field(f, *this);
    }
  }

 private:
  template <class N>
  void put(N value) {
    while ((out_.size() - kHeader) % sizeof(N) != 0) out_.push_back(0);
    const auto at = out_.size();
    out_.resize(at + sizeof(N));
    std::memcpy(out_.data() + at, &value, sizeof(N));
  }
  void put_string(const char* name, const std::string& s) {
    if (std::memchr(s.data(), '\0', s.size()) != nullptr) {
      throw wire::UnrepresentableSample(std::string(name) + ": string contains a NUL character, which CDR strings cannot carry");
    }
    put(static_cast<std::uint32_t>(s.size() + 1));
    out_.insert(out_.end(), s.begin(), s.end());
    out_.push_back(0);
  }
  std::vector<std::uint8_t>& out_;
};

class Decoder {
 public:
  // check_enums false: the message's enums travel as numbers (msg::kEnumsAsNumbers).
  Decoder(std::span<const std::uint8_t> bytes, const char* type, bool check_enums)
      : bytes_(bytes), type_(type), check_enums_(check_enums) {
    if (bytes.size() < kHeader) fail("shorter than the 4-byte encapsulation header");
    if (bytes[0] != 0x00 || bytes[1] != 0x01) {
      fail("encapsulation " + std::to_string(bytes[0] << 8 | bytes[1]) + " is not CDR_LE (1)");
    }
  }

  template <class F>
  void operator()(const char* name, F& f) {
    path_[depth_++] = name;
    value(f);
    --depth_;
  }

  template <class F>
  void value(F& f) {
    if constexpr (std::is_same_v<F, bool>) {
      const auto b = get<std::uint8_t>();
      if (b > 1) fail("boolean byte " + std::to_string(b) + " is neither 0 nor 1");
      f = b == 1;
    } else if constexpr (std::is_arithmetic_v<F>) {
      f = get<F>();
    } else if constexpr (std::is_enum_v<F>) {
      const auto v = get<std::uint32_t>();
      if (check_enums_ && v >= msg::enum_count<F>()) fail("enumerator value " + std::to_string(v) + " is outside the IDL enum");
      f = static_cast<F>(v);
    } else if constexpr (kIsEigen<F>) {
      for (Eigen::Index r = 0; r < f.rows(); ++r)
        for (Eigen::Index c = 0; c < f.cols(); ++c) f(r, c) = get<typename F::Scalar>();
    } else if constexpr (std::is_same_v<F, std::string>) {
      get_string(f);
    } else if constexpr (kIsVector<F>) {
      get_sequence(f);
    } else {
      for_each_field(f, *this);
    }
  }

  // The encapsulation options' low two bits count padding a writer may
  // append (Cyclone does, to a multiple of 4); anything beyond is garbage.
  void finish() {
    const std::size_t padding = bytes_[3] & 0x3u;
    const std::size_t left = bytes_.size() - pos_;
    if (left > padding) fail(std::to_string(left) + " bytes after the end of the sample");
  }

  [[noreturn]] void fail(const std::string& what) const {
    std::string where;
    for (int i = 0; i < depth_; ++i) where += (i ? "." : " in field ") + std::string(path_[i]);
    throw CdrError(std::string("CDR of ") + type_ + " (" + std::to_string(bytes_.size()) + " bytes): " + what +
                   " at byte " + std::to_string(pos_) + where);
  }

 private:
  void need(std::size_t n) const {
    if (bytes_.size() - pos_ < n) {
      fail("truncated: needs " + std::to_string(n) + " bytes, " + std::to_string(bytes_.size() - pos_) + " left");
    }
  }
  template <class N>
  N get() {
    const std::size_t pad = (sizeof(N) - (pos_ - kHeader) % sizeof(N)) % sizeof(N);
    need(pad + sizeof(N));
    pos_ += pad;
    N value;
    std::memcpy(&value, bytes_.data() + pos_, sizeof(N));
    pos_ += sizeof(N);
    return value;
  }
  void get_string(std::string& s) {
    const auto length = get<std::uint32_t>();
    if (length == 0) fail("string length 0 (a CDR string carries its NUL)");
    need(length);
    const auto* chars = reinterpret_cast<const char*>(bytes_.data() + pos_);
    if (chars[length - 1] != '\0') fail("string of length " + std::to_string(length) + " is not NUL-terminated");
    if (std::memchr(chars, '\0', length - 1) != nullptr) fail("string holds a NUL before its end");
    s.assign(chars, length - 1);
    pos_ += length;
  }
  template <class E>
  void get_sequence(std::vector<E>& v) {
    const auto count = get<std::uint32_t>();
    // Checked before resizing, so a corrupt count cannot allocate gigabytes.
    if (count > (bytes_.size() - pos_) / sizeof(E)) {
      fail("sequence count " + std::to_string(count) + " exceeds the " + std::to_string(bytes_.size() - pos_) +
           " bytes left");
    }
    v.resize(count);
    for (auto& e : v) value(e);
  }

  std::span<const std::uint8_t> bytes_;
  const char* type_;
  bool check_enums_;
  std::size_t pos_ = kHeader;
  std::array<const char*, 8> path_{};
  int depth_ = 0;
};

template <class T>
void encode(const T& sample, std::vector<std::uint8_t>& out) {
  wire::check_bounds(sample);
  Encoder encoder(out);
  for_each_field(sample, encoder);
}

template <class T>
void decode(std::span<const std::uint8_t> bytes, T& sample) {
  Decoder decoder(bytes, kTypeName<T>, !msg::kEnumsAsNumbers<T>);
  for_each_field(sample, decoder);
  decoder.finish();
  try {
    wire::check_bounds(sample);
  } catch (const wire::UnrepresentableSample& e) {
    decoder.fail(std::string("over an IDL bound: ") + e.what());
  }
}

}  // namespace

#define MVIP_CDR_DEFINE_CODEC(T, FIELDS)                                                                   \
  void serialize_into(const msg::T& sample, std::vector<std::uint8_t>& out) { encode(sample, out); }       \
  void deserialize_into(std::span<const std::uint8_t> bytes, msg::T& sample) { decode(bytes, sample); }
MVIP_MESSAGE_TYPES(MVIP_CDR_DEFINE_CODEC)
#undef MVIP_CDR_DEFINE_CODEC

}  // namespace mvip::bus::cdr
