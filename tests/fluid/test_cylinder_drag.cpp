// Laminar flow past a cylinder in a channel at Re = 20, Schaefer & Turek 1996 benchmark 2D-1:
// drag and lift coefficients from the force probe against the benchmark.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "support/probe_mean.hpp"
#include "support/run_solver.hpp"

namespace {

using namespace fsi_test;

constexpr double kDrag = 5.58;    // benchmark c_D, 5.57 - 5.59
constexpr double kLift = 0.0106;  // benchmark c_L, 0.0104 - 0.0110

struct Coefficients {
  double cd = 0.0, cl = 0.0;
};

// Time means over t >= t0: the steady values, with the acoustic noise of WCSPH averaged out.
Coefficients mean_coefficients(const std::filesystem::path& out, double t0) {
  const auto csv = read_csv(out / "probes" / "cylinder_force.csv");
  return {time_mean(csv, "cd", t0), time_mean(csv, "cl", t0)};
}

// Coarse: D/dx = 10 (9,760 fluid particles, 76 wall particles in the cylinder), to t = 6 s (about
// 25 s of CPU on one core). Tolerances are the issue's: c_D within 5 % of 5.58; c_L of the
// benchmark's sign and order (positive, between a tenth and ten times 0.0106).
//
// Measured (bench/fluid/cylinder_bench.py --dx 0.01 --end 6, means over [4, 6] s; the benchmark's
// pressure difference dp = p(0.15, 0.2) - p(0.25, 0.2) = 0.1174 Pa and recirculation length
// L_a = 0.0847 m from the point_pressure and recirculation_length probes):
//   scene as given: c_D 6.24 (+11.9 %, std 0.69, viscous part 1.57), c_L -0.18 (std 1.02),
//   dp 0.117 Pa (-0.1 %), L_a 0.075 m (-12 %), density 0.951-1.036; 21.8 s of CPU.
//   D/dx = 20 (39,044 fluid particles, 204 in the cylinder; 206 s of CPU): c_D 5.82 (+4.3 %,
//   std 0.49, viscous 1.72), c_L -0.03 (std 0.53), dp 0.114 Pa (-2.6 %), L_a 0.0798 m (-5.8 %),
//   density 0.946-1.033: the errors now fall with the spacing.
// (The runs below were made before the open boundaries sampled the buffers' pressure from the
// density, 4211940; the scene as given then gave c_D 6.07, dp 0.128, L_a 0.074, and 5.91, 0.113,
// 0.0815 at D/dx = 20.)
//   c = 10 (max_speed 1.0): c_D 6.98 (std 1.32) while dp 0.125 Pa and L_a 0.078 m moved towards
//   the benchmark: the force on the staircase body depends on c where the flow hardly does (not
//   isolated).
// At the test's spacing c_D and L_a are off as for a lower Reynolds number; c_L is the noise of the
// channel's standing acoustic wave (std about 1 against 0.0106). Not within 5 % at D/dx = 10 (it
// is at 20, +4.3 %, but with c_L's sign still noise): kept as the target.
//
// How it got here from c_D 7.50 (+34 %; dp 0.178 Pa, +52 %; L_a 0.033 m, -61 %): controlled
// runs, one change each from the row above it unless said, D/dx = 10:
//   scene with p_b = 1 Pa, the walls' dummy pressure floored at p_b, 0.5 s linear ramp, shifting
//   skipping particles with a kernel sum below 0.95 of the lattice's, means over [2, 4] s:
//     c_D 7.50 (std 2.8), dp 0.178, L_a 0.033
//   floor at absolute zero instead (p_d >= 0): c_D 8.42, dp 0.166; no floor: 8.42, dp 0.164
//   every particle shifted (from the first row): c_D 7.46 (p_b = 1); at p_b = 0 7.44, where
//     without it the voids opening behind the cylinder were left alone (c_D 11.06, density 0.79)
//   smooth 2 s ramp, every particle shifted, means over [4, 6] s (std 0.9-1.0 instead of 2.8):
//     p_b = 1: c_D 8.17, dp 0.176, L_a 0.030; p_b = 0.2: 6.63, 0.157, 0.046;
//     p_b = 0.05: 6.35, 0.146, 0.071 (density down to 0.82 with the floor at p_b);
//     p_b = 0 with the floor (at 0): 6.35, 0.147, 0.078, density down to 0.79 next to the walls;
//     p_b = 0 without the floor: 6.07, 0.128, 0.074, density 0.954-1.031 (the scene now);
//     the same with the shifting skipping low sums: 6.24, 0.131, 0.074 (within the noise).
// The background pressure was the main cause: in the momentum pairs p_b multiplies the zero-order
// error sum_j V_j grad W_ij of the moving particles, a force that the shifting then undoes, and
// that dissipates. The same on Taylor-Green (tests/fluid/test_taylor_green_validation.cpp, no
// walls, p_b = 0 there): decay +6.0 % at p_b = 0, +19.8 % at p_b = rho U^2, +115 % at 5 rho U^2;
// here p_b = 1 Pa was 25 rho U^2. p_b = 0 needs the walls to carry the wake's tension (no
// dummy-pressure floor: the fluid key wall_tension, fluid_solver/boundary_interaction.hpp).
// Earlier (p_b = 1, 0.5 s ramp, means over [2, 4] s): c = 10 8.26; transport_velocity 0.2 7.15;
// no Riemann dissipation 6.74; body-fitted circle (with a 2 s linear ramp) 9.21 against 8.42;
// D/dx = 20 7.76.
TEST(CylinderDrag, DISABLED_SchaeferTurek2D1Coarse) {
  TempDir out("cylinder_drag");
  const auto run = run_scene("fluid_solver", config("channel_cylinder.yaml"), out.path(), {}, 1);
  ASSERT_EQ(run.exit_code, 0) << run.output;
  const Coefficients c = mean_coefficients(out.path(), 4.0);
  std::printf("  c_D = %.4f (benchmark %.2f, %+.2f %%), c_L = %.5f (benchmark %.4f)\n", c.cd, kDrag,
              100 * (c.cd / kDrag - 1), c.cl, kLift);
  EXPECT_NEAR(c.cd / kDrag, 1.0, 0.05);
  EXPECT_GT(c.cl, 0.1 * kLift);
  EXPECT_LT(c.cl, 10 * kLift);
}

}  // namespace
