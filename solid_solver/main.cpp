// solid_solver: runs a TLSPH scene standalone, or as the solid participant of a coupled run.
#include "solid_solver/solid_run.hpp"

int main(int argc, char** argv) {
  return sph::run_solver_main(
      argc, argv, "solid_solver: total Lagrangian SPH with plasticity and fracture",
      [](const sph::SolverOptions& options) { return solid::run_solid_scene(options); });
}
