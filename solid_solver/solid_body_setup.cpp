// A body's construction: its particles and fields, reference neighbours and corrections (Eq. 9),
// the effects' fixed data, the mirrored clamps' images, and the frequency analysis that sets its
// stable step (stiffness_frequency.hpp, solid_time_step.hpp). The stages of a step are in
// solid_body.cpp.
#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "solid_solver/correction_matrix.hpp"
#include "solid_solver/solid_body.hpp"
#include "solid_solver/stiffness_frequency.hpp"

namespace solid {

template <int D>
SolidBody<D>::SolidBody(BodySetup<D> setup)
    : name_(setup.name),
      formulation_(setup.formulation),
      spacing_(setup.spacing),
      density_(setup.density),
      kernel_(setup.kernel, setup.smoothing_ratio * setup.spacing),
      storage_(setup.name),
      model_(std::move(setup.model)),
      damping_(setup.damping),
      hourglass_(setup.hourglass),
      gravity_(setup.gravity),
      contact_(setup.contact),
      wall_contact_(setup.wall_contact),
      rayleigh_(setup.rayleigh),
      settling_(setup.settling),
      constraints_(std::move(setup.constraints)) {
  if (!model_) throw std::invalid_argument("body '" + name_ + "' has no constitutive model");
  if (!(spacing_ > 0.0) || !(density_ > 0.0))
    throw std::invalid_argument("body '" + name_ + "' needs positive spacing and density");
  const std::size_t n = setup.positions.size();
  storage_.resize(n);
  position_ = &storage_.add_vector("position", false);
  reference_position_ = &storage_.add_vector("reference_position", false);
  displacement_ = &storage_.add_vector("displacement");
  velocity_ = &storage_.add_vector("velocity");
  acceleration_ = &storage_.add_vector("acceleration", false);
  volume_ = &storage_.add_scalar("volume", false);
  mass_ = &storage_.add_scalar("mass", false);
  current_density_ = &storage_.add_scalar("density");
  deformation_gradient_ = &storage_.add_matrix("deformation_gradient");
  correction_ = &storage_.add_matrix("correction");
  corrected_stress_ = &storage_.add_matrix("corrected_stress");
  for (std::size_t i = 0; i < n; ++i) {
    storage_.ids()[i] = i;
    (*position_)[i] = setup.positions[i];
    (*reference_position_)[i] = setup.positions[i];
    // Lattice particles: each owns one cell of the lattice.
    (*volume_)[i] = std::pow(spacing_, D);
    (*mass_)[i] = density_ * (*volume_)[i];
    (*current_density_)[i] = density_;
    (*deformation_gradient_)[i] = Mat<D>::Identity();
  }
  model_->allocate_state(storage_);
  wave_speed_ = model_->elastic().longitudinal_wave_speed(density_);

  neighbours_ = build_reference_neighbours<D>(*reference_position_, kernel_, setup.pair_visibility);
  if (!setup.initial_velocity.empty()) {
    if (setup.initial_velocity.size() != n)
      throw std::invalid_argument("body '" + name_ + "': initial velocity size mismatch");
    *velocity_ = setup.initial_velocity;
  }
  if (setup.fracture) {
    if (!model_->has_plastic_strain())
      throw std::invalid_argument("body '" + name_ + "': fracture needs a plastic model (model '" +
                                  model_->name() + "' has no plastic strain)");
    fracture_ = std::make_unique<FractureChains<D>>(neighbours_, *setup.fracture,
                                                    *reference_position_, spacing_);
    damage_ = &storage_.add_scalar("damage");
  }
  if (damping_) {
    damping_viscosity_ = damping_->coefficient * density_ * wave_speed_ * kernel_.h();
    damping_power_.assign(n, 0.0);
  }
  if (rayleigh_) damping_power_.assign(n, 0.0);
  if (damping_ || rayleigh_) rate_of_F_.assign(n, Mat<D>::Zero());
  if (contact_) contact_force_ = &storage_.add_vector("contact_force", false);
  if (hourglass_) {
    hourglass_force_ = &storage_.add_vector("hourglass_force", false);
    hourglass_power_.assign(n, 0.0);
    // alpha/2 E V_i V_j W(|X_ij|) / |X_ij|^2 is fixed by the reference configuration.
    const double factor = 0.5 * hourglass_->coefficient * model_->elastic().youngs_modulus;
    hourglass_scale_.resize(neighbours_.entry_count());
    double omega2 = 0.0;
    for (std::size_t i = 0; i < n; ++i) {
      double sum = 0.0;
      for (std::size_t k = neighbours_.offsets[i]; k < neighbours_.offsets[i + 1]; ++k) {
        const double r0 = neighbours_.separation[k].norm();
        hourglass_scale_[k] = factor * (*volume_)[i] * (*volume_)[neighbours_.neighbour[k]] *
                              kernel_.value(r0) / (r0 * r0);
        sum += hourglass_scale_[k];
      }
      // Broken chains only weaken the pairs, so the reference bound holds for the whole run.
      omega2 = std::max(omega2, 4.0 * sum / (*mass_)[i]);
    }
    hourglass_frequency_ = std::sqrt(omega2);
  }
  if (setup.coupling) fluid_force_ = &storage_.add_vector("fluid_force");

  constrained_.assign(n, 0);
  for (const auto& constraint : constraints_)
    for (auto p : constraint.particles) constrained_[p] |= constraint.axes;
  for (std::uint32_t i = 0; i < n; ++i)
    if (constrained_[i]) constrained_particles_.push_back(i);
  build_clamp_images();

  // Eq. 9, once, in the reference configuration.
  with_chain_weight([&](const auto& weight) {
    compute_correction_matrices<D>(neighbours_, *volume_, weight, *correction_);
  });
  update_largest_correction(nullptr);
  initial_largest_correction_ = largest_correction_;
  if (fracture_) {
    // The re-evaluation bar of each particle: the same fraction of its own initial support
    // (correction_matrix.hpp), kFractureMinimumEigenvalue for the body's fullest support.
    fracture_minimum_eigenvalue_.resize(n);
    double fullest = 0.0;
    for (std::size_t i = 0; i < n; ++i) {
      fracture_minimum_eigenvalue_[i] =
          smallest_moment_eigenvalue<D>(i, neighbours_, *volume_, FullChains{});
      fullest = std::max(fullest, fracture_minimum_eigenvalue_[i]);
    }
    for (double& bar : fracture_minimum_eigenvalue_)
      bar = std::max(kInitialMinimumEigenvalue, kFractureMinimumEigenvalue * bar / fullest);
  }
  if (formulation_ == GradientFormulation::quadratic) {
    if (fracture_)
      throw std::invalid_argument("body '" + name_ +
                                  "': formulation 'quadratic' does not support fracture (its pair "
                                  "weights are not re-evaluated when chains break)");
    pair_gradients_ = quadratic_pair_gradients<D>(neighbours_, *volume_, spacing_, *correction_);
    volume_stress_.assign(n, Mat<D>::Zero());
  }
  // The acoustic step of Eq. 22 is the seed's, for B0 with the clamp held by its particles. A
  // formulation or a mirrored clamp whose stiffest mode is faster shortens it by the ratio of the
  // two largest frequencies of the same body (and the viscous limit, whose operator has the same
  // structure, by its square).
  double own_frequency = 0.0;
  if (formulation_ != GradientFormulation::first_order || !ghosts_.empty()) {
    own_frequency = largest_frequency(formulation_);
    formulation_stiffening_ = std::max(1.0, own_frequency / seed_frequency());
  }
  // At the reference state the Kelvin-Voigt stress is eta sym(grad v): the viscous operator is the
  // elastic one with lambda = 0 and 2 mu = eta, so the same power iteration gives its largest
  // rate (omega^2 of that "material" is gamma_max of M^-1 C), and with omega_max the damping
  // ratio of the stiffest mode that the step must respect (solid_time_step.hpp).
  if (damping_) {
    ElasticConstants viscous;
    viscous.shear_modulus = 0.5 * damping_viscosity_;
    const double root = largest_frequency(formulation_, viscous);
    if (own_frequency == 0.0) own_frequency = largest_frequency(formulation_);
    damping_rate_ = root * root;
    stiffest_damping_ratio_ = own_frequency > 0.0 ? damping_rate_ / (2.0 * own_frequency) : 0.0;
  }
  apply_constraints();
}

template <int D>
double SolidBody<D>::largest_frequency(GradientFormulation formulation) const {
  return largest_frequency(formulation, model_->elastic());
}

template <int D>
double SolidBody<D>::largest_frequency(GradientFormulation formulation,
                                       const ElasticConstants& elastic) const {
  const PairGradients<D> gradients =
      formulation == GradientFormulation::first_order
          ? first_order_pair_gradients<D>(neighbours_, *volume_, *correction_)
          : quadratic_pair_gradients<D>(neighbours_, *volume_, spacing_, *correction_);
  if (ghosts_.empty())
    return largest_stiffness_frequency<D>(neighbours_, gradients, *volume_, *mass_, elastic,
                                          constrained_);
  auto image = [&](std::vector<Vec<D>>& u) {
    for (std::size_t g = 0; g < ghosts_.size(); ++g) {
      Vec<D> value = Vec<D>::Zero();
      for (std::size_t k = ghost_offsets_[g]; k < ghost_offsets_[g + 1]; ++k)
        value -= ghost_weight_[k] * u[ghost_source_[k]];
      u[ghosts_[g]] = value;
    }
  };
  auto stress_free = [&](std::size_t i) { return is_ghost_[i] != 0; };
  auto transfer = [&](std::vector<Vec<D>>& force) {
    for (std::size_t g = 0; g < ghosts_.size(); ++g)
      for (std::size_t k = ghost_offsets_[g]; k < ghost_offsets_[g + 1]; ++k)
        force[ghost_source_[k]] -= ghost_weight_[k] * force[ghosts_[g]];
  };
  return largest_stiffness_frequency<D>(neighbours_, gradients, *volume_, *mass_, elastic,
                                        constrained_, image, stress_free, transfer);
}

template <int D>
double SolidBody<D>::seed_frequency() const {
  // The seed's scheme on this body: B0, the clamp held by its particles only.
  return largest_stiffness_frequency<D>(
      neighbours_, first_order_pair_gradients<D>(neighbours_, *volume_, *correction_), *volume_,
      *mass_, model_->elastic(), constrained_);
}

template <int D>
void SolidBody<D>::build_clamp_images() {
  const std::size_t n = size();
  const auto& X = *reference_position_;
  const unsigned all = (1u << D) - 1u;
  is_ghost_.assign(n, 0);
  // Plastic bodies keep the clamp held by its particles. Measured: with the mirror the notched
  // beams' energy balance went from < 1e-3 to 8-9 % (cause not isolated; a candidate is that the
  // image drives plastic flow, counted as plastic work, in the stress-free clamped particles).
  if (model_->has_plastic_strain()) return;
  std::vector<std::vector<std::pair<std::uint32_t, double>>> imaged(n);
  ghost_offsets_ = {0};
  for (const auto& constraint : constraints_)
    for (const MirrorPoint<D>& mirror : constraint.mirror) {
      const std::uint32_t c = mirror.particle;
      if (constrained_[c] != all || is_ghost_[c]) continue;
      // Candidates: free particles within two reference hops of the clamped particle.
      std::vector<std::uint32_t> candidates;
      for (std::size_t k = neighbours_.offsets[c]; k < neighbours_.offsets[c + 1]; ++k) {
        const std::uint32_t j = neighbours_.neighbour[k];
        if (constrained_[j]) continue;
        candidates.push_back(j);
        for (std::size_t l = neighbours_.offsets[j]; l < neighbours_.offsets[j + 1]; ++l)
          if (!constrained_[neighbours_.neighbour[l]])
            candidates.push_back(neighbours_.neighbour[l]);
      }
      std::sort(candidates.begin(), candidates.end());
      candidates.erase(std::unique(candidates.begin(), candidates.end()), candidates.end());
      std::vector<std::pair<std::uint32_t, double>> sources;
      for (auto j : candidates)
        if ((X[j] - mirror.image).norm() < 1e-6 * spacing_) sources = {{j, 1.0}};
      if (sources.empty()) {
        // Linear moving least squares at the image: exact for linear displacement fields.
        using Basis = Eigen::Matrix<double, D + 1, 1>;
        Eigen::Matrix<double, D + 1, D + 1> A = Eigen::Matrix<double, D + 1, D + 1>::Zero();
        std::vector<std::pair<std::uint32_t, double>> weighted;
        for (auto j : candidates) {
          const double w = kernel_.value((X[j] - mirror.image).norm());
          if (w <= 0.0) continue;
          Basis p;
          p << 1.0, (X[j] - mirror.image) / spacing_;
          A += w * p * p.transpose();
          weighted.push_back({j, w});
        }
        if (weighted.size() < static_cast<std::size_t>(D + 1)) continue;
        const Eigen::FullPivLU<Eigen::Matrix<double, D + 1, D + 1>> lu(A);
        if (!lu.isInvertible()) continue;
        const Basis e0 = lu.solve(Basis::Unit(0));
        for (const auto& [j, w] : weighted) {
          Basis p;
          p << 1.0, (X[j] - mirror.image) / spacing_;
          sources.push_back({j, w * e0.dot(p)});
        }
      }
      is_ghost_[c] = 1;
      for (const auto& [j, w] : sources) {
        ghost_source_.push_back(j);
        ghost_weight_.push_back(w);
        imaged[j].push_back({static_cast<std::uint32_t>(ghosts_.size()), w});
      }
      ghosts_.push_back(c);
      ghost_offsets_.push_back(static_cast<std::uint32_t>(ghost_source_.size()));
    }
  if (ghosts_.empty()) return;
  imaged_offsets_ = {0};
  for (std::size_t i = 0; i < n; ++i) {
    for (const auto& [g, w] : imaged[i]) {
      imaged_ghost_.push_back(g);
      imaged_weight_.push_back(w);
    }
    imaged_offsets_.push_back(static_cast<std::uint32_t>(imaged_ghost_.size()));
  }
  ghost_force_.assign(ghosts_.size(), Vec<D>::Zero());
  stencil_displacement_.assign(n, Vec<D>::Zero());
  stencil_velocity_.assign(n, Vec<D>::Zero());
  stencil_position_ = *reference_position_;
}

template class SolidBody<2>;
template class SolidBody<3>;

}  // namespace solid
