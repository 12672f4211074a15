// The solid's stable time step: Eq. 22's solid half, plus the viscous limit of the numerical
// damping when that effect is on. Reports which criterion set the step.
#pragma once

#include <string>

namespace solid {

struct SolidTimeStep {
  double step = 0.0;        // [s]
  std::string criterion;    // "acoustic", "body_force" or "damping"
  double acoustic = 0.0;    // 0.6 h / (c_s + |v|max)
  double body_force = 0.0;  // 0.6 sqrt(h / |a|max)
  double damping = 0.0;     // 0.25 h^2 rho0 / eta, infinite without damping
};

// Eq. 22 (solid half): dt = 0.6 min( h / (c_s + |v|max), sqrt(h / |dv/dt|max) ).
// `kinematic_viscosity` = eta / rho0 of the numerical damping (0 when off) [m^2/s].
SolidTimeStep solid_time_step(double smoothing_length, double wave_speed, double max_speed,
                              double max_acceleration, double kinematic_viscosity = 0.0);

}  // namespace solid
