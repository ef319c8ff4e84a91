// Loading, validating and writing deployment/platform/*.yaml.
// The YAML keys mirror PlatformConfig's members (control.axes.x.kp is
// PlatformConfig::control.axes[kX].kp); the schema with units and ranges is in
// docs/algorithms/geometry-and-actuators.md. Every key is required: a flight
// configuration must not silently fall back to a compiled-in value.
#pragma once

#include <stdexcept>
#include <string>

#include "mvip/core/platform_config.hpp"

namespace mvip::core {

// Rejected configuration. what() reads "<origin>:<line>: <key path>: <problem>".
class ConfigError : public std::runtime_error {
 public:
  ConfigError(const std::string& origin, int line, const std::string& key_path,
              const std::string& problem);
  const std::string& origin() const { return origin_; }
  int line() const { return line_; }  // 1-based; 0 when unknown
  const std::string& key_path() const { return key_path_; }

 private:
  std::string origin_;
  int line_;
  std::string key_path_;
};

// Throws ConfigError; returns by value so a failed load changes nothing.
PlatformConfig load_platform_config(const std::string& path);
PlatformConfig parse_platform_config(const std::string& yaml_text, const std::string& origin);

// YAML that parse_platform_config reads back to an identical config
// (shortest round-trip formatting of every double).
std::string to_yaml(const PlatformConfig& config);

// Axis names used as YAML keys, index = Axis.
inline constexpr const char* kAxisNames[kDof] = {"x", "y", "z", "rx", "ry", "rz"};

}  // namespace mvip::core
