#include "mvip/pki/pki.hpp"

#include <algorithm>
#include <charconv>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <sstream>

#include <unistd.h>

#include "mvip/bus/security.hpp"
#include "openssl_objects.hpp"

namespace mvip::pki {

namespace fs = std::filesystem;
using Clock = std::chrono::system_clock;

namespace {

constexpr bus::Stack kStacks[] = {bus::Stack::kFastDds, bus::Stack::kCyclone};
constexpr std::chrono::hours kRenewMargin{24};
const char* kListFile = "/identities.list";

std::vector<std::pair<std::string, std::string>> subject_of(const std::string& name, bus::Stack stack, int n) {
  return {{"O", "MVIP"}, {"OU", bus::stack_unit_prefix(stack) + std::to_string(n)}, {"CN", name}};
}

// The secure GUID prefix starts with 0x80 | (SHA-256(subject)[0] >> 1) on
// both stacks, and a Fast DDS 2.9 <-> Cyclone DDS 0.10 handshake works only
// when the Cyclone side has the lower prefix (shared/dds-facts.md). So every
// Cyclone identity's subject hashes below 0x80 and every Fast identity's at
// or above it: the counter in OU is the first that gives that.
std::vector<std::pair<std::string, std::string>> ordered_subject(const std::string& name, bus::Stack stack) {
  for (int n = 0;; ++n) {
    auto subject = subject_of(name, stack, n);
    const bool low = ossl::subject_hash_byte(subject) < 0x80;
    if (low == (stack == bus::Stack::kCyclone)) return subject;
  }
}

long next_serial() {
  static long counter = 0;
  const auto ns = Clock::now().time_since_epoch().count();
  return static_cast<long>((ns / 1000) & 0x3fffffffffffL) * 16 + (counter++ % 16);
}

bool good_for_a_while(X509* cert) { return ossl::not_after(cert) > Clock::now() + kRenewMargin; }

struct Ca {
  ossl::Cert cert;
  ossl::Key key;
};

Ca ensure_ca(const std::string& dir, int validity_days, std::vector<std::string>& made) {
  Ca ca{ossl::read_certificate(dir + "/ca.pem"), ossl::read_key(dir + "/ca.key.pem")};
  if (ca.cert && ca.key && good_for_a_while(ca.cert.get()) && X509_check_private_key(ca.cert.get(), ca.key.get()) == 1) {
    return ca;
  }
  ca.key = ossl::make_key();
  const auto days = std::max(validity_days, 365);
  ca.cert = ossl::make_certificate({{{"O", "MVIP"}, {"CN", "mvip-ca"}}, next_serial(), std::chrono::hours(24 * days), true},
                                   ca.key.get(), nullptr, nullptr);
  ossl::write_key(dir + "/ca.key.pem", ca.key.get());
  ossl::write_certificate(dir + "/ca.pem", ca.cert.get());
  made.push_back("made the CA " + dir + "/ca.pem (valid " + std::to_string(days) + " days)");
  return ca;
}

ossl::Cert ensure_identity(const std::string& dir, const std::string& name, bus::Stack stack, const Ca& ca,
                           int validity_days, std::vector<std::string>& made) {
  const auto files = bus::security_files_in(dir, name, stack);
  ossl::Cert cert = ossl::read_certificate(files.certificate);
  ossl::Key key = ossl::read_key(files.private_key);
  if (cert && key && ossl::signed_by(cert.get(), ca.cert.get()) && good_for_a_while(cert.get()) &&
      ossl::common_name(cert.get()) == name && X509_check_private_key(cert.get(), key.get()) == 1) {
    return cert;
  }
  key = ossl::make_key();
  cert = ossl::make_certificate({ordered_subject(name, stack), next_serial(), std::chrono::hours(24 * validity_days), false},
                                key.get(), ca.cert.get(), ca.key.get());
  ossl::write_key(files.private_key, key.get());
  ossl::write_certificate(files.certificate, cert.get());
  made.push_back("made identity " + ossl::subject_rfc2253(cert.get()) + " (" + files.certificate + ")");
  return cert;
}

// Through a rename: processes of another launcher sharing the folder (one
// per computer) never read half a document.
void write_text(const std::string& path, const std::string& text) {
  const std::string tmp = path + ".tmp" + std::to_string(::getpid());
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    out << text;
    if (!out) throw PkiError("cannot write " + tmp);
  }
  fs::rename(tmp, path);
}

std::string join_roles(const std::vector<bus::Role>& roles) {
  std::string out;
  for (auto r : roles) out += (out.empty() ? "" : ",") + std::string(bus::to_string(r));
  return out;
}

std::string join_domains(const std::vector<std::uint32_t>& ids) {
  std::string out;
  for (auto d : ids) out += (out.empty() ? "" : ",") + std::to_string(d);
  return out;
}

std::vector<std::string> split(const std::string& text) {
  std::vector<std::string> out;
  std::stringstream s(text);
  for (std::string item; std::getline(s, item, ',');) {
    if (!item.empty()) out.push_back(item);
  }
  return out;
}

// A whole decimal uint32 (std::stoul threw std::invalid_argument on "x"
// and wrapped 2^32 to 0; found by fuzz_pki_files).
std::uint32_t domain_id(const std::string& text, const std::string& file) {
  std::uint32_t id = 0;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), id);
  if (error != std::errc() || end != text.data() + text.size()) {
    throw PkiError(file + ": domain '" + text + "' is not a domain id (a number 0.." +
                   std::to_string(std::numeric_limits<std::uint32_t>::max()) + ")");
  }
  return id;
}

void save_identity_list(const std::string& dir, const std::vector<IdentitySpec>& ids) {
  std::ostringstream s;
  s << "# name roles domains (written by mvip-pki)\n";
  for (const auto& id : ids) s << id.name << " " << join_roles(id.roles) << " " << join_domains(id.domains) << "\n";
  write_text(dir + kListFile, s.str());
}

}  // namespace

std::vector<IdentitySpec> load_identity_list(const std::string& dir) {
  std::vector<IdentitySpec> out;
  std::ifstream in(dir + kListFile);
  for (std::string line; std::getline(in, line);) {
    if (line.empty() || line.front() == '#') continue;
    std::istringstream fields(line);
    std::string name, roles, domains;
    if (!(fields >> name >> roles >> domains)) throw PkiError(dir + kListFile + ": malformed line '" + line + "'");
    IdentitySpec id{name, {}, {}};
    for (const auto& r : split(roles)) {
      const auto role = bus::parse_role(r);
      if (!role) throw PkiError(dir + kListFile + ": unknown role '" + r + "'");
      id.roles.push_back(*role);
    }
    for (const auto& d : split(domains)) id.domains.push_back(domain_id(d, dir + kListFile));
    out.push_back(std::move(id));
  }
  return out;
}

std::vector<std::string> ensure_pki(const std::string& dir, const PkiSpec& spec) {
  if (spec.validity_days < 2) throw PkiError("identities must be valid for at least 2 days");
  fs::create_directories(dir + "/identities");
  std::vector<std::string> made;
  const Ca ca = ensure_ca(dir, spec.validity_days, made);
  std::vector<IdentitySpec> all = load_identity_list(dir);
  for (const auto& id : spec.identities) {
    if (id.name.empty() || id.name.find_first_of(" ,=/") != std::string::npos) {
      throw PkiError("identity name '" + id.name + "' must be non-empty, without spaces, commas, '=' or '/'");
    }
    if (id.domains.empty()) throw PkiError("identity '" + id.name + "' names no domain");
    std::erase_if(all, [&](const IdentitySpec& old) { return old.name == id.name; });
    all.push_back(id);
  }
  std::vector<Grant> grants;
  for (const auto& id : all) {
    for (auto stack : kStacks) {
      const auto cert = ensure_identity(dir, id.name, stack, ca, spec.validity_days, made);
      grants.push_back({ossl::subject_rfc2253(cert.get()), id});
    }
  }
  const auto now = Clock::now();
  const std::string governance = governance_xml(spec.loop_protection);
  const std::string permissions = permissions_xml(grants, now - std::chrono::hours(1), now + std::chrono::hours(24 * spec.validity_days));
  write_text(dir + "/governance.xml", governance);
  write_text(dir + "/permissions.xml", permissions);
  write_text(dir + "/governance.p7s", ossl::smime_sign(governance, ca.cert.get(), ca.key.get()));
  write_text(dir + "/permissions.p7s", ossl::smime_sign(permissions, ca.cert.get(), ca.key.get()));
  save_identity_list(dir, all);
  return made;
}

CheckReport check_pki(const std::string& dir, std::chrono::hours margin) {
  CheckReport report;
  const auto ids = load_identity_list(dir);
  if (ids.empty()) {
    report.lines.push_back(dir + ": no identities (" + dir + kListFile + " missing or empty)");
    report.expired = true;
  }
  const auto line_for = [&](const std::string& what, X509* cert) {
    const auto left = std::chrono::duration_cast<std::chrono::hours>(ossl::not_after(cert) - Clock::now());
    const bool soon = left < margin;
    report.expired = report.expired || soon;
    report.lines.push_back(what + ": " + (soon ? "EXPIRES" : "ok") + ", " + std::to_string(left.count() / 24) +
                           " days " + std::to_string(left.count() % 24) + " h left");
  };
  if (auto ca = ossl::read_certificate(dir + "/ca.pem")) line_for("CA " + dir + "/ca.pem", ca.get());
  for (const auto& id : ids) {
    for (auto stack : kStacks) {
      bus::ParticipantConfig c;
      c.name = id.name;
      c.stack = stack;
      c.security_dir = dir;
      const std::string what = id.name + " (" + bus::to_string(stack) + ")";
      try {
        const auto files = bus::checked_security_files(c);
        line_for(what, ossl::read_certificate(files.certificate).get());
      } catch (const bus::SecurityError& e) {
        report.lines.push_back(what + ": REFUSED: " + e.what());
        report.expired = true;
      }
    }
  }
  return report;
}

}  // namespace mvip::pki
