// The DDS Security files of one participant and the checks made before it
// is created (docs/security.md). Both backends hand the same files to their
// vendor's builtin plugins (PKI-DH, Access-Permissions, AES-GCM-GMAC); the
// property names differ per vendor, the files and the checks do not.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "mvip/bus/participant_config.hpp"

namespace mvip::bus {

// A participant that may not start: a security file missing, unreadable,
// expired, not signed by the CA, or made for another name or stack. The
// message names the file.
class SecurityError : public BusError {
 public:
  using BusError::BusError;
};

struct SecurityFiles {
  std::string ca;           // the CA certificate: signs identities, governance and permissions
  std::string certificate;  // the participant's identity (CN = its name)
  std::string private_key;
  std::string governance;   // S/MIME signed by the CA
  std::string permissions;  // S/MIME signed by the CA, a grant per identity
};

// Where `dir` keeps each file for participant `name` on `stack`: ca.pem,
// governance.p7s, permissions.p7s, identities/<name>.<stack>.{cert,key}.pem.
// One identity per stack, since the subject decides the GUID prefix and so
// which side starts the cross-vendor handshake (docs/security.md).
SecurityFiles security_files_in(const std::string& dir, const std::string& name, Stack stack);

// The subject's organizational unit for `stack` carries this prefix
// ("cyclone." / "fast."), the counter after it picked by mvip-pki.
std::string stack_unit_prefix(Stack stack);

// Checks the files of `config` (security on) and returns them; throws
// SecurityError naming the file otherwise: missing or unreadable; the CA not
// a certificate; the identity not signed by the CA, not yet valid or
// expired, its CN not the participant's name or its OU not for its stack,
// the key not its own; governance or permissions not signed by the CA.
SecurityFiles checked_security_files(const ParticipantConfig& config);

// The vendor properties that turn the builtin plugins on with `files`.
std::vector<std::pair<std::string, std::string>> fastdds_security_properties(const SecurityFiles& files);
std::vector<std::pair<std::string, std::string>> cyclone_security_properties(const SecurityFiles& files);

}  // namespace mvip::bus
