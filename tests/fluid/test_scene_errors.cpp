// Bad scenes: a clear message naming file, line, column and key, exit code 2, nothing run.
#include <gtest/gtest.h>

#include <fstream>

#include "support/run_solver.hpp"
#include "support/scene_rejection.hpp"

namespace {

using namespace fsi_test;

const char* const valid_scene = R"(scene: tiny
dimension: 2
time: {end: 0.01, output_interval: 0.01}
resolution: {dx: 0.02}
domain: {lower: [-0.1, -0.1], upper: [0.5, 0.5]}
fluids:
  - name: water
    shape: {box: {lower: [0.0, 0.0], upper: [0.1, 0.1]}}
    density: 1000.0
    max_speed: 1.0
    effects:
      gravity: {g: [0.0, -9.81]}
walls:
  - name: floor
    shape: {box: {lower: [-0.06, -0.06], upper: [0.3, 0.0]}}
)";

struct BadScene {
  std::string name;
  std::string replace;  // text of valid_scene to replace
  std::string with;
  std::string expected;  // must appear in the message
};

class SceneErrorTest : public ::testing::TestWithParam<BadScene> {};

TEST_P(SceneErrorTest, IsRejectedWithLocationAndExitCode2) {
  const BadScene& bad = GetParam();
  expect_edited_fluid_scene_rejected(valid_scene, bad.replace, bad.with, bad.expected);
}

INSTANTIATE_TEST_SUITE_P(
    FluidScenes, SceneErrorTest,
    ::testing::Values(
        BadScene{"unknown_key", "walls:", "wals:", "scene.yaml:13:1: wals: unknown key 'wals'"},
        BadScene{"misspelt_required_key", "density: 1000.0", "densty: 1000.0",
                 "missing required key 'density' (is 'densty' a misspelling of it?)"},
        BadScene{"wrong_type", "density: 1000.0", "density: heavy",
                 "scene.yaml:9:14: fluids[0].density"},
        BadScene{"out_of_range", "dx: 0.02", "dx: -0.02", "resolution.dx"},
        BadScene{"missing_key", "    max_speed: 1.0\n", "", "max_speed"},
        BadScene{"unknown_effect", "gravity: {g", "gravty: {g", "unknown fluid effect 'gravty'"},
        BadScene{"wrong_vector_length", "g: [0.0, -9.81]", "g: [-9.81]", "expected 2 numbers"},
        BadScene{"outside_domain", "upper: [0.1, 0.1]", "upper: [0.1, 0.9]",
                 "reaches outside the domain"},
        BadScene{"overlapping_bodies", "upper: [0.3, 0.0]", "upper: [0.3, 0.05]",
                 "overlaps body 'floor'"},
        BadScene{"yaml_syntax", "fluids:\n", "fluids: [\n", "scene.yaml:"},
        BadScene{"wall_tension_with_free_surface", "    effects:\n",
                 "    wall_tension: true\n    effects:\n      free_surface: {}\n",
                 "fluids[0].wall_tension"}),
    [](const auto& info) { return info.param.name; });

TEST(SceneErrors, BadOverrideNamesTheSetText) {
  TempDir dir("bad_set");
  const auto scene = dir.path() / "scene.yaml";
  std::ofstream(scene) << valid_scene;
  const auto result =
      run_scene("fluid_solver", scene.string(), dir.path() / "out", {"resolution.dx=-1"});
  EXPECT_EQ(result.exit_code, 2);
  EXPECT_NE(result.output.find("--set resolution.dx=-1"), std::string::npos) << result.output;
}

TEST(SceneErrors, MissingSceneFileIsAnInputError) {
  const auto result =
      run_command(binary("fluid_solver") + " --scene /nonexistent/scene.yaml --out /tmp/x");
  EXPECT_EQ(result.exit_code, 2);
  EXPECT_NE(result.output.find("/nonexistent/scene.yaml"), std::string::npos) << result.output;
}

TEST(SceneErrors, ValidSceneRuns) {
  TempDir dir("valid");
  const auto scene = dir.path() / "scene.yaml";
  std::ofstream(scene) << valid_scene;
  const auto result = run_scene("fluid_solver", scene.string(), dir.path() / "out", {});
  EXPECT_EQ(result.exit_code, 0) << result.output;
  EXPECT_TRUE(std::filesystem::exists(dir.path() / "out" / "summary.json"));
}

}  // namespace
