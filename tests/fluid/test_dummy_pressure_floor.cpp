// The floor of the walls' dummy pressure (Eq. 18): by default a wall never pulls on the fluid;
// with wall_tension it carries a confined fluid's tension (fluid_solver/boundary_interaction.hpp).
#include <gtest/gtest.h>

#include "fluid_solver/boundary_interaction.hpp"

namespace {

using sph::Vec;

const fluid::WeaklyCompressibleEos kEos{1.0, 5.0, 0.3};  // rho_0, c, p_b

// A fluid particle in tension (0.1 Pa below p_b) next to a wall at rest without gravity: the
// extrapolated dummy pressure is the particle's own.
double dummy(bool walls_carry_tension) {
  const double p_i = kEos.background_pressure - 0.1;
  return fluid::dummy_pressure<2>(p_i, 1.0, 0.01, Vec<2>(0.0, -1.0), Vec<2>::Zero(), Vec<2>::Zero(),
                                  fluid::dummy_pressure_floor(kEos, walls_carry_tension));
}

TEST(DummyPressureFloor, WallNeverPullsByDefault) {
  EXPECT_DOUBLE_EQ(dummy(false), kEos.background_pressure);
}

TEST(DummyPressureFloor, WallTensionCarriesTheFluidsTension) {
  EXPECT_DOUBLE_EQ(dummy(true), kEos.background_pressure - 0.1);
}

}  // namespace
