// Dam break on a dry floor against Martin & Moyce (1952), at a resolution CI affords.
#include <gtest/gtest.h>

#include <cmath>

#include "support/run_solver.hpp"

namespace {

using namespace fsi_test;

struct ReferencePoint {
  double T, Z;
};

std::vector<ReferencePoint> martin_moyce_in_window(double t_min, double t_max) {
  std::vector<ReferencePoint> points;
  std::ifstream in(std::filesystem::path(FSI_SOURCE_DIR) / "reference" /
                   "dambreak_front_martin_moyce_1952.csv");
  std::string line;
  std::getline(in, line);
  while (std::getline(in, line)) {
    double T = 0, Z = 0;
    if (std::sscanf(line.c_str(), "%lf,%lf", &T, &Z) == 2 && T >= t_min && T <= t_max)
      points.push_back({T, Z});
  }
  return points;
}

// dx = 5 mm (1,682 particles, 2 s of CPU). T = t sqrt(2 g / a), Z = x / a with a = 0.146 m.
//
// Tolerance. The comparison window 1 <= T <= 2.5 is the one in which the experiment is still a
// clean surge (reference README). Inviscid SPH runs ahead of Martin & Moyce, whose gate took
// time to lift: the error is largest at T = 1.2 (13-15 % at this resolution, 15-17 % at
// dx = 2.5 mm) and falls below 8 % by T = 2.3, a time lag, not a wrong front speed. The test
// therefore asserts (1) the mean relative error over the window's five points within 10 %,
// (2) every point within 20 %, so that a wrong speed (a slope error) fails even where the lag
// is small, and (3) the front runs ahead of the experiment, never behind it, at every point.
TEST(DamBreakValidation, SurgeFrontAgreesWithMartinMoyce) {
  TempDir out("dambreak");
  const auto run = run_scene("fluid_solver", config("dambreak.yaml"), out.path(),
                             {"resolution.dx=0.005", "time.end=0.25", "time.output_interval=0.25"});
  ASSERT_EQ(run.exit_code, 0) << run.output;
  const auto front = read_csv(out.path() / "probes" / "front.csv");
  const double a = 0.146;
  const double time_scale = std::sqrt(2.0 * 9.81 / a);
  std::vector<double> T, Z;
  for (std::size_t k = 0; k < front.at("t").size(); ++k) {
    T.push_back(front.at("t")[k] * time_scale);
    Z.push_back(front.at("x")[k] / a);
  }
  const auto reference = martin_moyce_in_window(1.0, 2.5);
  ASSERT_GE(reference.size(), 4u);
  double sum = 0.0;
  for (const auto& point : reference) {
    const double z = interpolate(T, Z, point.T);
    const double error = (z - point.Z) / point.Z;
    std::printf("  T = %.3f: Z = %.3f, Martin & Moyce %.3f, error %+.1f %%\n", point.T, z, point.Z,
                100 * error);
    EXPECT_LT(std::abs(error), 0.20) << "at T = " << point.T;
    EXPECT_GT(error, 0.0) << "front behind the experiment at T = " << point.T;
    sum += std::abs(error);
  }
  EXPECT_LT(sum / reference.size(), 0.10);
}

}  // namespace
