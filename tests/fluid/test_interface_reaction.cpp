// The loads a moving interface receives are the exact reaction of the fluid's momentum update:
// over one acoustic step, dt times the sum of the loads equals minus the fluid's momentum change,
// to round-off (the fluid-fluid pair forces cancel pairwise, there is no gravity and no other
// wall). Checked for an interface that moves and accelerates, so that the dummy pressure
// (Eq. 18) and the acoustic dissipation (Eq. 16) both take part.
#include <gtest/gtest.h>

#include <cmath>

#include "fluid_solver/fluid_system.hpp"
#include "support/floor_lattice.hpp"

namespace {

using fluid::BoundaryBody;
using fluid::FluidBody;
using fluid::FluidSystem;
using sph::Vec;

struct Column {
  std::unique_ptr<FluidSystem<2>> system;
  BoundaryBody<2>* interface = nullptr;
};

// 200 water particles in a non-uniform state over a moving, accelerating 3-layer interface.
// background_pressure: p_b of Eq. 2 (the same densities, every pressure shifted by p_b).
Column make_column(double background_pressure = 0.0) {
  const double dx = 0.01, rho0 = 1000.0, c = 20.0;
  auto water = std::make_unique<FluidBody<2>>("water");
  const int nx = 20, ny = 10;
  water->particles.resize(nx * ny);
  water->eos = fluid::WeaklyCompressibleEos{rho0, c, background_pressure};
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      const std::size_t k = static_cast<std::size_t>(j * nx + i);
      water->position[k] = Vec<2>((i + 0.5) * dx, (j + 0.5) * dx);
      // A non-uniform state: compressed near the floor, moving down and sideways.
      water->density[k] = rho0 * (1.0 + 0.004 * (ny - j) / ny);
      water->pressure[k] = water->eos.pressure(water->density[k]);
      water->velocity[k] = Vec<2>(0.05 * std::sin(i), -0.1 - 0.01 * j);
      water->mass[k] = rho0 * dx * dx;
    }
  sph::Kernel<2> kernel(sph::KernelType::WendlandC2, 1.3 * dx);
  auto owned =
      std::make_unique<FluidSystem<2>>(std::move(water), dx, kernel, 1.0, sph::PeriodicBox<2>{});
  FluidSystem<2>& system = *owned;
  auto plate = fsi_test::floor_lattice("interface", nx, 3, dx);
  plate->moving = true;
  for (std::size_t a = 0; a < plate->size(); ++a) {
    const int i = static_cast<int>(a % static_cast<std::size_t>(nx));  // the column
    plate->velocity[a] = Vec<2>(0.0, 0.02 * std::cos(0.3 * i));
    plate->acceleration[a] = Vec<2>(0.0, 3.0 * std::sin(0.2 * i));
  }
  BoundaryBody<2>& interface = system.add_boundary(std::move(plate));
  system.update_configuration();
  system.density_summation();
  system.reset_prior_acceleration();
  return {std::move(owned), &interface};
}

TEST(InterfaceReaction, LoadsAreMinusTheFluidsMomentumChangeToRoundOff) {
  Column column = make_column();
  FluidSystem<2>& system = *column.system;
  BoundaryBody<2>& interface = *column.interface;

  for (int step = 0; step < 3; ++step) {
    const double dt = 1e-4;
    FluidBody<2>& f = system.fluid();
    Vec<2> before = Vec<2>::Zero();
    double scale = 0.0;
    for (std::size_t i = 0; i < f.size(); ++i) before += f.mass[i] * f.velocity[i];
    system.pressure_relaxation(dt);
    Vec<2> after = Vec<2>::Zero();
    for (std::size_t i = 0; i < f.size(); ++i) {
      after += f.mass[i] * f.velocity[i];
      scale += f.mass[i] * (f.acceleration[i]).norm() * dt;  // size of the momentum changes
    }
    system.density_relaxation(dt);
    Vec<2> impulse = Vec<2>::Zero();
    for (const Vec<2>& load : system.momentum_reaction(interface)) impulse += load * dt;
    ASSERT_GT(impulse.norm(), 1e-3 * scale) << "the interface must carry a real load";
    // Round-off of a sum of ~1e4 terms of size `scale / n`: 1e-12 relative is ~1e3 ulps.
    EXPECT_LT((impulse + (after - before)).norm(), 1e-12 * scale)
        << "step " << step << ": loads " << impulse.transpose() << ", fluid momentum change "
        << (after - before).transpose();
  }
}

// The gauge load a structure receives, momentum_reaction minus background_pressure_reaction, is
// the reaction of the same density field without a background pressure: every pressure, the dummy
// pressures and their floor shift by p_b, and the Riemann p* is linear in the two pressures, so it
// shifts by p_b too (to round-off). p_b = 1e5 Pa (a quarter of rho c^2) makes its part of the
// load larger than the rest, so that a load still holding it misses by far more than round-off.
TEST(InterfaceReaction, GaugeLoadIsTheLoadWithoutTheBackgroundPressure) {
  Column plain = make_column();
  Column shifted = make_column(1.0e5);
  plain.system->pressure_relaxation(1e-4);
  shifted.system->pressure_relaxation(1e-4);
  const auto& expected = plain.system->momentum_reaction(*plain.interface);
  const auto& reaction = shifted.system->momentum_reaction(*shifted.interface);
  const auto& background = shifted.system->background_pressure_reaction(*shifted.interface);
  ASSERT_EQ(expected.size(), reaction.size());
  double scale = 0.0, shift = 0.0;
  for (std::size_t a = 0; a < expected.size(); ++a) {
    scale = std::max(scale, expected[a].norm());
    shift = std::max(shift, background[a].norm());
  }
  ASSERT_GT(shift, scale) << "p_b must dominate the load for the test to mean something";
  for (std::size_t a = 0; a < expected.size(); ++a) {
    // Round-off of sums whose terms are of size `shift`: 1e-12 relative.
    EXPECT_LT((reaction[a] - background[a] - expected[a]).norm(), 1e-12 * shift)
        << "particle " << a;
  }
  // Without a background pressure nothing is taken out.
  for (const Vec<2>& f : plain.system->background_pressure_reaction(*plain.interface))
    EXPECT_EQ(f.norm(), 0.0);
}

// Implicit coupling redoes a window from a checkpoint: restore, advance the same way, and the
// state is the same bit for bit (configuration updates and the periodic re-sort included).
TEST(WindowCheckpoint, FluidRedoIsBitIdentical) {
  Column column = make_column();
  FluidSystem<2>& system = *column.system;
  system.sort_interval = 2;  // a re-sort inside the window, so that the order is restored too
  auto window = [&](double wall_speed) {
    for (auto& v : column.interface->velocity) v.y() = wall_speed;
    for (int k = 0; k < 3; ++k) {
      system.update_configuration();
      system.density_summation();
      system.reset_prior_acceleration();
      for (int s = 0; s < 4; ++s) {
        system.pressure_relaxation(1e-4);
        system.density_relaxation(1e-4);
      }
    }
  };
  const auto start = system.checkpoint();
  window(0.3);
  system.restore(start);
  window(-0.1);
  const auto first = system.checkpoint();
  system.restore(start);
  window(-0.1);
  const auto second = system.checkpoint();
  EXPECT_EQ(first.fluid.vectors, second.fluid.vectors);
  EXPECT_EQ(first.fluid.scalars, second.fluid.scalars);
  EXPECT_EQ(first.fluid.ids, second.fluid.ids);
  EXPECT_EQ(first.configurations, second.configurations);
  EXPECT_NE(first.fluid.vectors.at("position"), start.fluid.vectors.at("position"));
}

}  // namespace
