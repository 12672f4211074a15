// The continuity equation's wall term against the time derivative of the density summation's
// (fluid_solver/fluid_system.cpp, density_relaxation): a block of fluid moving rigidly towards a
// floor, at a uniform pressure, so that the fluid pairs contribute nothing and the density rate
// is the wall term alone. The summation's derivative is a central difference of density_summation
// over the block moved by +-eps along its velocity.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "fluid_solver/fluid_system.hpp"
#include "support/floor_lattice.hpp"

namespace {

using fluid::FluidBody;
using fluid::FluidSystem;
using sph::Vec;

constexpr double dx = 0.01, rho0 = 1000.0;
constexpr int nx = 12, ny = 6;
const Vec<2> velocity(0.0, -0.2);  // towards the floor

// The block offset by `shift` above its lattice position, over a 3-layer floor (a full kernel
// support below the first fluid row).
std::unique_ptr<FluidSystem<2>> make_block(double shift, bool summation_wall_rate) {
  auto water = std::make_unique<FluidBody<2>>("water");
  water->particles.resize(nx * ny);
  water->eos = fluid::WeaklyCompressibleEos{rho0, 20.0, 0.0};
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      const std::size_t k = static_cast<std::size_t>(j * nx + i);
      water->position[k] = Vec<2>((i + 0.5) * dx, (j + 0.5) * dx + shift);
      water->density[k] = rho0;
      water->pressure[k] = 0.0;  // uniform: no pressure jump in the fluid pairs
      water->velocity[k] = velocity;
      water->mass[k] = rho0 * dx * dx;
    }
  sph::Kernel<2> kernel(sph::KernelType::WendlandC2, 1.3 * dx);
  auto system =
      std::make_unique<FluidSystem<2>>(std::move(water), dx, kernel, 1.0, sph::PeriodicBox<2>{});
  system->add_boundary(fsi_test::floor_lattice("floor", nx, 3, dx));
  system->summation_wall_rate = summation_wall_rate;
  system->update_configuration();
  system->density_summation();
  return system;
}

// d rho / dt of the continuity equation over d rho / dt of the summation, for the particle of
// the first row in the middle of the block (away from the block's open sides), divided by the
// ratio of the factors in front of the same wall sum sum_a V_a (v_a - v_i) . e dW/dr: rho_i in
// the continuity equation, rho_0 / sigma_0 in the summation (1.0105 here: sigma_0 of the
// Wendland kernel at h = 1.3 dx is not 1, a departure the two share with the fluid pairs).
double rate_ratio(bool summation_wall_rate) {
  const std::size_t k = nx / 2;  // row 0, column nx / 2
  auto system = make_block(0.0, summation_wall_rate);
  system->density_relaxation(1e-9);
  const double continuity = system->fluid().density_rate[k];
  const double eps = 1e-6;  // m, along the velocity: dt = eps / |v|
  const double dt = eps / velocity.norm();
  const double ahead = make_block(-eps, summation_wall_rate)->fluid().density[k];
  const double behind = make_block(+eps, summation_wall_rate)->fluid().density[k];
  const double summation = (ahead - behind) / (2.0 * dt);
  EXPECT_GT(summation, 0.0);  // approaching the floor compresses
  // The continuity equation's rho_i against the summation's rho_0 / sigma_0 in front of the same
  // sum over the wall particles.
  const double scale = system->fluid().density[k] * system->reference_number_density() / rho0;
  std::printf("  continuity / summation %.6f, rho_i sigma_0 / rho_0 = %.6f\n",
              continuity / summation, scale);
  return continuity / summation / scale;
}

// With numerics.summation_wall_rate the continuity equation integrates what the next summation
// counts. Tolerance: the central difference's truncation, O(eps^2) relative, far below 1e-6.
TEST(SummationWallRate, ContinuityWallTermIsTheSummationsDerivative) {
  EXPECT_NEAR(rate_ratio(true), 1.0, 1e-6);
}

// The mirrored dummy velocity of Eq. 19 (the default) doubles the wall term: the mismatch that a
// re-initialisation at every advection step resets.
TEST(SummationWallRate, MirroredDummyVelocityDoublesIt) {
  EXPECT_NEAR(rate_ratio(false), 2.0, 0.02);
}

}  // namespace
