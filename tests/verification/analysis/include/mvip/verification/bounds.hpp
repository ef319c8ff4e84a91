// The regression bounds the CI subset enforces on headline figures, loaded
// from a small YAML file:
//
//   bounds:
//     x_slope_1_10_db_per_dec: {max: -35, note: "paper -40"}
//     x_cutoff_hz: {min: 0.3, max: 1.5}
//
// Each entry has min and/or max (finite numbers) and an optional note; an
// entry with both gives two Bounds of the same name. Anything else is an
// error naming the file, line and key.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace mvip::verification {

struct Bound {
  std::string name;
  double limit = 0.0;
  bool upper = true;  // value must be <= limit (false: >= limit)
  std::string note;
};

struct BoundCheck {
  bool pass = false;
  std::string text;  // e.g. "PASS x_cutoff_hz = 0.82 (>= 0.3, <= 1.5)"
};

class Bounds {
 public:
  // Throw std::invalid_argument naming the source, line and key on bad input.
  static Bounds load(const std::filesystem::path& file);
  static Bounds parse(const std::string& yaml_text, const std::string& source_name);

  // Every bound of `name` (throws std::invalid_argument for an unknown name:
  // a typo must not pass silently). A non-finite value fails.
  BoundCheck check(const std::string& name, double value) const;
  bool has(const std::string& name) const;
  const std::vector<Bound>& all() const { return bounds_; }

 private:
  std::vector<Bound> bounds_;
};

}  // namespace mvip::verification
