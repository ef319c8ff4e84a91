// The deployment descriptor loader (deployment/*.yaml): any text is either a
// descriptor or a DescriptorError naming the problem, never another exception.
#include "fuzz_support.hpp"
#include "mvip/deployment/descriptor.hpp"

MVIP_FUZZ_TARGET(bytes) {
  mvip::fuzz::rejects_cleanly<mvip::deployment::DescriptorError>(
      [&] { mvip::deployment::parse_descriptor(std::string(mvip::fuzz::as_text(bytes)), "fuzz.yaml"); });
}
