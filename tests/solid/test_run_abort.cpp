// A run that fails at run time (here a body flung out of its domain) ends with status
// "aborted", the reason in summary.json, exit code 1, and the files written so far kept.
#include <gtest/gtest.h>

#include <fstream>

#include "scene_run_helpers.hpp"

namespace solid {
namespace {

TEST(RunAbort, ParticleLeavingTheDomainAbortsWithReasonAndKeepsOutput) {
  const auto dir = testing::run_directory("run_abort");
  std::filesystem::create_directories(dir);
  const auto scene = dir / "flung.yaml";
  std::ofstream(scene) << R"(scene: flung
dimension: 2
time: {end: 1.0, output_interval: 0.01, probe_interval: 0.001}
resolution: {dx: 0.01}
domain: {lower: [-0.1, -0.1], upper: [0.3, 0.2]}
solids:
  - name: block
    shape: {box: {lower: [0, 0], upper: [0.1, 0.05]}}
    material: {model: linear_elastic, density: 1000, youngs_modulus: 1.0e6, poisson_ratio: 0.3}
    initial_velocity: {x: "10", y: "0"}
probes:
  - {name: centre, type: displacement, body: block, point: [0.05, 0.025]}
)";
  const auto out = dir / "out";
  EXPECT_EQ(testing::run_scene(scene.string(), out, {}), 1);
  const auto summary = testing::read_summary(out);
  EXPECT_EQ(summary["status"], "aborted");
  EXPECT_NE(summary["abort_reason"].get<std::string>().find("left the domain"), std::string::npos);
  // The block moves 0.2 m (from x <= 0.1 to past 0.3) in 0.02 s: the abort comes then, not at
  // the end time, and what was written up to it is still there.
  EXPECT_LT(summary["end_time"].get<double>(), 0.03);
  EXPECT_TRUE(std::filesystem::exists(out / "block.pvd"));
  const auto centre = testing::read_csv(out / "probes" / "centre.csv");
  EXPECT_GT(centre.at("t").size(), 10u);
  EXPECT_NEAR(centre.at("ux")[10], 10.0 * centre.at("t")[10], 1e-9);
}

}  // namespace
}  // namespace solid
