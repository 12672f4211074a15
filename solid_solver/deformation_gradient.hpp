// Deformation gradient F (Eq. 13) and its rate, from the reference neighbour sums.
#pragma once

#include <vector>

#include "solid_solver/reference_neighbours.hpp"

namespace solid {

// Eq. 13: F_i = ( sum_j V_j (s_j - s_i) (x) grad0_i W_ij ) B0_i + I, with s = r - R (Eq. 5).
// Reproduces any linear displacement field exactly wherever B0_i is defined.
template <int D, class Weight>
Mat<D> deformation_gradient(std::size_t i, const ReferenceNeighbours<D>& neighbours,
                            const std::vector<double>& volume,
                            const std::vector<Vec<D>>& displacement, const Mat<D>& correction,
                            const Weight& weight) {
  Mat<D> sum = Mat<D>::Zero();
  for (std::size_t k = neighbours.offsets[i]; k < neighbours.offsets[i + 1]; ++k) {
    const std::size_t j = neighbours.neighbour[k];
    sum += (weight(k) * volume[j]) * (displacement[j] - displacement[i]) *
           neighbours.gradient[k].transpose();
  }
  return sum * correction + Mat<D>::Identity();
}

// Time derivative of Eq. 13: dF_i/dt = ( sum_j V_j (v_j - v_i) (x) grad0_i W_ij ) B0_i. Used
// only by the numerical damping (the stress itself always comes from the total F of Eq. 13, so
// F never drifts).
template <int D, class Weight>
Mat<D> deformation_gradient_rate(std::size_t i, const ReferenceNeighbours<D>& neighbours,
                                 const std::vector<double>& volume,
                                 const std::vector<Vec<D>>& velocity, const Mat<D>& correction,
                                 const Weight& weight) {
  Mat<D> sum = Mat<D>::Zero();
  for (std::size_t k = neighbours.offsets[i]; k < neighbours.offsets[i + 1]; ++k) {
    const std::size_t j = neighbours.neighbour[k];
    sum +=
        (weight(k) * volume[j]) * (velocity[j] - velocity[i]) * neighbours.gradient[k].transpose();
  }
  return sum * correction;
}

// Eq. 13 and its rate in one pass over the pairs (the damped solver needs both every step).
template <int D, class Weight>
void deformation_gradient_and_rate(std::size_t i, const ReferenceNeighbours<D>& neighbours,
                                   const std::vector<double>& volume,
                                   const std::vector<Vec<D>>& displacement,
                                   const std::vector<Vec<D>>& velocity, const Mat<D>& correction,
                                   const Weight& weight, Mat<D>& gradient, Mat<D>& rate) {
  Mat<D> displacement_sum = Mat<D>::Zero();
  Mat<D> velocity_sum = Mat<D>::Zero();
  for (std::size_t k = neighbours.offsets[i]; k < neighbours.offsets[i + 1]; ++k) {
    const std::size_t j = neighbours.neighbour[k];
    const Vec<D> scaled_gradient = (weight(k) * volume[j]) * neighbours.gradient[k];
    displacement_sum += (displacement[j] - displacement[i]) * scaled_gradient.transpose();
    velocity_sum += (velocity[j] - velocity[i]) * scaled_gradient.transpose();
  }
  gradient = displacement_sum * correction + Mat<D>::Identity();
  rate = velocity_sum * correction;
}

}  // namespace solid
