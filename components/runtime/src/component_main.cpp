#include "mvip/runtime/component_registration.hpp"
#include "process_run.hpp"

namespace mvip::runtime {

int component_main(int argc, char** argv, const ComponentRegistration& r) {
  CLI::App app{"mvip " + r.name + " component"};
  CommonOptions common;
  double run_for_s = 0.0;
  add_common_options(app, common, r.name);
  app.add_option("--run-for", run_for_s, "stop by itself after this many seconds (0: until a signal)")
      ->check(CLI::NonNegativeNumber);
  r.add_options(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 2;
  }
  return run_process(common, run_for_s, {&r});
}

}  // namespace mvip::runtime
