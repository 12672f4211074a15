// Shepard interpolation of a fluid field at a point, for probes: the kernel-weighted mean
// sum_i W_i V_i q_i / sum_i W_i V_i over the fluid particles (minimum-image distances in a
// periodic box); zero where no particle is within the kernel's support.
#pragma once

#include <cstdint>
#include <type_traits>
#include <vector>

#include "fluid_solver/fluid_system.hpp"

namespace fluid {

// `value_of(i)` is particle i's value. `candidates`, if given, are the only particles summed
// (in that order): they must include every particle within the support of `point`, and then
// the result is the same as over all particles (the others add exact zeros).
template <int D, class ValueOf>
auto shepard_mean(const FluidSystem<D>& system, const Vec<D>& point, ValueOf&& value_of,
                  const std::vector<std::uint32_t>* candidates = nullptr) {
  const FluidBody<D>& f = system.fluid();
  using Value = std::decay_t<decltype(value_of(std::size_t{0}))>;
  Value weighted;
  if constexpr (std::is_arithmetic_v<Value>) {
    weighted = 0.0;
  } else {
    weighted = Value::Zero();
  }
  double weight = 0.0;
  const auto add = [&](std::size_t i) {
    const double w =
        system.kernel().value(system.periodic_box().displacement(point, f.position[i]).norm());
    weighted += (w * f.volume[i]) * value_of(i);
    weight += w * f.volume[i];
  };
  if (candidates) {
    for (const std::uint32_t i : *candidates) add(i);
  } else {
    for (std::size_t i = 0; i < f.size(); ++i) add(i);
  }
  if (weight > 0.0) weighted /= weight;
  return weighted;  // zero if no particle is within the support
}

}  // namespace fluid
