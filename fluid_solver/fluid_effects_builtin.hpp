// The fluid effects this solver ships with. Each lives in its own effect_*.cpp file.
#pragma once

#include "fluid_solver/fluid_effect.hpp"

namespace fluid {

template <int D>
std::unique_ptr<FluidEffect<D>> make_gravity_effect(const sph::SceneNode&, FluidSystem<D>&);
template <int D>
std::unique_ptr<FluidEffect<D>> make_free_surface_effect(const sph::SceneNode&, FluidSystem<D>&);
template <int D>
std::unique_ptr<FluidEffect<D>> make_viscosity_effect(const sph::SceneNode&, FluidSystem<D>&);
template <int D>
std::unique_ptr<FluidEffect<D>> make_transport_velocity_effect(const sph::SceneNode&,
                                                               FluidSystem<D>&);
template <int D>
std::unique_ptr<FluidEffect<D>> make_settling_effect(const sph::SceneNode&, FluidSystem<D>&);

}  // namespace fluid
