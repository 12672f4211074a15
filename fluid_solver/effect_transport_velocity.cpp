// transport_velocity: {coefficient: 0.2} — transport-velocity (particle-shifting) correction
// after Zhang, Hu & Adams (2017b): at each advection step each interior particle moves by
//   dr_i = -coefficient (dt / dt_ref) h^2 sum_j V_j grad_i W_ij,
// down the gradient of the particle number density, which keeps the distribution uniform and
// removes the tensile clumping of long low-Reynolds runs. dt is the advection step and dt_ref =
// 0.25 h / U_ref the advective step at the default CFL 0.25 and the fluid's reference speed
// (max_speed, c / 10): the coefficient is the shift per reference step, so that the shifting's
// rate is a property of the scene and not of the step. Zhang et al. shift by the coefficient once
// per advection step whatever its length (dt / dt_ref = 1), which makes the rate grow as the step
// shrinks: in configs/channel_cylinder.yaml (D/dx = 10, means over [4, 8] s) halving the step
// (advection_cfl 0.125) lowered c_D from 6.47 to 5.84, and 6.25 with the coefficient halved as
// well, i.e. the same rate (tests/fluid/test_cylinder_drag.cpp). The step-proportional
// displacement is the form of Lind et al. (2012, J. Comput. Phys. 231) and of delta+-SPH (Sun et
// al. 2017, Comput. Phys. Commun. 215): dr = -D grad C with D proportional to U dt.
// The shift per step, coefficient dt / dt_ref, is an explicit diffusion step and has a stability
// limit: 1.0 per step aborted the cylinder channel at t = 0.40 s (density 1.61), 0.5 runs.
// In a fluid with a free surface
// (the free_surface effect), particles whose kernel sum is below 95 % of a full lattice's sit
// near the surface and are left alone (shifting them would push them out of the fluid). A
// confined fluid has no surface, and there a sum that low is a void opening in the fluid, the
// one place the shifting must act: left alone, voids grew behind the cylinder of
// configs/channel_cylinder.yaml at p_b = 0 (density down to 0.79, c_D 11.06 over [2, 4] s; with
// every particle shifted c_D 7.44, the same scene and run otherwise).
#include <tbb/parallel_for.h>

#include "fluid_solver/fluid_effects_builtin.hpp"

namespace fluid {

namespace {
template <int D>
class TransportVelocityEffect : public FluidEffect<D> {
 public:
  explicit TransportVelocityEffect(double coefficient) : coefficient_(coefficient) {}
  std::string name() const override { return "transport_velocity"; }
  std::map<std::string, double> parameters() const override {
    return {{"coefficient", coefficient_}};
  }

  void after_density_summation(FluidSystem<D>& system) override {
    FluidBody<D>& f = system.fluid();
    const auto& pairs = system.fluid_pairs();
    const double h = system.kernel().h();
    const double sigma0 = system.reference_number_density();
    const double rho0 = f.eos.reference_density;
    const bool free_surface = system.free_surface_density;
    shift_.resize(f.size());
    // The coming advection step (the standalone loop and an acoustic coupling window take it;
    // an advection coupling window may be shorter, and then the shift is that of a full step).
    const double reference_step = 0.25 * h / system.reference_speed();
    const double factor = coefficient_ * system.advection_time_step().value / reference_step;
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, f.size(), 512), [&](const auto& r) {
      for (std::size_t i = r.begin(); i != r.end(); ++i) {
        // grad_i W_ij = -dW/dr e_ij, so -sum V grad W = +sum V dW e.
        Vec<D> sum = Vec<D>::Zero();
        double sigma = f.mass[i] / rho0 * system.kernel().value(0.0);
        for (auto p = pairs.begin(i); p < pairs.end(i); ++p) {
          const double v0 = f.mass[pairs.index[p]] / rho0;
          sum += v0 * pairs.kernel_derivative[p] * pairs.direction[p];
          sigma += v0 * system.kernel().value(pairs.distance[p]);
        }
        for (std::size_t b = 0; b < system.boundaries().size(); ++b) {
          const auto& list = system.boundary_pairs(b);
          const auto& volume = system.boundaries()[b]->volume;
          for (auto p = list.begin(i); p < list.end(i); ++p) {
            sum += volume[list.index[p]] * list.kernel_derivative[p] * list.direction[p];
            sigma += volume[list.index[p]] * system.kernel().value(list.distance[p]);
          }
        }
        shift_[i] =
            free_surface && sigma < 0.95 * sigma0 ? Vec<D>::Zero() : Vec<D>(factor * h * h * sum);
      }
    });
    for (std::size_t i = 0; i < f.size(); ++i) f.position[i] += shift_[i];
  }

 private:
  double coefficient_;
  std::vector<Vec<D>> shift_;
};
}  // namespace

template <int D>
std::unique_ptr<FluidEffect<D>> make_transport_velocity_effect(const sph::SceneNode& params,
                                                               FluidSystem<D>&) {
  return std::make_unique<TransportVelocityEffect<D>>(
      params.get_in_range_or("coefficient", 0.0, 2.0, 0.2));
}

template std::unique_ptr<FluidEffect<2>> make_transport_velocity_effect<2>(const sph::SceneNode&,
                                                                           FluidSystem<2>&);
template std::unique_ptr<FluidEffect<3>> make_transport_velocity_effect<3>(const sph::SceneNode&,
                                                                           FluidSystem<3>&);

}  // namespace fluid
