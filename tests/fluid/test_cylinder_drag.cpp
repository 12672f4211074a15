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
// The advection step's share (cylinder_bench.py --dx 0.01 --end 12 --average 4
// --probe-interval 0.013, 0.0065 at half the step; means over [4, 12] s, the SE of the two 4 s
// windows' means combined; one change each from the row it names):
//   before: c_D 6.51 (SE 0.05), dp 0.126, L_a 0.075; half the step with the shift's coefficient
//     halved too (the same shift per unit time) 6.36 (SE 0.06), where the fixed shift per step
//     had given 5.84 ([4, 8] s): the shifting's rate, which grew as 1/dt, made most of the step's
//     share. The first-order corrections of the shifted particles' state did not remove it
//     ([4, 8] s, default / half step): velocity v += (dr . grad) v 6.26 / 5.87, density
//     rho += dr . grad rho 6.58 / 5.70. Now the shift is in proportion to the step
//     (fluid_solver/effect_transport_velocity.cpp);
//   the continuity equation's wall term halved to the time derivative of the summation's
//     (numerics.summation_wall_rate, which the scene sets; off by default as it weakens walls in
//     impacts: fluid_solver/fluid_system.cpp, density_relaxation): c_D 5.98 (5.94 from a build
//     that differs in round-off only, the runs' spread at a fixed scene) (SE 0.04; viscous 1.58,
//     wall dissipation 0.78), c_L -0.04 (SD 0.8), dp 0.098 Pa, L_a 0.075 m, density 0.941-1.030,
//     29 s of CPU to 12 s; at half the step 6.09 (SE 0.04), dp 0.111, L_a 0.074: the step's share
//     down from -0.67 to +0.11. The scene as it is now (this build's round-off): c_D 5.94
//     (SE 0.07, +6.4 %). D/dx = 20 (--dx 0.005 --probe-interval 0.0065, 39,044 fluid
//     particles, 258 s of CPU to 12 s): c_D 5.78 (SE 0.06, +3.5 %; viscous 1.74, wall
//     dissipation 0.31), c_L -0.02 (SD 0.4), dp 0.115 Pa (-2 %), L_a 0.082 m (-3 %), density
//     0.953-1.028; before the two changes 5.94 ([4, 8] s, below).
//   the shift's coefficient 0.25 instead of 0.5: c_D 6.24 (SE 0.04), dp 0.104 (7.01 against 6.49
//     before the changes, [4, 6] s); 1.0: aborted at t = 0.40 s (density 1.61);
//   without the continuity equation's Riemann dissipation (fluid pairs): aborted at t = 0.61 s
//     (density 1.52) at the scene's step, 6.44 (SE 0.05) at half of it (against 6.09);
//   c = 10 (max_speed 1.0, the shift's coefficient 0.25 for the same rate, which scales with
//     U_ref) at the step of c = 5's half step: 5.67 (SE 0.10; SD 1.3), dp 0.092, against 6.09 at
//     c = 5: the sound speed's share is smaller than before (5.89 -> 4.83 at c = 5 -> 10), not
//     gone, and not isolated.
// The runs below were made before these two changes.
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
//   the benchmark (that run also had half the advection step and 0.05 s probes; at a fixed step,
//   probed at every step, a higher c lowers c_D: below).
// Probe times cut advection steps (fluid_run.cpp), so the runs below, unless said, sample at
// the advection step itself (--probe-interval 0.65 dx / 0.5 m/s, no cut step) and run to 8 s;
// means over [4, 8] s, two periods of the channel's quarter wave (0.5 Hz, +-0.4 in c_D's 0.5 s
// means). SE: the standard error of correlated samples (cylinder_bench.py), which a 2 s window
// underestimates (one period of that wave). One thread, CPU seconds, D/dx = 10 unless said:
//   scene as given (9,760 fluid particles, 21 s): c_D 6.49 (SE 0.15; viscous 1.58, wall pairs'
//     Riemann dissipation 0.75), c_L -0.015 (SD 1.18, SE 0.14), dp 0.120 Pa, L_a 0.078 m;
//     over [4, 6] s c_D 6.50 (SE 0.11);
//   wall pairs without Riemann dissipation (to 6 s, [4, 6] s): c_D 6.19 (SE 0.12; viscous 1.84),
//     c_L +0.09 (SD 1.07), dp 0.124, L_a 0.074;
//   the wall pairs' velocity jump along the wall normal (SPHinXsys's form; the normal from
//     sum_a V_a grad W_ia): c_D 6.28 (SE 0.07; viscous 1.85, dissipation 0.17), c_L +0.23
//     (SD 1.04), dp 0.116, L_a 0.071;
//   fluid pairs without Riemann dissipation: c_D 6.28 (SE 0.08; viscous 1.52, wall dissipation
//     0.72), c_L -0.07 (SD 0.97, SE 0.10), dp 0.123, L_a 0.086;
//   transport_velocity 0.25 instead of 0.5 ([4, 6] s): c_D 7.01 (SE 0.14), dp 0.126, L_a 0.076;
//   advection step halved (advection_cfl 0.125, [4, 6] s): c_D 5.83 (SE 0.31), L_a 0.080;
//   D/dx = 14 (18,996, 58 s): c_D 6.62 (SE 0.12; viscous 1.75, dissipation 0.54), c_L -0.04
//     (SD 0.54, SE 0.08), dp 0.130, L_a 0.084;
//   D/dx = 15 (21,788, 70 s): c_D 6.25 (SE 0.11; 1.70, 0.46), c_L -0.07 (SD 0.46, SE 0.05),
//     dp 0.127, L_a 0.074;
//   D/dx = 20 (39,044, 169 s): c_D 5.94 (SE 0.05, +6.5 %; 1.76, 0.30), c_L -0.015 (SD 0.54,
//     SE 0.05), dp 0.134, L_a 0.080.
// - c_D does not converge monotonically (D/dx = 10, 14, 15, 20: 6.49, 6.62, 6.25, 5.94): the
//   spacings are not in the asymptotic range, and a Richardson estimate, or a tolerance at
//   D/dx = 10 taken from one, has no footing. At D/dx = 15 (R/dx = 7.5) the staircase is also
//   narrower: across the flow its particles end dx/2 inside the circle (extent 0.0933 m), where
//   at R/dx = 5, 7 and 10 the extent is D (cell areas 1.019, 0.973, 1.006 of the circle at 10,
//   15, 20).
// - c at a fixed advection step: max_speed 1.0 (c = 10) also halves the advection step (its
//   reference speed is max_speed), so it is compared with advection_cfl 0.125 at c = 5 (2,462
//   steps to 8 s, probes at the step): c_D 5.89 (SE 0.19, SD 0.96) at c = 5, 5.34 (SE 0.15,
//   SD 1.28) at c = 7.07 (max_speed 0.7071, advection_cfl 0.1768), 4.83 (SE 0.40, SD 2.12) at
//   c = 10, with dp 0.117 / 0.107 / 0.116, L_a 0.080 / 0.075 / 0.075, viscous 1.56 / 1.58 /
//   1.59 and wall dissipation 0.74 / 0.76 / 0.77 unmoved: the change is in the pressure part of the
//   force alone (3.59 -> 2.47) while dp and L_a hold (not isolated; not the pressure level's
//   residue: the mean of the two dp probes rose 0.069 -> 0.089 Pa, and a uniform pressure's residue
//   on this staircase is 1.5 in c_D per Pa, c_D 9.66 against 8.16 at p_b = 1 Pa, i.e. 0.03). Split
//   by the wall particles' sector (90 degrees each, a debug build of the probe, not kept), c = 5
//   against 10: front 4.21 / 4.32, sides 1.92 / 1.71, rear -0.23 / -1.20: the change sits on
//   the rear face, in the recirculation, where the rear dp probe's pressure rose 0.011 -> 0.032
//   Pa (a rise of 0.027 Pa over the rear sector's projected 0.071 m is 0.97 in c_D). The
//   noise grows as c (SD of c_L 1.09, 1.65, 2.58): acoustic, p' = rho c u'. The step itself: 6.49
//   (SE 0.15) at the scene's step, 5.89 at half of it (c = 5). With the scene's 0.05 s probes
//   (which cut steps and sample 20 times a second) the same pairs had read 7.05 and 6.67
//   ([4, 6] s, 41 samples); the scene as given reads 6.34 (SE 0.08) over [4, 8] s with them,
//   6.49 with probes at every step. c = 10 at the scene's step
//   (advection_cfl 0.5) aborted at t = 0.94 s, density 1.55.
// - The wall pairs' dissipation (U_L - U_R = 2 (v_i - v_a) . e_ia is not zero for flow along a
//   wall) falls as dx (0.75, 0.54, 0.46, 0.30); without it the viscous part rises by 0.27 and
//   c_D falls by only 0.31: not the main excess.
// - c_L: SE 0.14 over 4 s at D/dx = 10, 0.05 at 20, against the 0.005 its sign needs: at the
//   noise's correlation time (tau 50-100 ms) about 1,000 s simulated at 20 and 3,000 at 10.
//   Spectrum over [4, 8] s (0.25 Hz bins): peaks at 5.75, 5.0, 10.0, 1.25, 2.75 Hz (D/dx =
//   10); 3.0, 7.25, 0.5, 5.0, 6.75 Hz (20). The channel's modes (velocity inlet closed, pressure
//   outlet open, L ~ 2.3 m, H = 0.41 m, c = 5 m/s): plane waves at (2n - 1) c / 4L = 0.54,
//   1.63, 2.72, 3.80, 4.89 Hz, ...; the first transverse (antisymmetric, lifting) mode at c / 2H
//   = 6.10 Hz and above, so the lift's power below 6.1 Hz is not a transverse mode. Viscosity damps
//   that mode at about (2/3) nu (pi / H)^2 = 0.04 /s, and the limiter leaves expansions without
//   Riemann dissipation: nothing in the scheme damps the channel's modes within the run.
// The test itself (the scene's 0.05 s probes, means over [4, 6] s) now reads c_D 5.78 (+3.7 %)
// and c_L +0.017, and would pass; not enabled, because c_L's sign is noise (SE 0.06 over 4 s at
// every second step, means -0.002 and -0.08 over [4, 8] and [8, 12] s) and the [4, 12] s mean of
// c_D at every second step is +6.4 % (SE 0.07): a pass on the window's luck.
// Not within 5 % at the test's spacing (now +6.4 % at D/dx = 10, +3.5 % at 20, from +16 % and
// +6.5 % before the two changes above), and c_L's sign is noise: kept as the target.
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
