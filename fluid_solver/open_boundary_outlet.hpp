// The outlet buffer of open_boundary.hpp, built by build_open_boundaries.
#pragma once

#include <memory>
#include <optional>
#include <string>

#include "fluid_solver/fluid_effect.hpp"
#include "fluid_solver/open_boundary.hpp"
#include "fluid_solver/open_boundary_buffer.hpp"
#include "sph/formula.hpp"

namespace fluid::open_boundary {

// `pressure`: p(x, y, z, t) relative to the background pressure; `relaxation_time`:
// non-reflecting if given.
template <int D>
std::unique_ptr<FluidEffect<D>> make_outlet(std::string name, Buffer<D> buffer,
                                            sph::Formula pressure,
                                            std::optional<double> relaxation_time,
                                            FluidSystem<D>& system);

}  // namespace fluid::open_boundary
