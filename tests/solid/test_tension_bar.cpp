// A notched bar pulled past its failure strain separates into two pieces that stay separated
// (tests/solid/scenes/tension_bar.yaml): fracture (Eqs. 23-24), chain irreversibility and
// fragment contact working together in a run.
#include <gtest/gtest.h>

#include <cstdio>
#include <numeric>

#include "scene_run_helpers.hpp"
#include "solid_solver/fragments.hpp"
#include "solid_solver/solid_scene.hpp"
#include "solid_solver/solid_system.hpp"
#include "sph/scene_node.hpp"

namespace solid {
namespace {

std::vector<int> components(const SolidBody<2>& body) {
  return fragment_labels<2>(body);
}

// Smallest distance between the particles of two components.
double gap(const SolidBody<2>& body, const std::vector<int>& label, int a, int b) {
  double smallest = 1e30;
  for (std::size_t i = 0; i < body.size(); ++i)
    for (std::size_t j = 0; j < body.size(); ++j)
      if (label[i] == a && label[j] == b)
        smallest = std::min(smallest, (body.position()[i] - body.position()[j]).norm());
  return smallest;
}

TEST(TensionBar, SeparatesIntoTwoPiecesThatStaySeparated) {
  const auto document =
      sph::SceneDocument::load(testing::config("tests/solid/scenes/tension_bar.yaml"));
  SolidScene<2> scene = read_solid_scene<2>(document.root());
  document.check_all_consumed();
  const double dx = scene.spacing;
  SolidSystem<2> system;
  for (auto& setup : scene.bodies) system.add_body(std::move(setup));
  if (scene.contact) system.enable_contact(*scene.contact);
  system.initialise();
  SolidBody<2>& bar = *system.bodies()[0];
  const auto& clamp = bar.constraints()[0].particles;
  const auto& pull = bar.constraints()[1].particles;

  double break_time = -1.0, gap_after_break = 0.0;
  std::size_t broken_at_break = 0;
  while (system.time() < scene.end_time) {
    system.step(system.propose_step().limit.step);
    if (break_time < 0.0 && system.steps() % 50 == 0) {
      const auto label = components(bar);
      if (label[clamp.front()] != label[pull.front()]) {
        break_time = system.time();
        broken_at_break = bar.fracture()->counts().broken;
        gap_after_break = gap(bar, label, label[clamp.front()], label[pull.front()]);
      }
    }
    ASSERT_TRUE(bar.all_finite()) << "t = " << system.time();
  }
  ASSERT_GT(break_time, 0.0) << "the bar never separated";
  const auto label = components(bar);
  const int left = label[clamp.front()], right = label[pull.front()];
  // Still two pieces at the end; every clamped particle on one side, every pulled one on the
  // other (no particle "teleports" across through a chain).
  EXPECT_NE(left, right);
  for (auto i : clamp) EXPECT_EQ(label[i], left);
  for (auto i : pull) EXPECT_EQ(label[i], right);
  // Counted pieces: the two halves hold nearly all particles; the rest are the isolated
  // particles of the crack band itself.
  std::vector<int> sizes(*std::max_element(label.begin(), label.end()) + 1, 0);
  for (int l : label) ++sizes[l];
  const double halves = sizes[left] + sizes[right];
  EXPECT_GT(halves / bar.size(), 0.95);
  EXPECT_EQ(count_fragments<2>(bar).fragments, 2u);
  // Separated, and the gap opened further: the pulled half moved on at 0.2 m/s.
  const double final_gap = gap(bar, label, left, right);
  std::printf(
      "tension bar: separated at t = %.4f s with %zu broken chains; gap %.2f dx then, "
      "%.2f dx at t = %.3f s; pieces %d + %d of %zu particles\n",
      break_time, broken_at_break, gap_after_break / dx, final_gap / dx, system.time(), sizes[left],
      sizes[right], bar.size());
  EXPECT_GT(final_gap, 4.0 * dx);
  EXPECT_GT(final_gap, gap_after_break);
  // Irreversibility in a run: no chain was restored after the break.
  EXPECT_GE(bar.fracture()->counts().broken, broken_at_break);
}

}  // namespace
}  // namespace solid
