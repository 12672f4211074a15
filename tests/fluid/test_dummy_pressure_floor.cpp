// The floor of the walls' dummy pressure (Eq. 18): a wall never pulls on a fluid with a free
// surface, and carries the tension of a confined fluid (fluid_solver/boundary_interaction.hpp).
#include <gtest/gtest.h>

#include "fluid_solver/boundary_interaction.hpp"

namespace {

using sph::Vec;

const fluid::WeaklyCompressibleEos kEos{1.0, 5.0, 0.3};  // rho_0, c, p_b

// A fluid particle in tension (0.1 Pa below p_b) next to a wall at rest without gravity: the
// extrapolated dummy pressure is the particle's own.
double dummy(bool free_surface) {
  const double p_i = kEos.background_pressure - 0.1;
  return fluid::dummy_pressure<2>(p_i, 1.0, 0.01, Vec<2>(0.0, -1.0), Vec<2>::Zero(), Vec<2>::Zero(),
                                  fluid::dummy_pressure_floor(kEos, free_surface));
}

TEST(DummyPressureFloor, FreeSurfaceWallNeverPulls) {
  EXPECT_DOUBLE_EQ(dummy(true), kEos.background_pressure);
}

TEST(DummyPressureFloor, ConfinedWallCarriesTheTension) {
  EXPECT_DOUBLE_EQ(dummy(false), kEos.background_pressure - 0.1);
}

}  // namespace
