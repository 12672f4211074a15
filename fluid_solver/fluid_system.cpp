#include "fluid_solver/fluid_system.hpp"

#include <tbb/parallel_for.h>
#include <tbb/parallel_reduce.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "fluid_solver/boundary_interaction.hpp"

namespace fluid {

namespace {

// Particles per task: large enough that a task outweighs TBB's scheduling cost (~1 us),
// small enough that two cores share a 7,000-particle body evenly.
constexpr std::size_t grain = 512;

template <class Body>
void parallel_particles(std::size_t n, Body&& body) {
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, n, grain), [&](const auto& range) {
    for (std::size_t i = range.begin(); i != range.end(); ++i) body(i);
  });
}

// Two pairs' a . e side by side, [a0 . e0, a1 . e1], with Eigen's order of the dot product's
// sum (component 0 first), so each lane is the bits of Vec::dot.
template <int D>
Pack2 dots(const Vec<D>& a0, const Vec<D>& a1, const Vec<D>& e0, const Vec<D>& e1) {
  Pack2 s = Pack2::of(a0[0], a1[0]) * Pack2::of(e0[0], e1[0]);
  for (int k = 1; k < D; ++k) s = s + Pack2::of(a0[k], a1[k]) * Pack2::of(e0[k], e1[k]);
  return s;
}

// The fluid's state of two neighbours j0, j1, side by side.
inline Pack2 pair_of(const std::vector<double>& field, std::uint32_t j0, std::uint32_t j1) {
  return Pack2::of(field[j0], field[j1]);
}

// Fluid pairs p and p + 1 of particle i in two lanes: the Riemann states of i (left) and of
// the neighbours (right), velocities projected on each pair's e_ij, the neighbours' volumes and
// dW/dr. Each lane holds the bits the one-pair loops compute.
template <int D>
struct TwoPairs {
  const Vec<D>& e0;
  const Vec<D>& e1;
  BasicRiemannState<Pack2> left, right;
  Pack2 volume, kernel_derivative;
};
// Forced inline: as a call it returned the lanes through memory (1.37 times the run's
// instructions, cachegrind).
template <int D>
[[gnu::always_inline]] inline TwoPairs<D> two_pairs(const FluidBody<D>& f,
                                                    const sph::NeighbourList<D>& list,
                                                    std::size_t i, std::uint32_t p) {
  const std::uint32_t j0 = list.index[p], j1 = list.index[p + 1];
  const Vec<D>& e0 = list.direction[p];
  const Vec<D>& e1 = list.direction[p + 1];
  return {e0,
          e1,
          {Pack2::of(f.density[i], f.density[i]), dots<D>(f.velocity[i], f.velocity[i], e0, e1),
           Pack2::of(f.pressure[i], f.pressure[i])},
          {pair_of(f.density, j0, j1), dots<D>(f.velocity[j0], f.velocity[j1], e0, e1),
           pair_of(f.pressure, j0, j1)},
          pair_of(f.volume, j0, j1),
          Pack2::load(&list.kernel_derivative[p])};
}

}  // namespace

template <int D>
double lattice_number_density(const sph::Kernel<D>& kernel, double dx) {
  const int reach = static_cast<int>(std::ceil(kernel.support() / dx)) + 1;
  const double cell_volume = std::pow(dx, D);
  double sum = 0.0;
  std::array<int, D> k;
  k.fill(-reach);
  while (true) {
    double r2 = 0.0;
    for (int d = 0; d < D; ++d) r2 += std::pow(k[d] * dx, 2);
    sum += kernel.value(std::sqrt(r2));
    int d = 0;
    while (d < D && k[d] == reach) k[d++] = -reach;
    if (d == D) break;
    ++k[d];
  }
  return sum * cell_volume;
}

template <int D>
FluidSystem<D>::FluidSystem(std::unique_ptr<FluidBody<D>> fluid, double particle_spacing,
                            sph::Kernel<D> kernel, double reference_speed, sph::PeriodicBox<D> box)
    : fluid_(std::move(fluid)),
      dx_(particle_spacing),
      kernel_(kernel),
      reference_speed_(reference_speed),
      box_(box),
      riemann_(fluid_->eos.sound_speed),
      lattice_number_density_(lattice_number_density(kernel, particle_spacing)) {}

template <int D>
BoundaryBody<D>& FluidSystem<D>::add_boundary(std::unique_ptr<BoundaryBody<D>> body) {
  boundaries_.push_back(std::move(body));
  boundary_grids_.emplace_back();
  boundary_grid_built_.push_back(false);
  boundary_pairs_.emplace_back();
  reaction_pair_force_.emplace_back();
  reaction_.emplace_back();
  background_reaction_.emplace_back();
  return *boundaries_.back();
}

template <int D>
void FluidSystem<D>::sort_fluid_by_cell() {
  fluid_grid_.build(fluid_->position, kernel_.support(), box_);
  fluid_->particles.reorder(fluid_grid_.sorted());
}

template <int D>
void FluidSystem<D>::update_configuration() {
  FluidBody<D>& f = *fluid_;
  if (box_.any()) {
    parallel_particles(f.size(), [&](std::size_t i) { box_.wrap(f.position[i]); });
  }
  if (sort_interval > 0 && configurations_ % sort_interval == 0) sort_fluid_by_cell();
  ++configurations_;

  fluid_grid_.build(f.position, kernel_.support(), box_);
  sph::build_neighbour_list(fluid_pairs_, f.position, f.position, fluid_grid_, kernel_, box_, true);
  for (std::size_t b = 0; b < boundaries_.size(); ++b) {
    BoundaryBody<D>& wall = *boundaries_[b];
    if (wall.moving || !boundary_grid_built_[b]) {
      boundary_grids_[b].build(wall.position, kernel_.support(), box_);
      boundary_grid_built_[b] = true;
    }
    sph::build_neighbour_list(boundary_pairs_[b], f.position, wall.position, boundary_grids_[b],
                              kernel_, box_, false);
  }
}

// The Shepard filter as re-initialisation (the filter of SPHysics, Gomez-Gesteira et al. 2012,
// Comput. Geosci. 48; a zeroth-order form of Colagrossi & Landrini's 2003 MLS re-initialisation).
// Why not the summation: rho_0 sum_j V0_j W_ij / sigma_0 reads the particles' disorder as density,
// and c^2 turns a kernel sum off by 0.06 % into kPa of pressure. A 1.2 m column at rest (dx 10 mm,
// c = 68.6 m/s) took pressure jumps of 1-3 kPa RMS at each re-initialisation against a floor
// pressure of 11.8 kPa, and rang at 12-19 % of it; more often (shorter advection steps) rang more.
// The filter averages the continuity equation's own density, so a uniform density stays uniform
// however the particles sit, and the normalisation removes the kernel's deficit at a free
// surface. The free-surface clamp at rho_0 is kept all the same, against tension at the surface.
// The same column rang at 0.7-2.9 %.
template <int D>
void FluidSystem<D>::shepard_density_filter() {
  FluidBody<D>& f = *fluid_;
  const double self = kernel_.value(0.0);
  filtered_density_.resize(f.size());
  parallel_particles(f.size(), [&](std::size_t i) {
    double mass = f.mass[i] * self;
    double volume = f.mass[i] / f.density[i] * self;
    for (auto p = fluid_pairs_.begin(i); p < fluid_pairs_.end(i); ++p) {
      const std::uint32_t j = fluid_pairs_.index[p];
      const double w = kernel_.value(fluid_pairs_.distance[p]);
      mass += f.mass[j] * w;
      volume += f.mass[j] / f.density[j] * w;
    }
    filtered_density_[i] = mass / volume;
  });
  // Written after every particle has read its neighbours' densities.
  const double rho0 = f.eos.reference_density;
  parallel_particles(f.size(), [&](std::size_t i) {
    f.density[i] =
        free_surface_density ? std::max(filtered_density_[i], rho0) : filtered_density_[i];
    f.volume[i] = f.mass[i] / f.density[i];
  });
}

template <int D>
void FluidSystem<D>::density_summation() {
  if (density_reinitialisation == DensityReinitialisation::shepard) {
    shepard_density_filter();
    return;
  }
  FluidBody<D>& f = *fluid_;
  const double rho0 = f.eos.reference_density;
  const double self = kernel_.value(0.0);
  const double inv_sigma0 = 1.0 / lattice_number_density_;
  parallel_particles(f.size(), [&](std::size_t i) {
    // V0_j = m_j / rho_0: the reference volumes, so that an undisturbed lattice gives rho_0.
    double sigma = f.mass[i] / rho0 * self;
    for (auto p = fluid_pairs_.begin(i); p < fluid_pairs_.end(i); ++p)
      sigma += f.mass[fluid_pairs_.index[p]] / rho0 * kernel_.value(fluid_pairs_.distance[p]);
    for (std::size_t b = 0; b < boundaries_.size(); ++b) {
      const auto& list = boundary_pairs_[b];
      const auto& volume = boundaries_[b]->volume;
      for (auto p = list.begin(i); p < list.end(i); ++p)
        sigma += volume[list.index[p]] * kernel_.value(list.distance[p]);
    }
    if (density_reinitialisation == DensityReinitialisation::summation) {
      double rho = rho0 * sigma * inv_sigma0;
      if (free_surface_density) rho = std::max(rho, rho0);
      f.density[i] = rho;
    }
    f.volume[i] = f.mass[i] / f.density[i];
  });
}

template <int D>
void FluidSystem<D>::reset_prior_acceleration() {
  FluidBody<D>& f = *fluid_;
  std::fill(f.prior_acceleration.begin(), f.prior_acceleration.end(), gravity);
}

template <int D>
void FluidSystem<D>::pressure_relaxation(double dt) {
  FluidBody<D>& f = *fluid_;
  const double half = 0.5 * dt;
  parallel_particles(f.size(), [&](std::size_t i) {
    f.density[i] += f.density_rate[i] * half;
    f.pressure[i] = f.eos.pressure(f.density[i]);
    f.volume[i] = f.mass[i] / f.density[i];
    f.position[i] += f.velocity[i] * half;
  });

  const double p_floor = dummy_pressure_floor(f.eos, wall_tension);
  for (std::size_t b = 0; b < boundaries_.size(); ++b) {
    if (boundaries_[b]->moving) reaction_pair_force_[b].resize(boundary_pairs_[b].pairs());
  }
  parallel_particles(f.size(), [&](std::size_t i) {
    const double rho_i = f.density[i];
    const double p_i = f.pressure[i];
    const Vec<D> v_i = f.velocity[i];
    Vec<D> sum = Vec<D>::Zero();
    // Eq. 3, momentum: dv_i/dt = -2 sum_j m_j P* / (rho_i rho_j) grad_i W_ij, and
    // grad_i W_ij = -dW/dr e_ij with e_ij from i to j; m_j / rho_j = V_j and the common 2/rho_i
    // is applied once after the sum.
    // Two pairs at a time (pair_pack.hpp): per pair the same operations as the loop below, and
    // the terms added in the same order, so the same bits in half the instructions.
    auto p = fluid_pairs_.begin(i);
    for (; p + 1 < fluid_pairs_.end(i); p += 2) {
      const TwoPairs<D> two = two_pairs(f, fluid_pairs_, i, p);
      const Pack2 p_star = riemann_.interface_pressure(two.left, two.right);
      const Pack2 factor = two.volume * p_star * two.kernel_derivative;
      sum += factor.first() * two.e0;
      sum += factor.second() * two.e1;
    }
    for (; p < fluid_pairs_.end(i); ++p) {
      const std::uint32_t j = fluid_pairs_.index[p];
      const Vec<D>& e = fluid_pairs_.direction[p];
      const double p_star = riemann_.interface_pressure(
          {rho_i, v_i.dot(e), p_i}, {f.density[j], f.velocity[j].dot(e), f.pressure[j]});
      sum += (f.volume[j] * p_star * fluid_pairs_.kernel_derivative[p]) * e;
    }
    // Eq. 16 divided by m_i: the boundary particles' dummy states (Eqs. 18-19).
    for (std::size_t b = 0; b < boundaries_.size(); ++b) {
      const BoundaryBody<D>& wall = *boundaries_[b];
      const auto& list = boundary_pairs_[b];
      for (auto p = list.begin(i); p < list.end(i); ++p) {
        const std::uint32_t a = list.index[p];
        const Vec<D>& e = list.direction[p];
        const double p_d = dummy_pressure<D>(p_i, rho_i, list.distance[p], e, gravity,
                                             wall.acceleration[a], p_floor);
        const double rho_d = f.eos.density(p_d);
        const Vec<D> v_d = dummy_velocity<D>(v_i, wall.velocity[a]);
        const double p_star =
            boundary_interface_pressure(riemann_, p_i, rho_i, p_d, rho_d, (v_i - v_d).dot(e));
        const Vec<D> term = (wall.volume[a] * p_star * list.kernel_derivative[p]) * e;
        sum += term;
        // m_i (2 / rho_i) term is this pair's force on i; its reaction acts on a (Eq. 20).
        if (wall.moving) reaction_pair_force_[b][p] = (-2.0 * f.volume[i]) * term;
      }
    }
    f.acceleration[i] = (2.0 / rho_i) * sum + f.prior_acceleration[i];
  });
  // Gathered per boundary particle in a fixed order (deterministic, no atomics).
  for (std::size_t b = 0; b < boundaries_.size(); ++b) {
    if (!boundaries_[b]->moving) continue;
    const auto& list = boundary_pairs_[b];
    std::vector<Vec<D>>& reaction = reaction_[b];
    reaction.assign(boundaries_[b]->size(), Vec<D>::Zero());
    for (std::size_t p = 0; p < list.pairs(); ++p)
      reaction[list.index[p]] += reaction_pair_force_[b][p];
    std::vector<Vec<D>>& background = background_reaction_[b];
    background.assign(boundaries_[b]->size(), Vec<D>::Zero());
    if (f.eos.background_pressure <= 0.0) continue;
    for (std::size_t i = 0; i < f.size(); ++i) {  // the volumes the momentum update used
      for (auto p = list.begin(i); p < list.end(i); ++p)
        background[list.index[p]] += background_pressure_pair_force(b, i, p);
    }
  }
  // Updates only after every pair has read the old state: a neighbour's velocity must not
  // change under a particle's sum (that would make results depend on thread timing). The first
  // half drift of the density relaxation rides on the same pass.
  parallel_particles(f.size(), [&](std::size_t i) {
    f.velocity[i] += f.acceleration[i] * dt;
    f.position[i] += f.velocity[i] * half;
  });
}

template <int D>
void FluidSystem<D>::density_relaxation(double dt) {
  FluidBody<D>& f = *fluid_;
  const double half = 0.5 * dt;
  // (The drift x += v dt/2 was done at the end of pressure_relaxation.)
  // Hydrostatic reconstruction (well-balanced): the Riemann states are taken at the pair's
  // midpoint with the hydrostatic pressure rho g . r carried from each particle, so the pressure
  // jump of Eq. 4 loses its hydrostatic part rho_bar g . r_ij (r_ij = d e_ij from i to j) and
  // U* gains rho_bar g . r_ij / (2 rho_bar c) = d (g . e_ij) / (2 c). The dissipation then acts on
  // the dynamic pressure only: a column at rest under gravity keeps d rho/dt = 0 where the
  // kernel's support is cut (free surface, the rows above a wall), which it otherwise does not.
  // The same idea as the hydrostatic correction of the density diffusion term in delta-SPH
  // (Fourtakas et al. 2019, Comput. Fluids 190) and the hydrostatic reconstruction of
  // well-balanced finite-volume schemes (Audusse et al. 2004, SIAM J. Sci. Comput. 25).
  const bool reconstruct = hydrostatic_reconstruction && gravity.squaredNorm() > 0.0;
  const double hydrostatic_velocity = 0.5 / riemann_.sound_speed();
  // numerics.summation_wall_rate (off by default): with the density re-initialised by summation at
  // each advection step, the wall pairs' term halved, to the time derivative of the summation's
  // wall term rho_i sum_a V_a W_ia (the wall particle's own velocity as the dummy's, U* = (v_i +
  // v_a) . e / 2), so that the continuity equation integrates between two summations what the next
  // one will count. The mirrored velocity's term is twice that: as soon as a particle moves along a
  // wall normal, the summation resets half of the compression (or expansion) the continuity
  // equation built next to the wall, once per advection step, which makes the solution depend on
  // that step. Measured, one change each: configs/channel_cylinder.yaml at D/dx = 10, c_D over [4,
  // 12] s 6.51 (SE 0.05) -> 5.94 (SE 0.07) at the default step, 6.36 (SE 0.06) -> 6.09 (SE 0.04) at
  // half of it with the shifting's rate kept (tests/fluid/test_cylinder_drag.cpp);
  // configs/hydrostatic.yaml at dx = 1 cm (with numerics.hydrostatic_reconstruction on, then the
  // default), floor pressure against rho g H (mean over 1-2 s) at advection steps of 1, 1/2 and 1/4
  // of the default: -1.56, -0.84, -0.75 % -> -0.49, -0.64, -0.79 % (-0.45 and -0.14 at steps 1 and
  // 1/4 from a build that differs in round-off only); at acoustic_cfl 0.55 (steps 1 and 1/4):
  // -1.01, +0.07 % -> -0.92, -1.09 %, i.e. the step's share gone to within this measure's spread
  // (0.4 % when only the acoustic step changes, 0.65 % between round-off variants). Without the
  // hydrostatic reconstruction (off by default now), steps 1 and 1/4: -3.47, -0.69 % -> -3.04,
  // -0.33 %: there the reconstruction's share of the step dependence is the larger one. Not the
  // default: in impacts the mirrored term is the wall's stiffness, and without it tests/stability's
  // water column striking a wall at 20 m/s lost a particle through the wall (t = 0.019 s), the
  // light flap with explicit coupling and the stiff aluminium baffle failed too; with the halving
  // blended back to the full term by the Riemann limiter of the jump 2 (v_i - v_a) . e, the same
  // three failed.
  // Without re-initialisation by summation (none, or the Shepard filter, which averages the
  // continuity equation's own density) the mirrored velocity's full term stays.
  const double wall_rate_factor =
      density_reinitialisation == DensityReinitialisation::summation && summation_wall_rate ? 0.5
                                                                                            : 1.0;

  parallel_particles(f.size(), [&](std::size_t i) {
    const double rho_i = f.density[i];
    const double p_i = f.pressure[i];
    const Vec<D> v_i = f.velocity[i];
    double rate = 0.0;
    // Eq. 3, continuity: d rho_i/dt = 2 rho_i sum_j (m_j/rho_j) (U* - v_i . e_ij) dW/dr.
    // Two pairs at a time, as in pressure_relaxation.
    auto p = fluid_pairs_.begin(i);
    for (; p + 1 < fluid_pairs_.end(i); p += 2) {
      const TwoPairs<D> two = two_pairs(f, fluid_pairs_, i, p);
      Pack2 u_star = riemann_.interface_velocity(two.left, two.right);
      if (reconstruct) {
        u_star = u_star + hydrostatic_velocity * Pack2::load(&fluid_pairs_.distance[p]) *
                              dots<D>(gravity, gravity, two.e0, two.e1);
      }
      const Pack2 term = two.volume * (u_star - two.left.velocity) * two.kernel_derivative;
      rate += term.first();
      rate += term.second();
    }
    for (; p < fluid_pairs_.end(i); ++p) {
      const std::uint32_t j = fluid_pairs_.index[p];
      const Vec<D>& e = fluid_pairs_.direction[p];
      const double u_i = v_i.dot(e);
      double u_star = riemann_.interface_velocity(
          {rho_i, u_i, p_i}, {f.density[j], f.velocity[j].dot(e), f.pressure[j]});
      if (reconstruct) u_star += hydrostatic_velocity * fluid_pairs_.distance[p] * gravity.dot(e);
      rate += f.volume[j] * (u_star - u_i) * fluid_pairs_.kernel_derivative[p];
    }
    // Boundaries: with the mirrored dummy velocity (Eq. 19) the interface velocity is the
    // boundary's own, U* = v_a . e, and the pair's term V_a (v_a - v_i) . e dW/dr.
    for (std::size_t b = 0; b < boundaries_.size(); ++b) {
      const BoundaryBody<D>& wall = *boundaries_[b];
      const auto& list = boundary_pairs_[b];
      for (auto p = list.begin(i); p < list.end(i); ++p) {
        const std::uint32_t a = list.index[p];
        rate += wall_rate_factor * wall.volume[a] *
                (wall.velocity[a] - v_i).dot(list.direction[p]) * list.kernel_derivative[p];
      }
    }
    f.density_rate[i] = 2.0 * rho_i * rate;
  });
  parallel_particles(f.size(), [&](std::size_t i) { f.density[i] += f.density_rate[i] * half; });
}

template <int D>
double FluidSystem<D>::max_speed() const {
  const FluidBody<D>& f = *fluid_;
  const double max2 = tbb::parallel_reduce(
      tbb::blocked_range<std::size_t>(0, f.size(), 4096), 0.0,
      [&](const auto& range, double m) {
        for (std::size_t i = range.begin(); i != range.end(); ++i)
          m = std::max(m, f.velocity[i].squaredNorm());
        return m;
      },
      [](double a, double b) { return std::max(a, b); });
  return std::sqrt(max2);
}

template <int D>
TimeStepLimit FluidSystem<D>::acoustic_time_step() const {
  return {acoustic_cfl * kernel_.h() / (riemann_.sound_speed() + max_speed()), "acoustic"};
}

template <int D>
TimeStepLimit FluidSystem<D>::advection_time_step() const {
  const double h = kernel_.h();
  const double speed = std::max(max_speed(), reference_speed_);
  TimeStepLimit limit{advection_cfl * h / speed, "advective"};
  const double nu = fluid_->dynamic_viscosity / fluid_->eos.reference_density;
  if (nu > 0.0 && advection_cfl * h * h / nu < limit.value) {
    limit = {advection_cfl * h * h / nu, "viscous"};
  }
  return limit;
}

template <int D>
std::size_t FluidSystem<D>::boundary_index(const BoundaryBody<D>& wall) const {
  for (std::size_t b = 0; b < boundaries_.size(); ++b) {
    if (boundaries_[b].get() == &wall) return b;
  }
  throw std::logic_error("boundary not part of this fluid system");
}

template <int D>
const std::vector<Vec<D>>& FluidSystem<D>::momentum_reaction(const BoundaryBody<D>& wall) const {
  return reaction_[boundary_index(wall)];
}

template <int D>
const std::vector<Vec<D>>& FluidSystem<D>::background_pressure_reaction(
    const BoundaryBody<D>& wall) const {
  return background_reaction_[boundary_index(wall)];
}

template <int D>
void FluidSystem<D>::compute_boundary_loads(BoundaryBody<D>& wall, bool viscous_only,
                                            bool with_dissipation) {
  const FluidBody<D>& f = *fluid_;
  const std::size_t b = boundary_index(wall);

  // The same pairs the fluid's momentum equation used, so that the load on the boundary is the
  // exact reaction of the boundary's force on the fluid (momentum is conserved across the
  // interface). Per-pair values are computed in parallel over fluid particles, then gathered
  // per boundary particle in a fixed order (deterministic, no atomics).
  const auto& list = boundary_pairs_[b];
  pair_force_.resize(list.pairs());
  pair_pressure_.resize(list.pairs());
  const double h = kernel_.h();
  const double eta = f.dynamic_viscosity * f.viscous_normalisation;  // as the viscosity effect's
  const double p_floor = dummy_pressure_floor(f.eos, wall_tension);
  parallel_particles(f.size(), [&](std::size_t i) {
    const double rho_i = f.density[i];
    const double p_i = f.pressure[i];
    const Vec<D>& v_i = f.velocity[i];
    for (auto p = list.begin(i); p < list.end(i); ++p) {
      const std::uint32_t a = list.index[p];
      const Vec<D>& e_ia = list.direction[p];  // from fluid particle i to boundary particle a
      const double p_d = dummy_pressure<D>(p_i, rho_i, list.distance[p], e_ia, gravity,
                                           wall.acceleration[a], p_floor);
      const double rho_d = f.eos.density(p_d);
      const Vec<D> v_d = dummy_velocity<D>(v_i, wall.velocity[a]);
      const double p_star = boundary_interface_pressure(
          riemann_, p_i, rho_i, p_d, rho_d, with_dissipation ? (v_i - v_d).dot(e_ia) : 0.0);
      const double volumes = wall.volume[a] * f.volume[i];
      // Eq. 20: the reaction of Eq. 16, pushing a away from i.
      Vec<D> force = viscous_only
                         ? Vec<D>::Zero()
                         : Vec<D>(-(2.0 * volumes * p_star * list.kernel_derivative[p]) * e_ia);
      // Eq. 21 with v_a^d the mirror of v_i about v_a: v_a^d - v_i = 2 (v_a - v_i).
      if (eta > 0.0) {
        force += volumes * viscous_pair_term<D>(eta, Vec<D>(v_d - v_i), list.distance[p], h,
                                                list.kernel_derivative[p]);
      }
      pair_force_[p] = force;
      pair_pressure_[p] = p_d;
    }
  });
  std::fill(wall.force.begin(), wall.force.end(), Vec<D>::Zero());
  std::vector<double>& weight = pair_weight_;
  weight.assign(wall.size(), 0.0);
  std::fill(wall.pressure.begin(), wall.pressure.end(), 0.0);
  for (std::size_t i = 0; i < f.size(); ++i) {
    for (auto p = list.begin(i); p < list.end(i); ++p) {
      const std::uint32_t a = list.index[p];
      const double w = kernel_.value(list.distance[p]);
      wall.force[a] += pair_force_[p];
      wall.pressure[a] += pair_pressure_[p] * w;
      weight[a] += w;
    }
  }
  for (std::size_t a = 0; a < wall.size(); ++a)
    wall.pressure[a] = weight[a] > 0.0 ? wall.pressure[a] / weight[a] : 0.0;
}

template <int D>
std::size_t FluidSystem<D>::pair_count() const {
  std::size_t n = fluid_pairs_.pairs();
  for (const auto& list : boundary_pairs_) n += list.pairs();
  return n;
}

template <int D>
std::size_t FluidSystem<D>::bytes() const {
  std::size_t n = fluid_->particles.bytes() + fluid_pairs_.bytes();
  for (const auto& w : boundaries_) n += w->particles.bytes();
  for (const auto& list : boundary_pairs_) n += list.bytes();
  return n;
}

template class FluidSystem<2>;
template class FluidSystem<3>;
template double lattice_number_density<2>(const sph::Kernel<2>&, double);
template double lattice_number_density<3>(const sph::Kernel<3>&, double);

}  // namespace fluid
