// Field-by-field copies between the domain messages (messages.hpp) and a
// DDS stack's generated types, for the representations both stacks share
// (numbers, enums, fixed arrays, std::vector). A backend adds overloads only
// for what is its own (Fast DDS fixed_string, Cyclone char[] and
// dds_sequence), then generates whole-struct copies from the MVIP_*_FIELDS
// lists with one macro. Matrices travel row-major.
#pragma once

#include <Eigen/Core>
#include <concepts>
#include <cstdint>
#include <iterator>
#include <string>
#include <type_traits>
#include <vector>

#include "mvip/bus/messages.hpp"
#include "mvip/bus/participant_config.hpp"

namespace mvip::bus::wire {

// A sample that arrived but cannot be represented in the domain type (an
// enum value the IDL does not define): the reader drops and counts it.
class MalformedSample : public BusError {
 public:
  using BusError::BusError;
};

// A sample that cannot be put on the wire (over an IDL bound): write() throws.
class UnrepresentableSample : public BusError {
 public:
  using BusError::BusError;
};

template <class T>
concept Arithmetic = std::is_arithmetic_v<T>;
template <class T>
concept Enum = std::is_enum_v<T>;
template <class T>
concept EigenDense = std::is_base_of_v<Eigen::DenseBase<T>, T>;
template <class T>
concept FlatArray = requires(T& t) {
  std::size(t);
  t[0];
} && !std::is_same_v<std::remove_cvref_t<T>, std::string> && !requires(T& t) { t.push_back(t[0]); };

// ---- numbers: the IDL type and the domain type must be the same type.
template <Arithmetic D, Arithmetic W>
void to_wire(const D& d, W& w) {
  static_assert(std::is_same_v<D, W>, "domain and IDL field types differ");
  w = d;
}
template <Arithmetic W, Arithmetic D>
void from_wire(const W& w, D& d) {
  static_assert(std::is_same_v<D, W>, "domain and IDL field types differ");
  d = w;
}

// ---- enums: by value; values read off the wire are range-checked.
template <Enum D, Enum W>
void to_wire(const D& d, W& w) {
  w = static_cast<W>(static_cast<std::uint32_t>(d));
}
template <Enum W, Enum D>
void from_wire(const W& w, D& d) {
  const auto value = static_cast<std::uint32_t>(w);
  if (value >= msg::enum_count<D>()) {
    throw MalformedSample("enumerator value " + std::to_string(value) + " is outside the IDL enum");
  }
  d = static_cast<D>(value);
}

// ---- enums that travel as unsigned long (msg::kEnumsAsNumbers): by value
// both ways and never range-checked here, so a bad value reaches the
// receiver, which answers it (the mode manager's REJECTED).
template <Enum D>
void to_wire(const D& d, std::uint32_t& w) {
  static_assert(std::is_same_v<std::underlying_type_t<D>, std::uint32_t>, "enum not carried as unsigned long");
  w = static_cast<std::uint32_t>(d);
}
template <Enum D>
void from_wire(const std::uint32_t& w, D& d) {
  static_assert(std::is_same_v<std::underlying_type_t<D>, std::uint32_t>, "enum not carried as unsigned long");
  d = static_cast<D>(w);
}

// ---- Eigen fixed-size vectors and matrices <-> flat fixed arrays, row-major.
template <EigenDense D, FlatArray W>
void to_wire(const D& d, W& w) {
  static_assert(D::SizeAtCompileTime == static_cast<int>(std::size(W{})), "array size differs from IDL");
  for (Eigen::Index r = 0; r < d.rows(); ++r)
    for (Eigen::Index c = 0; c < d.cols(); ++c) w[static_cast<std::size_t>(r * d.cols() + c)] = d(r, c);
}
template <FlatArray W, EigenDense D>
void from_wire(const W& w, D& d) {
  static_assert(D::SizeAtCompileTime == static_cast<int>(std::size(W{})), "array size differs from IDL");
  for (Eigen::Index r = 0; r < d.rows(); ++r)
    for (Eigen::Index c = 0; c < d.cols(); ++c) d(r, c) = w[static_cast<std::size_t>(r * d.cols() + c)];
}

// ---- std::vector <-> std::vector (Fast DDS sequences); bounds are checked
// before conversion by check_bounds().
template <class E>
void to_wire(const std::vector<E>& d, std::vector<E>& w) {
  w = d;
}
template <class E>
void from_wire(const std::vector<E>& w, std::vector<E>& d) {
  d = w;
}

// Throws UnrepresentableSample when a bounded string or sequence of `sample`
// is longer than its IDL bound. Both backends call it before converting, so
// that both stacks refuse the same samples with the same message.
inline void check_bounds(const msg::SensorFrame&) {}
inline void check_bounds(const msg::StateEstimate&) {}
inline void check_bounds(const msg::WrenchCommand&) {}
inline void check_bounds(const msg::CoilCurrents&) {}
inline void check_bounds(const msg::ModeState&) {}
inline void check_bounds(const msg::PlatformTelemetry&) {}
void check_bounds(const msg::HealthStatus& sample);
void check_bounds(const msg::ModeCommand& sample);
void check_bounds(const msg::CommandAck& sample);
void check_bounds(const msg::Event& sample);
void check_bounds(const msg::CalibrationResult& sample);

}  // namespace mvip::bus::wire
