#include <gtest/gtest.h>

#include <random>

#include "fluid_solver/boundary_interaction.hpp"
#include "fluid_solver/riemann_solver.hpp"

namespace {

using fluid::LowDissipationRiemannSolver;
using fluid::RiemannState;

TEST(RiemannSolver, EqualStatesGiveThoseStates) {
  const LowDissipationRiemannSolver solver(30.0);
  const RiemannState s{1000.0, 0.7, 1234.0};
  EXPECT_DOUBLE_EQ(solver.interface_pressure(s, s), 1234.0);
  EXPECT_DOUBLE_EQ(solver.interface_velocity(s, s), 0.7);
}

TEST(RiemannSolver, SwappingSidesMirrorsTheSolution) {
  // Swapping L and R reverses the direction e_ij, so velocities change sign: P* is unchanged
  // and U* flips sign. This is what makes the pair force antisymmetric (momentum conserved).
  const LowDissipationRiemannSolver solver(25.0);
  const RiemannState left{1002.0, 0.4, 800.0};
  const RiemannState right{998.0, -0.3, -200.0};
  const RiemannState left_seen_from_right{left.density, -left.velocity, left.pressure};
  const RiemannState right_seen_from_left{right.density, -right.velocity, right.pressure};
  EXPECT_DOUBLE_EQ(solver.interface_pressure(left, right),
                   solver.interface_pressure(right_seen_from_left, left_seen_from_right));
  EXPECT_DOUBLE_EQ(solver.interface_velocity(left, right),
                   -solver.interface_velocity(right_seen_from_left, left_seen_from_right));
}

TEST(RiemannSolver, NoDissipationInExpansion) {
  const LowDissipationRiemannSolver solver(20.0);
  // U_L < U_R: particles separate, the limiter is zero and P* is the plain average.
  const RiemannState left{1000.0, -0.5, 100.0};
  const RiemannState right{1000.0, 0.5, 300.0};
  EXPECT_DOUBLE_EQ(solver.limiter(left.velocity - right.velocity), 0.0);
  EXPECT_DOUBLE_EQ(solver.interface_pressure(left, right), 200.0);
}

TEST(RiemannSolver, LimiterGrowsWithCompressionAndSaturates) {
  const LowDissipationRiemannSolver solver(20.0);
  // beta = min(3 dU / c, 1): 3 * 2 / 20 = 0.3 by hand.
  EXPECT_DOUBLE_EQ(solver.limiter(2.0), 0.3);
  EXPECT_DOUBLE_EQ(solver.limiter(20.0 / 3.0), 1.0);
  EXPECT_DOUBLE_EQ(solver.limiter(50.0), 1.0);
  // P* = 0 + 0.5 * 0.3 * 1000 * 20 * 2 = 6000 Pa.
  EXPECT_DOUBLE_EQ(solver.interface_pressure({1000.0, 1.0, 0.0}, {1000.0, -1.0, 0.0}), 6000.0);
}

TEST(RiemannSolver, InterfaceVelocityCarriesThePressureJump) {
  const LowDissipationRiemannSolver solver(10.0);
  // U* = 0 + 0.5 * (2000 - 0) / (1000 * 10) = 0.1 m/s towards the low-pressure side.
  EXPECT_DOUBLE_EQ(solver.interface_velocity({1000.0, 0.0, 2000.0}, {1000.0, 0.0, 0.0}), 0.1);
}

TEST(BoundaryInteraction, DummyPressureIsHydrostaticAlongThePair) {
  const Eigen::Vector2d g(0.0, -9.81);
  const Eigen::Vector2d still = Eigen::Vector2d::Zero();
  // Wall particle 0.01 m straight below: p_d = p_i + rho g r (Eq. 18).
  const Eigen::Vector2d down(0.0, -1.0);
  EXPECT_NEAR(fluid::dummy_pressure<2>(500.0, 1000.0, 0.01, down, g, still, 0.0), 500.0 + 98.1,
              1e-9);
  // Diagonal pair: the exact hydrostatic difference rho g . (r_a - r_i).
  const Eigen::Vector2d diagonal = Eigen::Vector2d(1.0, -1.0).normalized();
  EXPECT_NEAR(fluid::dummy_pressure<2>(0.0, 1000.0, 0.02, diagonal, g, still, 0.0),
              1000.0 * 9.81 * 0.02 / std::sqrt(2.0), 1e-9);
  // Wall particle above: the hydrostatic value, lower by rho g r = 98.1 Pa ...
  EXPECT_NEAR(fluid::dummy_pressure<2>(300.0, 1000.0, 0.01, -down, g, still, 0.0), 201.9, 1e-9);
  // ... but never below the zero of gauge pressure: a wall does not pull on the fluid.
  EXPECT_DOUBLE_EQ(fluid::dummy_pressure<2>(50.0, 1000.0, 0.01, -down, g, still, 0.0), 0.0);
  // A wall accelerating downwards at g is in free fall: no hydrostatic increment.
  EXPECT_DOUBLE_EQ(fluid::dummy_pressure<2>(300.0, 1000.0, 0.01, down, g, g, 0.0), 300.0);
}

TEST(BoundaryInteraction, DummyVelocityAveragesToTheWallVelocity) {
  const Eigen::Vector2d v_i(1.0, -2.0);
  const Eigen::Vector2d v_wall(0.25, 0.5);
  const Eigen::Vector2d v_d = fluid::dummy_velocity<2>(v_i, v_wall);
  EXPECT_NEAR(((v_i + v_d) / 2.0 - v_wall).norm(), 0.0, 1e-15);
}

TEST(BoundaryInteraction, InterfacePressureWeightsByDensity) {
  const LowDissipationRiemannSolver solver(20.0);
  // (p_i rho_d + p_d rho_i) / (rho_i + rho_d) with no velocity jump, by hand:
  // (100 * 1001 + 300 * 1000) / 2001.
  EXPECT_NEAR(fluid::boundary_interface_pressure(solver, 100.0, 1000.0, 300.0, 1001.0, 0.0),
              (100.0 * 1001.0 + 300.0 * 1000.0) / 2001.0, 1e-12);
  // Approaching the wall adds the limited acoustic dissipation.
  EXPECT_GT(fluid::boundary_interface_pressure(solver, 0.0, 1000.0, 0.0, 1000.0, 1.0), 0.0);
  EXPECT_DOUBLE_EQ(fluid::boundary_interface_pressure(solver, 0.0, 1000.0, 0.0, 1000.0, -1.0), 0.0);
}

}  // namespace

// The pair loops evaluate two pairs at once in SSE2 lanes (fluid_solver/pair_pack.hpp) and rely
// on each lane giving the bits of the one-pair formula: checked on random states that cover
// compression, expansion and the limiter's saturation (|jump| up to 2 c / 3 and beyond).
TEST(RiemannSolver, TwoLanesGiveTheBitsOfOnePairEach) {
  const fluid::LowDissipationRiemannSolver riemann(20.0);
  std::mt19937 gen(12);
  std::uniform_real_distribution<double> rho(990.0, 1010.0), u(-20.0, 20.0), p(-2e3, 2e4);
  for (int n = 0; n < 1000; ++n) {
    const fluid::RiemannState l0{rho(gen), u(gen), p(gen)}, r0{rho(gen), u(gen), p(gen)};
    const fluid::RiemannState l1{rho(gen), u(gen), p(gen)}, r1{rho(gen), u(gen), p(gen)};
    using fluid::Pack2;
    const fluid::BasicRiemannState<Pack2> left{Pack2::of(l0.density, l1.density),
                                               Pack2::of(l0.velocity, l1.velocity),
                                               Pack2::of(l0.pressure, l1.pressure)};
    const fluid::BasicRiemannState<Pack2> right{Pack2::of(r0.density, r1.density),
                                                Pack2::of(r0.velocity, r1.velocity),
                                                Pack2::of(r0.pressure, r1.pressure)};
    const Pack2 p_star = riemann.interface_pressure(left, right);
    const Pack2 u_star = riemann.interface_velocity(left, right);
    ASSERT_EQ(p_star.first(), riemann.interface_pressure(l0, r0));
    ASSERT_EQ(p_star.second(), riemann.interface_pressure(l1, r1));
    ASSERT_EQ(u_star.first(), riemann.interface_velocity(l0, r0));
    ASSERT_EQ(u_star.second(), riemann.interface_velocity(l1, r1));
  }
}
