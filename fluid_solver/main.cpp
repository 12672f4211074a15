// fluid_solver: runs a WCSPH scene standalone, without broker or network.
#include <CLI/CLI.hpp>

#include "fluid_solver/fluid_run.hpp"

#include <exception>
#include <iostream>

namespace {

int run(int argc, char** argv) {
  CLI::App app{"fluid_solver: weakly compressible SPH with a Riemann solver (standalone)"};
  fluid::RunOptions options;
  std::string scene;
  std::string out = "out";
  app.add_option("--scene", scene, "scene file (YAML)")->required()->check(CLI::ExistingFile);
  app.add_option("--out", out, "output directory")->capture_default_str();
  app.add_option("--set", options.overrides, "override a scene value: key.path=value (repeatable)");
  app.add_option("--threads", options.threads, "worker threads (0: all cores)")
      ->check(CLI::NonNegativeNumber);
  app.add_flag("--check", options.check_only, "validate the scene and exit (0 valid, 2 invalid)");
  app.add_option("--coupling", options.coupling_endpoint,
                 "broker endpoint: run as the fluid participant of a coupled run (set by fsi)");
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
  return fluid::run_fluid_scene(options);
}

}  // namespace

int main(int argc, char** argv) {
  try {
    return run(argc, argv);
  } catch (const std::exception& e) {  // run_fluid_scene reports its own; this is a last guard
    std::cerr << "error: " << e.what() << "\n";
    return 1;
  }
}
