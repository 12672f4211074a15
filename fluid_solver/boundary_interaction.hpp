// Fluid-boundary pair formulas (seed paper Eqs. 16-21). Fixed walls and moving solid interface
// points use exactly these functions; only the boundary velocity and acceleration differ.
#pragma once

#include <algorithm>
#include <limits>

#include "fluid_solver/equation_of_state.hpp"
#include "fluid_solver/riemann_solver.hpp"
#include "sph/vector_types.hpp"

namespace fluid {

using sph::Vec;

// Eq. 18: pressure of the dummy state of boundary particle a seen from fluid particle i,
//   p_a^d = p_i + rho_i max(0, (g - dv_a/dt) . n) (r_ia . n).
// Two departures, both for the hydrostatic balance next to walls that are not horizontal:
// the projection is taken along the pair itself, p_a^d = p_i + rho_i (g - dv_a/dt) . (r_a - r_i),
// the exact hydrostatic difference for any wall orientation and with no normal needed at
// corners; and the max(0, .) that keeps a wall from pulling on the fluid is applied to the
// resulting pressure instead (p_a^d >= p_floor, see dummy_pressure_floor). With the clamp on
// the projection, a side wall's particles above a fluid particle took p_i instead of the lower
// hydrostatic value and pushed the water next to the wall upwards, driving a spurious
// circulation of 5-8 % of sqrt(g H) in a tank at rest.
template <int D>
double dummy_pressure(double pressure_i, double density_i, double distance, const Vec<D>& e_ia,
                      const Vec<D>& gravity, const Vec<D>& boundary_acceleration,
                      double pressure_floor) {
  const double extrapolated =
      pressure_i + density_i * distance * (gravity - boundary_acceleration).dot(e_ia);
  return std::max(extrapolated, pressure_floor);
}

// The floor of Eq. 18's dummy pressure: p_a^d >= p_b, the EoS's zero gauge pressure, so that a
// wall never pulls on the fluid (Eq. 18's max(0, .)), as a free surface needs; or none, with the
// fluid key `wall_tension: true`, for a confined fluid whose pressure is fixed only up to a
// constant (by an outlet or the initial state) and is in tension wherever the flow's pressure
// dips below that level (the sides and the wake of a body): a wall that stays at zero gauge
// pressure next to it pushes the fluid away and tears it off. Measured in
// configs/channel_cylinder.yaml with p_b = 0: density down to 0.79 next to the channel walls and
// the cylinder with the floor, 0.954 without it (c_D 6.35 against 6.07 over [4, 6] s;
// tests/fluid/test_cylinder_drag.cpp). Not the default for every confined fluid: without the
// floor the acoustic channel of tests/fluid/test_open_boundary_reflection.cpp (p_b = 2 Pa) gave a
// prescribed-velocity inlet's reflection of +3.2 instead of +1.3 (1 for a closed end), not
// explained yet.
inline double dummy_pressure_floor(const WeaklyCompressibleEos& eos, bool walls_carry_tension) {
  return walls_carry_tension ? -std::numeric_limits<double>::infinity() : eos.background_pressure;
}

// Eq. 19: dummy velocity mirrored about the boundary velocity, v_a^d = 2 v_a - v_i, so that the
// pair average equals the boundary velocity (no penetration, no slip). The seed prints the
// indices the other way round; the mirrored form is the one of Zhang et al. (2021a) it cites.
template <int D>
Vec<D> dummy_velocity(const Vec<D>& velocity_i, const Vec<D>& boundary_velocity) {
  return 2.0 * boundary_velocity - velocity_i;
}

// Eq. 16 (and Eq. 20 with opposite sign): the density-weighted interface pressure
// (p_i rho_a^d + p_a^d rho_i) / (rho_i + rho_a^d), plus the limited acoustic dissipation of
// Eq. 4 for the velocity jump between i and its dummy state, which keeps fluid particles from
// penetrating a boundary during an impact.
inline double boundary_interface_pressure(const LowDissipationRiemannSolver& riemann,
                                          double pressure_i, double density_i,
                                          double pressure_dummy, double density_dummy,
                                          double velocity_jump) {
  const double average =
      (pressure_i * density_dummy + pressure_dummy * density_i) / (density_i + density_dummy);
  const double rho_bar = 0.5 * (density_i + density_dummy);
  return average +
         0.5 * riemann.limiter(velocity_jump) * rho_bar * riemann.sound_speed() * velocity_jump;
}

// Eqs. 17/21 share this pair factor: 2 eta (v_i - v_a^d) / (|r_ia| + 0.01 h) dW/dr, a force per
// unit volume squared; multiplied by V_i V_a it is the viscous force on i.
template <int D>
Vec<D> viscous_pair_term(double dynamic_viscosity, const Vec<D>& velocity_difference,
                         double distance, double smoothing_length, double kernel_derivative) {
  return 2.0 * dynamic_viscosity * velocity_difference * kernel_derivative /
         (distance + 0.01 * smoothing_length);
}

}  // namespace fluid
