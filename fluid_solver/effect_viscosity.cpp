// viscosity: {dynamic_viscosity: eta} — laminar viscous force in the pair form of Eqs. 17/21
// (Morris et al. 1997), between fluid particles and against boundaries with the mirrored dummy
// velocity of Eq. 19 (no slip). Evaluated once per advection step and held as a prior
// acceleration over the acoustic steps, as in the dual-criteria scheme.
#include <tbb/parallel_for.h>

#include "fluid_solver/boundary_interaction.hpp"
#include "fluid_solver/fluid_effects_builtin.hpp"

namespace fluid {

namespace {
template <int D>
class ViscosityEffect : public FluidEffect<D> {
 public:
  explicit ViscosityEffect(double eta) : eta_(eta) {}
  std::string name() const override { return "viscosity"; }
  std::map<std::string, double> parameters() const override {
    return {{"dynamic_viscosity", eta_}};
  }

  void add_prior_acceleration(FluidSystem<D>& system) override {
    FluidBody<D>& f = system.fluid();
    const auto& pairs = system.fluid_pairs();
    const double h = system.kernel().h();
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, f.size(), 512), [&](const auto& r) {
      for (std::size_t i = r.begin(); i != r.end(); ++i) {
        Vec<D> acc = Vec<D>::Zero();
        // Eq. 17 form between fluid particles: force / m_i = sum_j V_j term / rho_i.
        for (auto p = pairs.begin(i); p < pairs.end(i); ++p) {
          const std::uint32_t j = pairs.index[p];
          acc +=
              f.volume[j] * viscous_pair_term<D>(eta_, Vec<D>(f.velocity[i] - f.velocity[j]),
                                                 pairs.distance[p], h, pairs.kernel_derivative[p]);
        }
        for (std::size_t b = 0; b < system.boundaries().size(); ++b) {
          const BoundaryBody<D>& wall = *system.boundaries()[b];
          const auto& list = system.boundary_pairs(b);
          for (auto p = list.begin(i); p < list.end(i); ++p) {
            const std::uint32_t a = list.index[p];
            const Vec<D> v_d = dummy_velocity<D>(f.velocity[i], wall.velocity[a]);
            acc += wall.volume[a] * viscous_pair_term<D>(eta_, Vec<D>(f.velocity[i] - v_d),
                                                         list.distance[p], h,
                                                         list.kernel_derivative[p]);
          }
        }
        f.prior_acceleration[i] += acc / f.density[i];
      }
    });
  }

 private:
  double eta_;
};
}  // namespace

template <int D>
std::unique_ptr<FluidEffect<D>> make_viscosity_effect(const sph::SceneNode& params,
                                                      FluidSystem<D>& system) {
  const double eta = params.get_positive("dynamic_viscosity");
  system.fluid().dynamic_viscosity = eta;
  return std::make_unique<ViscosityEffect<D>>(eta);
}

template std::unique_ptr<FluidEffect<2>> make_viscosity_effect<2>(const sph::SceneNode&,
                                                                  FluidSystem<2>&);
template std::unique_ptr<FluidEffect<3>> make_viscosity_effect<3>(const sph::SceneNode&,
                                                                  FluidSystem<3>&);

}  // namespace fluid
