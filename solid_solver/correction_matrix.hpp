// Kernel correction matrix B0 (Eq. 9), computed once in the reference configuration.
#pragma once

#include <vector>

#include "solid_solver/parallel_for.hpp"
#include "solid_solver/reference_neighbours.hpp"

namespace solid {

// Below this determinant of the uncorrected moment matrix a particle has too few neighbours in
// too few directions (an isolated fragment, a lone row of particles) to define a gradient; its
// B0 is then zero, which makes its F the identity (Eq. 13) and its stress drop out of Eq. 12.
// On a full interior lattice the determinant is 1 to a few percent; at a plate corner ~0.2.
inline constexpr double kMinimumMomentDeterminant = 1e-3;

// Eq. 9: B0_i = ( sum_j V_j (R_j - R_i) (x) grad0_i W_ij )^-1, each pair scaled by its chain
// weight (all ones unless fracture has broken chains; see fracture_chains.hpp for why B0 is
// re-evaluated for the particles whose chains change).
template <int D, class Weight>
Mat<D> correction_matrix(std::size_t i, const ReferenceNeighbours<D>& neighbours,
                         const std::vector<double>& volume, const Weight& weight) {
  Mat<D> moment = Mat<D>::Zero();
  for (std::size_t k = neighbours.offsets[i]; k < neighbours.offsets[i + 1]; ++k) {
    const double w = weight(k);
    if (w == 0.0) continue;
    moment += (w * volume[neighbours.neighbour[k]]) * neighbours.separation[k] *
              neighbours.gradient[k].transpose();
  }
  if (!(moment.determinant() > kMinimumMomentDeterminant)) return Mat<D>::Zero();
  return moment.inverse();
}

template <int D, class Weight>
void compute_correction_matrices(const ReferenceNeighbours<D>& neighbours,
                                 const std::vector<double>& volume, const Weight& weight,
                                 std::vector<Mat<D>>& correction) {
  for_each_particle(neighbours.particle_count(), [&](std::size_t i) {
    correction[i] = correction_matrix<D>(i, neighbours, volume, weight);
  });
}

}  // namespace solid
