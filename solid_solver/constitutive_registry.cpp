// The table of constitutive models. Adding a model means one header and one row here. (A table
// rather than static self-registration: solid_core is a static library, and the linker drops
// translation units whose only content is a registering static object.)
#include "solid_solver/constitutive_registry.hpp"

#include <functional>
#include <map>

#include "solid_solver/j2_plasticity.hpp"
#include "solid_solver/linear_elastic.hpp"
#include "solid_solver/neo_hookean.hpp"
#include "solid_solver/unknown_name_error.hpp"

namespace solid {

namespace {

template <int D>
using Factory = std::function<std::unique_ptr<ConstitutiveModel<D>>(ParameterReader&)>;

template <int D>
const std::map<std::string, Factory<D>>& model_table() {
  static const std::map<std::string, Factory<D>> table = {
      {"linear_elastic",
       [](ParameterReader& p) {
         return std::make_unique<LinearElasticModel<D>>(ElasticConstants::read(p));
       }},
      {"neo_hookean",
       [](ParameterReader& p) {
         return std::make_unique<NeoHookeanModel<D>>(ElasticConstants::read(p));
       }},
      {"j2_plasticity",
       [](ParameterReader& p) {
         const ElasticConstants elastic = ElasticConstants::read(p);
         const double yield = p.required("yield_stress", 0.0, kInfinity);
         const double hardening = p.optional("hardening_modulus", 0.0, 0.0, kInfinity);
         return std::make_unique<J2PlasticityModel<D>>(elastic, yield, hardening);
       }},
  };
  return table;
}

}  // namespace

std::vector<std::string> constitutive_model_names() {
  std::vector<std::string> names;
  for (const auto& [name, factory] : model_table<2>()) names.push_back(name);
  return names;
}

template <int D>
std::unique_ptr<ConstitutiveModel<D>> make_constitutive_model(const std::string& name,
                                                              ParameterReader& parameters) {
  const auto& table = model_table<D>();
  const auto it = table.find(name);
  if (it == table.end())
    throw UnknownNameError("constitutive model", name, constitutive_model_names());
  return it->second(parameters);
}

template std::unique_ptr<ConstitutiveModel<2>> make_constitutive_model<2>(const std::string&,
                                                                          ParameterReader&);
template std::unique_ptr<ConstitutiveModel<3>> make_constitutive_model<3>(const std::string&,
                                                                          ParameterReader&);

}  // namespace solid
