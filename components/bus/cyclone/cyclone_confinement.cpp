#include "cyclone_confinement.hpp"

#include <tinyxml2.h>

#include <algorithm>
#include <cctype>
#include <fstream>
#include <sstream>
#include <string_view>

#include "mvip/bus/detail/confinement.hpp"
#include "mvip/bus/participant_config.hpp"

namespace mvip::bus::cyclone {

namespace {

using tinyxml2::XMLElement;

std::string lower(std::string_view s) {
  std::string out(s);
  std::transform(out.begin(), out.end(), out.begin(), [](unsigned char c) { return std::tolower(c); });
  return out;
}

std::string trim(std::string_view s) {
  const auto first = s.find_first_not_of(" \t\r\n");
  if (first == std::string_view::npos) return {};
  return std::string(s.substr(first, s.find_last_not_of(" \t\r\n") - first + 1));
}

// Cyclone matches element names case-insensitively; so does the check.
bool named(const XMLElement* e, std::string_view name) { return lower(e->Name()) == lower(name); }

std::string attribute(const XMLElement* e, std::string_view name) {
  for (auto* a = e->FirstAttribute(); a != nullptr; a = a->Next()) {
    if (lower(a->Name()) == lower(name)) return trim(a->Value());
  }
  return {};
}

template <class Fn>
void for_children(const XMLElement* parent, std::string_view name, Fn fn) {
  if (parent == nullptr) return;
  for (auto* c = parent->FirstChildElement(); c != nullptr; c = c->NextSiblingElement()) {
    if (named(c, name)) fn(c);
  }
}

// What the applicable <Domain> elements say, merged in document order
// (Cyclone lets a later setting override an earlier one).
struct Findings {
  int applicable_domains = 0;
  std::string allow_multicast;  // empty: not set (Cyclone's default allows multicast)
  int interfaces = 0;
  int peers = 0;
  std::string shared_memory;  // SharedMemory/Enable; empty: not set (off)
};

void inspect_general(const XMLElement* general, Findings& f) {
  for_children(general, "AllowMulticast", [&](const XMLElement* e) { f.allow_multicast = lower(trim(e->GetText() ? e->GetText() : "")); });
  for_children(general, "Interfaces", [&](const XMLElement* ifs) {
    for_children(ifs, "NetworkInterface", [&](const XMLElement* e) {
      const bool autodetermine = lower(attribute(e, "autodetermine")) == "true";
      if (!autodetermine && (!attribute(e, "name").empty() || !attribute(e, "address").empty())) ++f.interfaces;
    });
  });
  // Deprecated spelling, still honoured by Cyclone 0.10.
  for_children(general, "NetworkInterfaceAddress", [&](const XMLElement* e) {
    const std::string v = lower(trim(e->GetText() ? e->GetText() : ""));
    if (!v.empty() && v != "auto") ++f.interfaces;
  });
}

void inspect_discovery(const XMLElement* discovery, Findings& f) {
  for_children(discovery, "Peers", [&](const XMLElement* peers) {
    for_children(peers, "Peer", [&](const XMLElement* e) {
      if (!attribute(e, "address").empty()) ++f.peers;
    });
  });
}

// Shared memory (iceoryx) never leaves the host: it needs no check of its
// own, and it does not replace the network checks above (discovery and
// every Fast DDS peer still use UDP on the named interface).
void inspect_shared_memory(const XMLElement* shm, Findings& f) {
  for_children(shm, "Enable", [&](const XMLElement* e) { f.shared_memory = lower(trim(e->GetText() ? e->GetText() : "")); });
}

bool applies(const XMLElement* domain, std::uint32_t domain_id) {
  const std::string id = lower(attribute(domain, "Id"));
  return id.empty() || id == "any" || id == std::to_string(domain_id);
}

[[noreturn]] void refuse(const std::string& source, const std::string& what) {
  throw ConfinementError("Cyclone DDS configuration " + source + " is not confined: " + what +
                         " (see deployment/dds/cyclonedds-loopback.xml)");
}

Findings inspect(const tinyxml2::XMLDocument& doc, const std::string& source, std::uint32_t domain_id) {
  const XMLElement* root = doc.RootElement();
  if (root == nullptr || !named(root, "CycloneDDS")) refuse(source, "the root element must be <CycloneDDS>");
  Findings f;
  for (auto* c = root->FirstChildElement(); c != nullptr; c = c->NextSiblingElement()) {
    // Settings outside <Domain> would escape the check below.
    if (!named(c, "Domain")) refuse(source, std::string("unexpected element <") + c->Name() + "> outside <Domain>");
    if (!applies(c, domain_id)) continue;
    ++f.applicable_domains;
    for_children(c, "General", [&](const XMLElement* g) { inspect_general(g, f); });
    for_children(c, "Discovery", [&](const XMLElement* d) { inspect_discovery(d, f); });
    for_children(c, "SharedMemory", [&](const XMLElement* m) { inspect_shared_memory(m, f); });
  }
  return f;
}

void check(const Findings& f, const std::string& source, std::uint32_t domain_id) {
  if (f.applicable_domains == 0) {
    refuse(source, "no <Domain> applies to domain " + std::to_string(domain_id) +
                       " (Cyclone would silently use its multicast defaults)");
  }
  if (f.allow_multicast.empty()) refuse(source, "General/AllowMulticast is not set (Cyclone's default enables multicast)");
  if (f.allow_multicast != "false") refuse(source, "General/AllowMulticast is '" + f.allow_multicast + "', must be false");
  if (f.interfaces == 0) {
    refuse(source, "no explicit General/Interfaces/NetworkInterface with a name or address (Cyclone would pick one itself)");
  }
  if (f.peers == 0) refuse(source, "no Discovery/Peers/Peer with an address (without multicast nothing would be discovered)");
}

std::string read_file(const std::string& path, const std::string& source) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ConfinementError("Cyclone DDS configuration " + source + " cannot be read (missing file?)");
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

}  // namespace

CheckedConfig load_confined_config(const std::string& uri, std::uint32_t domain_id) {
  const std::string spec = trim(uri);
  if (spec.empty()) {
    throw ConfinementError(
        "Cyclone DDS configuration (ParticipantConfig::cyclone_uri / CYCLONEDDS_URI) is empty: refusing to start "
        "with Cyclone's multicast defaults; point it at a confined file such as deployment/dds/cyclonedds-loopback.xml");
  }
  const bool inline_xml = spec.front() == '<';
  std::string source = inline_xml ? std::string("(inline XML)") : "'" + spec + "'";
  std::string xml = inline_xml ? spec : read_file(spec.rfind("file://", 0) == 0 ? spec.substr(7) : spec, source);
  // Cyclone expands ${VAR} in its configuration: what is checked would not
  // be what it uses.
  if (xml.find('$') != std::string::npos) refuse(source, "environment-variable expansion ('$') is not allowed");
  tinyxml2::XMLDocument doc;
  if (doc.Parse(xml.data(), xml.size()) != tinyxml2::XML_SUCCESS) {
    throw ConfinementError("Cyclone DDS configuration " + source + " is malformed XML: " + doc.ErrorStr());
  }
  const Findings f = inspect(doc, source, domain_id);
  check(f, source, domain_id);
  if (!f.shared_memory.empty() && f.shared_memory != "true" && f.shared_memory != "false") {
    refuse(source, "SharedMemory/Enable is '" + f.shared_memory + "', must be true or false");
  }
  return CheckedConfig{xml, source, f.shared_memory == "true"};
}

}  // namespace mvip::bus::cyclone

namespace mvip::bus::detail {
std::string confined_cyclone_config(const ParticipantConfig& config) {
  const auto checked = cyclone::load_confined_config(config.cyclone_uri, config.domain_id);
  if (checked.shared_memory) cyclone::require_roudi(checked.source);
  return checked.xml;
}
}  // namespace mvip::bus::detail
