// fluid_solver: runs a WCSPH scene standalone, or as the fluid participant of a coupled run.
#include "fluid_solver/fluid_run.hpp"

int main(int argc, char** argv) {
  return sph::run_solver_main(
      argc, argv, "fluid_solver: weakly compressible SPH with a Riemann solver",
      [](const sph::SolverOptions& options) { return fluid::run_fluid_scene(options); });
}
