// Weakly compressible equation of state (seed paper Eq. 2).
#pragma once

#include <stdexcept>

namespace fluid {

struct WeaklyCompressibleEos {
  double reference_density;  // rho_0 [kg/m^3]
  double sound_speed;        // c [m/s], chosen as 10 U_max so density varies by about 1 %
  // p_b [Pa]: a constant added to Eq. 2 for confined flows whose pressure dips below zero
  // (a vortex core), where negative pressure would make particles clump (tensile
  // instability). It does not change any pressure gradient. Zero for free-surface flows.
  double background_pressure = 0.0;

  // Eq. 2: P = c^2 (rho - rho_0) (+ p_b).
  double pressure(double density) const {
    return sound_speed * sound_speed * (density - reference_density) + background_pressure;
  }

  // Inverse of Eq. 2, used for the dummy density of wall particles.
  double density(double pressure) const {
    return reference_density + (pressure - background_pressure) / (sound_speed * sound_speed);
  }
};

// c = 10 U_max (seed paper, after Eq. 2; Morris et al. 1997).
inline double artificial_sound_speed(double max_expected_speed) {
  if (!(max_expected_speed > 0.0)) throw std::invalid_argument("U_max must be positive");
  return 10.0 * max_expected_speed;
}

}  // namespace fluid
