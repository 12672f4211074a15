#include <sstream>

#include "fluid_solver/fluid_effect.hpp"
#include "fluid_solver/fluid_effects_builtin.hpp"

namespace fluid {

// One line per effect: adding an effect means writing its file and adding its line here.
template <int D>
const std::map<std::string, FluidEffectFactory<D>>& fluid_effect_registry() {
  static const std::map<std::string, FluidEffectFactory<D>> registry = {
      {"gravity", make_gravity_effect<D>},
      {"free_surface", make_free_surface_effect<D>},
      {"viscosity", make_viscosity_effect<D>},
      {"transport_velocity", make_transport_velocity_effect<D>},
      {"settling", make_settling_effect<D>},
  };
  return registry;
}

template <int D>
std::vector<std::unique_ptr<FluidEffect<D>>> build_fluid_effects(const sph::SceneNode& effects,
                                                                 FluidSystem<D>& system) {
  std::vector<std::unique_ptr<FluidEffect<D>>> built;
  if (effects.is_null()) return built;
  if (!effects.is_map()) effects.fail("expected a map of effect names to their parameters");
  const auto& registry = fluid_effect_registry<D>();
  for (const std::string& name : effects.keys()) {
    auto it = registry.find(name);
    if (it == registry.end()) {
      std::ostringstream known;
      for (const auto& [known_name, factory] : registry)
        known << (known.tellp() > 0 ? ", " : "") << known_name;
      effects.fail_at(name, "unknown fluid effect '" + name + "' (known: " + known.str() + ")");
    }
    built.push_back(it->second(effects.child(name), system));
  }
  return built;
}

template const std::map<std::string, FluidEffectFactory<2>>& fluid_effect_registry<2>();
template const std::map<std::string, FluidEffectFactory<3>>& fluid_effect_registry<3>();
template std::vector<std::unique_ptr<FluidEffect<2>>> build_fluid_effects<2>(const sph::SceneNode&,
                                                                             FluidSystem<2>&);
template std::vector<std::unique_ptr<FluidEffect<3>>> build_fluid_effects<3>(const sph::SceneNode&,
                                                                             FluidSystem<3>&);

}  // namespace fluid
