// What the inlet and outlet buffers share (open_boundary.hpp describes the method): the
// axis-aligned buffer box, the particle fields that mark buffer membership, particle removal,
// and the state of a non-reflecting boundary (acoustic_characteristics.hpp).
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "fluid_solver/fluid_body.hpp"
#include "sph/scene_common.hpp"

namespace fluid {
namespace open_boundary {

using sph::Vec;

inline constexpr const char* kZoneField = "open_zone";      // 0: fluid, k: buffer k (1-based)
inline constexpr const char* kAnchorField = "open_anchor";  // a buffer particle's rigid position

// An axis-aligned buffer: the box, the axis and the sign of the flow along it.
template <int D>
struct Buffer {
  int id = 0;
  sph::BoundingBox<D> box;
  int axis = 0;
  double sign = 1.0;  // flow towards +axis (1) or -axis (-1)
  double along(const Vec<D>& x) const { return sign * x[axis]; }
  // The downstream face's coordinate along the flow, and the length.
  double downstream() const { return sign > 0 ? box.upper[axis] : -box.lower[axis]; }
  double length() const { return box.upper[axis] - box.lower[axis]; }
  bool across(const Vec<D>& x) const {  // inside the box's section (the other axes)
    for (int k = 0; k < D; ++k)
      if (k != axis && (x[k] < box.lower[k] || x[k] > box.upper[k])) return false;
    return true;
  }
  bool inside(const Vec<D>& x) const {
    const double a = along(x);
    return across(x) && a >= downstream() - length() && a < downstream();
  }
  Vec<D> unit() const {  // the axis's unit vector (not signed)
    Vec<D> e = Vec<D>::Zero();
    e[axis] = 1.0;
    return e;
  }
  // Points on the face at coordinate `face` along the flow, one per spacing dx of the section
  // (at the centres of the section's cells): where the boundary's targets are averaged.
  std::vector<Vec<D>> face_points(double face, double dx) const {
    std::vector<Vec<D>> points(1, Vec<D>::Zero());
    for (int k = 0; k < D; ++k) {
      std::vector<Vec<D>> next;
      if (k == axis) {
        for (Vec<D> p : points) {
          p[k] = sign * face;  // `face` is along the flow: sign x[axis]
          next.push_back(p);
        }
      } else {
        const int n = std::max(1, static_cast<int>(std::round((box.upper[k] - box.lower[k]) / dx)));
        const double step = (box.upper[k] - box.lower[k]) / n;
        for (const Vec<D>& p : points) {
          for (int c = 0; c < n; ++c) {
            Vec<D> q = p;
            q[k] = box.lower[k] + (c + 0.5) * step;
            next.push_back(q);
          }
        }
      }
      points = std::move(next);
    }
    return points;
  }
};

// Keeps the particles with keep[i], in order; fields of every effect move alike.
template <int D>
void remove_particles(FluidBody<D>& f, const std::vector<char>& keep) {
  std::vector<std::uint32_t> order;
  order.reserve(f.size());
  for (std::size_t i = 0; i < f.size(); ++i)
    if (keep[i]) order.push_back(static_cast<std::uint32_t>(i));
  const std::size_t kept = order.size();
  if (kept == f.size()) return;
  for (std::size_t i = 0; i < f.size(); ++i)
    if (!keep[i]) order.push_back(static_cast<std::uint32_t>(i));
  f.particles.reorder(order);
  f.particles.resize(kept);
}

template <int D>
std::uint64_t next_free_id(const FluidBody<D>& f) {
  const auto& ids = f.particles.ids();
  return ids.empty() ? 0 : *std::max_element(ids.begin(), ids.end()) + 1;
}

// The values of a boundary formula's variables x, y, z, t (an array: evaluated per buffer
// particle and step, so no allocation).
inline std::array<double, 4> formula_arguments(const double* x, int dims, double t) {
  return {x[0], x[1], dims == 3 ? x[2] : 0.0, t};
}

// A non-reflecting boundary's own state: the invariant it lets enter the fluid
// (acoustic_characteristics.hpp), and the section mean of its target when that invariant last
// took the target's change. Off (tau = 0) the boundary reflects.
struct EnteringInvariant {
  double tau = 0.0;  // relaxation time [s]
  bool started = false;
  double value = 0.0;
  double target = 0.0;
  bool on() const { return tau > 0.0; }
  void save(std::map<std::string, double>& s) const {
    s["entering"] = value;
    s["entering_target"] = target;
    s["entering_started"] = started ? 1.0 : 0.0;
  }
  void restore(const std::map<std::string, double>& s) {
    value = s.at("entering");
    target = s.at("entering_target");
    started = s.at("entering_started") != 0.0;
  }
  // The first sample starts it at the value that meets the target; afterwards a change of the
  // target enters at once: 2 scale dT, with scale the impedance Z for a velocity target and 1
  // for a pressure target (the state is half of each invariant).
  void follow_target(double meeting_value, double section_target, double scale) {
    if (!started) {
      value = meeting_value;
      target = section_target;
      started = true;
    }
    value += 2.0 * (section_target - target) * scale;
    target = section_target;
  }
};

}  // namespace open_boundary
}  // namespace fluid
