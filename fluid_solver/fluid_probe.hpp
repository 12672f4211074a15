// Probes: named time series a scene asks for, written to OUT/probes/NAME.csv.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "fluid_solver/fluid_system.hpp"
#include "sph/scene_node.hpp"

namespace fluid {

template <int D>
class FluidProbe {
 public:
  explicit FluidProbe(std::string name) : name_(std::move(name)) {}
  virtual ~FluidProbe() = default;
  const std::string& name() const { return name_; }
  virtual std::vector<std::string> columns() const = 0;
  virtual std::vector<double> sample(FluidSystem<D>& system) = 0;

 private:
  std::string name_;
};

// Reads one entry of the scene's `probes:` list. `boundary_names` are the walls by index.
template <int D>
std::unique_ptr<FluidProbe<D>> make_fluid_probe(const sph::SceneNode& node, double dx,
                                                const std::vector<std::string>& boundary_names);

}  // namespace fluid
