// The stages of a body's step (kick, drift, stress, fracture, acceleration, settling), its stable
// step and its energy. Construction and the frequency analysis are in solid_body_setup.cpp.
#include "solid_solver/solid_body.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <type_traits>

#include "solid_solver/correction_matrix.hpp"
#include "solid_solver/deformation_gradient.hpp"
#include "solid_solver/hourglass_force_sse2.hpp"
#include "solid_solver/momentum.hpp"
#include "solid_solver/parallel_for.hpp"

namespace solid {
template <int D>
void SolidBody<D>::update_stencil_fields() {
  if (ghosts_.empty()) return;
  stencil_displacement_ = *displacement_;
  stencil_velocity_ = *velocity_;
  for (std::size_t g = 0; g < ghosts_.size(); ++g) {
    Vec<D> u = Vec<D>::Zero(), v = Vec<D>::Zero();
    for (std::size_t k = ghost_offsets_[g]; k < ghost_offsets_[g + 1]; ++k) {
      u -= ghost_weight_[k] * (*displacement_)[ghost_source_[k]];
      v -= ghost_weight_[k] * (*velocity_)[ghost_source_[k]];
    }
    stencil_displacement_[ghosts_[g]] = u;
    stencil_velocity_[ghosts_[g]] = v;
  }
  for (std::size_t i = 0; i < size(); ++i)
    stencil_position_[i] = (*reference_position_)[i] + stencil_displacement_[i];
}

template <int D>
void SolidBody<D>::update_largest_correction(const std::vector<std::uint32_t>* changed) {
  auto largest_of = [&](std::size_t i) {
    const Mat<D>& B = (*correction_)[i];
    if (B.isZero()) return 0.0;
    const Mat<D> symmetric = 0.5 * (B + B.transpose());
    return Eigen::SelfAdjointEigenSolver<Mat<D>>(symmetric, Eigen::EigenvaluesOnly)
        .eigenvalues()
        .maxCoeff();
  };
  if (!changed) {
    largest_correction_ = 0.0;
    for (std::size_t i = 0; i < size(); ++i)
      largest_correction_ = std::max(largest_correction_, largest_of(i));
    if (largest_correction_ == 0.0) largest_correction_ = 1.0;
    return;
  }
  // Chains only weaken, so after an event only the changed particles can raise the maximum.
  for (auto i : *changed) largest_correction_ = std::max(largest_correction_, largest_of(i));
}

template <int D>
void SolidBody<D>::apply_constraints() {
  auto& v = *velocity_;
  for (const auto& constraint : constraints_)
    for (auto p : constraint.particles)
      for (int d = 0; d < D; ++d)
        if (constraint.axes & (1u << d)) v[p][d] = constraint.velocity[d];
}

template <int D>
void SolidBody<D>::kick(double half_step) {
  auto& v = *velocity_;
  const auto& a = *acceleration_;
  for_each_particle(size(), [&](std::size_t i) { v[i] += half_step * a[i]; });
  apply_constraints();
}

template <int D>
void SolidBody<D>::drift(double step) {
  for_each_particle(size(), [&](std::size_t i) { drift_particle(i, step); });
}

template <int D>
void SolidBody<D>::kick_and_drift(double half_step, double step) {
  auto& v = *velocity_;
  const auto& a = *acceleration_;
  for_each_particle(size(), [&](std::size_t i) {
    v[i] += half_step * a[i];
    if (!constrained_[i]) drift_particle(i, step);
  });
  apply_constraints();
  for (auto i : constrained_particles_) drift_particle(i, step);
}

template <int D>
void SolidBody<D>::compute_stress(double step) {
  const bool stiffness_damping = rayleigh_ && rayleigh_->beta > 0.0;
  const double lambda = model_->elastic().lame_lambda;
  const double mu = model_->elastic().shear_modulus;
  update_stencil_fields();
  const std::vector<Vec<D>>& displacement = stencil_displacement();
  const std::vector<Vec<D>>& velocity = stencil_velocity();
  const bool need_rate = damping_ || stiffness_damping;
  with_chain_weight([&](const auto& weight) {
    const auto& V = *volume_;
    // Per chunk, F (the pair sums) of every particle first, then the stresses: the constitutive
    // model's short chain of dependent 2 x 2 products per particle (9 % of the hourglass beam's
    // samples for 3 % of its instructions) then overlaps with the next particle's instead of
    // waiting behind a pass over its pairs.
    for_each_block(size(), [&](std::size_t begin, std::size_t end) {
      for (std::size_t i = begin; i != end; ++i) {
        const Mat<D>& B = (*correction_)[i];
        Mat<D>& F = (*deformation_gradient_)[i];
        Mat<D> rate_of_F = Mat<D>::Zero();  // set below whenever need_rate
        if (pair_gradients_) {
          F = Mat<D>::Identity() + pair_gradient<D>(i, neighbours_, *pair_gradients_, displacement);
          if (damping_ || stiffness_damping)
            rate_of_F = pair_gradient<D>(i, neighbours_, *pair_gradients_, velocity);
        } else if (fracture_) {
          // Rate form of Eq. 13 integrated with the mid-step velocity, which is the drift's own
          // velocity: between chain events the increment equals that of the total form exactly,
          // and when chains break F stays continuous (see fracture_chains.hpp).
          rate_of_F = deformation_gradient_rate<D>(i, neighbours_, V, velocity, B, weight);
          F += step * rate_of_F;
        } else if (damping_ || stiffness_damping) {
          deformation_gradient_and_rate<D>(i, neighbours_, V, displacement, velocity, B, weight, F,
                                           rate_of_F);
        } else {
          F = solid::deformation_gradient<D>(i, neighbours_, V, displacement, B, weight);
        }
        if (need_rate) rate_of_F_[i] = rate_of_F;
      }
      for (std::size_t i = begin; i != end; ++i) {
        const Mat<D>& B = (*correction_)[i];
        const Mat<D>& F = (*deformation_gradient_)[i];
        const Mat<D> rate_of_F = need_rate ? rate_of_F_[i] : Mat<D>::Zero();
        Mat<D> P = model_->first_piola_stress(i, F);
        if (damping_) {
          const Mat<D> strain_rate = green_lagrange_strain_rate<D>(F, rate_of_F);
          P += kelvin_voigt_first_piola<D>(F, strain_rate, damping_viscosity_);
          damping_power_[i] = kelvin_voigt_dissipation_rate<D>(strain_rate, damping_viscosity_);
        }
        if (rayleigh_) {
          // Mass term: power alpha rho0 |v|^2 per unit reference volume, with the mid-step
          // velocity that compute_acceleration's drag -alpha v also uses.
          double power = rayleigh_->alpha * density_ * (*velocity_)[i].squaredNorm();
          if (stiffness_damping) {
            const Mat<D> strain_rate = green_lagrange_strain_rate<D>(F, rate_of_F);
            P += stiffness_proportional_first_piola<D>(F, strain_rate, rayleigh_->beta, lambda, mu);
            power += stiffness_proportional_dissipation_rate<D>(strain_rate, rayleigh_->beta,
                                                                lambda, mu);
          }
          damping_power_[i] = (damping_ ? damping_power_[i] : 0.0) + power;
        }
        // A mirrored clamp's particle is the stencil's boundary: rigid, no stress, no energy.
        if (!ghosts_.empty() && is_ghost_[i]) {
          P.setZero();
          if (damping_ || rayleigh_) damping_power_[i] = 0.0;
        }
        if (pair_gradients_)
          volume_stress_[i] = V[i] * P;
        else
          (*corrected_stress_)[i] = P * B;
        (*current_density_)[i] = density_ / F.determinant();  // Eq. 11, first line
      }
    });
  });
  if (damping_ || rayleigh_) {
    double power = 0.0;
    for (std::size_t i = 0; i < size(); ++i) power += (*volume_)[i] * damping_power_[i];
    damping_work_ += power * step;
  }
}

template <int D>
bool SolidBody<D>::update_fracture() {
  if (!fracture_) return false;
  auto changed = fracture_->update(*model_->effective_plastic_strain(), *damage_);
  if (changed.empty()) return false;
  const auto& V = *volume_;
  const ChainFactors weight{fracture_->factors().data()};
  while (!changed.empty()) {
    bool isolated_any = false;
    for (auto i : changed) {
      // F is continuous across the event (rate form); what changes is whether the particle
      // still has a gradient. One left without (B0 = 0) carries no stress, so its elastic
      // energy is released with it, and it counts as fully damaged: otherwise its frozen F
      // and plastic strain would keep its remaining chains, a bridge across the crack, alive.
      const bool had_gradient = !(*correction_)[i].isZero();
      (*correction_)[i] =
          correction_matrix<D>(i, neighbours_, V, weight, fracture_minimum_eigenvalue_[i]);
      if (had_gradient && (*correction_)[i].isZero())
        fracture_release_ += V[i] * model_->stored_energy_density(i, (*deformation_gradient_)[i]);
      if ((*correction_)[i].isZero() && (*damage_)[i] < 1.0) {
        (*damage_)[i] = 1.0;
        isolated_any = true;
      }
    }
    update_largest_correction(&changed);
    if (isolated_any) fracture_->mark_damage_raised();
    changed = isolated_any ? fracture_->update(*model_->effective_plastic_strain(), *damage_)
                           : std::vector<std::uint32_t>{};
  }
  return true;
}

template <int D>
void SolidBody<D>::compute_acceleration(double step) {
  with_chain_weight([&](const auto& weight) {
    auto internal_force = [&](std::size_t i) -> Vec<D> {
      if (pair_gradients_)
        return pair_gradient_force<D>(i, neighbours_, *pair_gradients_, volume_stress_);
      return (*mass_)[i] *
             internal_acceleration<D>(i, neighbours_, *volume_, *mass_, *corrected_stress_, weight);
    };
    // The force the free material's stresses exert on each mirrored clamp particle (their own
    // stress is zero); through u_g = -sum w u_source it acts on the imaged particles below.
    for_each_particle(ghosts_.size(),
                      [&](std::size_t g) { ghost_force_[g] = internal_force(ghosts_[g]); });
    const Vec<D> body_force = gravity_ ? *gravity_ : Vec<D>::Zero();
    for_each_particle(size(), [&](std::size_t i) {
      const unsigned fixed_axes = constrained_[i];
      if (fixed_axes == (1u << D) - 1u) {
        (*acceleration_)[i].setZero();
        return;
      }
      // The internal and hourglass forces share one pass over the pairs when both are pair
      // sums of the first-order formulation (each keeps its own sum, in entry order).
      Vec<D> hourglass = Vec<D>::Zero();
      Vec<D> force;
      if (hourglass_ && !pair_gradients_) {
        force = internal_and_hourglass_force_on(i, weight, hourglass);
      } else {
        force = internal_force(i);
        if (hourglass_) hourglass = hourglass_force_on(i, weight);
      }
      // Chain rule of the image: f_j = f_j(direct) - sum_g w_gj f_g (clamp_mirror.hpp).
      if (!ghosts_.empty())
        for (std::size_t k = imaged_offsets_[i]; k < imaged_offsets_[i + 1]; ++k)
          force -= imaged_weight_[k] * ghost_force_[imaged_ghost_[k]];
      Vec<D> a = force / (*mass_)[i] + body_force;
      if (hourglass_) {
        // Trapezoidal work over the step, as velocity Verlet moves the particle:
        // (f_n + f_n+1) / 2 . (x_n+1 - x_n), with x_n+1 - x_n = dt v_n+1/2 (the velocity now).
        const Vec<D>& f = hourglass;
        hourglass_power_[i] = 0.5 * ((*hourglass_force_)[i] + f).dot((*velocity_)[i]);
        (*hourglass_force_)[i] = f;
        a += f / (*mass_)[i];
      }
      if (rayleigh_) a -= rayleigh_->alpha * (*velocity_)[i];  // mass-proportional Rayleigh term
      if (contact_force_) a += (*contact_force_)[i] / (*mass_)[i];
      if (fluid_force_) a += (*fluid_force_)[i] / (*mass_)[i];  // Eq. 15
      (*acceleration_)[i] = a;
    });
    if (hourglass_) {
      // The work taken from the motion is minus the forces' work on it.
      double power = 0.0;
      for (double p : hourglass_power_) power += p;
      hourglass_work_ -= power * step;
    }
  });
}

template <int D>
template <class Weight>
Vec<D> SolidBody<D>::hourglass_force_on(std::size_t i, const Weight& weight) const {
  // Raw pointers and a local sum: with the vectors reached through `this` and the sum in the
  // returned object, GCC must assume the sum's stores alias the fields and reloads every data
  // pointer (and stores the sum) once per entry. Same sums in the same order.
  const Vec<D>* x = stencil_position().data();
  const Mat<D>* F = deformation_gradient_->data();
  const std::uint32_t* neighbour = neighbours_.neighbour.data();
  const Vec<D>* separation = neighbours_.separation.data();
  const double* scale = hourglass_scale_.data();
  const std::size_t end = neighbours_.offsets[i + 1];
  const Mat<D> F_i = F[i];
  const Vec<D> x_i = x[i];
  Vec<D> force = Vec<D>::Zero();
  for (std::size_t k = neighbours_.offsets[i]; k < end; ++k) {
    const double w = weight(k);
    if (w == 0.0) continue;
    const std::size_t j = neighbour[k];
    force += hourglass_force<D>(F_i, F[j], separation[k], x[j] - x_i, w * scale[k]);
  }
  return force;
}

template <int D>
template <class Weight>
Vec<D> SolidBody<D>::internal_and_hourglass_force_on(std::size_t i, const Weight& weight,
                                                     Vec<D>& hourglass) const {
  // hourglass_force_on and internal_acceleration's loops in one (same terms, same order).
  const Vec<D>* x = stencil_position().data();
  const Mat<D>* F = deformation_gradient_->data();
  const Mat<D>* corrected_stress = corrected_stress_->data();
  const double* V = volume_->data();
  const std::uint32_t* neighbour = neighbours_.neighbour.data();
  const Vec<D>* separation = neighbours_.separation.data();
  const Vec<D>* gradient = neighbours_.gradient.data();
  const double* scale = hourglass_scale_.data();
  const std::size_t end = neighbours_.offsets[i + 1];
  const Mat<D> F_i = F[i];
  const Mat<D> corrected_stress_i = corrected_stress[i];
  const Vec<D> x_i = x[i];
  Vec<D> sum = Vec<D>::Zero(), force = Vec<D>::Zero();
  std::size_t k = neighbours_.offsets[i];
#if defined(__SSE2__)
  if constexpr (D == 2 && std::is_same_v<Weight, FullChains>) {
    // Two pairs per step of the loop (hourglass_force_sse2.hpp); the sums stay in entry order.
    for (; k + 1 < end; k += 2) {
      const std::size_t a = neighbour[k], b = neighbour[k + 1];
      sum += internal_force_term<D>(V[a], corrected_stress_i, corrected_stress[a], gradient[k]);
      sum += internal_force_term<D>(V[b], corrected_stress_i, corrected_stress[b], gradient[k + 1]);
      Vec<D> f_a, f_b;
      hourglass_force_two(F_i, F[a], F[b], separation[k], separation[k + 1], x[a] - x_i, x[b] - x_i,
                          scale + k, f_a, f_b);
      force += f_a;
      force += f_b;
    }
  }
#endif
  for (; k < end; ++k) {
    const double w = weight(k);
    if (w == 0.0) continue;
    const std::size_t j = neighbour[k];
    sum += internal_force_term<D>(w * V[j], corrected_stress_i, corrected_stress[j], gradient[k]);
    force += hourglass_force<D>(F_i, F[j], separation[k], x[j] - x_i, w * scale[k]);
  }
  hourglass = force;
  const double m_i = (*mass_)[i];
  return m_i * internal_acceleration_of_sum<D>(V[i], m_i, sum);
}

template <int D>
double SolidBody<D>::max_speed() const {
  double v2 = 0.0;
  for (const auto& v : *velocity_) v2 = std::max(v2, v.squaredNorm());
  return std::sqrt(v2);
}

template <int D>
SolidTimeStep SolidBody<D>::time_step() const {
  double a2 = 0.0;
  for (const auto& a : *acceleration_) a2 = std::max(a2, a.squaredNorm());
  // Grown corrections stiffen the elastic response by sqrt(growth) and the viscous one by the
  // growth itself (B0 enters both the rate and the force).
  const double stiffening = correction_stiffening() * formulation_stiffening_;
  SolidTimeStep limit =
      solid_time_step(kernel_.h(), wave_speed_ * stiffening, max_speed(), std::sqrt(a2),
                      stiffest_damping_ratio_ * correction_stiffening(), hourglass_frequency_);
  if (rayleigh_) {
    const double rayleigh =
        std::min(stiffness_damping_step(kernel_.h(), wave_speed_ * stiffening, rayleigh_->beta),
                 mass_damping_step(rayleigh_->alpha));
    if (rayleigh < limit.step) {
      limit.step = rayleigh;
      limit.criterion = "rayleigh_damping";
    }
  }
  return limit;
}

template <int D>
void SolidBody<D>::settle(double time, double step) {
  if (!settling_ || time > settling_->duration) return;
  const double factor = std::exp(-step / settling_->time_constant);
  const double removed = 1.0 - factor * factor;
  auto& v = *velocity_;
  for (std::size_t i = 0; i < size(); ++i) {
    settling_work_ += 0.5 * (*mass_)[i] * removed * v[i].squaredNorm();
    v[i] *= factor;
  }
}

template <int D>
BodyEnergy SolidBody<D>::energy() const {
  BodyEnergy e;
  const auto& V = *volume_;
  const auto& m = *mass_;
  for (std::size_t i = 0; i < size(); ++i) {
    e.kinetic += 0.5 * m[i] * (*velocity_)[i].squaredNorm();
    if (!(*correction_)[i].isZero() && (ghosts_.empty() || !is_ghost_[i]))
      e.stored += V[i] * model_->stored_energy_density(i, (*deformation_gradient_)[i]);
    if (gravity_) e.gravity_potential -= m[i] * gravity_->dot((*position_)[i]);
  }
  if (const auto* work = model_->plastic_work_density())
    for (std::size_t i = 0; i < size(); ++i) e.plastic_work += V[i] * (*work)[i];
  e.hourglass = hourglass_work_;
  e.damping_work = damping_work_;
  e.settling_work = settling_work_;
  e.fracture_release = fracture_release_;
  return e;
}

template <int D>
bool SolidBody<D>::all_finite() const {
  for (std::size_t i = 0; i < size(); ++i)
    if (!(*position_)[i].allFinite() || !(*velocity_)[i].allFinite()) return false;
  return true;
}

template class SolidBody<2>;
template class SolidBody<3>;

}  // namespace solid
