// A deployment descriptor (docs/deployment.md): which computers there are,
// the partitions each offers (CPUs, priority, memory, DDS stack and domain),
// and the processes that run in them, each hosting one component or several
// co-located on one participant, with a restart policy. DDS-free data.
#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "mvip/bus/access.hpp"

namespace mvip::deployment {

// A descriptor that cannot be used; the message names the file, line and key.
class DescriptorError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct Computer {
  std::string name;
  std::string interface;  // empty: loopback only
  std::string address;    // IPv4 address on `interface`; empty for loopback
  bool loopback() const { return address.empty(); }
};

struct Partition {
  std::string name;
  std::string computer;
  std::vector<int> cpus;                     // empty: no affinity
  std::optional<int> priority;               // SCHED_FIFO 1..99; empty: normal scheduling
  std::optional<std::uint64_t> memory_limit_mb;  // RLIMIT_AS; empty: none
  bool lock_memory = false;                  // mlockall + pre-faulted loop stacks
  // What a process does when cpus / priority / lock_memory cannot be had:
  // refuse to start (required) or warn and run on (optional).
  bool realtime_required = true;
  std::string dds = "fast";                  // fast | cyclone
  std::uint32_t domain = 0;
  // Same-host delivery through shared memory next to UDP (docs/deployment.md):
  // Fast DDS's SHM transport; Cyclone DDS's iceoryx, for which the launcher
  // starts and supervises the iceoryx RouDi daemon on the computer.
  bool shared_memory = false;
};

struct RestartPolicy {
  enum class Kind { kNever, kOnFailure };
  Kind kind = Kind::kNever;
  int max_restarts = 3;
  std::uint32_t backoff_ms = 1000;
};

// One component inside a process, with its own command-line parameters
// (`--key value`, a list repeats the option).
struct ComponentInstance {
  std::string component;
  std::vector<std::pair<std::string, std::vector<std::string>>> parameters;
};

struct ProcessSpec {
  std::string name;
  std::string partition;
  RestartPolicy restart;
  std::vector<ComponentInstance> components;  // more than one: co-located in mvip-host
};

struct Descriptor {
  std::string source;         // file name, for messages
  std::string name;
  std::string platform_file;  // empty: the components' default
  std::vector<Computer> computers;
  std::vector<Partition> partitions;
  std::vector<ProcessSpec> processes;
  // DDS Security on every participant (docs/security.md); off only when the
  // descriptor says `security: off`.
  bool security = true;
  // `loop_protection: none | sign | encrypt` (default none): what the
  // governance gives the topics the access table leaves unprotected
  // (docs/security.md, "Cost": what each costs, and why none).
  bus::Protection loop_protection = bus::Protection::kNone;
  // The only domain the replay identity may join; empty: the first
  // partition's domain + 1.
  std::optional<std::uint32_t> replay_domain;

  const Computer& computer(const std::string& name) const;    // throws DescriptorError
  const Partition& partition(const std::string& name) const;  // throws DescriptorError
};

// The components a descriptor may name (one mvip-<component> executable each).
const std::vector<std::string>& known_components();

// Parses and validates; throws DescriptorError naming `source`, the line and
// the offending key on anything wrong (unknown key, missing key, bad value,
// dangling reference, duplicate name).
Descriptor parse_descriptor(const std::string& yaml_text, const std::string& source);
Descriptor load_descriptor(const std::string& path);

}  // namespace mvip::deployment
