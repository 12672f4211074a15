// hourglass_pass_bench: the hourglass pass of one step on a deformed body, one pair at a time
// (hourglass_force, the loop main had) against the blocked divisions of hourglass_row_force,
// alternating, with the smallest time of many repetitions of each (other users of the machine
// only ever add time, so the minimum is the steadiest figure on a shared machine). Checks that
// both give the same bits; times nothing else.
//
//   build/release/bin/hourglass_pass_bench                       # the oscillating plate
//   build/release/bin/hourglass_pass_bench --scene bench/solid/oscillating_beam_sphinxsys.yaml
#include <CLI/CLI.hpp>
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <string>
#include <vector>

#include "solid_solver/hourglass_control.hpp"
#include "solid_solver/solid_scene.hpp"
#include "solid_solver/solid_system.hpp"
#include "sph/kernel.hpp"
#include "sph/scene_node.hpp"

namespace {

using solid::Mat;
using solid::Vec;
using Clock = std::chrono::steady_clock;

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"hourglass_pass_bench: one pair at a time against blocked divisions"};
  std::string scene_file = "configs/oscillating_plate.yaml";
  int steps = 2000, repeat = 400;
  app.add_option("--scene", scene_file, "scene (relative to the source tree)")
      ->capture_default_str();
  app.add_option("--steps", steps, "steps run first, for a deformed state")->capture_default_str();
  app.add_option("--repeat", repeat, "passes timed per variant")->capture_default_str();
  CLI11_PARSE(app, argc, argv);

  const auto document =
      sph::SceneDocument::load(std::filesystem::path(FSI_SOURCE_DIR) / scene_file);
  solid::SolidScene<2> scene = solid::read_solid_scene<2>(document.root());
  solid::SolidSystem<2> system;
  for (auto& setup : scene.bodies) system.add_body(std::move(setup));
  system.initialise();
  for (int s = 0; s < steps; ++s) system.step(system.propose_step().limit.step);

  const solid::SolidBody<2>& body = *system.bodies()[0];
  const auto& nb = body.neighbours();
  const auto& F = body.deformation_gradient();
  const auto& x = body.position();
  const auto& V = body.volume();
  const std::size_t n = body.size();
  // The solver's scale, alpha/2 E V_i V_j W / |X|^2, with alpha = 10 and E = 2 MPa.
  const sph::Kernel<2> kernel(sph::KernelType::WendlandC2, body.smoothing_length());
  std::vector<double> scale(nb.entry_count());
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t k = nb.offsets[i]; k < nb.offsets[i + 1]; ++k) {
      const double r0 = nb.separation[k].norm();
      scale[k] = 0.5 * 10.0 * 2.0e6 * V[i] * V[nb.neighbour[k]] * kernel.value(r0) / (r0 * r0);
    }

  std::vector<Vec<2>> one(n), blocked(n);
  auto pass_one = [&] {
    for (std::size_t i = 0; i < n; ++i) {
      Vec<2> force = Vec<2>::Zero();
      for (std::size_t k = nb.offsets[i]; k < nb.offsets[i + 1]; ++k) {
        const std::size_t j = nb.neighbour[k];
        force += solid::hourglass_force<2>(F[i], F[j], nb.separation[k], x[j] - x[i], scale[k]);
      }
      one[i] = force;
    }
  };
  auto pass_blocked = [&] {
    for (std::size_t i = 0; i < n; ++i)
      blocked[i] = solid::hourglass_row_force<2>(
          nb.offsets[i], nb.offsets[i + 1], [&](std::size_t k, Vec<2>& separation, double& num) {
            const std::size_t j = nb.neighbour[k];
            separation = x[j] - x[i];
            num = solid::hourglass_numerator<2>(F[i], F[j], nb.separation[k], separation, scale[k]);
            return true;
          });
  };
  auto seconds = [](const auto& pass) {
    const auto start = Clock::now();
    pass();
    return std::chrono::duration<double>(Clock::now() - start).count();
  };
  double best_one = 1e30, best_blocked = 1e30;
  for (int r = 0; r < repeat; ++r) {
    best_one = std::min(best_one, seconds(pass_one));
    best_blocked = std::min(best_blocked, seconds(pass_blocked));
  }
  const bool same = std::memcmp(one.data(), blocked.data(), n * sizeof(Vec<2>)) == 0;
  const double entries = static_cast<double>(nb.entry_count());
  std::printf(
      "%s: %zu particles, %zu entries, smallest of %d passes each\n"
      "  one pair at a time  %8.1f us (%.2f ns per entry)\n"
      "  blocked divisions   %8.1f us (%.2f ns per entry)\n"
      "  blocked / one at a time %.3f, results %s\n",
      scene_file.c_str(), n, nb.entry_count(), repeat, 1e6 * best_one, 1e9 * best_one / entries,
      1e6 * best_blocked, 1e9 * best_blocked / entries, best_blocked / best_one,
      same ? "identical to the bit" : "DIFFER");
  return same ? 0 : 1;
}
