// Run-time selection of constitutive models by the name a scene uses (`material: {model: ...}`).
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "solid_solver/constitutive_model.hpp"
#include "solid_solver/parameter_reader.hpp"

namespace solid {

std::vector<std::string> constitutive_model_names();

// Builds the named model from its parameters; throws UnknownNameError listing the known names.
template <int D>
std::unique_ptr<ConstitutiveModel<D>> make_constitutive_model(const std::string& name,
                                                              ParameterReader& parameters);

}  // namespace solid
