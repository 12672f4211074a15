#include "fluid_solver/fluid_case.hpp"

#include <cstdio>

#include "fluid_solver/open_boundary.hpp"
#include "sph/lattice.hpp"
#include "sph/material_limits.hpp"
#include "sph/particle_budget.hpp"
#include "sph/scene_names.hpp"
#include "sph/shape_parser.hpp"
#include "sph/wall_points.hpp"

namespace fluid {

namespace {

DensityReinitialisation density_reinitialisation(const sph::SceneNode& numerics) {
  const std::string name = numerics.get_choice_or("density_reinitialisation",
                                                  {"summation", "shepard", "none"}, "summation");
  if (name == "shepard") return DensityReinitialisation::shepard;
  if (name == "none") return DensityReinitialisation::none;
  return DensityReinitialisation::summation;
}

template <int D>
std::unique_ptr<FluidBody<D>> read_fluid_body(const sph::SceneNode& node, double dx,
                                              sph::ShapePtr<D>& shape) {
  auto body = std::make_unique<FluidBody<D>>(node.get<std::string>("name"));
  shape = sph::parse_shape<D>(node.child("shape"));
  const double rho0 = node.get_positive("density");
  if (rho0 > sph::kMaxDensity)
    node.fail_at("density", "expected at most 1e5 kg/m^3 (four times osmium, the densest element)");
  // c = 10 U_max (Eq. 2) from the expected maximum speed, or an explicit sound speed.
  const bool has_speed = node.has("max_speed");
  const bool has_sound = node.has("sound_speed");
  if (has_speed == has_sound) {
    node.fail("give exactly one of 'max_speed' (U_max, c = 10 U_max) or 'sound_speed'");
  }
  const double c = has_speed ? artificial_sound_speed(node.get_positive("max_speed"))
                             : node.get_positive("sound_speed");
  body->eos = WeaklyCompressibleEos{rho0, c, node.get_non_negative_or("background_pressure", 0.0)};

  const auto points = sph::lattice_points(*shape, dx);
  if (points.empty()) node.fail_at("shape", "shape holds no particle at this resolution");
  body->particles.resize(points.size());
  const double mass = rho0 * std::pow(dx, D);
  for (std::size_t i = 0; i < points.size(); ++i) {
    body->position[i] = points[i];
    body->mass[i] = mass;
    body->density[i] = rho0;
    body->volume[i] = mass / rho0;
    body->particles.ids()[i] = i;
  }

  if (const auto velocity = node.optional_child("initial_velocity")) {
    const auto items = velocity->items();
    if (items.size() != static_cast<std::size_t>(D))
      velocity->fail("expected " + std::to_string(D) + " formulas, one per velocity component");
    std::vector<sph::Formula> formulas;
    for (const sph::SceneNode& item : items) formulas.push_back(item.as_formula({"x", "y", "z"}));
    for (std::size_t i = 0; i < points.size(); ++i) {
      const double xyz[3] = {points[i][0], points[i][1], D == 3 ? points[i][D - 1] : 0.0};
      for (int k = 0; k < D; ++k) body->velocity[i][k] = formulas[k].evaluate(xyz);
    }
  }
  if (node.has("initial_pressure")) {
    // The density that gives this pressure through Eq. 2; kept only where density is not
    // re-initialised by summation (numerics.density_reinitialisation: none or shepard).
    const sph::Formula formula = node.get_formula("initial_pressure", {"x", "y", "z"});
    for (std::size_t i = 0; i < points.size(); ++i) {
      const double xyz[3] = {points[i][0], points[i][1], D == 3 ? points[i][D - 1] : 0.0};
      body->pressure[i] = formula.evaluate(xyz);
      body->density[i] = body->eos.density(body->pressure[i]);
    }
  }
  return body;
}

template <int D>
std::string point_text(const Vec<D>& x) {
  std::string out = "(";
  for (int d = 0; d < D; ++d) {
    char number[32];
    std::snprintf(number, sizeof number, "%.6g", x[d]);
    out += (d ? ", " : "") + std::string(number);
  }
  return out + ")";
}

template <int D>
std::unique_ptr<BoundaryBody<D>> read_wall(const sph::SceneNode& node, double dx, int reach_layers,
                                           sph::ShapePtr<D>& shape) {
  auto wall = std::make_unique<BoundaryBody<D>>(node.get<std::string>("name"));
  const auto points = sph::read_wall_points<D>(node, dx, shape, reach_layers);
  wall->particles.resize(points.size());
  for (std::size_t a = 0; a < points.size(); ++a) {
    wall->position[a] = points[a];
    wall->volume[a] = std::pow(dx, D);
    wall->particles.ids()[a] = a;
  }
  return wall;
}

// Measured: the growth of peak resident memory per particle (fluid and wall) of the 2D dam break
// from dx = 2.5 mm to 1.25 mm (25.9 -> 70.7 MB for 12,914 -> 39,690 particles: 1.67 kB), rounded
// up. 3D particles have about four times the neighbours, so there the estimate is low: the
// refusal errs on the side of letting a scene run.
constexpr double kBytesPerFluidParticle = 2000.0;

// Before any lattice is generated: the particles of the fluid and the walls must fit in memory.
template <int D>
void check_particle_memory(const sph::SceneNode& root, double dx, int reach_layers) {
  std::vector<sph::BodyEstimate> bodies;
  for (const sph::SceneNode& node : root.child("fluids").items())
    bodies.push_back({node.get<std::string>("name"),
                      sph::estimate_lattice_points(*sph::parse_shape<D>(node.child("shape")), dx)});
  if (const auto walls = root.optional_child("walls")) {
    for (const sph::SceneNode& node : walls->items()) {
      const sph::ShapePtr<D> shape = sph::parse_shape<D>(node.child("shape"));
      const int layers = sph::kept_wall_layers(node, reach_layers);
      const double n = layers > 0 ? sph::estimate_layer_points(*shape, dx, layers)
                                  : sph::estimate_lattice_points(*shape, dx);
      bodies.push_back({node.get<std::string>("name"), n});
    }
  }
  sph::check_memory_budget(bodies, kBytesPerFluidParticle, root.child("resolution"), "dx");
}

// The fluid may not start inside a solid body: the solid's interface particles would sit among
// the fluid's, and the first steps would blow the two apart.
template <int D>
void check_no_solid_overlap(const sph::SceneNode& root, const std::vector<Vec<D>>& fluid,
                            const sph::SceneNode& where) {
  const auto solids = root.optional_child("solids");
  if (!solids || !solids->is_sequence()) return;
  for (const sph::SceneNode& node : solids->items()) {
    if (!node.is_map() || !node.has("shape") || !node.has("name")) continue;
    const sph::ShapePtr<D> shape = sph::parse_shape<D>(node.child("shape"));
    for (const auto& x : fluid)
      if (shape->contains(x))
        where.fail("overlaps solid '" + node.get<std::string>("name") + "' (fluid particle at " +
                   point_text<D>(x) + " inside it)");
  }
}

template <int D>
void check_no_overlap(const std::vector<Vec<D>>& points, const sph::Shape<D>& other,
                      const std::string& other_name, const sph::SceneNode& where) {
  for (const auto& x : points) {
    if (other.contains(x)) {
      where.fail("overlaps body '" + other_name + "' (particles of both would share the lattice)");
    }
  }
}

}  // namespace

template <int D>
FluidCase<D> build_fluid_case(const sph::SceneDocument& document) {
  const sph::SceneNode root = document.root();
  FluidCase<D> c;
  c.scene_name = root.get<std::string>("scene");
  root.get_int_in_range("dimension", D, D);
  c.time = sph::read_time_settings(root);
  c.resolution = sph::read_resolution_settings(root);
  c.domain = sph::read_domain_settings<D>(root);
  const double dx = c.resolution.dx;

  // Sections that belong to the other solver are validated there.
  if (root.has("solids")) root.child("solids").accept_subtree();
  if (root.has("parameters")) root.child("parameters").accept_subtree();
  if (const auto coupling = root.optional_child("coupling")) {
    // The fluid reads the window; the coordinator validates the rest of the section.
    c.coupling_window = coupling->get_choice_or("window", {"acoustic", "advection"}, "advection");
    coupling->accept_subtree();
  }

  sph::check_unique_names(root);
  const auto fluids = root.child("fluids").items();
  if (fluids.size() != 1) root.fail_at("fluids", "exactly one fluid body is supported");
  // A wall's layers beyond the kernel's reach from its surface are never in a fluid particle's
  // support (no wall-wall pairs are summed), so they are not kept whatever `layers` says.
  sph::Kernel<D> kernel(c.resolution.kernel, c.resolution.smoothing_length());
  const int reach_layers = sph::layers_in_reach(kernel.support(), dx);
  check_particle_memory<D>(root, dx, reach_layers);
  sph::ShapePtr<D> fluid_shape;
  auto body = read_fluid_body<D>(fluids[0], dx, fluid_shape);
  sph::check_inside_domain(*fluid_shape, c.domain, fluids[0].child("shape"));
  check_no_solid_overlap<D>(root, body->position, fluids[0].child("shape"));

  const double reference_speed = fluids[0].has("max_speed") ? fluids[0].get_positive("max_speed")
                                                            : body->eos.sound_speed / 10.0;
  c.system = std::make_unique<FluidSystem<D>>(std::move(body), dx, kernel, reference_speed,
                                              c.domain.periodic);

  std::vector<std::string> wall_names;
  std::vector<sph::ShapePtr<D>> wall_shapes;
  if (const auto walls = root.optional_child("walls")) {
    for (const sph::SceneNode& node : walls->items()) {
      sph::ShapePtr<D> shape;
      auto wall = read_wall<D>(node, dx, reach_layers, shape);
      sph::check_inside_domain(*shape, c.domain, node.child("shape"));
      check_no_overlap(c.system->fluid().position, *shape, wall->particles.name(),
                       fluids[0].child("shape"));
      for (std::size_t w = 0; w < wall_shapes.size(); ++w)
        check_no_overlap(wall->position, *wall_shapes[w], wall_names[w], node.child("shape"));
      wall_names.push_back(wall->particles.name());
      wall_shapes.push_back(shape);
      c.system->add_boundary(std::move(wall));
    }
  }

  c.effects = build_fluid_effects<D>(fluids[0].child("effects"), *c.system);
  // Walls that carry a confined fluid's tension (boundary_interaction.hpp, dummy_pressure_floor).
  c.system->wall_tension = fluids[0].get_or<bool>("wall_tension", false);
  if (c.system->wall_tension && c.system->free_surface_density)
    fluids[0].fail_at("wall_tension",
                      "a fluid with a free surface must not pull on walls (remove "
                      "wall_tension or the free_surface effect)");
  // Open boundaries act last in every hook: they overwrite the buffer particles' states.
  auto open_boundaries = build_open_boundaries<D>(root, *c.system, c.domain);
  c.open_boundaries = !open_boundaries.empty();
  for (auto& open : open_boundaries) c.effects.push_back(std::move(open));

  if (const auto numerics = root.optional_child("numerics")) {
    c.system->sort_interval = numerics->get_int_in_range_or("sort_interval", 0, 1000000, 100);
    c.system->density_reinitialisation = density_reinitialisation(*numerics);
    c.system->hydrostatic_reconstruction =
        numerics->get_or<bool>("hydrostatic_reconstruction", false);
    c.system->summation_wall_rate = numerics->get_or<bool>("summation_wall_rate", false);
    c.system->acoustic_cfl = numerics->get_in_range_or("acoustic_cfl", 0.01, 1.0, 0.6);
    c.system->advection_cfl = numerics->get_in_range_or("advection_cfl", 0.001, 1.0, 0.25);
  }

  {
    // The acoustic step (0.6 h / c at rest) bounds the step count the end time asks for.
    const double sound_speed = c.system->fluid().eos.sound_speed;
    const double step = c.system->acoustic_cfl * c.resolution.smoothing_length() / sound_speed;
    char speed[32];
    std::snprintf(speed, sizeof speed, "%.4g", sound_speed);
    sph::check_step_budget(static_cast<double>(c.system->fluid().size()), c.time.end, step,
                           std::string("the fluid's acoustic step at c = ") + speed + " m/s",
                           root.child("time"));
  }

  if (const auto probes = root.optional_child("probes")) {
    for (const sph::SceneNode& node : probes->items()) {
      // In a coupled scene each probe may say which solver measures it.
      if (node.has("solver") &&
          node.get_choice("solver", {"fluid", "solid"}) == std::string("solid")) {
        node.accept_subtree();
        continue;
      }
      c.probes.push_back(make_fluid_probe<D>(node, dx, wall_names));
    }
  }
  document.check_all_consumed();
  return c;
}

template FluidCase<2> build_fluid_case<2>(const sph::SceneDocument&);
template FluidCase<3> build_fluid_case<3>(const sph::SceneDocument&);

}  // namespace fluid
