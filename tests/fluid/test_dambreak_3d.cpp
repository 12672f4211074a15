// The 3D dam break runs with the code of the 2D one (dimension is a template parameter) and
// its front moves like the 2D front: at t = 0.1 s the two agree within the coarse resolution.
#include <gtest/gtest.h>

#include <cmath>

#include "support/run_solver.hpp"

namespace {

using namespace fsi_test;

// dx = 2 cm in 3D (about 800 water particles), 0.1 s: Z = x/a of the front against the 2D run
// at the same dx. The tank's side walls (y) are free-slip like its floor, so the flow is nearly
// two-dimensional; a 3D kernel normalisation or a missing axis in the neighbour search would
// move the front by tens of percent, the resolution by a few.
TEST(DamBreak3D, RunsAndItsFrontFollowsThe2DFront) {
  TempDir out3("dambreak3d"), out2("dambreak2d");
  const std::vector<std::string> sets = {"resolution.dx=0.02", "time.end=0.1",
                                         "time.output_interval=0.1"};
  const auto run3 = run_scene("fluid_solver", config("dambreak_3d.yaml"), out3.path(), sets);
  ASSERT_EQ(run3.exit_code, 0) << run3.output;
  const auto run2 = run_scene("fluid_solver", config("dambreak.yaml"), out2.path(), sets);
  ASSERT_EQ(run2.exit_code, 0) << run2.output;
  const double x3 = read_csv(out3.path() / "probes" / "front.csv").at("x").back();
  const double x2 = read_csv(out2.path() / "probes" / "front.csv").at("x").back();
  std::printf("  front at 0.1 s: 3D %.4f m, 2D %.4f m\n", x3, x2);
  EXPECT_GT(x3, 0.16);  // it moved beyond the initial column (0.14-0.15 m at this dx)
  EXPECT_NEAR(x3 / x2, 1.0, 0.1);
}

}  // namespace
