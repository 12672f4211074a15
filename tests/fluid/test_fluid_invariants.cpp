// Symmetry and reproducibility of the fluid solver.
#include <gtest/gtest.h>

#include <cmath>

#include "support/run_solver.hpp"

namespace {

using namespace fsi_test;

// A column in the middle of a tank collapses to both sides. Mirror symmetry holds exactly in
// exact arithmetic; in floating point the pair sums run in different orders on the two sides,
// and the round-off grows (the free-surface density clamp is not smooth) from 1e-17 m to about
// 1e-5 m by t = 0.1 s. A one-sided error (a wall, a pair term or a sort that favours one side)
// shows at the scale of the particle spacing at once, so 1e-3 dx over the first 0.1 s separates
// the two by two orders of magnitude.
TEST(FluidInvariants, SymmetricSceneStaysSymmetric) {
  TempDir out("symmetry");
  const auto run =
      run_scene("fluid_solver", config("symmetric_collapse.yaml"), out.path(), {"time.end=0.1"});
  ASSERT_EQ(run.exit_code, 0) << run.output;
  const auto right = read_csv(out.path() / "probes" / "right_front.csv");
  const auto left = read_csv(out.path() / "probes" / "left_front.csv");
  const double dx = 0.01, centre = 0.3;
  ASSERT_EQ(right.at("t").size(), left.at("t").size());
  for (std::size_t k = 0; k < right.at("t").size(); ++k) {
    const double mismatch = (right.at("x")[k] - centre) - (centre - left.at("x")[k]);
    EXPECT_LT(std::abs(mismatch), 1e-3 * dx) << "at t = " << right.at("t")[k];
  }
  EXPECT_GT(right.at("x").back() - right.at("x").front(), 5 * dx);  // the fronts did move
}

// Same build, same scene: bit-identical output, with the same and with a different thread count
// (each particle sums its own pairs in a fixed order, and the neighbour lists are built in
// fixed blocks, so no result depends on scheduling).
TEST(FluidInvariants, RunsAreBitIdenticalAcrossRunsAndThreadCounts) {
  TempDir a("repro_a"), b("repro_b"), c("repro_c");
  const std::vector<std::string> sets = {"resolution.dx=0.01", "time.end=0.15",
                                         "time.output_interval=0.05"};
  ASSERT_EQ(run_scene("fluid_solver", config("dambreak.yaml"), a.path(), sets, 2).exit_code, 0);
  ASSERT_EQ(run_scene("fluid_solver", config("dambreak.yaml"), b.path(), sets, 2).exit_code, 0);
  ASSERT_EQ(run_scene("fluid_solver", config("dambreak.yaml"), c.path(), sets, 1).exit_code, 0);
  for (const char* file :
       {"probes/front.csv", "probes/floor_pressure.csv", "vtk/water_00003.vtp"}) {
    const std::string first = read_text(a.path() / file);
    ASSERT_FALSE(first.empty()) << file;
    EXPECT_EQ(first, read_text(b.path() / file)) << file << " differs between two runs";
    EXPECT_EQ(first, read_text(c.path() / file)) << file << " differs between 1 and 2 threads";
  }
}

}  // namespace
