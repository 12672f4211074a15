// Hourglass control after Ganzenmueller (2015, "An hourglass control algorithm for Lagrangian
// Smooth Particle Hydrodynamics"): a central pair force that penalises the part of a pair's
// current separation the particles' own deformation gradients do not predict.
//
//   delta_ij = ((F_i + F_j) X_ij - 2 x_ij) . x_ij / |x_ij|        (both ends' prediction error)
//   f_i = -alpha/2 E V_i V_j W(|X_ij|) / |X_ij|^2 delta_ij x_ij / |x_ij|
//
// (a pair longer than predicted has delta < 0 and pulls i towards j)
//
// with X_ij = R_j - R_i, x_ij = r_j - r_i. An affine motion (everything Eq. 13 can represent)
// has delta = 0 and feels nothing; a zig-zag that F cannot see (the zero-energy mode that the
// Kelvin-Voigt damping, which acts through the same gradient, cannot see either) is resisted.
// It is a stiffness, not a damping: the force derives from the energy
// alpha/8 E V_i V_j W / |X|^2 delta^2 summed over pairs (with F held fixed).
#pragma once

#include "sph/vector_types.hpp"

namespace solid {

using sph::Mat;
using sph::Vec;

struct HourglassParameters {
  double coefficient = 10.0;  // alpha [-]
};

// Force on particle i from pair (i, j); `scale` = alpha/2 E V_i V_j W(|X_ij|) / |X_ij|^2.
// Forced inline, for the same reason as internal_force_term (momentum.hpp).
template <int D>
[[gnu::always_inline]] inline Vec<D> hourglass_force(const Mat<D>& F_i, const Mat<D>& F_j,
                                                     const Vec<D>& reference_separation,
                                                     const Vec<D>& current_separation,
                                                     double scale) {
  // delta x / |x| = ((e . x) / |x|^2) x with e the prediction error: no square root needed.
  const double length2 = current_separation.squaredNorm();
  if (length2 == 0.0) return Vec<D>::Zero();
  const Vec<D> error = (F_i + F_j) * reference_separation - 2.0 * current_separation;
  return (-scale * error.dot(current_separation) / length2) * current_separation;
}

}  // namespace solid
