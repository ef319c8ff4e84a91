// Governance and permissions, generated from the bus's access table.
#include <ctime>
#include <sstream>

#include "mvip/pki/pki.hpp"

namespace mvip::pki {

namespace {

const char* kHeader = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";

void topic_rule(std::ostringstream& s, std::string_view expression, bus::Protection p) {
  const char* kind = bus::to_string(p);
  // Metadata (the RTPS submessage) is encrypted with the data on the command
  // path; a signed loop topic signs its payload only.
  const char* metadata = p == bus::Protection::kEncrypt ? "ENCRYPT" : "NONE";
  s << "        <topic_rule>\n"
    << "          <topic_expression>" << expression << "</topic_expression>\n"
    << "          <enable_discovery_protection>true</enable_discovery_protection>\n"
    << "          <enable_liveliness_protection>true</enable_liveliness_protection>\n"
    << "          <enable_read_access_control>true</enable_read_access_control>\n"
    << "          <enable_write_access_control>true</enable_write_access_control>\n"
    << "          <metadata_protection_kind>" << metadata << "</metadata_protection_kind>\n"
    << "          <data_protection_kind>" << kind << "</data_protection_kind>\n"
    << "        </topic_rule>\n";
}

std::string iso_time(std::chrono::system_clock::time_point t) {
  const std::time_t tt = std::chrono::system_clock::to_time_t(t);
  std::tm tm{};
  gmtime_r(&tt, &tm);
  char buffer[32];
  std::strftime(buffer, sizeof buffer, "%Y-%m-%dT%H:%M:%S", &tm);
  return buffer;
}

void domains(std::ostringstream& s, const std::vector<std::uint32_t>& ids, const char* indent) {
  s << indent << "<domains>";
  for (auto id : ids) s << "<id>" << id << "</id>";
  s << "</domains>\n";
}

}  // namespace

std::string governance_xml(bus::Protection loop_protection) {
  std::ostringstream s;
  s << kHeader
    << "<!-- written by mvip-pki from components/bus access_table(); do not edit -->\n"
    << "<dds xmlns:xsi=\"http://www.w3.org/2001/XMLSchema-instance\" "
       "xsi:noNamespaceSchemaLocation=\"http://www.omg.org/spec/DDS-SECURITY/20170901/omg_shared_ca_governance.xsd\">\n"
    << "  <domain_access_rules>\n"
    << "    <domain_rule>\n"
    // Cyclone 0.10 refuses a governance naming a domain above 230.
    << "      <domains><id_range><min>0</min><max>230</max></id_range></domains>\n"
    << "      <allow_unauthenticated_participants>false</allow_unauthenticated_participants>\n"
    << "      <enable_join_access_control>true</enable_join_access_control>\n"
    << "      <discovery_protection_kind>ENCRYPT</discovery_protection_kind>\n"
    << "      <liveliness_protection_kind>ENCRYPT</liveliness_protection_kind>\n"
    << "      <rtps_protection_kind>NONE</rtps_protection_kind>\n"
    << "      <topic_access_rules>\n";
  for (const auto& row : bus::access_table()) {
    topic_rule(s, row.topic.name, row.protection == bus::Protection::kNone ? loop_protection : row.protection);
  }
  // No catch-all rule: a topic outside the catalogue has no rule, and both
  // stacks refuse its endpoints (Fast DDS 2.9 may match a "*" rule first).
  s << "      </topic_access_rules>\n"
    << "    </domain_rule>\n"
    << "  </domain_access_rules>\n"
    << "</dds>\n";
  return s.str();
}

std::string permissions_xml(const std::vector<Grant>& grants, std::chrono::system_clock::time_point not_before,
                            std::chrono::system_clock::time_point not_after) {
  std::ostringstream s;
  s << kHeader << "<!-- written by mvip-pki from components/bus access_table(); do not edit -->\n"
    << "<dds xmlns:xsi=\"http://www.w3.org/2001/XMLSchema-instance\" "
       "xsi:noNamespaceSchemaLocation=\"http://www.omg.org/spec/DDS-SECURITY/20170901/omg_shared_ca_permissions.xsd\">\n"
    << "  <permissions>\n";
  for (const auto& g : grants) {
    const auto written = bus::topics_written_by(g.identity.roles);
    s << "    <grant name=\"" << g.identity.name << "_" << (&g - grants.data()) << "\">\n"
      << "      <subject_name>" << g.subject << "</subject_name>\n"
      << "      <validity><not_before>" << iso_time(not_before) << "</not_before><not_after>" << iso_time(not_after)
      << "</not_after></validity>\n"
      << "      <allow_rule>\n";
    domains(s, g.identity.domains, "        ");
    if (!written.empty()) {
      s << "        <publish>\n          <topics>";
      for (const auto& t : written) s << "<topic>" << t << "</topic>";
      s << "</topics>\n          <partitions><partition>*</partition></partitions>\n        </publish>\n";
    }
    s << "        <subscribe>\n          <topics><topic>*</topic></topics>\n"
      << "          <partitions><partition>*</partition></partitions>\n        </subscribe>\n"
      << "      </allow_rule>\n"
      << "      <default>DENY</default>\n"
      << "    </grant>\n";
  }
  s << "  </permissions>\n</dds>\n";
  return s.str();
}

}  // namespace mvip::pki
