// The density re-initialisations on a disordered lattice with a uniform density: the Shepard
// filter (a normalised average of the current density) keeps a uniform field uniform whatever the
// particles' positions, while the summation reads the disorder as density. That difference is
// why the filter holds a resting column that the summation makes ring (test_tall_column.cpp).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>

#include "fluid_solver/fluid_system.hpp"

namespace {

using fluid::DensityReinitialisation;
using fluid::FluidBody;
using fluid::FluidSystem;
using sph::Vec;

constexpr double kDx = 0.01, kRho = 1.003;  // a compressed state: rho_0 = 1
constexpr int kSide = 16;

// Largest |rho_i / kRho - 1| after one re-initialisation of a periodic kSide x kSide lattice,
// each particle displaced by up to 0.1 dx, every density kRho.
double largest_deviation(DensityReinitialisation mode) {
  auto water = std::make_unique<FluidBody<2>>("water");
  water->particles.resize(kSide * kSide);
  water->eos = fluid::WeaklyCompressibleEos{1.0, 10.0};
  std::mt19937 random(7);
  std::uniform_real_distribution<double> jitter(-0.1 * kDx, 0.1 * kDx);
  for (int j = 0; j < kSide; ++j)
    for (int i = 0; i < kSide; ++i) {
      const auto k = static_cast<std::size_t>(j * kSide + i);
      water->position[k] =
          Vec<2>((i + 0.5) * kDx + jitter(random), (j + 0.5) * kDx + jitter(random));
      water->mass[k] = kRho * kDx * kDx;
      water->density[k] = kRho;
    }
  sph::Kernel<2> kernel(sph::KernelType::WendlandC2, 1.3 * kDx);
  sph::PeriodicBox<2> box;
  box.lower = Vec<2>(0.0, 0.0);
  box.upper = Vec<2>(kSide * kDx, kSide * kDx);
  box.periodic = {true, true};
  FluidSystem<2> system(std::move(water), kDx, kernel, 1.0, box);
  system.density_reinitialisation = mode;
  system.update_configuration();
  system.density_summation();
  const FluidBody<2>& f = system.fluid();
  double worst = 0.0;
  for (std::size_t k = 0; k < f.size(); ++k)
    worst = std::max(worst, std::abs(f.density[k] / kRho - 1.0));
  return worst;
}

// The filter: exact for a constant field (its weights sum to one), so only round-off is left
// (1e-12 is ten thousand times the round-off of a ~20-term sum; measured 6.7e-16). The summation
// on the same lattice reads the disorder as density: measured up to 7.2 % off, which at
// c = 10 U_max is seven times the stagnation pressure. The test asserts it is at least 1e-4, so
// the comparison shows what the filter removes.
TEST(DensityReinitialisation, ShepardFilterKeepsAUniformDensityOnADisorderedLattice) {
  const double shepard = largest_deviation(DensityReinitialisation::shepard);
  const double summation = largest_deviation(DensityReinitialisation::summation);
  std::printf("  largest |rho / rho_uniform - 1|: Shepard %.2e, summation %.2e\n", shepard,
              summation);
  EXPECT_LT(shepard, 1e-12);
  EXPECT_GT(summation, 1e-4);
}

// Without re-initialisation the density is left as it is.
TEST(DensityReinitialisation, NoneLeavesTheDensity) {
  EXPECT_EQ(largest_deviation(DensityReinitialisation::none), 0.0);
}

}  // namespace
