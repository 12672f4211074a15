// What the two stabilisations do to particle-scale motion that Eq. 13 cannot see.
//
// A checkerboard velocity field (v_y = +-1 cm/s alternating) is the shortest wave a lattice
// carries; its displacement has almost no SPH gradient, so F stays ~I and the stress gives it
// (nearly) no restoring force: the hourglass / zero-energy mode. Measured by the hourglass
// error, the RMS over pairs of |x_ij - F_i X_ij| / dx (the pair separation F does not explain).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "solid_solver/solid_system.hpp"
#include "solid_test_helpers.hpp"

namespace solid {
namespace {

double hourglass_error(const SolidBody<2>& body) {
  double sum = 0.0;
  std::size_t count = 0;
  const auto& pairs = body.neighbours();
  for (std::size_t i = 0; i < body.size(); ++i)
    for (auto k = pairs.offsets[i]; k < pairs.offsets[i + 1]; ++k) {
      const auto j = pairs.neighbour[k];
      const Vec<2> x_ij = body.position()[j] - body.position()[i];
      sum += (x_ij - body.deformation_gradient()[i] * pairs.separation[k]).squaredNorm();
      ++count;
    }
  return std::sqrt(sum / count) / body.spacing();
}

struct ModeRun {
  double error_end = 0.0;   // hourglass error at the end
  double energy_end = 0.0;  // (kinetic + stored) / initial
};

enum class Stabilisation { none, damping, hourglass_control };

ModeRun run_checkerboard(Stabilisation stabilisation) {
  BodySetup<2> setup;
  const double dx = 0.01;
  setup.positions = testing::box_lattice<2>(Vec<2>::Zero(), Vec<2>(0.4, 0.1), dx);
  setup.spacing = dx;
  setup.density = 1000.0;
  setup.model =
      testing::model<2>("linear_elastic", {{"youngs_modulus", 1e6}, {"poisson_ratio", 0.3}});
  if (stabilisation == Stabilisation::damping) setup.damping = DampingParameters{};
  if (stabilisation == Stabilisation::hourglass_control) setup.hourglass = HourglassParameters{};
  for (const auto& x : setup.positions) {
    const int parity = (static_cast<int>(x.x() / dx) + static_cast<int>(x.y() / dx)) % 2;
    setup.initial_velocity.push_back(Vec<2>(0.0, parity ? 0.01 : -0.01));
  }
  SolidSystem<2> system;
  auto& body = system.add_body(std::move(setup));
  system.initialise();
  const BodyEnergy start = body.energy();
  const double initial = start.kinetic + start.stored;
  // 0.2 s: a free checkerboard particle drifts 2 mm = 0.2 dx in that time.
  while (system.time() < 0.2) system.step(system.propose_step().limit.step);
  const BodyEnergy e = body.energy();
  return {hourglass_error(body), (e.kinetic + e.stored) / initial};
}

TEST(Stabilisation, HourglassControlBoundsTheCheckerboardModeThatDampingCannotSee) {
  const ModeRun none = run_checkerboard(Stabilisation::none);
  const ModeRun damped = run_checkerboard(Stabilisation::damping);
  const ModeRun controlled = run_checkerboard(Stabilisation::hourglass_control);
  std::printf(
      "checkerboard after 0.2 s: hourglass error / dx  none %.4f  damping %.4f  "
      "hourglass_control %.4f; energy left  none %.3f  damping %.3f  control %.3f\n",
      none.error_end, damped.error_end, controlled.error_end, none.energy_end, damped.energy_end,
      controlled.energy_end);
  // Measured: none 0.0078, damping 0.0071, hourglass_control 0.0003 (dx). The mode is not
  // exactly zero-energy here (it rings, energy conserved), but F explains almost none of it.
  // Hourglass control suppresses it more than tenfold (measured 26x).
  EXPECT_LT(controlled.error_end, 0.1 * none.error_end);
  // The Kelvin-Voigt damping works through the same SPH velocity gradient as Eq. 13, so it
  // leaves most of this mode in place (measured -9 %): it damps what F sees, which is why it
  // does not touch the bending mode either (test_oscillating_plate.cpp).
  EXPECT_GT(damped.error_end, 0.5 * none.error_end);
  // Undamped and uncontrolled, the energy of the ringing mode is conserved.
  EXPECT_NEAR(none.energy_end, 1.0, 0.01);
}

}  // namespace
}  // namespace solid
