// Test support: a boundary body of `layers` lattice rows below y = 0 under `columns` fluid
// columns of spacing dx (particle centres at ((i + 1/2) dx, -(j + 1/2) dx), volume dx^2), the
// wall of the fluid unit tests' small boxes.
#pragma once

#include <memory>
#include <string>

#include "fluid_solver/fluid_body.hpp"

namespace fsi_test {

inline std::unique_ptr<fluid::BoundaryBody<2>> floor_lattice(const std::string& name, int columns,
                                                             int layers, double dx) {
  auto wall = std::make_unique<fluid::BoundaryBody<2>>(name);
  wall->particles.resize(static_cast<std::size_t>(columns * layers));
  for (int j = 0; j < layers; ++j)
    for (int i = 0; i < columns; ++i) {
      const std::size_t a = static_cast<std::size_t>(j * columns + i);
      wall->position[a] = sph::Vec<2>((i + 0.5) * dx, -(j + 0.5) * dx);
      wall->volume[a] = dx * dx;
    }
  return wall;
}

}  // namespace fsi_test
