// "linear_elastic": linear stress-strain law in terms of the Green-Lagrange strain
// (St. Venant-Kirchhoff), S = lambda tr(E) I + 2 mu E, P = F S (Eq. 8 and P = F S).
// Linear for small strains, objective for large rotations (a rotated beam carries no stress).
#pragma once

#include <memory>

#include "solid_solver/constitutive_model.hpp"

namespace solid {

template <int D>
Mat<D> st_venant_kirchhoff_second_piola(const Mat<D>& green_strain, const ElasticConstants& c) {
  return c.lame_lambda * green_strain.trace() * Mat<D>::Identity() +
         2.0 * c.shear_modulus * green_strain;
}

template <int D>
class LinearElasticModel final : public ConstitutiveModel<D> {
 public:
  using ConstitutiveModel<D>::ConstitutiveModel;
  std::string name() const override { return "linear_elastic"; }

  Mat<D> first_piola_stress(std::size_t, const Mat<D>& F) override {
    return F * st_venant_kirchhoff_second_piola<D>(green_lagrange_strain<D>(F), this->elastic());
  }

  double stored_energy_density(std::size_t, const Mat<D>& F) const override {
    const Mat<D> E = green_lagrange_strain<D>(F);
    const double trace = E.trace();
    return 0.5 * this->elastic().lame_lambda * trace * trace +
           this->elastic().shear_modulus * (E.array() * E.array()).sum();
  }
};

}  // namespace solid
