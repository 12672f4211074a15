// Weakly compressible equation of state (seed paper Eq. 2).
#pragma once

#include <stdexcept>

namespace fluid {

struct WeaklyCompressibleEos {
  double reference_density;  // rho_0 [kg/m^3]
  double sound_speed;        // c [m/s], chosen as 10 U_max so density varies by about 1 %
  // p_b [Pa]: a constant added to Eq. 2 against the tensile instability where the pressure
  // dips below zero. It changes no pressure gradient of the continuum, but in the momentum pairs
  // it multiplies the zero-order error sum_j V_j grad W_ij of the disordered particles, a
  // force that the shifting of the transport_velocity effect then undoes, and that dissipates:
  // measured on configs/taylor_green.yaml at dx = 1/80, the kinetic energy decays +6.0 % too
  // fast at p_b = 0, +19.8 % at p_b = rho U^2, +115 % at 5 rho U^2; on the cylinder channel
  // (tests/fluid/test_cylinder_drag.cpp) c_D 8.17 at p_b = 1 Pa (50 times the dynamic pressure),
  // 6.63 at 0.2 Pa, 6.07 at 0 against the benchmark's 5.58. So: zero unless a run shows the
  // clumping, and then as small as does.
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
