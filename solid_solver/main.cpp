// solid_solver: runs a TLSPH scene standalone, without broker or network.
#include <CLI/CLI.hpp>

#include "solid_solver/solid_run.hpp"

int main(int argc, char** argv) {
  CLI::App app{"solid_solver: total Lagrangian SPH with plasticity and fracture (standalone)"};
  solid::RunOptions options;
  std::string scene;
  std::string out = "out";
  app.add_option("--scene", scene, "scene file (YAML)")->required()->check(CLI::ExistingFile);
  app.add_option("--out", out, "output directory")->capture_default_str();
  app.add_option("--set", options.overrides, "override a scene value: key.path=value (repeatable)");
  app.add_option("--threads", options.threads, "worker threads (0: all cores)")
      ->check(CLI::NonNegativeNumber);
  app.add_flag("--check", options.check_only, "validate the scene and exit (0 valid, 2 invalid)");
  app.add_option("--coupling", options.coupling_endpoint,
                 "broker endpoint: run as the solid participant of a coupled run (set by fsi)");
  app.add_option("--run-token", options.run_token, "the coupled run's token (set by fsi)");
  bool quiet = false;
  app.add_flag("--quiet", quiet, "no progress line");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? 0 : 2;
  }
  options.scene = scene;
  options.out = out;
  options.progress = !quiet;
  return solid::run_solid_scene(options);
}
