// Eq. 23 damage, chain breaking and irreversibility.
#include <gtest/gtest.h>

#include "solid_solver/fracture_chains.hpp"
#include "solid_test_helpers.hpp"

namespace solid {
namespace {

TEST(ParticleDamage, StepFunctionOfEquation23) {
  const FractureParameters p{0.1, 0.1};
  EXPECT_EQ(particle_damage(0.0, p), 0.0);
  EXPECT_EQ(particle_damage(0.0999, p), 0.0);
  EXPECT_EQ(particle_damage(0.1, p), 1.0);
  EXPECT_EQ(particle_damage(0.5, p), 1.0);
}

TEST(ParticleDamage, OptionalLinearRamp) {
  const FractureParameters p{0.2, 0.1};
  EXPECT_EQ(particle_damage(0.1, p), 0.0);
  EXPECT_NEAR(particle_damage(0.15, p), 0.5, 1e-15);
  EXPECT_EQ(particle_damage(0.2, p), 1.0);
}

struct ChainFixture : ::testing::Test {
  ChainFixture() {
    positions = testing::box_lattice<2>(Vec<2>::Zero(), Vec<2>(1.0, 0.3), 0.1);
    neighbours =
        build_reference_neighbours<2>(positions, sph::Kernel<2>(sph::KernelType::WendlandC2, 0.13));
  }
  std::vector<Vec<2>> positions;
  ReferenceNeighbours<2> neighbours;
};

TEST_F(ChainFixture, DamagedParticleBreaksAllItsChainsAndTheyNeverHeal) {
  FractureChains<2> chains(neighbours, FractureParameters{0.1, 0.1});
  const std::size_t pairs = neighbours.entry_count() / 2;
  EXPECT_EQ(chains.counts().intact, pairs);

  std::vector<double> plastic(positions.size(), 0.0), damage(positions.size(), 0.0);
  const std::uint32_t victim = 15;  // an interior particle of the 10 x 3 lattice
  plastic[victim] = 0.2;
  const auto changed = chains.update(plastic, damage);
  EXPECT_EQ(damage[victim], 1.0);
  const std::size_t victim_chains = neighbours.offsets[victim + 1] - neighbours.offsets[victim];
  EXPECT_EQ(chains.counts().broken, victim_chains);
  EXPECT_EQ(chains.counts().intact, pairs - victim_chains);
  // The victim and each of its neighbours had a chain change.
  EXPECT_EQ(changed.size(), victim_chains + 1);

  // The plastic strain cannot drop in the model, but even if a field were reset the damage
  // and the chains stay: nothing heals.
  plastic[victim] = 0.0;
  EXPECT_TRUE(chains.update(plastic, damage).empty());
  EXPECT_EQ(damage[victim], 1.0);
  EXPECT_EQ(chains.counts().broken, victim_chains);
  for (std::size_t k = neighbours.offsets[victim]; k < neighbours.offsets[victim + 1]; ++k)
    EXPECT_EQ(chains.factors()[k], 0.0);
}

TEST_F(ChainFixture, PartialDamageGivesDamagedChainsThatOnlyWeaken) {
  FractureChains<2> chains(neighbours, FractureParameters{0.2, 0.1});
  std::vector<double> plastic(positions.size(), 0.0), damage(positions.size(), 0.0);
  plastic[15] = 0.15;  // D = 0.5
  chains.update(plastic, damage);
  EXPECT_EQ(chains.counts().broken, 0u);
  EXPECT_GT(chains.counts().damaged, 0u);
  const auto k = neighbours.offsets[15];
  EXPECT_NEAR(chains.factors()[k], 0.5, 1e-15);
  plastic[15] = 0.12;  // lower strain: the chain keeps its lower factor
  chains.update(plastic, damage);
  EXPECT_NEAR(chains.factors()[k], 0.5, 1e-15);
}

TEST_F(ChainFixture, BrokenChainsDropOutOfTheMomentumSum) {
  // Move the left half (x < 0.5) by 1 cm. With the chains across x = 0.5 intact, the pairs
  // across the cut are stretched and pull on the right half; with them broken, the right half
  // feels nothing at all.
  auto largest_right_acceleration = [&](bool cut) {
    BodySetup<2> setup;
    setup.positions = positions;
    setup.spacing = 0.1;
    setup.density = 1000.0;
    setup.model = testing::model<2>(
        "j2_plasticity", {{"youngs_modulus", 1e6}, {"poisson_ratio", 0.3}, {"yield_stress", 1e9}});
    setup.fracture = FractureParameters{0.1, 0.1};
    SolidBody<2> body(std::move(setup));
    if (cut) {
      for (std::uint32_t i = 0; i < body.size(); ++i)
        for (auto k = body.neighbours().offsets[i]; k < body.neighbours().offsets[i + 1]; ++k) {
          const auto j = body.neighbours().neighbour[k];
          if ((positions[i].x() < 0.5) != (positions[j].x() < 0.5))
            body.fracture()->break_chain(i, j);
        }
    }
    for (std::size_t i = 0; i < body.size(); ++i)
      if (positions[i].x() < 0.5) body.velocity()[i] = Vec<2>(-1.0, 0.0);
    body.drift(0.01);
    body.compute_stress(0.0);
    body.compute_acceleration();
    double largest = 0.0;
    for (std::size_t i = 0; i < body.size(); ++i)
      if (positions[i].x() > 0.5) largest = std::max(largest, body.acceleration()[i].norm());
    return largest;
  };
  // 1 cm on 10 cm spacing at E = 1 MPa, rho = 1000: accelerations of order 10 m/s^2.
  EXPECT_GT(largest_right_acceleration(false), 1.0);
  EXPECT_EQ(largest_right_acceleration(true), 0.0);
}

}  // namespace
}  // namespace solid
