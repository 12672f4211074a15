// "neo_hookean": compressible Neo-Hookean solid with stored energy
// psi = mu/2 (tr C - 3 - 2 ln J) + lambda/2 (ln J)^2, whose first Piola-Kirchhoff stress is
// P = mu (F - F^-T) + lambda ln(J) F^-T. In 2D plane strain tr C - 3 = tr C_2D - 2.
#pragma once

#include <cmath>

#include "solid_solver/constitutive_model.hpp"

namespace solid {

template <int D>
Mat<D> neo_hookean_first_piola(const Mat<D>& F, const ElasticConstants& c) {
  const double jacobian = F.determinant();
  const Mat<D> inverse_transpose = F.inverse().transpose();
  return c.shear_modulus * (F - inverse_transpose) +
         c.lame_lambda * std::log(jacobian) * inverse_transpose;
}

template <int D>
class NeoHookeanModel final : public ConstitutiveModel<D> {
 public:
  using ConstitutiveModel<D>::ConstitutiveModel;
  std::string name() const override { return "neo_hookean"; }

  Mat<D> first_piola_stress(std::size_t, const Mat<D>& F) override {
    return neo_hookean_first_piola<D>(F, this->elastic());
  }

  double stored_energy_density(std::size_t, const Mat<D>& F) const override {
    const double log_j = std::log(F.determinant());
    const double trace_c = (F.transpose() * F).trace();
    return 0.5 * this->elastic().shear_modulus * (trace_c - D - 2.0 * log_j) +
           0.5 * this->elastic().lame_lambda * log_j * log_j;
  }
};

}  // namespace solid
