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

#include <algorithm>
#include <cstddef>

#include "sph/vector_types.hpp"

namespace solid {

using sph::Mat;
using sph::Vec;

struct HourglassParameters {
  double coefficient = 10.0;  // alpha [-]
};

// The force on particle i from pair (i, j) is (n_ij / |x_ij|^2) x_ij with the numerator
//   n_ij = -scale (e . x_ij),  e = (F_i + F_j) X_ij - 2 x_ij  (the prediction error),
// `scale` = alpha/2 E V_i V_j W(|X_ij|) / |X_ij|^2: delta x / |x| without a square root.
// (Always inlined: GCC 12 otherwise calls it once per entry, which costs more than the pair term.)
template <int D>
[[gnu::always_inline]] inline double hourglass_numerator(const Mat<D>& F_i, const Mat<D>& F_j,
                                                         const Vec<D>& reference_separation,
                                                         const Vec<D>& current_separation,
                                                         double scale) {
  const Vec<D> error = (F_i + F_j) * reference_separation - 2.0 * current_separation;
  return -scale * error.dot(current_separation);
}

// The force of one pair alone, (n_ij / |x_ij|^2) x_ij, nothing at zero distance (the reference
// that hourglass_row_force reproduces to the bit; bench/solid/hourglass_pass_bench.cpp).
template <int D>
Vec<D> hourglass_force(const Mat<D>& F_i, const Mat<D>& F_j, const Vec<D>& reference_separation,
                       const Vec<D>& current_separation, double scale) {
  const double length2 = current_separation.squaredNorm();
  if (length2 == 0.0) return Vec<D>::Zero();
  return (hourglass_numerator<D>(F_i, F_j, reference_separation, current_separation, scale) /
          length2) *
         current_separation;
}

// The hourglass force on one particle, sum over its pairs of (n_ij / |x_ij|^2) x_ij (a pair at
// zero distance gives nothing). pair(k, x) returns false for an entry that does not count (a
// broken chain); otherwise it sets x = x_ij and returns n_ij through `numerator`.
// Why in blocks: the division is the slowest operation of the pair term and its result feeds
// the rest, so one pair at a time waits on every division; a block's divisions are independent
// and the compiler issues them as packed divisions. The sum is taken in entry order, so the
// result is the same to the bit as one pair at a time.
template <int D, class Pair>
Vec<D> hourglass_row_force(std::size_t begin, std::size_t end, const Pair& pair) {
  constexpr int kBlock = 8;
  Vec<D> force = Vec<D>::Zero();
  for (std::size_t first = begin; first < end; first += kBlock) {
    const int count = static_cast<int>(std::min<std::size_t>(kBlock, end - first));
    double numerator[kBlock], length2[kBlock], factor[kBlock];
    Vec<D> separation[kBlock];
    for (int l = 0; l < kBlock; ++l) {
      numerator[l] = 0.0;
      length2[l] = 1.0;
    }
    for (int l = 0; l < count; ++l) {
      double n = 0.0;
      if (!pair(first + l, separation[l], n)) {
        separation[l].setZero();
        continue;
      }
      const double r2 = separation[l].squaredNorm();
      if (r2 == 0.0) continue;
      numerator[l] = n;
      length2[l] = r2;
    }
    for (int l = 0; l < kBlock; ++l) factor[l] = numerator[l] / length2[l];
    // A skipped entry adds factor 0 times its separation, +0 or -0, which leaves every sum
    // unchanged (a sum that starts at +0 never becomes -0).
    for (int l = 0; l < count; ++l) force += factor[l] * separation[l];
  }
  return force;
}

}  // namespace solid
