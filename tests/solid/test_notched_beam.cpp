// The notched beams (configs/notched_beam_scheme1..4.yaml) at a coarse lattice: within each
// notch type the deflection grows with the impact speed, the energy the beam and projectile
// dissipate never exceeds the projectile's initial kinetic energy, and the run's energy
// balance closes.
#include <gtest/gtest.h>

#include <cstdio>

#include "scene_run_helpers.hpp"

namespace solid {
namespace {

struct BeamOutcome {
  double peak_deflection = 0.0;  // largest downward mid-span displacement [m]
  double initial_kinetic = 0.0;  // [J/m]
  double dissipated = 0.0;       // plastic + damping + fracture at the end [J/m]
  double worst_balance_error = 0.0;
  double broken_chains = 0.0;
  double max_plastic_strain = 0.0;
  double fragments = 0.0;
};

// dx = 0.635 mm (10 particles through the thickness, 4,450 particles, against 0.423 mm and
// ~13,000 in the seed) and 0.8 ms (the mid-span deflection peaks at 0.4-0.6 ms and the
// projectile rebounds): ~10 s per scheme on 2 cores.
BeamOutcome run_scheme(int scheme) {
  const auto out = testing::run_directory("notched_beam_" + std::to_string(scheme));
  const std::string scene = "notched_beam_scheme" + std::to_string(scheme) + ".yaml";
  EXPECT_EQ(testing::run_scene(scene, out,
                               {"resolution.dx=0.000635", "time.end=0.0008",
                                "time.output_interval=0.0004", "time.probe_interval=0.00001"}),
            0);
  BeamOutcome outcome;
  const auto midspan = testing::read_csv(out / "probes" / "midspan.csv");
  for (double uy : midspan.at("uy"))
    outcome.peak_deflection = std::max(outcome.peak_deflection, -uy);
  const auto energy = testing::read_csv(out / "probes" / "energy.csv");
  outcome.initial_kinetic = energy.at("kinetic").front();
  outcome.dissipated =
      energy.at("plastic").back() + energy.at("damping").back() + energy.at("fracture").back();
  for (double balance : energy.at("balance"))
    outcome.worst_balance_error =
        std::max(outcome.worst_balance_error,
                 std::abs(balance - outcome.initial_kinetic) / outcome.initial_kinetic);
  const auto summary = testing::read_summary(out);
  EXPECT_EQ(summary["status"], "completed");
  outcome.broken_chains = summary["chains"]["beam"]["broken"].get<double>();
  outcome.max_plastic_strain = summary["extremes"]["beam"]["max_effective_plastic_strain"];
  outcome.fragments = summary["chains"]["beam"]["fragments"].get<double>();
  std::printf(
      "scheme %d: peak deflection %.2f mm, max plastic strain %.3f, broken chains %.0f, "
      "fragments %.0f, dissipated %.1f of %.1f J/m, worst balance error %.2e\n",
      scheme, 1e3 * outcome.peak_deflection, outcome.max_plastic_strain, outcome.broken_chains,
      outcome.fragments, outcome.dissipated, outcome.initial_kinetic, outcome.worst_balance_error);
  return outcome;
}

TEST(NotchedBeam, DeflectionGrowsWithSpeedAndDissipationIsBoundedByImpactEnergy) {
  BeamOutcome outcome[5];
  for (int scheme = 1; scheme <= 4; ++scheme) outcome[scheme] = run_scheme(scheme);
  // Notch I: 14.2 then 18.2 m/s; notch II: 19.2 then 27.1 m/s.
  EXPECT_GT(outcome[2].peak_deflection, outcome[1].peak_deflection);
  EXPECT_GT(outcome[4].peak_deflection, outcome[3].peak_deflection);
  for (int scheme = 1; scheme <= 4; ++scheme) {
    EXPECT_GT(outcome[scheme].dissipated, 0.0);
    EXPECT_LE(outcome[scheme].dissipated, outcome[scheme].initial_kinetic) << scheme;
    // Kinetic + stored + contact + dissipated equals the impact energy up to the time
    // integration error: measured below 0.1 %, bound 1 %.
    EXPECT_LT(outcome[scheme].worst_balance_error, 0.01) << scheme;
  }
}

}  // namespace
}  // namespace solid
