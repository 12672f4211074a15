// Bad inlets, outlets and flow probes: refused with file:line:column, exit code 2, nothing run.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "support/run_solver.hpp"
#include "support/scene_rejection.hpp"

namespace {

using namespace fsi_test;

struct BadOpenScene {
  std::string name;
  std::string replace;  // text of configs/channel_poiseuille.yaml to replace
  std::string with;
  std::string expected;  // must appear in the message
};

class OpenBoundaryErrorTest : public ::testing::TestWithParam<BadOpenScene> {};

TEST_P(OpenBoundaryErrorTest, IsRejectedWithLocationAndExitCode2) {
  const BadOpenScene& bad = GetParam();
  std::ifstream in(config("channel_poiseuille.yaml"));
  std::stringstream buffer;
  buffer << in.rdbuf();
  expect_edited_fluid_scene_rejected(buffer.str(), bad.replace, bad.with, bad.expected);
}

INSTANTIATE_TEST_SUITE_P(
    OpenBoundaries, OpenBoundaryErrorTest,
    ::testing::Values(
        BadOpenScene{"unknown_inlet_key", "    direction: [1, 0]\n    velocity:",
                     "    direction: [1, 0]\n    speed: 1\n    velocity:", "unknown key 'speed'"},
        BadOpenScene{"oblique_direction",
                     "    direction: [1, 0]\n    velocity:", "    direction: [1, 1]\n    velocity:",
                     "direction: expected a coordinate axis"},
        BadOpenScene{"length_not_whole_spacings", "lower: [-0.25, 0.0]\n    upper: [0.0, 1.0]",
                     "lower: [-0.23, 0.0]\n    upper: [0.0, 1.0]",
                     "is not a whole number of particle spacings"},
        BadOpenScene{"shorter_than_support", "lower: [1.75, 0.0]", "lower: [1.95, 0.0]",
                     "shorter than the kernel support"},
        BadOpenScene{"bad_formula", "4*y*(1-y)*min(t/0.5, 1)", "4*y*(1-y*min(t/0.5, 1)",
                     "scene.yaml:30:"},
        BadOpenScene{"unknown_variable", "4*y*(1-y)*min(t/0.5, 1)", "4*w*(1-y)", "scene.yaml:30:"},
        BadOpenScene{"one_velocity_formula",
                     "      - 0\noutlets:", "outlets:", "velocity: expected 2 formulas"},
        BadOpenScene{"missing_outlet_pressure", "    pressure: 0\n", "",
                     "missing required key 'pressure'"},
        BadOpenScene{"outlet_at_domain_end", "upper: [2.5, 1.3]", "upper: [2.05, 1.3]",
                     "past the outlet's downstream face"},
        BadOpenScene{"outside_domain", "lower: [-0.25, 0.0]\n    upper: [0.0, 1.0]",
                     "lower: [-0.25, 0.0]\n    upper: [0.0, 1.4]",
                     "buffer reaches outside the domain"},
        BadOpenScene{"non_reflecting_without_time", "    pressure: 0\n",
                     "    pressure: 0\n    non_reflecting: {}\n",
                     "missing required key 'relaxation_time'"},
        BadOpenScene{"non_reflecting_negative_time", "    pressure: 0\n",
                     "    pressure: 0\n    non_reflecting: {relaxation_time: -1}\n",
                     "relaxation_time"},
        BadOpenScene{
            "non_reflecting_unknown_key", "    direction: [1, 0]\n    velocity:",
            "    direction: [1, 0]\n    non_reflecting: {relaxation_time: 1, sigma: 0.25}\n"
            "    velocity:",
            "unknown key 'sigma'"},
        BadOpenScene{"force_probe_unknown_wall", "  - name: mass\n    type: mass",
                     "  - name: drag\n    type: force_coefficients\n    wall: cylinder\n"
                     "    reference_length: 0.1\n    reference_speed: 0.2",
                     "no wall named 'cylinder'"}),
    [](const auto& info) { return info.param.name; });

}  // namespace
