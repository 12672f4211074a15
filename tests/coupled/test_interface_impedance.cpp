// The impedance the fluid sends with its loads (fluid_solver/fluid_coupled_run_impedance.hpp) is
// the Jacobian of its boundary load with respect to the interface point's velocity, dF_a/dv_a =
// -Z_a, wherever Eq. 16's Riemann dissipation is at its full strength (limiter 1). Checked on a
// water block at rest at its reference density over a 3-layer interface that moves into it at
// 2 c: every pair's velocity jump 2 v_a . |e_y| >= 2 c x 0.19 is then above the limiter's
// saturation c / 3 (the closest pair is at least 0.5 dx below and at most 2h = 2.6 dx away), and
// the dissipation term is linear in v_a. A change dv of one point's velocity must change that
// point's load by -Z_a dv to round-off (1e-9 of the change) and no other point's load at all
// (each pair's dummy state depends on its own boundary point only).
#include <gtest/gtest.h>

#include "fluid_solver/fluid_coupled_run_impedance.hpp"
#include "fluid_solver/fluid_system.hpp"
#include "support/floor_lattice.hpp"

namespace {

using sph::Vec;

TEST(InterfaceImpedance, IsMinusTheJacobianOfTheLoadWhereTheDissipationIsFull) {
  const double dx = 0.01, rho0 = 1000.0, c = 20.0;
  const int nx = 20, ny = 8;
  auto water = std::make_unique<fluid::FluidBody<2>>("water");
  water->particles.resize(nx * ny);
  water->eos = fluid::WeaklyCompressibleEos{rho0, c, 0.0};
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      const std::size_t k = static_cast<std::size_t>(j * nx + i);
      water->position[k] = Vec<2>((i + 0.5) * dx, (j + 0.5) * dx);
      water->density[k] = rho0;
      water->pressure[k] = water->eos.pressure(rho0);
      water->mass[k] = rho0 * dx * dx;
      water->volume[k] = dx * dx;
    }
  sph::Kernel<2> kernel(sph::KernelType::WendlandC2, 1.3 * dx);
  fluid::FluidSystem<2> system(std::move(water), dx, kernel, 1.0, sph::PeriodicBox<2>{});
  auto plate = fsi_test::floor_lattice("interface", nx, 3, dx);
  plate->moving = true;
  for (auto& v : plate->velocity) v = Vec<2>(0.0, 2.0 * c);
  fluid::BoundaryBody<2>& interface = system.add_boundary(std::move(plate));
  system.update_configuration();
  const std::vector<double> z = fluid::interface_impedance(system, interface);
  ASSERT_EQ(z.size(), 4 * interface.size());
  system.compute_boundary_loads(interface);
  const std::vector<Vec<2>> before = interface.force;
  // A point in the middle of the top layer and one in the second layer.
  for (const std::size_t a : {std::size_t{nx / 2}, std::size_t{nx + nx / 2 + 1}}) {
    const Vec<2> dv(0.3, -0.2);
    const Vec<2> v = interface.velocity[a];
    interface.velocity[a] += dv;
    system.compute_boundary_loads(interface);
    interface.velocity[a] = v;
    Eigen::Matrix2d za;
    za << z[4 * a], z[4 * a + 1], z[4 * a + 2], z[4 * a + 3];
    const Vec<2> expected = -za * dv;
    const Vec<2> change = interface.force[a] - before[a];
    ASSERT_GT(expected.norm(), 0.0) << a;
    EXPECT_LT((change - expected).norm(), 1e-9 * expected.norm())
        << a << ": load change " << change.transpose() << ", -Z dv " << expected.transpose();
    for (std::size_t b = 0; b < interface.size(); ++b) {
      if (b != a) {
        EXPECT_EQ(interface.force[b], before[b]) << a << " moved, " << b << " changed";
      }
    }
  }
}

}  // namespace
