// The viscous operator of the viscosity effect (pair form of Morris et al. 1997, Eqs. 17/21, with
// the mirrored dummy velocity of Eq. 19 at walls) applied to known velocity fields on a particle
// lattice, against the exact Laplacian. rho = 1 and eta = 1, so the prior acceleration the effect
// adds is the operator's value of Laplacian(u).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <functional>
#include <numbers>

#include "fluid_solver/fluid_effects_builtin.hpp"
#include "fluid_solver/fluid_system.hpp"
#include "support/floor_lattice.hpp"

namespace {

using fluid::BoundaryBody;
using fluid::FluidBody;
using fluid::FluidSystem;
using sph::Vec;

constexpr double kDx = 0.01;
constexpr int kColumns = 16;
constexpr int kRows = 16;

using Field = std::function<Vec<2>(const Vec<2>&)>;

// A block of kColumns x kRows fluid particles on the lattice (x in [0, 16 dx) periodic,
// y in [0, 16 dx)); with `floor`, four layers of wall particles at rest under y = 0 (the no-slip
// wall is y = 0). The fields below depend on y only, so the periodic x needs no wrapping.
// Returns the operator's value at every fluid particle, in the block's order (row j, column i;
// the configuration update reorders the particles by cell, so they are put back by position).
struct Result {
  std::vector<Vec<2>> laplacian;                  // per fluid particle, block order
  Vec<2> wall_force_per_length = Vec<2>::Zero();  // viscous load on the floor / its length
};

Result apply_viscous_operator(double h_over_dx, bool floor, const Field& u) {
  auto water = std::make_unique<FluidBody<2>>("water");
  water->particles.resize(kColumns * kRows);
  water->eos = fluid::WeaklyCompressibleEos{1.0, 10.0};
  for (int j = 0; j < kRows; ++j)
    for (int i = 0; i < kColumns; ++i) {
      const std::size_t k = static_cast<std::size_t>(j * kColumns + i);
      water->position[k] = Vec<2>((i + 0.5) * kDx, (j + 0.5) * kDx);
      water->velocity[k] = u(water->position[k]);
      water->mass[k] = kDx * kDx;
    }
  sph::Kernel<2> kernel(sph::KernelType::WendlandC2, h_over_dx * kDx);
  sph::PeriodicBox<2> box;
  box.lower = Vec<2>(0.0, -1.0);
  box.upper = Vec<2>(kColumns * kDx, 1.0);
  box.periodic = {true, false};
  FluidSystem<2> system(std::move(water), kDx, kernel, 1.0, box);
  if (floor) {
    system.add_boundary(fsi_test::floor_lattice("floor", kColumns, 4, kDx));
  }
  system.update_configuration();
  system.density_summation();
  // The operator sees exactly rho = 1 and V = dx^2 (the summation's deficit at the block's edges
  // would otherwise enter through V_j and 1 / rho_i).
  FluidBody<2>& f = system.fluid();
  for (std::size_t i = 0; i < f.size(); ++i) {
    f.density[i] = 1.0;
    f.volume[i] = kDx * kDx;
  }
  system.reset_prior_acceleration();
  const auto params = sph::SceneDocument::from_string("dynamic_viscosity: 1.0\n", "viscosity");
  auto effect = fluid::make_viscosity_effect<2>(params.root(), system);
  effect->add_prior_acceleration(system);
  Result result;
  result.laplacian.resize(f.size());
  for (std::size_t k = 0; k < f.size(); ++k) {
    const int i = static_cast<int>(std::floor(f.position[k][0] / kDx));
    const int j = static_cast<int>(std::floor(f.position[k][1] / kDx));
    result.laplacian[static_cast<std::size_t>(j * kColumns + i)] = f.prior_acceleration[k];
  }
  if (floor) {
    BoundaryBody<2>& wall = *system.boundaries()[0];
    system.compute_boundary_loads(wall, true);
    for (std::size_t a = 0; a < wall.size(); ++a) result.wall_force_per_length += wall.force[a];
    result.wall_force_per_length /= kColumns * kDx;
  }
  return result;
}

Vec<2> at(const Result& values, int column, int row) {
  return values.laplacian[static_cast<std::size_t>(row * kColumns + column)];
}

// u = (y^2, 0) away from every edge of the block (a full lattice neighbourhood): the exact
// Laplacian is (2, 0).
double interior_laplacian_of_y_squared(double h_over_dx) {
  const auto lap = apply_viscous_operator(h_over_dx, false,
                                          [](const Vec<2>& x) { return Vec<2>(x[1] * x[1], 0.0); });
  return at(lap, kColumns / 2, kRows / 2)[0];
}

// Exact (to round-off) for a quadratic on the full lattice at any h / dx, because the pair sum is
// normalised by its lattice moment; before that it was -3.62 % at h = 1.3 dx, -1.33 % at 1.5 dx.
TEST(ViscousOperator, InteriorLaplacianOfAQuadraticIsExactOnTheLattice) {
  for (double h : {1.3, 1.5, 2.0}) {
    const double value = interior_laplacian_of_y_squared(h);
    std::printf("  h = %.1f dx: Laplacian of y^2 = %.6f (exact 2)\n", h, value);
    EXPECT_NEAR(value, 2.0, 1e-9) << "h = " << h << " dx";
  }
}

// -(1/D) times the integral of r^2 dW/dr / (r + 0.01 h) over the plane (D = 2) or space: the
// continuous value of the lattice moment (1 without Morris' 0.01 h), by the midpoint rule.
template <int D>
double continuous_moment(const sph::Kernel<D>& kernel) {
  const int n = 100000;
  const double dr = kernel.support() / n, h = kernel.h();
  double sum = 0.0;
  for (int k = 0; k < n; ++k) {
    const double r = (k + 0.5) * dr;
    const double shell = D == 2 ? 2.0 * std::numbers::pi * r : 4.0 * std::numbers::pi * r * r;
    sum += r * r * kernel.derivative(r) / (r + 0.01 * h) * shell * dr;
  }
  return -sum / D;
}

// The moment itself: 0.9638 at the default h = 1.3 dx in 2D (the -3.6 % above); for a wide kernel
// (h = 3 dx) the lattice sum is the continuous integral (measured to 2e-5 in 2D and 3D: 0.98852
// against 0.98850, 0.99011 against 0.99011; the 1 % below 1 is Morris' 0.01 h).
TEST(ViscousOperator, LatticeMomentIsTheIntegralForWideKernels) {
  const double dx = 0.01;
  const sph::Kernel<2> narrow(sph::KernelType::WendlandC2, 1.3 * dx);
  EXPECT_NEAR(fluid::pair_laplacian_lattice_moment(narrow, dx), 0.9638, 1e-4);
  const sph::Kernel<2> wide2(sph::KernelType::WendlandC2, 3.0 * dx);
  const sph::Kernel<3> wide3(sph::KernelType::WendlandC2, 3.0 * dx);
  EXPECT_NEAR(fluid::pair_laplacian_lattice_moment(wide2, dx), continuous_moment(wide2), 1e-4);
  EXPECT_NEAR(fluid::pair_laplacian_lattice_moment(wide3, dx), continuous_moment(wide3), 1e-4);
}

// Next to the wall (rows 0 and 1 within the kernel's reach of the wall particles at h = 1.3 dx):
// the operator is only approximate there, since the mirrored dummy velocity of Eq. 19 takes
// every wall particle's velocity as -u_i whatever its depth. Recorded, and checked for what must
// hold: the shear stress the wall receives from a linear shear u = (y, 0) is eta du/dy = 1 (the
// wall pairs' sum, Eq. 21), and rows beyond the reach are exact. Measured at h = 1.3 dx: row 0
// (y = dx/2) Lap(y^2) = 1.48, row 1 1.91 (exact 2); Lap(y) = +-0.036 / dx in rows 0 and 1.
TEST(ViscousOperator, NextToANoSlipWall) {
  for (double h : {1.3, 1.5}) {
    const Result shear =
        apply_viscous_operator(h, true, [](const Vec<2>& x) { return Vec<2>(x[1], 0.0); });
    const Result parabola =
        apply_viscous_operator(h, true, [](const Vec<2>& x) { return Vec<2>(x[1] * x[1], 0.0); });
    for (int row = 0; row < 4; ++row)
      std::printf(
          "  h = %.1f dx, row %d: dx Lap(y) = %+.4f (exact 0), Lap(y^2) = %+.4f (exact 2)\n", h,
          row, at(shear, kColumns / 2, row)[0] * kDx, at(parabola, kColumns / 2, row)[0]);
    std::printf("  h = %.1f dx: wall shear stress of u = y: %.10f (exact 1)\n", h,
                shear.wall_force_per_length[0]);
    // Measured 1.0000000000 at both h: a discrete identity of the mirrored pair sum on a flat
    // lattice wall once the sum is normalised (0.964 before, at h = 1.3 dx).
    EXPECT_NEAR(shear.wall_force_per_length[0], 1.0, 1e-9);
    EXPECT_NEAR(shear.wall_force_per_length[1], 0.0, 1e-12);
    const int beyond = static_cast<int>(std::ceil(2.0 * h + 0.5));  // first row out of reach
    EXPECT_NEAR(at(parabola, kColumns / 2, beyond)[0], 2.0, 1e-9);
  }
}

}  // namespace
