// The recirculation_length probe (fluid_solver/force_probe.cpp) on a lattice with a known
// velocity field along the axis: backwards up to x_r, forwards after it.
#include <gtest/gtest.h>

#include <cmath>

#include "fluid_solver/fluid_system.hpp"
#include "fluid_solver/force_probe.hpp"
#include "sph/scene_node.hpp"

namespace {

using fluid::FluidBody;
using fluid::FluidSystem;
using sph::Vec;

// A 1 x 0.2 m lattice at dx = 0.01 with u = f(x), v = 0.
template <class F>
std::unique_ptr<FluidSystem<2>> make_strip(F&& u) {
  const double dx = 0.01;
  auto body = std::make_unique<FluidBody<2>>("fluid");
  const int nx = 100, ny = 20;
  body->particles.resize(nx * ny);
  body->eos = fluid::WeaklyCompressibleEos{1.0, 5.0, 0.0};
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      const std::size_t k = static_cast<std::size_t>(j * nx + i);
      body->position[k] = Vec<2>((i + 0.5) * dx, (j + 0.5) * dx);
      body->velocity[k] = Vec<2>(u(body->position[k][0]), 0.0);
      body->mass[k] = dx * dx;
      body->density[k] = 1.0;
      body->volume[k] = dx * dx;
    }
  sph::Kernel<2> kernel(sph::KernelType::WendlandC2, 1.3 * dx);
  return std::make_unique<FluidSystem<2>>(std::move(body), dx, kernel, 1.0, sph::PeriodicBox<2>{});
}

double probe_length(FluidSystem<2>& system) {
  const auto doc = sph::SceneDocument::from_string(
      "{name: wake, type: recirculation_length, from: [0.2, 0.1], to: [0.8, 0.1], samples: 61}",
      "probe.yaml");
  auto probe = fluid::make_flow_probe<2>(doc.root(), "recirculation_length", {});
  return probe->sample(system).at(0);
}

// u = x - 0.5: backwards up to 0.5, 0.3 m behind `from`. A linear field is interpolated exactly
// on the lattice, and the zero lies between samples, so the linear interpolation finds it.
TEST(RecirculationProbe, FindsWhereTheAxialVelocityTurnsForwards) {
  auto system = make_strip([](double x) { return x - 0.5; });
  EXPECT_NEAR(probe_length(*system), 0.3, 1e-3);
}

// A forward-moving layer at the rear end (as at a staircase body's corner) does not end the
// zone: the last sign change counts.
TEST(RecirculationProbe, IgnoresForwardFlowAtTheRearEnd) {
  auto system = make_strip([](double x) { return x < 0.23 ? 0.05 : x - 0.5; });
  EXPECT_NEAR(probe_length(*system), 0.3, 1e-3);
}

TEST(RecirculationProbe, ZeroWithoutBackflowAndFullLengthWhenItNeverEnds) {
  auto forward = make_strip([](double) { return 0.1; });
  EXPECT_DOUBLE_EQ(probe_length(*forward), 0.0);
  auto backward = make_strip([](double) { return -0.1; });
  EXPECT_NEAR(probe_length(*backward), 0.6, 1e-12);
}

}  // namespace
