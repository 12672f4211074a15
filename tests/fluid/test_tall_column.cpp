// A tall column at rest (tests/fluid/scenes/tall_column.yaml: 1.2 m of water, dx = 20 mm) must not
// ring once the settling effect stops at 0.3 s. The density re-initialisation at each advection
// step is what feeds the ringing: re-initialised by summation, the density reads the particles'
// disorder, which c^2 turns into pressure jumps at every step. The scene uses the numerics meant
// for water at rest or in slow motion, the Shepard filter with the hydrostatic reconstruction.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>
#include <utility>
#include <vector>

#include "support/run_solver.hpp"

namespace {

using namespace fsi_test;

constexpr double kRhoGH = 1000.0 * 9.81 * 1.2;  // the floor's hydrostatic pressure, Pa

struct Window {
  double mean = 0.0, sd = 0.0;  // of the floor pressure, relative to rho g H
};

Window floor_pressure(const std::map<std::string, std::vector<double>>& csv, double t0, double t1) {
  std::vector<double> p;
  for (std::size_t k = 0; k < csv.at("t").size(); ++k)
    if (csv.at("t")[k] >= t0 && csv.at("t")[k] < t1) p.push_back(csv.at("p")[k] / kRhoGH);
  Window w;
  for (double x : p) w.mean += x / p.size();
  for (double x : p) w.sd += (x - w.mean) * (x - w.mean) / p.size();
  w.sd = std::sqrt(w.sd);
  return w;
}

// Floor pressure over 0.3-0.5 / 0.5-0.75 / 0.75-1 s, SD and mean error against rho g H:
//   the scene's numerics (Shepard filter, hydrostatic reconstruction):
//     0.60 / 0.34 / 0.88 % and -0.97 / -0.91 / -1.13 %;
//   the filter without the reconstruction: 0.69 / 0.41 / 0.32 %, -1.03 / -1.10 / -1.07 %;
//   without re-initialisation: 0.68 / 0.66 / 0.52 %, -1.13 / -1.18 / -1.10 %;
//   the defaults (re-initialisation by summation): 2.13 / 4.27 / 10.33 % and
//     -2.00 / -3.28 / -3.17 %: it rings, and more the longer it runs.
// Bounds: the SD below 2 % of rho g H in every window (twice the largest measured with the
// filter; the summation exceeds it from the second window on), and the mean within 2 % (the
// hydrostatic test's bound on the boundary treatment's error).
TEST(TallColumn, RestingColumnDoesNotRingAfterSettling) {
  TempDir out("tall_column");
  const auto run =
      run_scene("fluid_solver", test_scene("fluid/scenes/tall_column.yaml"), out.path(), {});
  ASSERT_EQ(run.exit_code, 0) << run.output;
  const auto csv = read_csv(out.path() / "probes" / "floor_pressure.csv");
  for (const auto& [t0, t1] : {std::pair{0.3, 0.5}, {0.5, 0.75}, {0.75, 1.0 + 1e-9}}) {
    const Window w = floor_pressure(csv, t0, t1);
    std::printf("  %.2f-%.2f s: floor pressure SD %.2f %%, mean %+.2f %% of rho g H\n", t0, t1,
                100 * w.sd, 100 * (w.mean - 1));
    EXPECT_LT(w.sd, 0.02) << "over " << t0 << "-" << t1 << " s";
    EXPECT_NEAR(w.mean, 1.0, 0.02) << "over " << t0 << "-" << t1 << " s";
  }
}

}  // namespace
