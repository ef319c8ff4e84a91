// mvip-pki's library: the certificate authority, one identity per process
// and stack, and the CA-signed governance and permissions the DDS Security
// plugins of both stacks read (docs/security.md). The permissions come from
// the bus's access table (mvip/bus/access.hpp), never from hand-written XML.
// Keys are written only where the caller says (a run folder or the build
// tree), never into the repository.
#pragma once

#include <chrono>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include "mvip/bus/access.hpp"
#include "mvip/bus/participant_config.hpp"

namespace mvip::pki {

class PkiError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// One participant name on the bus with the roles it holds and the domains
// its permissions allow.
struct IdentitySpec {
  std::string name;
  std::vector<bus::Role> roles;
  std::vector<std::uint32_t> domains;
};

struct PkiSpec {
  std::vector<IdentitySpec> identities;
  int validity_days = 30;
  // What the topics the access table leaves unprotected (the loop topics,
  // their monitors, telemetry, health) get instead: the descriptor's
  // `loop_protection` (docs/security.md, "Cost").
  bus::Protection loop_protection = bus::Protection::kNone;
};

// Makes `dir` hold what the bus reads for every identity on both stacks
// (bus::security_files_in): creates the CA when it is missing; creates an
// identity's certificate when missing, expiring within a day or not signed
// by this CA; rewrites and signs governance and permissions for every
// identity the folder holds (those of `spec` replace earlier ones of the
// same name). Returns one line per thing it made, for a log.
std::vector<std::string> ensure_pki(const std::string& dir, const PkiSpec& spec);

// What `mvip-pki check` prints: one line per certificate with its expiry;
// `expired` says whether any has expired or expires within `margin`.
struct CheckReport {
  std::vector<std::string> lines;
  bool expired = false;
};
CheckReport check_pki(const std::string& dir, std::chrono::hours margin = std::chrono::hours(24));

// The documents before signing (tests read them).
std::string governance_xml(bus::Protection loop_protection = bus::Protection::kNone);
struct Grant {
  std::string subject;  // RFC 2253, as the certificate prints it
  IdentitySpec identity;
};
std::string permissions_xml(const std::vector<Grant>& grants, std::chrono::system_clock::time_point not_before,
                            std::chrono::system_clock::time_point not_after);

// The identities the folder holds (identities.list), for check and rewrite.
std::vector<IdentitySpec> load_identity_list(const std::string& dir);

}  // namespace mvip::pki
