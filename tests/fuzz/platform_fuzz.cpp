// The platform YAML loader (deployment/platform/*.yaml): any text is either
// a config or a ConfigError, and a config it accepts survives to_yaml and
// back unchanged.
#include "fuzz_support.hpp"
#include "mvip/core/platform_config_loader.hpp"

MVIP_FUZZ_TARGET(bytes) {
  using mvip::core::ConfigError;
  mvip::core::PlatformConfig config;
  if (mvip::fuzz::rejects_cleanly<ConfigError>(
          [&] { config = mvip::core::parse_platform_config(std::string(mvip::fuzz::as_text(bytes)), "fuzz.yaml"); })) {
    return;
  }
  const std::string yaml = mvip::core::to_yaml(config);
  mvip::core::PlatformConfig again;
  if (mvip::fuzz::rejects_cleanly<ConfigError>([&] { again = mvip::core::parse_platform_config(yaml, "to_yaml"); })) {
    mvip::fuzz::fail("to_yaml wrote a config parse_platform_config refuses:\n" + yaml);
  }
  if (mvip::core::to_yaml(again) != yaml) mvip::fuzz::fail("config changed on the way through to_yaml:\n" + yaml);
}
