// The coupling's energy account on the seed's elastic baffle (configs/dambreak_elastic_baffle
// .yaml at dx = 5 mm, to 0.45 s, `subcycled`, the default interface kinematics): the energy the
// coupling creates stays a small fraction of the work it exchanges, and the solid holds no more
// energy than the loads put into it (support/coupled_energy.hpp states both accounts).
#include <gtest/gtest.h>

#include <cstdio>

#include "support/coupled_energy.hpp"
#include "support/run_solver.hpp"

namespace {

using namespace fsi_test;

// Measured with the default (`previous_mean`, zero acceleration, the interface damping of
// solid_solver/solid_coupled_run_damping.hpp, whose work is part of the account): the work
// exchanged (largest cumulative work on the baffle) 1.267 J/m; the coupling's cumulative created
// energy at most 7.2e-3 J/m (0.57 %), +2.5e-3 J/m at the end; the solid's energy above the work
// put in at most 8.3e-4 J/m (0.07 %). Without the damping: 1.247, 0.0139 (1.1 %), +9.0e-4 and
// 1.9e-3 J/m (0.15 %). The bound 2 % is the stability suite's (justified there: first-order
// error ~ window / load rise time ~ 0.6 %); to 0.5 s the earlier `predicted` default created
// 3.67 J/m here (251 % of the 1.46 J/m exchanged in that run), `start` 0.139 J/m (11 %), so the
// test tells the choices apart. The solid's balance: 1 %, the integrator's tolerance (stability
// suite). ~10 s.
TEST(CouplingEnergy, ElasticBaffleCreatesLittleEnergyWithTheDefaultKinematics) {
  TempDir out("coupled_energy");
  const std::string cmd = binary("fsi") + " run " + config("dambreak_elastic_baffle.yaml") +
                          " --out " + out.path().string() +
                          " --quiet --no-plots --set resolution.dx=0.005 --set time.end=0.45"
                          " --set time.output_interval=0.45 --set coupling.scheme=subcycled"
                          " --set 'probes=[{name: energy, type: energy, solver: solid}]'";
  const auto result = run_command(cmd);
  ASSERT_EQ(result.exit_code, 0) << result.output;
  const CoupledEnergy e = coupled_energy(out.path() / "solid");
  std::printf(
      "  work exchanged %.4f J/m, coupling energy created at most %.2e J/m (%.2f %%), at the "
      "end %.2e J/m; solid energy above the work put in at most %.2e J/m (%.3f %%)\n",
      e.peak_work_in, e.max_created, 100 * e.max_created / e.peak_work_in, e.created, e.max_excess,
      100 * e.max_excess / e.peak_work_in);
  ASSERT_GT(e.peak_work_in, 0.1);  // the baffle was loaded (1.25 J/m)
  EXPECT_LT(e.max_created, 0.02 * e.peak_work_in);
  EXPECT_LT(std::abs(e.created), 0.02 * e.peak_work_in);
  EXPECT_LT(e.max_excess, 0.01 * e.peak_work_in);
}

}  // namespace
