#include "coupler/broker_mapping.hpp"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <stdexcept>

#include "coupler/wire.hpp"

namespace coupler::broker_detail {

namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

template <class Repeated>
auto to_vector(const Repeated& field) {
  return std::vector<typename Repeated::value_type>(field.begin(), field.end());
}

template <class Repeated, class T>
void assign(Repeated* field, const std::vector<T>& values) {
  field->Clear();
  field->Add(values.begin(), values.end());
}

// Total force and moment about the origin of point loads `f` at `x` (d per point; the moment
// is 1 component in 2D, 3 in 3D), and the scales they are compared with (sum |f|, sum |x||f|).
struct Resultant {
  std::array<double, 3> force{}, moment{};
  double force_scale = 0.0, moment_scale = 0.0;
};

Resultant resultant(const std::vector<double>& x, const std::vector<double>& f, int d) {
  Resultant r;
  for (std::size_t i = 0; i * d < f.size(); ++i) {
    const double* p = &x[i * d];
    const double* q = &f[i * d];
    double f2 = 0.0, x2 = 0.0;
    for (int a = 0; a < d; ++a) {
      r.force[a] += q[a];
      f2 += q[a] * q[a];
      x2 += p[a] * p[a];
    }
    if (d == 2) {
      r.moment[0] += p[0] * q[1] - p[1] * q[0];
    } else {
      r.moment[0] += p[1] * q[2] - p[2] * q[1];
      r.moment[1] += p[2] * q[0] - p[0] * q[2];
      r.moment[2] += p[0] * q[1] - p[1] * q[0];
    }
    r.force_scale += std::sqrt(f2);
    r.moment_scale += std::sqrt(f2 * x2);
  }
  return r;
}

double relative_difference(const std::array<double, 3>& a, const std::array<double, 3>& b,
                           double scale) {
  double d2 = 0.0;
  for (int k = 0; k < 3; ++k) d2 += (a[k] - b[k]) * (a[k] - b[k]);
  return scale > 0.0 ? std::sqrt(d2) / scale : std::sqrt(d2);
}

std::vector<double> sum(const std::vector<double>& a, const std::vector<double>& b) {
  if (b.empty()) return a;
  std::vector<double> out(a);
  for (std::size_t i = 0; i < out.size(); ++i) out[i] += b[i];
  return out;
}

}  // namespace

InterfaceMapper::InterfaceMapper(const std::optional<MappingConfig>& config,
                                 const fsi::v1::InterfaceKinematics& first) {
  const auto& f = first.fluid_points();
  dimension_ = static_cast<int>(first.dimension());
  solid_ids_ = to_vector(first.ids());
  solid_reference_ = to_vector(first.positions());
  fluid_ids_ = to_vector(f.ids());
  fluid_reference_ = to_vector(f.positions());
  fluid_volumes_ = to_vector(f.volumes());
  solid_positions_ = solid_reference_;
  fluid_positions_ = fluid_reference_;
  const std::optional<std::string> unmapped = wire::unmapped_fluid_points(first);
  if (!unmapped) return;  // the points match: nothing to map
  if (!config) throw std::invalid_argument(*unmapped);
  method_ = config->method;
  const auto start = Clock::now();
  map_.emplace(config->method, solid_reference_, fluid_reference_, dimension_,
               config->support_radius);
  build_seconds_ = seconds_since(start);
}

void InterfaceMapper::to_fluid(const fsi::v1::InterfaceKinematics& in,
                               fsi::v1::InterfaceKinematics& out) {
  out = in;
  out.clear_fluid_points();
  if (!map_ || (in.converged() && in.ids_size() == 0)) return;
  if (!std::equal(in.ids().begin(), in.ids().end(), solid_ids_.begin(), solid_ids_.end())) {
    throw std::invalid_argument(
        "kinematics: the ids differ from those of the first kinematics, which the mapping was "
        "built for");
  }
  if (static_cast<int>(in.dimension()) != dimension_) {
    throw std::invalid_argument("kinematics: the dimension changed during the run");
  }
  const auto start = Clock::now();
  const int d = dimension_;
  solid_positions_ = to_vector(in.positions());
  std::vector<double> displacement(solid_positions_);
  for (std::size_t i = 0; i < displacement.size(); ++i) displacement[i] -= solid_reference_[i];
  fluid_positions_ = map_->to_fluid(displacement, d);
  for (std::size_t i = 0; i < fluid_positions_.size(); ++i)
    fluid_positions_[i] += fluid_reference_[i];
  assign(out.mutable_ids(), fluid_ids_);
  assign(out.mutable_positions(), fluid_positions_);
  assign(out.mutable_velocities(), map_->to_fluid(to_vector(in.velocities()), d));
  if (in.accelerations_size() > 0) {
    assign(out.mutable_accelerations(), map_->to_fluid(to_vector(in.accelerations()), d));
  }
  out.clear_normals();  // optional; an interpolated normal would not be unit
  assign(out.mutable_volumes(), fluid_volumes_);
  map_seconds_ += seconds_since(start);
  ++kinematics_mapped_;
}

void InterfaceMapper::to_solid(const fsi::v1::InterfaceLoads& in, fsi::v1::InterfaceLoads& out) {
  out = in;
  if (!map_) return;
  if (!std::equal(in.ids().begin(), in.ids().end(), fluid_ids_.begin(), fluid_ids_.end())) {
    throw std::invalid_argument(
        "loads: the ids are not the fluid points the solid declared (in the same order)");
  }
  const auto start = Clock::now();
  const int d = dimension_;
  const std::vector<double> pressure = to_vector(in.pressure_forces());
  const std::vector<double> viscous = to_vector(in.viscous_forces());
  const std::vector<double> solid_pressure = map_->to_solid(pressure, d);
  const std::vector<double> solid_viscous =
      viscous.empty() ? std::vector<double>{} : map_->to_solid(viscous, d);
  assign(out.mutable_ids(), solid_ids_);
  assign(out.mutable_pressure_forces(), solid_pressure);
  assign(out.mutable_viscous_forces(), solid_viscous);
  out.clear_impedance();                 // optional; the fluid's points' damping has no mapping yet
  map_seconds_ += seconds_since(start);  // the check below is diagnostics, not the mapping's
  ++loads_mapped_;
  const Resultant sent = resultant(fluid_positions_, sum(pressure, viscous), d);
  const Resultant received = resultant(solid_positions_, sum(solid_pressure, solid_viscous), d);
  force_error_ =
      std::max(force_error_, relative_difference(sent.force, received.force, sent.force_scale));
  moment_error_ =
      std::max(moment_error_, relative_difference(sent.moment, received.moment, sent.moment_scale));
}

nlohmann::json InterfaceMapper::summary() const {
  nlohmann::json j = {{"solid_points", solid_ids_.size()},
                      {"fluid_points", fluid_ids_.size()},
                      {"mapped", map_.has_value()}};
  if (!map_) return j;
  const std::uint64_t windows = std::max(kinematics_mapped_, loads_mapped_);
  j["method"] = mapping::to_string(method_);
  j["support_radius"] = map_->support_radius();
  j["build_us"] = 1e6 * build_seconds_;
  j["kinematics_mapped"] = kinematics_mapped_;
  j["loads_mapped"] = loads_mapped_;
  j["us_per_window"] = windows > 0 ? 1e6 * map_seconds_ / static_cast<double>(windows) : 0.0;
  // Largest over the windows, relative to sum |F| (force) and sum |x| |F| (moment about the
  // origin) of the fluid's loads.
  j["max_force_error"] = force_error_;
  j["max_moment_error"] = moment_error_;
  return j;
}

}  // namespace coupler::broker_detail
