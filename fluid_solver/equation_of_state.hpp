// Weakly compressible equation of state (seed paper Eq. 2).
#pragma once

#include <stdexcept>

namespace fluid {

struct WeaklyCompressibleEos {
  double reference_density;  // rho_0 [kg/m^3]
  double sound_speed;        // c [m/s], chosen as 10 U_max so density varies by about 1 %

  // Eq. 2: P = c^2 (rho - rho_0).
  double pressure(double density) const {
    return sound_speed * sound_speed * (density - reference_density);
  }

  // Inverse of Eq. 2, used for the dummy density of wall particles.
  double density(double pressure) const {
    return reference_density + pressure / (sound_speed * sound_speed);
  }
};

// c = 10 U_max (seed paper, after Eq. 2; Morris et al. 1997).
inline double artificial_sound_speed(double max_expected_speed) {
  if (!(max_expected_speed > 0.0)) throw std::invalid_argument("U_max must be positive");
  return 10.0 * max_expected_speed;
}

}  // namespace fluid
