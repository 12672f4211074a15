// The explicit coupling's interface damping (solid_solver/solid_coupled_run_damping.hpp) against
// the closed form it integrates. A free plate translating rigidly at (u, w), no gravity, no
// fluid load, an impedance Z = diag(z, 0) on every point and a reference velocity of zero: each
// point obeys m dv/dt = -Z v (a rigid translation strains nothing, so the internal and damping
// forces vanish), whose solution is u e^(-z t / m) along x and w unchanged along y.
// - At z h / m = 0.005 over 200 sub-steps (z t / m = 1): the x-velocity within 1 % of u / e and
//   the booked work within 1 % of the kinetic energy lost. Kick-drift-kick takes each step's
//   first half-kick from the force of the step before, so the damping acts half a step late, an
//   error of order z h / m = 0.5 %. Measured: u / u0 = 0.36788 (e^-1 = 0.36788), the work
//   0.33 % above the kinetic energy lost.
// - At z h / m = 5 (an explicit damper v' = -z v / m with that step would overshoot and diverge):
//   the per-step impulse m (1 - e^(-z h / m)) v never exceeds m v, so the velocity decays
//   (below 1e-3 u after 20 sub-steps) and the work is negative.
// - The y-velocity stays w to 1e-9 (round-off of the stiff plate's internal forces, ~5e-13).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "solid_solver/solid_coupled_run_damping.hpp"
#include "solid_solver/solid_scene.hpp"
#include "sph/scene_node.hpp"

namespace solid {
namespace {

constexpr const char* kScene = R"(
scene: damping
dimension: 2
time: {end: 1.0, output_interval: 1.0, probe_interval: 1.0}
resolution: {dx: 0.01}
domain: {lower: [-1.0, -1.0], upper: [1.0, 1.0]}
solids:
  - name: plate
    shape: {box: {lower: [0.0, 0.0], upper: [0.1, 0.02]}}
    material: {model: linear_elastic, density: 2700, youngs_modulus: 7.0e10, poisson_ratio: 0.33}
    effects:
      damping: {coefficient: 0.25}
      coupling: {}
)";

void build_plate(SolidSystem<2>& system) {
  const auto document = sph::SceneDocument::from_string(kScene, "damping");
  SolidScene<2> scene = read_solid_scene<2>(document.root());
  for (auto& setup : scene.bodies) system.add_body(std::move(setup));
  system.initialise();
}

struct Relaxed {
  double u_over_initial = 0.0, w_error = 0.0, work = 0.0, kinetic_change = 0.0;
};

Relaxed relax(double zh_over_m, int steps) {
  SolidSystem<2> system;
  build_plate(system);
  SolidBody<2>& plate = *system.bodies()[0];
  const double u = 0.3, w = -0.2;
  for (auto& v : plate.velocity()) v = sph::Vec<2>(u, w);
  const SolidInterface<2> interface(system);
  const double h = 0.5 * system.propose_step().limit.step;
  const double z = zh_over_m * plate.mass()[0] / h;
  coupler::Loads loads;
  loads.dimension = 2;
  loads.ids = interface.ids();
  loads.pressure_forces.assign(2 * interface.size(), 0.0);
  loads.impedance.assign(4 * interface.size(), 0.0);
  for (std::size_t a = 0; a < interface.size(); ++a) loads.impedance[4 * a] = z;  // Z_xx
  const std::vector<sph::Vec<2>> zero(interface.size(), sph::Vec<2>::Zero());
  InterfaceDamping<2> damping(system, interface);
  double kinetic_before = 0.0;
  for (std::size_t i = 0; i < plate.size(); ++i)
    kinetic_before += 0.5 * plate.mass()[i] * plate.velocity()[i].squaredNorm();
  EXPECT_TRUE(damping.begin_window(interface, loads, h, zero, zero, 0.0, 0.0));
  for (int k = 0; k < steps; ++k) {
    damping.before_substep(interface, k);
    system.step(h);
    damping.after_substep(interface);
  }
  Relaxed r;
  r.work = damping.end_window(interface);
  double kinetic_after = 0.0, largest_u = 0.0;
  for (std::size_t i = 0; i < plate.size(); ++i) {
    kinetic_after += 0.5 * plate.mass()[i] * plate.velocity()[i].squaredNorm();
    largest_u = std::max(largest_u, std::abs(plate.velocity()[i].x()));
    r.w_error = std::max(r.w_error, std::abs(plate.velocity()[i].y() - w));
    EXPECT_EQ((*plate.fluid_force())[i], sph::Vec<2>::Zero()) << i;  // the load is put back
  }
  r.u_over_initial = largest_u / u;
  r.kinetic_change = kinetic_after - kinetic_before;
  return r;
}

TEST(InterfaceDamping, RelaxesARigidTranslationLikeTheExponential) {
  const Relaxed r = relax(0.005, 200);
  std::printf("  u / u0 = %.5f (e^-1 = %.5f), work %.6e J/m, kinetic energy change %.6e J/m\n",
              r.u_over_initial, std::exp(-1.0), r.work, r.kinetic_change);
  EXPECT_NEAR(r.u_over_initial, std::exp(-1.0), 0.01 * std::exp(-1.0));
  EXPECT_NEAR(r.work, r.kinetic_change, 0.01 * std::abs(r.kinetic_change));
  EXPECT_LT(r.w_error, 1e-9);
}

TEST(InterfaceDamping, StaysStableAtAStepFarBeyondAnExplicitDampersLimit) {
  const Relaxed r = relax(5.0, 20);
  EXPECT_LT(r.u_over_initial, 1e-3);
  EXPECT_LT(r.work, 0.0);
  EXPECT_LT(r.w_error, 1e-9);
}

TEST(InterfaceDamping, IsOffWithoutAnImpedance) {
  SolidSystem<2> system;
  build_plate(system);
  const SolidInterface<2> interface(system);
  coupler::Loads loads;
  loads.dimension = 2;
  loads.ids = interface.ids();
  loads.pressure_forces.assign(2 * interface.size(), 0.0);
  const std::vector<sph::Vec<2>> zero(interface.size(), sph::Vec<2>::Zero());
  InterfaceDamping<2> damping(system, interface);
  EXPECT_FALSE(damping.begin_window(interface, loads, 1e-6, zero, zero, 0.0, 0.0));
  EXPECT_EQ(damping.end_window(interface), 0.0);
}

}  // namespace
}  // namespace solid
