#include "solid_solver/solid_effects.hpp"

#include <algorithm>
#include <functional>
#include <map>

#include "solid_solver/unknown_name_error.hpp"

namespace solid {

namespace {

template <int D>
void read_gravity(const sph::SceneNode& node, EffectTarget<D>& target) {
  target.body.gravity = node.get_vec<D>("g");
}

template <int D>
void read_damping(const sph::SceneNode& node, EffectTarget<D>& target) {
  DampingParameters damping;
  damping.coefficient = node.get_in_range_or("coefficient", 0.0, 10.0, damping.coefficient);
  target.body.damping = damping;
}

template <int D>
void read_hourglass_control(const sph::SceneNode& node, EffectTarget<D>& target) {
  HourglassParameters hourglass;
  hourglass.coefficient = node.get_in_range_or("coefficient", 0.0, 1000.0, hourglass.coefficient);
  target.body.hourglass = hourglass;
}

template <int D>
void read_fracture(const sph::SceneNode& node, EffectTarget<D>& target) {
  FractureParameters fracture;
  fracture.max_plastic_strain = node.get_positive("max_plastic_strain");
  fracture.damage_onset_strain = node.get_in_range_or(
      "damage_onset_strain", 0.0, fracture.max_plastic_strain, fracture.max_plastic_strain);
  if (!target.body.model->has_plastic_strain())
    node.fail("fracture needs a plastic material (Eq. 23 uses the plastic strain), but model '" +
              target.body.model->name() + "' has none; use model: j2_plasticity");
  target.body.fracture = fracture;
}

template <int D>
void read_contact(const sph::SceneNode& node, EffectTarget<D>& target) {
  ContactParameters contact;
  contact.stiffness_factor = node.get_positive_or("stiffness_factor", contact.stiffness_factor);
  target.body.contact = true;
  // One penalty law for the whole scene: the smallest requested factor (the softest contact is
  // the one all bodies can afford with the common time step).
  if (!target.contact || contact.stiffness_factor < target.contact->stiffness_factor)
    target.contact = contact;
}

// coupling: {} — the body is loaded by a fluid through the coupler; its particles are the
// interface points the fluid sees as a moving boundary.
template <int D>
void read_coupling(const sph::SceneNode& node, EffectTarget<D>& target) {
  if (node.size() != 0) node.fail("coupling takes no parameters (write 'coupling: {}')");
  target.body.coupling = true;
}

template <int D>
using EffectReader = std::function<void(const sph::SceneNode&, EffectTarget<D>&)>;

template <int D>
const std::map<std::string, EffectReader<D>>& effect_table() {
  static const std::map<std::string, EffectReader<D>> table = {
      {"contact", read_contact<D>}, {"coupling", read_coupling<D>},
      {"damping", read_damping<D>}, {"fracture", read_fracture<D>},
      {"gravity", read_gravity<D>}, {"hourglass_control", read_hourglass_control<D>},
  };
  return table;
}

}  // namespace

std::vector<std::string> solid_effect_names() {
  std::vector<std::string> names;
  for (const auto& [name, reader] : effect_table<2>()) names.push_back(name);
  return names;
}

template <int D>
void read_solid_effects(const sph::SceneNode& effects, EffectTarget<D> target) {
  const auto& table = effect_table<D>();
  for (const std::string& key : effects.keys()) {
    const auto it = table.find(key);
    if (it == table.end())
      effects.fail_at(key, UnknownNameError("effect", key, solid_effect_names()).what());
    const sph::SceneNode parameters = effects.child(key);
    if (!parameters.is_map())
      effects.fail_at(key, "expected a map of the effect's parameters ({} for the defaults)");
    it->second(parameters, target);
  }
}

template void read_solid_effects<2>(const sph::SceneNode&, EffectTarget<2>);
template void read_solid_effects<3>(const sph::SceneNode&, EffectTarget<3>);

}  // namespace solid
