#include "solid_solver/j2_plasticity.hpp"

#include <cmath>

namespace solid {

namespace {

Eigen::Matrix3d deviator(const Eigen::Matrix3d& tensor) {
  return tensor - (tensor.trace() / 3.0) * Eigen::Matrix3d::Identity();
}

}  // namespace

Eigen::Matrix3d radial_return(const Eigen::Matrix3d& total_strain, const J2Parameters& p,
                              J2State& state, double* plastic_work) {
  const double sqrt_two_thirds = std::sqrt(2.0 / 3.0);
  const double volumetric = total_strain.trace();

  // Elastic predictor: trial deviatoric stress with the plastic strain frozen.
  const Eigen::Matrix3d trial_deviator =
      2.0 * p.shear_modulus * (deviator(total_strain) - state.plastic_strain);
  const double trial_norm = trial_deviator.norm();

  // von Mises yield function with linear isotropic hardening, in the Simo-Hughes form
  // f = |s| - sqrt(2/3) (sigma_y + H alpha); equivalent to sqrt(J2) - sigma_y(alpha)/sqrt(3).
  const double yield_radius =
      sqrt_two_thirds * (p.yield_stress + p.hardening_modulus * state.effective_plastic_strain);
  const double trial_yield = trial_norm - yield_radius;

  Eigen::Matrix3d deviatoric_stress = trial_deviator;
  double work = 0.0;
  if (trial_yield > 0.0) {
    // Plastic corrector: the consistency condition is linear in the multiplier for linear
    // hardening, so one step returns exactly to the updated yield surface.
    const double multiplier =
        trial_yield / (2.0 * p.shear_modulus + 2.0 / 3.0 * p.hardening_modulus);
    const Eigen::Matrix3d flow_direction = trial_deviator / trial_norm;
    state.plastic_strain += multiplier * flow_direction;
    state.effective_plastic_strain += sqrt_two_thirds * multiplier;
    deviatoric_stress = trial_deviator - 2.0 * p.shear_modulus * multiplier * flow_direction;
    work = multiplier * deviatoric_stress.norm();
  }
  if (plastic_work) *plastic_work = work;
  return p.bulk_modulus * volumetric * Eigen::Matrix3d::Identity() + deviatoric_stress;
}

double j2_stored_energy(const Eigen::Matrix3d& total_strain, const J2Parameters& p,
                        const J2State& state) {
  const double volumetric = total_strain.trace();
  const Eigen::Matrix3d elastic_deviator = deviator(total_strain) - state.plastic_strain;
  return 0.5 * p.bulk_modulus * volumetric * volumetric +
         p.shear_modulus * elastic_deviator.squaredNorm();
}

}  // namespace solid
