// Well-balancedness of the continuity equation: a column at rest under gravity with the exact
// hydrostatic pressure p = rho_0 g (H - y) is a steady solution of the continuous equations, so
// the discrete density rate must vanish there. The Riemann solver's interface velocity (Eq. 4)
// carries the dissipation (P_L - P_R) / (2 rho_bar c), which for a pressure that grows with depth
// does not cancel where the kernel's support is cut (the free surface, the rows above a wall):
// without the hydrostatic reconstruction it drives the density of a resting column away from the
// summation's, and the re-initialisation at each advection step turns that drift into an error
// of first order in the step (tests/fluid/test_hydrostatic_validation.cpp).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "fluid_solver/fluid_system.hpp"
#include "support/floor_lattice.hpp"

namespace {

using fluid::FluidBody;
using fluid::FluidSystem;
using sph::Vec;

constexpr double kDx = 0.01, kG = 1.0, kRho = 1.0, kC = 10.0;
constexpr int kColumns = 16, kRows = 16;

// Largest |d rho / dt| over a block of kColumns x kRows resting particles (x periodic) on a
// four-layer floor, with the hydrostatic pressure of a free surface at the block's top, and the
// largest |d rho / dt| of the same particles' single pair terms (the scale of the cancellation).
double max_density_rate(bool reconstruction) {
  auto water = std::make_unique<FluidBody<2>>("water");
  water->particles.resize(kColumns * kRows);
  water->eos = fluid::WeaklyCompressibleEos{kRho, kC};
  const double top = kRows * kDx;
  for (int j = 0; j < kRows; ++j)
    for (int i = 0; i < kColumns; ++i) {
      const auto k = static_cast<std::size_t>(j * kColumns + i);
      water->position[k] = Vec<2>((i + 0.5) * kDx, (j + 0.5) * kDx);
      water->mass[k] = kRho * kDx * kDx;
    }
  sph::Kernel<2> kernel(sph::KernelType::WendlandC2, 1.3 * kDx);
  sph::PeriodicBox<2> box;
  box.lower = Vec<2>(0.0, -1.0);
  box.upper = Vec<2>(kColumns * kDx, 1.0);
  box.periodic = {true, false};
  FluidSystem<2> system(std::move(water), kDx, kernel, 1.0, box);
  system.add_boundary(fsi_test::floor_lattice("floor", kColumns, 4, kDx));
  system.gravity = Vec<2>(0.0, -kG);
  system.hydrostatic_reconstruction = reconstruction;
  system.update_configuration();
  FluidBody<2>& f = system.fluid();
  // rho = rho_0 exactly (so the pressure's gradient is rho_bar g for every pair); the pressure is
  // the hydrostatic one. The state is at rest.
  for (std::size_t k = 0; k < f.size(); ++k) {
    f.density[k] = kRho;
    f.volume[k] = kDx * kDx;
    f.pressure[k] = kRho * kG * (top - f.position[k][1]);
    f.velocity[k] = Vec<2>::Zero();
  }
  system.density_relaxation(1e-6);
  double worst = 0.0;
  for (std::size_t k = 0; k < f.size(); ++k) worst = std::max(worst, std::abs(f.density_rate[k]));
  return worst;
}

// Without the reconstruction the surface rows drift at about rho g dx / (c h) per second
// (0.057 here); with it every pair's term cancels to round-off. 1e-12 of the unreconstructed rate
// is far above the round-off of a sum of ~20 terms of that size (1e-16 relative each) and far below
// any drift that matters.
TEST(HydrostaticBalance, RestingColumnHasNoDensityRateWithReconstruction) {
  const double plain = max_density_rate(false);
  const double balanced = max_density_rate(true);
  std::printf("  max |d rho/dt|: %.3e without, %.3e with the hydrostatic reconstruction\n", plain,
              balanced);
  EXPECT_GT(plain, 1e-3 * kRho * kG * kDx / (kC * 1.3 * kDx));  // the drift this test guards
  EXPECT_LT(balanced, 1e-12 * plain);
}

}  // namespace
