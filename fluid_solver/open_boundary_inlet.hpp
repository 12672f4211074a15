// The inlet buffer of open_boundary.hpp, built by build_open_boundaries.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "fluid_solver/fluid_effect.hpp"
#include "fluid_solver/open_boundary.hpp"
#include "fluid_solver/open_boundary_buffer.hpp"
#include "sph/formula.hpp"

namespace fluid::open_boundary {

// `velocity`: u_k(x, y, z, t), one per axis; `relaxation_time`: non-reflecting if given.
template <int D>
std::unique_ptr<FluidEffect<D>> make_inlet(std::string name, Buffer<D> buffer,
                                           std::vector<sph::Formula> velocity,
                                           std::optional<double> relaxation_time,
                                           FluidSystem<D>& system);

}  // namespace fluid::open_boundary
