// Reading the scene's `inlets:` and `outlets:` into the buffers of open_boundary_inlet.cpp and
// open_boundary_outlet.cpp.
#include "fluid_solver/open_boundary.hpp"

#include <cmath>
#include <optional>
#include <string>

#include "fluid_solver/open_boundary_inlet.hpp"
#include "fluid_solver/open_boundary_outlet.hpp"

namespace fluid {

namespace {

using open_boundary::Buffer;

// lower, upper and direction of one entry; the direction must be a signed axis.
template <int D>
Buffer<D> read_buffer(const sph::SceneNode& node, int id, const FluidSystem<D>& system,
                      const sph::DomainSettings<D>& domain, bool outlet) {
  Buffer<D> b;
  b.id = id;
  b.box = {node.get_vec<D>("lower"), node.get_vec<D>("upper")};
  if (!((b.box.upper.array() > b.box.lower.array()).all()))
    node.fail_at("upper", "expected every component above the one of 'lower'");
  const Vec<D> direction = node.get_vec<D>("direction");
  int axis = -1;
  for (int k = 0; k < D; ++k) {
    if (direction[k] == 0.0) continue;
    if (axis >= 0 || std::abs(direction[k]) != 1.0) axis = -2;
    if (axis == -1) axis = k;
  }
  if (axis < 0)
    node.fail_at("direction", "expected a coordinate axis, e.g. [1, 0] or [0, -1] (the flow's)");
  b.axis = axis;
  b.sign = direction[axis];
  for (int k = 0; k < D; ++k) {
    if (domain.periodic.periodic[k]) continue;
    if (b.box.lower[k] < domain.bounds.lower[k] || b.box.upper[k] > domain.bounds.upper[k])
      node.fail("buffer reaches outside the domain");
  }
  const double dx = system.particle_spacing();
  const double columns = b.length() / dx;
  if (std::abs(columns - std::round(columns)) > 1e-6 * columns)
    node.fail("buffer length " + std::to_string(b.length()) +
              " along the flow is not a whole number of particle spacings dx = " +
              std::to_string(dx) + " (emitted particles would leave the lattice)");
  if (b.length() < system.kernel().support() - 1e-9 * dx)
    node.fail("buffer length " + std::to_string(b.length()) +
              " is shorter than the kernel support " + std::to_string(system.kernel().support()) +
              " (the fluid next to it would see a truncated neighbourhood)");
  // Particles leave the outlet's face during an advection step and are removed at the next one;
  // the domain must still hold them then (the health check refuses particles outside it).
  const double beyond = b.sign > 0 ? domain.bounds.upper[axis] - b.box.upper[axis]
                                   : b.box.lower[axis] - domain.bounds.lower[axis];
  if (outlet && !domain.periodic.periodic[axis] && beyond < system.kernel().support())
    node.fail("the domain must reach at least one kernel support (" +
              std::to_string(system.kernel().support()) +
              ") past the outlet's downstream face, where particles are removed");
  return b;
}

const std::vector<std::string> kFormulaVariables = {"x", "y", "z", "t"};

sph::Formula read_formula(const sph::SceneNode& node) {
  return node.as_formula(kFormulaVariables);
}

// `non_reflecting: {relaxation_time: tau}`: the time constant of the mean state the arriving
// waves are measured against (acoustic_characteristics.hpp); absent: the boundary reflects.
std::optional<double> read_relaxation_time(const sph::SceneNode& node) {
  const auto nr = node.optional_child("non_reflecting");
  if (!nr) return std::nullopt;
  return nr->get_positive("relaxation_time");
}

}  // namespace

template <int D>
std::vector<std::unique_ptr<FluidEffect<D>>> build_open_boundaries(
    const sph::SceneNode& root, FluidSystem<D>& system, const sph::DomainSettings<D>& domain) {
  std::vector<std::unique_ptr<FluidEffect<D>>> built;
  int id = 0;
  if (const auto inlets = root.optional_child("inlets")) {
    for (const sph::SceneNode& node : inlets->items()) {
      const std::string name = node.get<std::string>("name");
      const Buffer<D> buffer = read_buffer<D>(node, ++id, system, domain, false);
      const auto items = node.child("velocity").items();
      if (items.size() != static_cast<std::size_t>(D))
        node.fail_at("velocity", "expected " + std::to_string(D) +
                                     " formulas of x, y, z and t, one per velocity component");
      std::vector<sph::Formula> velocity;
      velocity.reserve(items.size());
      for (const auto& item : items) velocity.push_back(read_formula(item));
      built.push_back(open_boundary::make_inlet<D>(name, buffer, std::move(velocity),
                                                   read_relaxation_time(node), system));
    }
  }
  if (const auto outlets = root.optional_child("outlets")) {
    for (const sph::SceneNode& node : outlets->items()) {
      const std::string name = node.get<std::string>("name");
      const Buffer<D> buffer = read_buffer<D>(node, ++id, system, domain, true);
      built.push_back(open_boundary::make_outlet<D>(
          name, buffer, read_formula(node.child("pressure")), read_relaxation_time(node), system));
    }
  }
  return built;
}

template std::vector<std::unique_ptr<FluidEffect<2>>> build_open_boundaries<2>(
    const sph::SceneNode&, FluidSystem<2>&, const sph::DomainSettings<2>&);
template std::vector<std::unique_ptr<FluidEffect<3>>> build_open_boundaries<3>(
    const sph::SceneNode&, FluidSystem<3>&, const sph::DomainSettings<3>&);

}  // namespace fluid
