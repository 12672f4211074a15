// Penalty contact between two bodies: they collide, push each other apart without
// interpenetrating, and conserve momentum and (elastic, undamped) energy.
#include <gtest/gtest.h>

#include <cstdio>

#include "solid_solver/solid_system.hpp"
#include "solid_test_helpers.hpp"

namespace solid {
namespace {

BodySetup<2> block(const std::string& name, double x0, double speed) {
  BodySetup<2> setup;
  setup.name = name;
  setup.positions = testing::box_lattice<2>(Vec<2>(x0, 0.0), Vec<2>(x0 + 0.05, 0.05), 0.005);
  setup.spacing = 0.005;
  setup.density = 1000.0;
  setup.model = testing::model<2>("neo_hookean", {{"youngs_modulus", 1e6}, {"poisson_ratio", 0.3}});
  setup.contact = true;
  setup.initial_velocity.assign(setup.positions.size(), Vec<2>(speed, 0.0));
  return setup;
}

TEST(PenaltyContact, HeadOnCollisionConservesMomentumAndEnergyAndRebounds) {
  SolidSystem<2> system;
  // Gap of one spacing between the faces' particle rows: contact distance dx, so they touch
  // as soon as they move; each moves at 1 m/s (c ~ 37 m/s: a gentle impact).
  auto& left = system.add_body(block("left", 0.0, 1.0));
  auto& right = system.add_body(block("right", 0.055, -1.0));
  system.enable_contact(ContactParameters{});
  system.initialise();
  auto momentum = [&] {
    Vec<2> p = Vec<2>::Zero();
    for (const auto* body : {&left, &right})
      for (std::size_t i = 0; i < body->size(); ++i) p += body->mass()[i] * body->velocity()[i];
    return p;
  };
  auto energy = [&] {
    const BodyEnergy e = system.total_energy();
    return e.kinetic + e.stored + system.contact_energy();
  };
  const double initial_energy = energy();
  const double scale = 2.0 * 1000.0 * 0.05 * 0.05 * 1.0;  // |p| of one block
  double closest = 1.0, worst_energy = 0.0, worst_momentum = 0.0;
  while (system.time() < 0.02) {
    system.step(system.propose_step().limit.step);
    worst_momentum = std::max(worst_momentum, momentum().norm() / scale);
    worst_energy = std::max(worst_energy, std::abs(energy() - initial_energy) / initial_energy);
    for (const auto& xl : left.position())
      for (const auto& xr : right.position()) closest = std::min(closest, (xr - xl).norm());
  }
  double left_speed = 0.0;
  for (const auto& v : left.velocity()) left_speed += v.x() / left.size();
  std::printf(
      "contact: closest approach %.2f dx, momentum error %.1e, energy error %.2e, "
      "left block mean velocity after %.3f m/s\n",
      closest / 0.005, worst_momentum, worst_energy, left_speed);
  // Pair forces are equal and opposite: momentum to round-off.
  EXPECT_LT(worst_momentum, 1e-10);
  // The penalty is conservative; what is lost is time-integration error at the kink of the
  // force at r = d0 (contact onset and release), first order in dt: measured 0.72 % at the
  // solver's step, 0.41 % at half of it, 0.12 % at a quarter. Bound: 1 %.
  EXPECT_LT(worst_energy, 0.01);
  // No interpenetration: particles never come within half the contact distance.
  EXPECT_GT(closest, 0.5 * 0.005);
  // They bounced: the left block now moves left.
  EXPECT_LT(left_speed, 0.0);
}

}  // namespace
}  // namespace solid
