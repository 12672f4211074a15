// free_surface: {} — density re-initialisation with the free-surface correction
// rho = max(rho_sum, rho_0): a particle near the surface lacks neighbours, not mass, so its
// summed density must not fall below the reference (which would create tension).
#include "fluid_solver/fluid_effects_builtin.hpp"

namespace fluid {

namespace {
template <int D>
class FreeSurfaceEffect : public FluidEffect<D> {
 public:
  std::string name() const override { return "free_surface"; }
};
}  // namespace

template <int D>
std::unique_ptr<FluidEffect<D>> make_free_surface_effect(const sph::SceneNode& params,
                                                         FluidSystem<D>& system) {
  if (!params.is_null() && !(params.is_map() && params.size() == 0))
    params.fail("free_surface takes no parameters (write 'free_surface: {}')");
  system.free_surface_density = true;
  return std::make_unique<FreeSurfaceEffect<D>>();
}

template std::unique_ptr<FluidEffect<2>> make_free_surface_effect<2>(const sph::SceneNode&,
                                                                     FluidSystem<2>&);
template std::unique_ptr<FluidEffect<3>> make_free_surface_effect<3>(const sph::SceneNode&,
                                                                     FluidSystem<3>&);

}  // namespace fluid
