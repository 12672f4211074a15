// The effects a solid body can name under `effects:`. Each is one small reader that fills the
// body's setup; an effect that is not named is neither built nor allocated.
//
//   gravity:  {g: [0, -9.81]}                      body force [m/s^2]
//   damping:  {coefficient: 0.25}                  Kelvin-Voigt hourglass damping
//   (numerical_damping.hpp) fracture: {max_plastic_strain: 0.3,            Eqs. 23-24
//   (fracture_chains.hpp); needs a
//              damage_onset_strain: 0.3}           plastic model
//   contact:  {stiffness_factor: 1.0}              penalty contact (penalty_contact.hpp)
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "solid_solver/penalty_contact.hpp"
#include "solid_solver/solid_body.hpp"
#include "sph/scene_node.hpp"

namespace solid {

std::vector<std::string> solid_effect_names();

template <int D>
struct EffectTarget {
  BodySetup<D>& body;
  std::optional<ContactParameters>& contact;  // system-wide; the stiffest request is softened
};

// Reads every key of `effects` (a map); an unknown name is a SceneError listing the known ones.
template <int D>
void read_solid_effects(const sph::SceneNode& effects, EffectTarget<D> target);

}  // namespace solid
