#include "coupler/wire.hpp"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace coupler {

const char* to_string(Role role) {
  return role == Role::fluid ? "fluid" : "solid";
}

Role parse_role(const std::string& text) {
  if (text == "fluid") return Role::fluid;
  if (text == "solid") return Role::solid;
  throw std::invalid_argument("unknown role '" + text + "' (allowed: fluid, solid)");
}

namespace wire {

const char* body_name(const fsi::v1::Envelope& envelope) {
  using E = fsi::v1::Envelope;
  switch (envelope.body_case()) {
    case E::kRegistration:
      return "registration";
    case E::kRegistrationReply:
      return "registration_reply";
    case E::kProposal:
      return "proposal";
    case E::kGrant:
      return "grant";
    case E::kKinematics:
      return "kinematics";
    case E::kLoads:
      return "loads";
    case E::kHeartbeat:
      return "heartbeat";
    case E::kFinished:
      return "finished";
    case E::kFinishedAck:
      return "finished_ack";
    case E::kAbort:
      return "abort";
    case E::kError:
      return "error";
    case E::kLinkChoice:
      return "link_choice";
    case E::BODY_NOT_SET:
      break;
  }
  return "empty";
}

namespace {

template <class Repeated>
std::optional<std::string> check_array(const char* name, const Repeated& values,
                                       std::size_t expected, std::size_t points, int per_point,
                                       bool may_be_empty = false) {
  const auto size = static_cast<std::size_t>(values.size());
  if (may_be_empty && size == 0) return std::nullopt;
  if (size != expected) {
    return std::string(name) + " has " + std::to_string(size) + " values, expected " +
           std::to_string(points) + " points x " + std::to_string(per_point) + " = " +
           std::to_string(expected);
  }
  for (int i = 0; i < values.size(); ++i) {
    if (!std::isfinite(values[i])) {
      return std::string(name) + "[" + std::to_string(i) + "] is not finite";
    }
  }
  return std::nullopt;
}

std::optional<std::string> check_dimension(std::uint32_t dimension) {
  if (dimension == 2 || dimension == 3) return std::nullopt;
  return "dimension is " + std::to_string(dimension) + ", expected 2 or 3";
}

}  // namespace

std::optional<std::string> unmapped_fluid_points(const fsi::v1::InterfaceKinematics& k) {
  if (!k.has_fluid_points()) return std::nullopt;
  const auto same = [](const auto& a, const auto& b) {
    return a.size() == b.size() && std::equal(a.begin(), a.end(), b.begin());
  };
  const auto& f = k.fluid_points();
  if (same(f.ids(), k.ids()) && same(f.positions(), k.positions()) &&
      same(f.volumes(), k.volumes()))
    return std::nullopt;
  return "the solid declared its own interface points (fluid_points in its kinematics), but the "
         "scene chooses no mapping: set coupling.mapping: {method: radial_basis | "
         "nearest_neighbour}";
}

std::optional<std::string> check(const fsi::v1::InterfaceKinematics& k) {
  // The acceptance of an implicit run's final window carries nothing else.
  if (k.converged() && k.ids_size() == 0) return std::nullopt;
  if (auto e = check_dimension(k.dimension())) return e;
  const auto n = static_cast<std::size_t>(k.ids_size());
  const int d = static_cast<int>(k.dimension());
  const std::size_t nd = n * static_cast<std::size_t>(d);
  if (auto e = check_array("positions", k.positions(), nd, n, d)) return e;
  if (auto e = check_array("velocities", k.velocities(), nd, n, d)) return e;
  if (auto e = check_array("accelerations", k.accelerations(), nd, n, d, true)) return e;
  if (auto e = check_array("normals", k.normals(), nd, n, d, true)) return e;
  if (auto e = check_array("volumes", k.volumes(), n, n, 1)) return e;
  if (k.has_fluid_points()) {
    const auto& f = k.fluid_points();
    const auto nf = static_cast<std::size_t>(f.ids_size());
    if (nf == 0) return std::string("fluid_points has no ids");
    const std::size_t nfd = nf * static_cast<std::size_t>(d);
    if (auto e = check_array("fluid_points.positions", f.positions(), nfd, nf, d)) return e;
    if (auto e = check_array("fluid_points.volumes", f.volumes(), nf, nf, 1)) return e;
  }
  return std::nullopt;
}

std::optional<std::string> check(const fsi::v1::InterfaceLoads& l) {
  if (auto e = check_dimension(l.dimension())) return e;
  const auto n = static_cast<std::size_t>(l.ids_size());
  const int d = static_cast<int>(l.dimension());
  const std::size_t nd = n * static_cast<std::size_t>(d);
  if (auto e = check_array("pressure_forces", l.pressure_forces(), nd, n, d)) return e;
  if (auto e = check_array("viscous_forces", l.viscous_forces(), nd, n, d, true)) return e;
  if (auto e =
          check_array("impedance", l.impedance(), nd * static_cast<std::size_t>(d), n, d * d, true))
    return e;
  return std::nullopt;
}

Grant from_proto(const fsi::v1::StepGrant& g) {
  Grant out;
  out.window = g.window();
  out.start = g.window_start();
  out.end = g.window_end();
  out.dt = g.window_dt();
  out.substeps = static_cast<int>(g.substeps() == 0 ? 1 : g.substeps());
  out.solid_substeps = static_cast<int>(g.solid_substeps() == 0 ? 1 : g.solid_substeps());
  out.is_output_time = g.is_output_time();
  out.is_final = g.is_final();
  out.limited_by = g.limited_by();
  out.criterion = g.criterion();
  return out;
}

RunParameters from_proto(const fsi::v1::RunParameters& p) {
  RunParameters out;
  out.run_id = p.run_id();
  out.scheme = p.scheme();
  out.start_time = p.start_time();
  out.end_time = p.end_time();
  out.output_interval = p.output_interval();
  out.heartbeat_interval = p.heartbeat_interval();
  out.liveness_timeout = p.liveness_timeout();
  out.window_timeout = p.window_timeout();
  out.piggyback = p.piggyback();
  out.roles.assign(p.roles().begin(), p.roles().end());
  out.max_window = p.max_window();
  return out;
}

void to_proto(const RunParameters& p, fsi::v1::RunParameters& out) {
  out.set_run_id(p.run_id);
  out.set_scheme(p.scheme);
  out.set_start_time(p.start_time);
  out.set_end_time(p.end_time);
  out.set_output_interval(p.output_interval);
  out.set_heartbeat_interval(p.heartbeat_interval);
  out.set_liveness_timeout(p.liveness_timeout);
  out.set_window_timeout(p.window_timeout);
  out.set_piggyback(p.piggyback);
  out.clear_roles();
  for (const std::string& r : p.roles) out.add_roles(r);
  out.set_max_window(p.max_window);
}

namespace {
template <class T, class Repeated>
void assign(Repeated* field, const std::vector<T>& values) {
  field->Clear();
  field->Add(values.begin(), values.end());
}
}  // namespace

void to_proto(const Kinematics& k, fsi::v1::InterfaceKinematics& out) {
  out.set_window(k.window);
  out.set_iteration(static_cast<std::uint32_t>(k.iteration));
  out.set_converged(k.converged);
  out.set_time(k.time);
  out.set_dimension(static_cast<std::uint32_t>(k.dimension));
  assign(out.mutable_ids(), k.ids);
  assign(out.mutable_positions(), k.positions);
  assign(out.mutable_velocities(), k.velocities);
  assign(out.mutable_accelerations(), k.accelerations);
  assign(out.mutable_normals(), k.normals);
  assign(out.mutable_volumes(), k.volumes);
  if (!k.fluid_points.ids.empty()) {
    auto* f = out.mutable_fluid_points();
    assign(f->mutable_ids(), k.fluid_points.ids);
    assign(f->mutable_positions(), k.fluid_points.positions);
    assign(f->mutable_volumes(), k.fluid_points.volumes);
  } else {
    out.clear_fluid_points();
  }
}

void to_proto(const Loads& l, fsi::v1::InterfaceLoads& out) {
  out.set_window(l.window);
  out.set_iteration(static_cast<std::uint32_t>(l.iteration));
  out.set_time(l.time);
  out.set_dimension(static_cast<std::uint32_t>(l.dimension));
  assign(out.mutable_ids(), l.ids);
  assign(out.mutable_pressure_forces(), l.pressure_forces);
  assign(out.mutable_viscous_forces(), l.viscous_forces);
  assign(out.mutable_impedance(), l.impedance);
}

Kinematics from_proto(const fsi::v1::InterfaceKinematics& k) {
  Kinematics out;
  out.window = k.window();
  out.iteration = static_cast<int>(k.iteration());
  out.converged = k.converged();
  out.time = k.time();
  out.dimension = static_cast<int>(k.dimension());
  out.ids.assign(k.ids().begin(), k.ids().end());
  out.positions.assign(k.positions().begin(), k.positions().end());
  out.velocities.assign(k.velocities().begin(), k.velocities().end());
  out.accelerations.assign(k.accelerations().begin(), k.accelerations().end());
  if (out.accelerations.empty()) out.accelerations.assign(out.velocities.size(), 0.0);
  out.normals.assign(k.normals().begin(), k.normals().end());
  out.volumes.assign(k.volumes().begin(), k.volumes().end());
  if (k.has_fluid_points()) {
    const auto& f = k.fluid_points();
    out.fluid_points.ids.assign(f.ids().begin(), f.ids().end());
    out.fluid_points.positions.assign(f.positions().begin(), f.positions().end());
    out.fluid_points.volumes.assign(f.volumes().begin(), f.volumes().end());
  }
  return out;
}

Loads from_proto(const fsi::v1::InterfaceLoads& l) {
  Loads out;
  out.window = l.window();
  out.iteration = static_cast<int>(l.iteration());
  out.time = l.time();
  out.dimension = static_cast<int>(l.dimension());
  out.ids.assign(l.ids().begin(), l.ids().end());
  out.pressure_forces.assign(l.pressure_forces().begin(), l.pressure_forces().end());
  out.viscous_forces.assign(l.viscous_forces().begin(), l.viscous_forces().end());
  if (out.viscous_forces.empty()) out.viscous_forces.assign(out.pressure_forces.size(), 0.0);
  out.impedance.assign(l.impedance().begin(), l.impedance().end());
  return out;
}

void poll_one(zmq_pollitem_t& item, std::chrono::milliseconds timeout) {
  poll_items(&item, 1, timeout);
}

void poll_items(zmq_pollitem_t* items, int count, std::chrono::milliseconds timeout) {
  for (int i = 0; i < count; ++i) items[i].revents = 0;
  if (zmq_poll(items, count, static_cast<long>(timeout.count())) < 0 && zmq_errno() != EINTR) {
    throw std::runtime_error(std::string("zmq_poll failed: ") + zmq_strerror(zmq_errno()));
  }
}

std::string printable_prefix(std::string_view bytes, std::size_t limit) {
  std::string out;
  for (std::size_t i = 0; i < bytes.size() && i < limit; ++i) {
    const auto c = static_cast<unsigned char>(bytes[i]);
    if (c >= 0x20 && c < 0x7f && c != '\\') {
      out += static_cast<char>(c);
    } else {
      char buf[5];
      std::snprintf(buf, sizeof buf, "\\x%02x", c);
      out += buf;
    }
  }
  if (bytes.size() > limit) out += "...";
  return out;
}

}  // namespace wire
}  // namespace coupler
