#include "mvip/runtime/component_registration.hpp"
#include "process_run.hpp"

namespace mvip::runtime {
namespace {

// The registrations named on the command line, in the order they were given.
std::vector<const ComponentRegistration*> chosen(const CLI::App& app,
                                                 const std::vector<ComponentRegistration>& available) {
  std::vector<const ComponentRegistration*> out;
  for (const auto* sub : app.get_subcommands()) {
    for (const auto& r : available) {
      if (r.name == sub->get_name()) out.push_back(&r);
    }
  }
  return out;
}

}  // namespace

int host_main(int argc, char** argv, const std::vector<ComponentRegistration>& available) {
  CLI::App app{"mvip host: several components on one participant"};
  CommonOptions common;
  double run_for_s = 0.0;
  add_common_options(app, common, "host");
  app.add_option("--run-for", run_for_s, "stop by itself after this many seconds (0: until a signal)")
      ->check(CLI::NonNegativeNumber);
  for (const auto& r : available) {
    auto* sub = app.add_subcommand(r.name, "host the " + r.name + " component");
    r.add_options(*sub);
  }
  app.require_subcommand(1, 0);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 2;
  }
  return run_process(common, run_for_s, chosen(app, available));
}

}  // namespace mvip::runtime
