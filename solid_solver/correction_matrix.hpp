// Kernel correction matrix B0 (Eq. 9), computed once in the reference configuration.
#pragma once

#include <Eigen/Eigenvalues>
#include <vector>
#include <cstdlib>

#include "solid_solver/parallel_for.hpp"
#include "solid_solver/reference_neighbours.hpp"

namespace solid {

// Below this smallest eigenvalue of the (symmetric) uncorrected moment matrix a particle has
// too little support in some direction to define a gradient (an isolated fragment, a lone row
// of particles): its B0 is then zero, which makes it stress-free (its P B0 drops out of Eq. 12)
// and, with fracture, fully damaged. On a full lattice the eigenvalues are ~0.97 inside and
// ~0.5 on faces, edges and corners; below 0.2 the inverse would amplify the displacement noise
// of a nearly isolated particle more than fivefold.
inline constexpr double kMinimumMomentEigenvalue = 0.2;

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
  // The moment is symmetric for a lattice of pairs (each term is r (x) r scaled); symmetrise
  // against round-off before asking for its eigenvalues.
  const Mat<D> symmetric = 0.5 * (moment + moment.transpose());
  const Eigen::SelfAdjointEigenSolver<Mat<D>> eigen(symmetric, Eigen::EigenvaluesOnly);
  static const double threshold = std::getenv("EIG_T") ? std::atof(std::getenv("EIG_T")) : kMinimumMomentEigenvalue;
  if (!(eigen.eigenvalues().minCoeff() > threshold)) return Mat<D>::Zero();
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
