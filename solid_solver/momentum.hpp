// TLSPH momentum equation (Eqs. 11, 12 and, with fracture, 24).
#pragma once

#include <vector>

#include "solid_solver/reference_neighbours.hpp"

namespace solid {

// Eq. 12: the pair-averaged corrected stress P~_ij = (P_i B0_i + P_j B0_j) / 2. The products
// P B0 are stored per particle (`corrected_stress`) so the pair loop does one addition.
template <int D>
Mat<D> pair_averaged_stress(const Mat<D>& corrected_stress_i, const Mat<D>& corrected_stress_j) {
  return 0.5 * (corrected_stress_i + corrected_stress_j);
}

// One pair's term of the sum in Eqs. 11 and 24: f_ij V_j P~_ij grad0_i W_ij (weighted_volume =
// f_ij V_j). Every loop that sums the internal force uses it, so their sums agree to the bit.
// Forced inline: GCC 12 otherwise calls it once per entry from the fused loop of solid_body.cpp.
template <int D>
[[gnu::always_inline]] inline Vec<D> internal_force_term(double weighted_volume,
                                                         const Mat<D>& corrected_stress_i,
                                                         const Mat<D>& corrected_stress_j,
                                                         const Vec<D>& gradient) {
  return weighted_volume *
         (pair_averaged_stress<D>(corrected_stress_i, corrected_stress_j) * gradient);
}

// The prefactor of Eqs. 11 and 24: dv_i/dt = 2 V_i / m_i times the sum of the terms above.
template <int D>
Vec<D> internal_acceleration_of_sum(double volume_i, double mass_i, const Vec<D>& sum) {
  return (2.0 * volume_i / mass_i) * sum;
}

// Eqs. 11 and 24: dv_i/dt = 2/m_i sum_j f_ij V_i V_j P~_ij grad0_i W_ij (internal part only;
// gravity, contact and coupling forces are added by their own units). With all f_ij = 1 this
// is Eq. 11; intact chains (f = 1) and damaged chains (0 < f < 1) together give Eq. 24, and
// broken chains (f = 0) drop out.
template <int D, class Weight>
Vec<D> internal_acceleration(std::size_t i, const ReferenceNeighbours<D>& neighbours,
                             const std::vector<double>& volume, const std::vector<double>& mass,
                             const std::vector<Mat<D>>& corrected_stress, const Weight& weight) {
  Vec<D> sum = Vec<D>::Zero();
  for (std::size_t k = neighbours.offsets[i]; k < neighbours.offsets[i + 1]; ++k) {
    const double w = weight(k);
    if (w == 0.0) continue;
    const std::size_t j = neighbours.neighbour[k];
    sum += internal_force_term<D>(w * volume[j], corrected_stress[i], corrected_stress[j],
                                  neighbours.gradient[k]);
  }
  return internal_acceleration_of_sum<D>(volume[i], mass[i], sum);
}

}  // namespace solid
