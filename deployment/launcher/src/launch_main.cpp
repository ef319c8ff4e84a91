// mvip-launch DESCRIPTOR: starts and supervises a deployment (docs/deployment.md).
#include <CLI/CLI.hpp>

#include "mvip/deployment/launcher.hpp"

int main(int argc, char** argv) {
  mvip::deployment::LaunchOptions o;
  o.build_dir = MVIP_BUILD_DIR;
  CLI::App app{"mvip-launch: start and supervise the processes of a deployment descriptor"};
  app.add_option("descriptor", o.descriptor, "deployment descriptor (YAML)")->required();
  app.add_option("--computer", o.computer, "start only this computer's processes (default: all, single host)");
  app.add_option("--domain", o.domain, "override every partition's DDS domain")->check(CLI::Range(0, 232));
  app.add_option("--run-for", o.run_for_s, "every process stops by itself after this many seconds")
      ->check(CLI::NonNegativeNumber);
  app.add_option("--run-dir", o.run_dir, "logs, generated DDS configuration and status.json (default: fresh in /tmp)");
  app.add_option("--build-dir", o.build_dir, "where the mvip-* executables are")->capture_default_str();
  app.add_option("--grace-ms", o.grace_ms, "on shutdown, time each process has after SIGTERM before SIGKILL")
      ->capture_default_str();
  app.add_option("--security-dir", o.security_dir,
                 "DDS Security identities (made or renewed by mvip-pki; default: RUN_DIR/security)");
  app.add_flag("--dry-run", o.dry_run, "print the plan and exit");
  app.add_flag("--dds-config-only", o.dds_config_only,
               "write the computer's DDS configuration (e.g. for a ground console) to --run-dir, print the paths, exit");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 2;
  }
  return mvip::deployment::launch(o);
}
