#include <gtest/gtest.h>

#include "fluid_solver/equation_of_state.hpp"

namespace {

TEST(EquationOfState, LinearInDensityAndZeroAtReference) {
  const fluid::WeaklyCompressibleEos eos{1000.0, 20.0};
  EXPECT_DOUBLE_EQ(eos.pressure(1000.0), 0.0);
  // Eq. 2 by hand: 20^2 * (1010 - 1000) = 4000 Pa.
  EXPECT_DOUBLE_EQ(eos.pressure(1010.0), 4000.0);
  EXPECT_DOUBLE_EQ(eos.pressure(990.0), -4000.0);
}

TEST(EquationOfState, DensityIsTheInverse) {
  const fluid::WeaklyCompressibleEos eos{998.2, 34.5};
  for (double rho : {990.0, 998.2, 1003.7}) EXPECT_NEAR(eos.density(eos.pressure(rho)), rho, 1e-10);
}

TEST(EquationOfState, SoundSpeedIsTenTimesTheExpectedMaximumSpeed) {
  EXPECT_DOUBLE_EQ(fluid::artificial_sound_speed(2.0), 20.0);
  EXPECT_THROW(fluid::artificial_sound_speed(0.0), std::invalid_argument);
  // With c = 10 U, the density variation rho U^2 / (rho c^2) stays at about 1 %.
  const double u = 3.0;
  const double c = fluid::artificial_sound_speed(u);
  EXPECT_NEAR(u * u / (c * c), 0.01, 1e-15);
}

}  // namespace
