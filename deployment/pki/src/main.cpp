// mvip-pki: make, extend and check the DDS Security folder of a deployment
// (docs/security.md). Only wires options to the library.
#include <CLI/CLI.hpp>
#include <iostream>
#include <sstream>

#include "mvip/deployment/identities.hpp"
#include "mvip/pki/pki.hpp"

namespace {

std::vector<mvip::bus::Role> roles_of(const std::string& list) {
  std::vector<mvip::bus::Role> out;
  std::stringstream s(list);
  for (std::string item; std::getline(s, item, ',');) {
    const auto role = mvip::bus::parse_role(item);
    if (!role) throw mvip::pki::PkiError("unknown role '" + item + "' (plant, sensing, control, allocation, health, "
                                         "calibration, ground, recorder, replay)");
    out.push_back(*role);
  }
  return out;
}

void print(const std::vector<std::string>& lines) {
  for (const auto& l : lines) std::cout << l << "\n";
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"mvip-pki: the DDS Security CA, identities, governance and permissions of a deployment"};
  app.require_subcommand(1);
  std::string dir, descriptor, name, roles;
  std::optional<std::uint32_t> domain;
  std::vector<std::uint32_t> domains;
  int days = 30;
  auto* init = app.add_subcommand("init", "make or renew the identities of every process of a descriptor");
  init->add_option("--dir", dir, "the security folder (keys inside: keep it out of the repository)")->required();
  init->add_option("descriptor", descriptor, "deployment descriptor (YAML)")->required();
  init->add_option("--domain", domain, "the domain the run uses instead of the descriptor's")->check(CLI::Range(0, 232));
  init->add_option("--days", days, "identity validity in days")->capture_default_str()->check(CLI::Range(2, 3650));
  auto* add = app.add_subcommand("add", "make or renew one identity");
  add->add_option("--dir", dir, "the security folder")->required();
  add->add_option("--name", name, "participant name (the certificate's CN)")->required();
  add->add_option("--roles", roles, "comma-separated roles")->required();
  add->add_option("--domain", domains, "a domain its permissions allow (repeat for more)")->required();
  add->add_option("--days", days, "identity validity in days")->capture_default_str()->check(CLI::Range(2, 3650));
  auto* check = app.add_subcommand("check", "check every identity as a process would, with its expiry");
  check->add_option("--dir", dir, "the security folder")->required();
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 2;
  }
  try {
    if (*init) {
      auto spec = mvip::deployment::identities_for(mvip::deployment::load_descriptor(descriptor), domain);
      spec.validity_days = days;
      print(mvip::pki::ensure_pki(dir, spec));
    } else if (*add) {
      mvip::pki::PkiSpec spec{{{name, roles_of(roles), domains}}, days};
      print(mvip::pki::ensure_pki(dir, spec));
    }
    if (*check || *init || *add) {
      const auto report = mvip::pki::check_pki(dir);
      print(report.lines);
      return report.expired ? 1 : 0;
    }
  } catch (const std::exception& e) {
    std::cerr << "mvip-pki: " << e.what() << "\n";
    return 2;
  }
  return 0;
}
