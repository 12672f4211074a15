// One TLSPH body: its particles, reference pairs, constitutive model and the effects it names,
// and the stages of one time step in the order of the paper's flow chart.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "solid_solver/chain_weight.hpp"
#include "solid_solver/constitutive_model.hpp"
#include "solid_solver/fracture_chains.hpp"
#include "solid_solver/gradient_formulation.hpp"
#include "solid_solver/hourglass_control.hpp"
#include "solid_solver/numerical_damping.hpp"
#include "solid_solver/rayleigh_damping.hpp"
#include "solid_solver/reference_neighbours.hpp"
#include "solid_solver/settling.hpp"
#include "solid_solver/solid_time_step.hpp"
#include "solid_solver/velocity_constraint.hpp"
#include "sph/kernel.hpp"
#include "sph/particle_storage.hpp"

namespace solid {

// Everything a body is built from; the scene loader and the tests fill it.
template <int D>
struct BodySetup {
  std::string name = "body";
  std::vector<Vec<D>> positions;  // reference configuration R [m]
  double spacing = 0.0;           // dx [m]
  double density = 0.0;           // rho0 [kg/m^3]
  sph::KernelType kernel = sph::KernelType::WendlandC2;
  double smoothing_ratio = 1.3;  // h / dx
  GradientFormulation formulation = GradientFormulation::first_order;
  std::unique_ptr<ConstitutiveModel<D>> model;
  std::optional<FractureParameters> fracture;
  std::optional<DampingParameters> damping;
  std::optional<HourglassParameters> hourglass;
  std::optional<RayleighParameters> rayleigh;  // damping of stated modal ratio (rayleigh_damping)
  std::optional<SettlingParameters> settling;  // velocity decay until a time (settling.hpp)
  std::optional<Vec<D>> gravity;
  bool contact = false;
  bool wall_contact = false;  // contact with the scene's walls (needs contact)
  bool coupling = false;      // loaded by a fluid through the coupler (Eq. 15's f^F terms)
  std::vector<VelocityConstraint<D>> constraints;
  std::vector<Vec<D>> initial_velocity;  // empty: at rest
  PairVisibility<D> pair_visibility;     // empty: all pairs within the support interact
};

// Energy bookkeeping of one body [J, or J/m in 2D].
// The energies a body accumulates over time rather than evaluates from its state; a window's
// redo (implicit coupling) restores them with the particle state.
struct WorkAccount {
  double damping = 0.0, settling = 0.0, hourglass = 0.0, fracture_release = 0.0;
};

struct BodyEnergy {
  double kinetic = 0.0;
  double stored = 0.0;  // elastic energy sum_i V_i psi(F_i)
  // Work the hourglass control's forces took from the motion since the start: held in its pair
  // springs or dissipated (the force derives from a potential only with F held fixed, so it is
  // accounted as work, like the damping's).
  double hourglass = 0.0;
  double gravity_potential = 0.0;
  double plastic_work = 0.0;   // dissipated by plasticity since the start
  double damping_work = 0.0;   // dissipated by the numerical and Rayleigh damping since the start
  double settling_work = 0.0;  // kinetic energy removed by the settling effect
  double fracture_release = 0.0;  // stored energy lost when chains broke
};

template <int D>
class SolidBody {
 public:
  explicit SolidBody(BodySetup<D> setup);

  const std::string& name() const { return name_; }
  std::size_t size() const { return storage_.size(); }
  sph::ParticleStorage<D>& storage() { return storage_; }
  const sph::ParticleStorage<D>& storage() const { return storage_; }
  const ReferenceNeighbours<D>& neighbours() const { return neighbours_; }
  const ConstitutiveModel<D>& model() const { return *model_; }
  const FractureChains<D>* fracture() const { return fracture_.get(); }
  FractureChains<D>* fracture() { return fracture_.get(); }
  const std::vector<VelocityConstraint<D>>& constraints() const { return constraints_; }
  bool has_contact() const { return contact_; }
  bool has_wall_contact() const { return wall_contact_; }
  const std::optional<RayleighParameters>& rayleigh() const { return rayleigh_; }
  double spacing() const { return spacing_; }
  double smoothing_length() const { return kernel_.h(); }
  double density() const { return density_; }
  double wave_speed() const { return wave_speed_; }
  // Acoustic stiffening by corrections grown since the start (1 without fracture).
  double correction_stiffening() const {
    return std::sqrt(std::max(1.0, largest_correction_ / initial_largest_correction_));
  }
  WorkAccount work_account() const {
    return {damping_work_, settling_work_, hourglass_work_, fracture_release_};
  }
  void restore_work_account(const WorkAccount& w) {
    damping_work_ = w.damping;
    settling_work_ = w.settling;
    hourglass_work_ = w.hourglass;
    fracture_release_ = w.fracture_release;
  }
  GradientFormulation formulation() const { return formulation_; }
  // omega_max of this body's formulation and clamp over that of the seed's scheme (B0, clamp by
  // particles) on the same body: the factor by which its acoustic step is shorter
  // (stiffness_frequency.hpp).
  double formulation_stiffening() const { return formulation_stiffening_; }
  // Largest natural frequency of the linearised internal force with the given formulation's
  // gradient (power iteration; costs some 160 force evaluations) [1/s].
  // A mirrored clamp's images are included; seed_frequency() is B0 with the clamp by particles.
  double largest_frequency(GradientFormulation formulation) const;
  // The same for an isotropic linear operator of the given constants in place of the model's.
  double largest_frequency(GradientFormulation formulation, const ElasticConstants& elastic) const;
  double seed_frequency() const;
  // Largest decay rate of the linearised Kelvin-Voigt damping, gamma_max = the largest eigenvalue
  // of M^-1 C, C the viscous operator (0 without damping) [1/s].
  double damping_rate() const { return damping_rate_; }
  double stiffest_damping_ratio() const { return stiffest_damping_ratio_; }

  std::vector<Vec<D>>& position() { return *position_; }
  const std::vector<Vec<D>>& position() const { return *position_; }
  const std::vector<Vec<D>>& reference_position() const { return *reference_position_; }
  std::vector<Vec<D>>& velocity() { return *velocity_; }
  const std::vector<Vec<D>>& velocity() const { return *velocity_; }
  const std::vector<Vec<D>>& acceleration() const { return *acceleration_; }
  const std::vector<double>& volume() const { return *volume_; }
  const std::vector<double>& mass() const { return *mass_; }
  const std::vector<Mat<D>>& deformation_gradient() const { return *deformation_gradient_; }
  const std::vector<Mat<D>>& correction() const { return *correction_; }
  // Force from contact on each particle, or nullptr when contact is off [N, N/m in 2D].
  std::vector<Vec<D>>* contact_force() { return contact_force_; }
  // Fluid force on each particle (Eqs. 20-21, held over the sub-steps of a coupling window), or
  // nullptr when the body is not coupled [N, N/m in 2D].
  std::vector<Vec<D>>* fluid_force() { return fluid_force_; }
  const std::vector<Vec<D>>* fluid_force() const { return fluid_force_; }
  const std::vector<Vec<D>>* contact_force() const { return contact_force_; }

  // --- stages of a step (velocity Verlet: kick, drift, forces, kick) ---
  void kick(double half_step);  // v += dt/2 a, then the velocity constraints
  void drift(double step);      // r += dt v
  // kick then drift in one pass over the particles (the constrained ones drift after the
  // constraints have set their velocity, as in kick(); drift()): the same values, one loop less.
  void kick_and_drift(double half_step, double step);
  // F (Eq. 13), stress from the model (+ damping), P B0 and density rho0 / J.
  void compute_stress(double step);
  // Eq. 23 damage and chain update; re-evaluates B0 where chains changed. Returns true if
  // any chain changed (contact candidates must then be refreshed).
  bool update_fracture();
  // Eqs. 11-12 / 24 plus gravity and contact forces.
  // `step`: the step that led to this state, for the work of non-conservative forces over it.
  void compute_acceleration(double step);
  // The settling effect after a step that ended at `time`: v *= exp(-dt / time_constant) while
  // time <= duration.
  void settle(double time, double step);

  SolidTimeStep time_step() const;
  BodyEnergy energy() const;
  double max_speed() const;
  bool all_finite() const;

 private:
  // Checkpoints save and restore the state below (solid_checkpoint.cpp).
  template <int>
  friend struct SolidStateFile;

  template <class Fn>
  void with_chain_weight(const Fn& fn) const {
    if (fracture_)
      fn(ChainFactors{fracture_->factors().data()});
    else
      fn(FullChains{});
  }
  void apply_constraints();
  void drift_particle(std::size_t i, double step) {
    (*position_)[i] += step * (*velocity_)[i];
    (*displacement_)[i] = (*position_)[i] - (*reference_position_)[i];  // Eq. 5
  }
  void build_clamp_images();
  // Displacement, velocity and position as the stencils see them: the particles' own, except
  // that a mirrored clamp's particles take the image of the free material (clamp_mirror.hpp).
  void update_stencil_fields();
  const std::vector<Vec<D>>& stencil_displacement() const {
    return ghosts_.empty() ? *displacement_ : stencil_displacement_;
  }
  const std::vector<Vec<D>>& stencil_velocity() const {
    return ghosts_.empty() ? *velocity_ : stencil_velocity_;
  }
  const std::vector<Vec<D>>& stencil_position() const {
    return ghosts_.empty() ? *position_ : stencil_position_;
  }
  template <class Weight>
  Vec<D> hourglass_force_on(std::size_t i, const Weight& weight) const;
  // The internal force (m_i times Eq. 11/24) of particle i, and its hourglass force into
  // `hourglass`, from one pass over its pairs (first-order formulation only).
  template <class Weight>
  Vec<D> internal_and_hourglass_force_on(std::size_t i, const Weight& weight,
                                         Vec<D>& hourglass) const;

  std::string name_;
  GradientFormulation formulation_;
  // Pair weights of a formulation other than first_order, and V_i P_i for its force.
  std::optional<PairGradients<D>> pair_gradients_;
  std::vector<Mat<D>> volume_stress_;
  double formulation_stiffening_ = 1.0;
  double spacing_;
  double density_;
  sph::Kernel<D> kernel_;
  sph::ParticleStorage<D> storage_;
  std::unique_ptr<ConstitutiveModel<D>> model_;
  ReferenceNeighbours<D> neighbours_;
  std::unique_ptr<FractureChains<D>> fracture_;
  std::optional<DampingParameters> damping_;
  std::optional<HourglassParameters> hourglass_;
  std::vector<double> hourglass_scale_;  // per pair entry, when hourglass control is on
  double hourglass_frequency_ = 0.0;     // omega_hg of solid_time_step.hpp [1/s]
  double damping_viscosity_ = 0.0;       // eta [Pa s]
  double damping_rate_ = 0.0;            // gamma_max of M^-1 C [1/s]
  double stiffest_damping_ratio_ = 0.0;  // gamma_max / (2 omega_max), solid_time_step.hpp
  std::optional<Vec<D>> gravity_;
  bool contact_;
  bool wall_contact_ = false;
  std::optional<RayleighParameters> rayleigh_;
  std::optional<SettlingParameters> settling_;
  double settling_work_ = 0.0;
  std::vector<VelocityConstraint<D>> constraints_;
  std::vector<unsigned char> constrained_;            // bit d: axis d of this particle is imposed
  std::vector<std::uint32_t> constrained_particles_;  // those with any axis imposed, ascending
  std::vector<Mat<D>> rate_of_F_;  // dF/dt of this step, when damping needs it (compute_stress)
  // Mirrored clamp particles ("ghosts"): u_g = -sum_k weight_k u_source_k in the stencils; per
  // particle, the ghosts that image it (for the chain rule of the force), and the force the free
  // material's stresses exert on each ghost.
  std::vector<std::uint32_t> ghosts_;
  std::vector<std::uint32_t> ghost_offsets_, ghost_source_;
  std::vector<double> ghost_weight_;
  std::vector<std::uint32_t> imaged_offsets_, imaged_ghost_;
  std::vector<double> imaged_weight_;
  std::vector<unsigned char> is_ghost_;
  std::vector<Vec<D>> ghost_force_;
  std::vector<Vec<D>> stencil_displacement_, stencil_velocity_, stencil_position_;
  double wave_speed_;
  // Largest eigenvalue of any B0 now, and at the start. A particle whose B0 grew (a crack face
  // with a thin support) responds stiffer, by sqrt of the growth; the acoustic step shrinks by
  // the same factor so that such particles stay stable.
  double largest_correction_ = 1.0;
  double initial_largest_correction_ = 1.0;
  void update_largest_correction(const std::vector<std::uint32_t>* changed);

  std::vector<Vec<D>>* position_;
  std::vector<Vec<D>>* reference_position_;
  std::vector<Vec<D>>* displacement_;
  std::vector<Vec<D>>* velocity_;
  std::vector<Vec<D>>* acceleration_;
  std::vector<double>* volume_;
  std::vector<double>* mass_;
  std::vector<double>* current_density_;
  std::vector<Mat<D>>* deformation_gradient_;
  std::vector<Mat<D>>* correction_;
  std::vector<Mat<D>>* corrected_stress_;  // P_i B0_i
  std::vector<double>* damage_ = nullptr;
  // Per particle, the smallest moment eigenvalue below which a re-evaluated B0 is refused
  // (fracturing bodies only; correction_matrix.hpp).
  std::vector<double> fracture_minimum_eigenvalue_;
  std::vector<Vec<D>>* contact_force_ = nullptr;
  std::vector<Vec<D>>* fluid_force_ = nullptr;
  std::vector<double> damping_power_;  // per unit reference volume, this step [W/m^3]
  double damping_work_ = 0.0;
  double fracture_release_ = 0.0;
  // The hourglass forces of the last evaluation (a storage field, so a window's redo restores
  // them) and the work they did since the start.
  std::vector<Vec<D>>* hourglass_force_ = nullptr;
  std::vector<double> hourglass_power_;  // per particle, this step [W]
  double hourglass_work_ = 0.0;
};

}  // namespace solid
