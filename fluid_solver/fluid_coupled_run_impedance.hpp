// The fluid's acoustic response to the velocity of each coupled interface point, sent with the
// loads (InterfaceLoads.impedance) so that the solid can damp, within a coupling window, the
// part of its interface motion that the fluid does not see (solid_solver/
// solid_coupled_run_damping.hpp, coupler/README.md, "Explicit coupling damps what its window
// cannot see").
//
// Eq. 16's interface pressure carries the Riemann dissipation 1/2 beta rho c (U_L - U_R), with
// U_L - U_R = 2 (v_i - v_a) . e_ia for the mirrored dummy velocity of Eq. 19. With the limiter
// beta at 1, a change dv_a of the point's velocity changes p* by -rho c dv_a . e_ia, and the
// point's load of Eq. 20, F_a = sum_i 2 V_i V_a p* |dW/dr| e_ia, by -Z_a dv_a with
//   Z_a = rho_0 c sum_i 2 V_i V_a |dW/dr(r_ia)| e_ia e_ia^T,
// the acoustic impedance rho_0 c of a plane wave distributed over the points as Eq. 20
// distributes the pressure: sum_a Z_a n = rho_0 c sum_a (pressure identity's weights) ~ rho_0 c A
// on a flat face of area A. (The limiter keeps beta < 1 for small jumps; the fluid then answers
// the same change through its continuity equation, with the same impedance rho_0 c once the
// wave has formed, one acoustic step later.)
#pragma once

#include <vector>

#include "fluid_solver/fluid_system.hpp"

namespace fluid {

// Packed point-major, D x D row-major per interface point, over the pairs of the current
// configuration (the last advection stages).
template <int D>
std::vector<double> interface_impedance(const FluidSystem<D>& system,
                                        const BoundaryBody<D>& interface) {
  std::size_t b = 0;
  while (b < system.boundaries().size() && system.boundaries()[b].get() != &interface) ++b;
  std::vector<double> z(interface.size() * D * D, 0.0);
  if (b == system.boundaries().size()) return z;
  const auto& list = system.boundary_pairs(b);
  const auto& fluid = system.fluid();
  const double impedance = fluid.eos.reference_density * fluid.eos.sound_speed;
  for (std::size_t i = 0; i < list.targets(); ++i)
    for (std::uint32_t p = list.begin(i); p < list.end(i); ++p) {
      const std::size_t a = list.index[p];
      const double w =
          -2.0 * impedance * fluid.volume[i] * interface.volume[a] * list.kernel_derivative[p];
      const Vec<D>& e = list.direction[p];
      for (int r = 0; r < D; ++r)
        for (int c = 0; c < D; ++c) z[(a * D + r) * D + c] += w * e[r] * e[c];
    }
  return z;
}

}  // namespace fluid
