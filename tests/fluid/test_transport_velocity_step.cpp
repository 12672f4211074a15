// The transport-velocity shift in proportion to the advection step
// (fluid_solver/effect_transport_velocity.cpp): dr_i = coefficient (dt / dt_ref) h^2 sum_j V_j
// dW/dr e_ij with dt_ref = 0.25 h / U_ref. A block of fluid at rest (its edges have a kernel sum
// below the lattice's, so the shift there is not zero) is shifted once at the default advection
// CFL 0.25 (dt = dt_ref) and once at 0.125: the second shift is half the first, and the first is
// the coefficient's amount per step that the effect applied before it was made proportional.
#include <gtest/gtest.h>

#include <cmath>

#include "fluid_solver/fluid_effects_builtin.hpp"
#include "fluid_solver/fluid_system.hpp"
#include "sph/scene_node.hpp"

namespace {

using fluid::FluidBody;
using fluid::FluidSystem;
using sph::Vec;

constexpr double dx = 0.01, coefficient = 0.5;
constexpr int n = 8;

// The displacements the effect gives the block's particles at the given advection CFL.
std::vector<Vec<2>> shifts(double advection_cfl) {
  auto water = std::make_unique<FluidBody<2>>("water");
  water->particles.resize(n * n);
  water->eos = fluid::WeaklyCompressibleEos{1.0, 10.0, 0.0};
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const std::size_t k = static_cast<std::size_t>(j * n + i);
      water->position[k] = Vec<2>((i + 0.5) * dx, (j + 0.5) * dx);
      water->density[k] = 1.0;
      water->mass[k] = dx * dx;
    }
  sph::Kernel<2> kernel(sph::KernelType::WendlandC2, 1.3 * dx);
  FluidSystem<2> system(std::move(water), dx, kernel, 1.0, sph::PeriodicBox<2>{});  // U_ref 1
  system.advection_cfl = advection_cfl;
  system.update_configuration();
  system.density_summation();
  const std::vector<Vec<2>> before = system.fluid().position;
  const auto params = sph::SceneDocument::from_string("coefficient: 0.5\n", "transport_velocity");
  auto effect = fluid::make_transport_velocity_effect<2>(params.root(), system);
  effect->after_density_summation(system);
  std::vector<Vec<2>> out(before.size());
  for (std::size_t k = 0; k < before.size(); ++k) out[k] = system.fluid().position[k] - before[k];
  return out;
}

TEST(TransportVelocityStep, ShiftIsInProportionToTheAdvectionStep) {
  const auto full = shifts(0.25), half = shifts(0.125);
  double largest = 0.0;
  for (std::size_t k = 0; k < full.size(); ++k) {
    largest = std::max(largest, full[k].norm());
    EXPECT_NEAR((half[k] - 0.5 * full[k]).norm(), 0.0, 1e-12 * dx) << "particle " << k;
  }
  EXPECT_GT(largest, 1e-4 * dx);  // the edges are shifted: the comparison is not of zeros
}

// At dt = dt_ref the shift is coefficient h^2 sum_j V_j dW/dr e_ij, checked on the block's corner
// particle against the sum taken here over the whole block (no neighbour list).
TEST(TransportVelocityStep, AtTheReferenceStepTheShiftIsTheCoefficientsPerStepAmount) {
  const auto full = shifts(0.25);
  sph::Kernel<2> kernel(sph::KernelType::WendlandC2, 1.3 * dx);
  const Vec<2> corner(0.5 * dx, 0.5 * dx);
  Vec<2> sum = Vec<2>::Zero();
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const Vec<2> r = Vec<2>((i + 0.5) * dx, (j + 0.5) * dx) - corner;
      const double d = r.norm();
      if (d > 0.0 && d < kernel.support()) sum += dx * dx * kernel.derivative(d) * (r / d);
    }
  const Vec<2> expected = coefficient * kernel.h() * kernel.h() * sum;
  EXPECT_NEAR((full[0] - expected).norm(), 0.0, 1e-9 * expected.norm());
  EXPECT_LT(expected[0], 0.0);  // a corner particle moves out, towards the empty side
}

}  // namespace
