// The WCSPH fluid with its boundaries: the stages of one dual-criteria time step
// (Zhang et al. 2017a; seed paper Eqs. 2-4, 16-19). The time loop in fluid_run.cpp calls them in
// the order of the paper's flow chart.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "fluid_solver/fluid_body.hpp"
#include "fluid_solver/riemann_solver.hpp"
#include "sph/cell_grid.hpp"
#include "sph/kernel.hpp"
#include "sph/neighbour_list.hpp"
#include "sph/periodic_box.hpp"

namespace fluid {

struct TimeStepLimit {
  double value;
  std::string criterion;  // "acoustic", "advective", "viscous", ...
};

// The density's re-initialisation at each advection step, between the acoustic sub-steps that
// integrate the continuity equation.
enum class DensityReinitialisation {
  none,       // the continuity equation alone
  summation,  // rho_i = rho_0 sum_j V0_j W_ij / sigma_0, from the positions
  shepard,    // rho_i = sum_j m_j W_ij / sum_j V_j W_ij: a Shepard filter of the current density
};

template <int D>
class FluidSystem {
 public:
  FluidSystem(std::unique_ptr<FluidBody<D>> fluid, double particle_spacing, sph::Kernel<D> kernel,
              double reference_speed, sph::PeriodicBox<D> box);

  FluidBody<D>& fluid() { return *fluid_; }
  const FluidBody<D>& fluid() const { return *fluid_; }
  std::vector<std::unique_ptr<BoundaryBody<D>>>& boundaries() { return boundaries_; }
  const std::vector<std::unique_ptr<BoundaryBody<D>>>& boundaries() const { return boundaries_; }
  BoundaryBody<D>& add_boundary(std::unique_ptr<BoundaryBody<D>> body);

  const sph::Kernel<D>& kernel() const { return kernel_; }
  double particle_spacing() const { return dx_; }
  double reference_speed() const { return reference_speed_; }  // U_ref of the advection step
  const sph::PeriodicBox<D>& periodic_box() const { return box_; }
  const LowDissipationRiemannSolver& riemann() const { return riemann_; }
  double reference_number_density() const { return lattice_number_density_; }  // sigma_0

  // Settings that effects switch on.
  Vec<D> gravity = Vec<D>::Zero();
  bool free_surface_density = false;  // density re-initialisation with free-surface correction
  bool wall_tension = false;  // walls carry the fluid's tension: no floor on Eq. 18 (scene key)

  // --- advection step -------------------------------------------------------------------
  // Re-bins particles and rebuilds all pair lists with their kernel values. Every
  // `sort_interval` calls the fluid particles are also reordered by cell for memory locality.
  void update_configuration();
  // rho_i = rho_0 sum_j V0_j W_ij / sigma_0 over fluid and boundary neighbours; with the
  // free-surface correction rho_i = max(rho_i, rho_0) (particles near the surface lack
  // neighbours, not mass). Refreshes volumes m/rho.
  void density_summation();
  void shepard_density_filter();
  // Resets the prior acceleration to gravity; effects add to it afterwards.
  void reset_prior_acceleration();

  // --- acoustic step --------------------------------------------------------------------
  // First half: rho += drho/dt dt/2, p = EoS(rho), x += v dt/2, then the momentum equation
  // (Eq. 3 second line with Eq. 4's P*, boundaries by Eqs. 16, 18, 19), v += a dt, and the
  // second half's drift x += v dt/2.
  void pressure_relaxation(double dt);
  // Second half: the continuity equation (Eq. 3 first line with Eq. 4's U*),
  // rho += drho/dt dt/2. Call right after pressure_relaxation with the same dt.
  void density_relaxation(double dt);

  // --- time step criteria ----------------------------------------------------------------
  // The dual criteria of Zhang, Rezavand & Hu 2020 (J. Comput. Phys. 404, 109135), not the seed's
  // Eq. 22 (Eq. 22 is the single step of a lockstep FSI run, the minimum over both solvers):
  TimeStepLimit acoustic_time_step() const;   // 0.6 h / (c + |v|max)
  TimeStepLimit advection_time_step() const;  // 0.25 min(h / max(|v|max, U_ref), h^2 / nu)
  double max_speed() const;

  // --- loads on boundaries (Eqs. 20-21) ---------------------------------------------------
  // Fills boundary.force with the fluid's pressure and viscous force on each particle (over the
  // pairs of the last configuration update), and boundary.pressure with the kernel average of
  // the dummy pressures.
  // viscous_only: the viscous part alone (Eq. 21), which is the exact reaction of the viscosity
  // effect's boundary term when called right after the advection stages (same states).
  // with_dissipation false: without the Riemann dissipation of Eq. 16's p* (the limited
  // 1/2 beta rho c (U_L - U_R) term), so that a probe can report that term's share of the load.
  void compute_boundary_loads(BoundaryBody<D>& boundary, bool viscous_only = false,
                              bool with_dissipation = true);
  // The exact reaction of the last pressure_relaxation's boundary term on every particle of a
  // moving boundary (Eq. 20 with the very p*, volumes and pair geometry the fluid's momentum
  // update used): sum over a of it equals minus the fluid's momentum change from that boundary
  // divided by dt, to round-off. Empty for fixed walls (not recorded, no cost).
  const std::vector<Vec<D>>& momentum_reaction(const BoundaryBody<D>& boundary) const;
  // The part of momentum_reaction that the background pressure p_b of Eq. 2 contributes (p* of
  // every pair shifts by exactly p_b when both sides' pressures do): Eq. 20 with p* = p_b.
  // momentum_reaction minus this is the load of the gauge pressure p - p_b, which is what a
  // structure feels: p_b is a numerical device of the fluid (it keeps the particles from
  // separating), and pressures of outlets and free surfaces are gauge. All zero when p_b = 0.
  const std::vector<Vec<D>>& background_pressure_reaction(const BoundaryBody<D>& boundary) const;
  // One pair's term of it: boundary b's particle list.index[p] paired with fluid particle i.
  Vec<D> background_pressure_pair_force(std::size_t b, std::size_t i, std::size_t p) const {
    const auto& list = boundary_pairs_[b];
    return -(2.0 * boundaries_[b]->volume[list.index[p]] * fluid_->volume[i] *
             fluid_->eos.background_pressure * list.kernel_derivative[p]) *
           list.direction[p];
  }

  // The fluid's state at a coupling window's start, for implicit coupling's redo: the fluid
  // particle storage (every field) and the configuration count (it schedules the sorting).
  // Pair lists need no copy: a redo rebuilds them exactly when the first evaluation did.
  struct Checkpoint {
    typename sph::ParticleStorage<D>::Snapshot fluid;
    int configurations = 0;
  };
  Checkpoint checkpoint() const { return {fluid_->particles.snapshot(), configurations_}; }
  void restore(const Checkpoint& c) {
    fluid_->particles.restore(c.fluid);
    configurations_ = c.configurations;
  }

  const sph::NeighbourList<D>& fluid_pairs() const { return fluid_pairs_; }
  const sph::NeighbourList<D>& boundary_pairs(std::size_t b) const { return boundary_pairs_[b]; }
  std::size_t pair_count() const;
  std::size_t bytes() const;

  int sort_interval = 100;
  double acoustic_cfl = 0.6;    // acoustic step: 0.6 h / (c + |v|max)
  double advection_cfl = 0.25;  // advection step: 0.25 h / |v|max
  // How the density is re-initialised at each advection step (numerics.density_reinitialisation;
  // fluid_system.cpp, density_summation, says why the filter exists).
  DensityReinitialisation density_reinitialisation = DensityReinitialisation::summation;
  // Remove the hydrostatic part rho_bar g . r_ij of the pressure jump in the continuity
  // equation's Riemann dissipation (well-balanced reconstruction, fluid_system.cpp). Off by
  // default: it halves the resting column's floor-pressure error at the default advection step,
  // but the drift it removes also damped the free surface, whose noise the re-initialisation at
  // each advection step then pumps (README, "Hydrostatic reconstruction").
  bool hydrostatic_reconstruction = false;
  // With re-initialisation by summation: the continuity equation's wall term as the time
  // derivative of the summation's (half the mirrored velocity's); off by default, as it weakens
  // walls in impacts.
  bool summation_wall_rate = false;

 private:
  void sort_fluid_by_cell();

  std::unique_ptr<FluidBody<D>> fluid_;
  std::vector<std::unique_ptr<BoundaryBody<D>>> boundaries_;
  double dx_;
  sph::Kernel<D> kernel_;
  double reference_speed_;
  sph::PeriodicBox<D> box_;
  LowDissipationRiemannSolver riemann_;
  double lattice_number_density_;  // sigma_0 = sum_j V0 W_ij on a full lattice

  sph::CellGrid<D> fluid_grid_;
  std::vector<sph::CellGrid<D>> boundary_grids_;
  std::vector<bool> boundary_grid_built_;
  sph::NeighbourList<D> fluid_pairs_;
  std::vector<sph::NeighbourList<D>> boundary_pairs_;  // fluid targets, boundary sources
  int configurations_ = 0;
  std::vector<Vec<D>> pair_force_;        // scratch of compute_boundary_loads
  std::vector<double> filtered_density_;  // scratch of the Shepard re-initialisation
  std::vector<double> pair_pressure_;     // scratch of compute_boundary_loads
  std::vector<double> pair_weight_;  // scratch of compute_boundary_loads (per boundary particle)
  // Per moving boundary: the per-pair force of the momentum update, and its sum per particle.
  std::vector<std::vector<Vec<D>>> reaction_pair_force_;
  std::vector<std::vector<Vec<D>>> reaction_;
  // The background pressure's part of reaction_ (zeros when p_b = 0).
  std::vector<std::vector<Vec<D>>> background_reaction_;
  std::size_t boundary_index(const BoundaryBody<D>& boundary) const;
};

// sigma_0 = V0 sum_j W(|x_j - x_i|) over a regular lattice of spacing dx, self included.
template <int D>
double lattice_number_density(const sph::Kernel<D>& kernel, double dx);

}  // namespace fluid
