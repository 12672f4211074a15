// Non-reflecting open boundaries: the acoustic (Riemann) invariants along the flow, after the
// characteristic boundary conditions of Lastiwka, Basa & Quinlan 2009 (Int. J. Numer. Meth.
// Fluids 61, 709-724, "Permeable and non-reflecting boundary conditions in SPH") with the
// relaxation to the target of Poinsot & Lele 1992 (J. Comput. Phys. 101, 104-129).
//
// In one dimension along the flow direction s, a weakly compressible fluid (density rho_0,
// sound speed c, impedance Z = rho_0 c) carries two invariants of linear acoustics:
//   J_down = p + Z u, constant along waves travelling down the flow (speed u + c),
//   J_up   = p - Z u, constant along waves travelling up it (speed u - c),
// with u the velocity along s. At a boundary one invariant arrives from the fluid and the other
// enters it. A boundary that holds its own state (a velocity at an inlet, a pressure at an
// outlet) makes the entering invariant a mirror of the arriving one, which reflects every
// arriving wave (a prescribed velocity like a closed end, a prescribed pressure like an open
// one). A non-reflecting boundary instead carries the entering invariant as a state of its own:
// it changes at once by the boundary's own target change (a velocity ramp still launches its
// compression, as a piston does), does not follow the arriving waves, and relaxes towards the
// value that meets the target with time constant tau. So waves much faster than tau pass out;
// a departure from the target decays in tau. The condition is partially non-reflecting: a wave
// of duration T leaves a reflection of order T / tau (Poinsot & Lele's relaxation constant is
// sigma c / L, sigma about 0.25 for a domain of length L).
#pragma once

#include <cmath>

namespace fluid {

inline double downstream_invariant(double pressure, double velocity, double impedance) {
  return pressure + impedance * velocity;
}

inline double upstream_invariant(double pressure, double velocity, double impedance) {
  return pressure - impedance * velocity;
}

// The state the two invariants make: p = (J_down + J_up) / 2.
inline double pressure_of_invariants(double downstream, double upstream) {
  return 0.5 * (downstream + upstream);
}

// ... and u = (J_down - J_up) / (2 Z).
inline double velocity_of_invariants(double downstream, double upstream, double impedance) {
  return 0.5 * (downstream - upstream) / impedance;
}

// One step dt of d(value)/dt = (target - value) / tau, exact for a target held over the step.
inline double relax_towards(double value, double target, double dt, double tau) {
  return value + (target - value) * -std::expm1(-dt / tau);
}

}  // namespace fluid
