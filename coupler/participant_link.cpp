#include "coupler/participant_link.hpp"

#include <algorithm>
#include <sstream>

namespace coupler {

namespace participant_detail {

double seconds_between(Clock::time_point a, Clock::time_point b) {
  return std::chrono::duration<double>(b - a).count();
}

}  // namespace participant_detail

namespace {

// The broker's abort reasons name a process, a log path and a window: well under this.
constexpr std::size_t kMaxReason = 2000;

std::string format_seconds(double s) {
  std::ostringstream out;
  out.precision(s < 10 ? 2 : 3);
  out << s << " s";
  return out.str();
}

}  // namespace

void Participant::Impl::require_connected(const char* call) const {
  if (!connected) throw std::logic_error(std::string(call) + " called before connect()");
  if (finished) throw std::logic_error(std::string(call) + " called after finish()");
  if (aborted) throw std::logic_error(std::string(call) + " called after abort()");
}

void Participant::Impl::require_role(const char* call, Role wanted) const {
  if (role != wanted) {
    throw std::logic_error(std::string(call) + " is for the " + to_string(wanted) +
                           " participant; this one is the " + role_name());
  }
}

std::string Participant::Impl::serialize(fsi::v1::Envelope& envelope,
                                         std::uint64_t sequence_number) {
  envelope.set_protocol_version(wire::kProtocolVersion);
  envelope.set_run_id(parameters.run_id);
  envelope.set_sender(role_name());
  envelope.set_sequence(sequence_number);
  return envelope.SerializeAsString();
}

void Participant::Impl::send_locked(fsi::v1::Envelope& envelope) {
  const auto t0 = Clock::now();
  const std::string bytes = serialize(envelope, ++sequence);
  const auto sent = socket.send(zmq::buffer(bytes), zmq::send_flags::none);
  if (!sent) {
    throw CouplingError(std::string("could not send ") + wire::body_name(envelope) +
                        " to the broker at " + endpoint + ": its queue stayed full (is the " +
                        "broker still running?)");
  }
  last_sent = Clock::now();
  ++stats.messages_sent;
  stats.bytes_sent += bytes.size();
  stats.send_seconds += seconds_between(t0, last_sent);
}

void Participant::Impl::send(fsi::v1::Envelope& envelope) {
  std::lock_guard lock(io);
  send_locked(envelope);
}

void Participant::Impl::handle_locked(std::string_view message) {
  ++stats.messages_received;
  stats.bytes_received += message.size();
  last_from_broker = Clock::now();
  fsi::v1::Envelope envelope;
  if (!envelope.ParseFromArray(message.data(), static_cast<int>(message.size()))) {
    throw CouplingError("unreadable message from the broker at " + endpoint + " (" +
                        std::to_string(message.size()) + " bytes: '" +
                        wire::printable_prefix(message) + "')");
  }
  // A version-1 broker speaks the explicit schemes' messages unchanged.
  if (envelope.protocol_version() != wire::kProtocolVersion &&
      envelope.protocol_version() != wire::kOldestProtocolVersion) {
    throw CouplingError("the broker at " + endpoint + " speaks protocol version " +
                        std::to_string(envelope.protocol_version()) + ", this client " +
                        std::to_string(wire::kProtocolVersion));
  }
  using E = fsi::v1::Envelope;
  switch (envelope.body_case()) {
    case E::kRegistrationReply:
      registration_reply = envelope.registration_reply();
      break;
    case E::kGrant:
      file_grant(envelope.grant());
      break;
    case E::kKinematics:
      if (role != Role::fluid) throw unexpected(envelope);
      if (envelope.kinematics().has_grant()) file_grant(envelope.kinematics().grant());
      inbox.push_back(std::move(envelope));
      break;
    case E::kLoads:
      if (role != Role::solid) throw unexpected(envelope);
      if (envelope.loads().has_grant()) file_grant(envelope.loads().grant());
      inbox.push_back(std::move(envelope));
      break;
    case E::kHeartbeat:
      break;
    case E::kFinishedAck:
      finished_ack = true;
      break;
    case E::kLinkChoice:
      if (!direct_link.is_open() || link_choice) throw unexpected(envelope);
      link_choice = envelope.link_choice().direct();
      if (!*link_choice) direct_link.close();
      break;
    case E::kAbort:
      // Escaped and cut: the reason is printed on the solver's terminal and log.
      abort_reason = wire::printable_prefix(envelope.abort().reason(), kMaxReason);
      stop = true;
      break;
    case E::kError:
      // The broker only sends Error to peers it has not registered: treat it as final.
      abort_reason = "the broker rejected a message: " +
                     wire::printable_prefix(envelope.error().message(), kMaxReason);
      stop = true;
      break;
    default:
      throw unexpected(envelope);
  }
}

CouplingError Participant::Impl::unexpected(const fsi::v1::Envelope& envelope) const {
  return CouplingError(std::string("the broker sent an unexpected ") + wire::body_name(envelope) +
                       " message to the " + role_name() + " participant");
}

namespace {

// The window as the broker decides it (the sub-steps are the solid's business).
bool same_window(const Grant& a, const Grant& b) {
  return a.window == b.window && a.start == b.start && a.end == b.end && a.dt == b.dt &&
         a.is_output_time == b.is_output_time && a.is_final == b.is_final &&
         a.limited_by == b.limited_by && a.criterion == b.criterion;
}

std::string describe(const Grant& g) {
  std::ostringstream out;
  out.precision(17);
  out << "[" << g.start << ", " << g.end << "] dt " << g.dt << (g.is_output_time ? " output" : "")
      << (g.is_final ? " final" : "") << " limited by " << g.limited_by << "/" << g.criterion;
  return out.str();
}

}  // namespace

void Participant::Impl::file_grant(const fsi::v1::StepGrant& g) {
  const Grant grant = wire::from_proto(g);
  if (const auto own = own_grants.find(grant.window); own != own_grants.end()) {
    if (!same_window(own->second, grant))
      throw CouplingError("the fluid's own grant of window " + std::to_string(grant.window) + " (" +
                          describe(own->second) + ") is not the broker's (" + describe(grant) +
                          ")");
    own_grants.erase(own);
    return;
  }
  // A grant can arrive twice (alone and riding on data); the first one counts.
  grants.emplace(grant.window, grant);
  if (role == Role::fluid && direct() && parameters.scheme == "subcycled" && !own_policy &&
      !grant.is_final) {
    PolicyConfig config;
    config.scheme = Scheme::subcycled;
    config.start_time = parameters.start_time;
    config.end_time = parameters.end_time;
    config.output_interval = parameters.output_interval;
    if (parameters.max_window > 0.0) config.max_window = parameters.max_window;
    config.resume_windows = grant.window + 1;  // the broker's state after this grant
    config.resume_time = grant.end;
    own_policy.emplace(config);
  }
}

void Participant::Impl::grant_own_locked(const fsi::v1::StepProposal& p) {
  if (!own_policy || own_policy->finished()) return;
  WindowGrant w;
  try {
    w = own_policy->next({RoleProposal{role_name(), p.max_dt(), p.criterion()}});
  } catch (const std::exception& e) {
    throw CouplingError(std::string("the fluid cannot grant its own window: ") + e.what());
  }
  if (w.window != p.window())
    throw CouplingError("the fluid's own grant is for window " + std::to_string(w.window) +
                        ", its proposal for window " + std::to_string(p.window()));
  Grant g;
  g.window = w.window;
  g.start = w.start;
  g.end = w.end;
  g.dt = w.dt;
  g.is_output_time = w.is_output_time;
  g.is_final = w.is_final;
  g.limited_by = w.limited_by;
  g.criterion = w.criterion;
  grants.emplace(g.window, g);
  own_grants.emplace(g.window, g);
}

void Participant::Impl::pump_locked(std::chrono::milliseconds timeout) {
  const bool with_link = direct() && !direct_link.closed();
  zmq::pollitem_t items[2] = {{socket.handle(), 0, ZMQ_POLLIN, 0},
                              {nullptr, with_link ? direct_link.fd() : -1, ZMQ_POLLIN, 0}};
  wire::poll_items(items, with_link ? 2 : 1, timeout);
  zmq::message_t message;
  while (socket.recv(message, zmq::recv_flags::dontwait)) handle_locked(message.to_string_view());
  if (with_link) drain_direct_locked();
}

void Participant::Impl::drain_direct_locked() {
  std::vector<std::string> frames;
  try {
    frames = direct_link.receive(security ? security->max_message_bytes : -1);
  } catch (const std::runtime_error& e) {
    throw CouplingError(std::string("from the ") + peer_name() + ": " + e.what());
  }
  if (direct_link.closed() && !direct_closed_at) direct_closed_at = Clock::now();
  for (const std::string& bytes : frames) {
    ++stats.messages_received;
    stats.bytes_received += bytes.size();
    fsi::v1::Envelope e;
    const std::string from = std::string("the ") + peer_name() + " sent over the direct link ";
    if (!e.ParseFromString(bytes))
      throw CouplingError(from + "an unreadable message (" + std::to_string(bytes.size()) +
                          " bytes: '" + wire::printable_prefix(bytes) + "')");
    if (e.run_id() != parameters.run_id)
      throw CouplingError(from + "a message of run '" +
                          wire::printable_prefix(e.run_id(), wire::kMaxLoggedName) +
                          "', expected '" + parameters.run_id + "'");
    std::optional<std::string> problem;
    bool grant = false;
    if (role == Role::fluid && e.has_kinematics()) {
      problem = wire::check(e.kinematics());
      // The direct link is chosen only when the scene has no coupling.mapping.
      if (!problem) problem = wire::unmapped_fluid_points(e.kinematics());
      grant = e.kinematics().has_grant();
    } else if (role == Role::solid && e.has_loads()) {
      problem = wire::check(e.loads());
      grant = e.loads().has_grant();
    } else {
      throw CouplingError(from + "a " + wire::body_name(e) + " message");
    }
    if (problem) throw CouplingError(from + wire::body_name(e) + ": " + *problem);
    if (grant) throw CouplingError(from + wire::body_name(e) + " with a grant in it");
    inbox.push_back(std::move(e));
  }
}

void Participant::Impl::await_link_choice() {
  if (!direct_link.is_open() || link_choice) return;
  wait_for([&] { return link_choice.has_value(); }, "the broker's choice of the data path",
           run_deadline());
}

void Participant::Impl::send_data(fsi::v1::Envelope& data, double compute_seconds) {
  await_link_choice();
  if (direct()) {
    send_direct(data, compute_seconds);
    return;
  }
  if (queued_proposal) {
    attach_queued_proposal(data.has_kinematics()
                               ? data.mutable_kinematics()->mutable_next_proposal()
                               : data.mutable_loads()->mutable_next_proposal());
  }
  send(data);
}

void Participant::Impl::send_direct(fsi::v1::Envelope& data, double compute_seconds) {
  std::lock_guard lock(io);
  const auto t0 = Clock::now();
  const std::string bytes = serialize(data, ++direct_sequence);
  try {
    direct_link.send(bytes, std::chrono::milliseconds(static_cast<long>(
                                1000.0 * std::max(1.0, parameters.liveness_timeout))));
  } catch (const std::runtime_error& e) {
    throw CouplingError(std::string("to the ") + peer_name() + ": " + e.what());
  }
  if (direct_link.closed() && !direct_closed_at) direct_closed_at = Clock::now();
  ++stats.messages_sent;
  stats.bytes_sent += bytes.size();
  stats.send_seconds += seconds_between(t0, Clock::now());
  // The proposal goes to the broker after the data: the data are on the critical path.
  if (queued_proposal) {
    fsi::v1::Envelope e;
    attach_queued_proposal(e.mutable_proposal());
    e.mutable_proposal()->set_compute_seconds(compute_seconds);
    grant_own_locked(e.proposal());
    send_locked(e);
  } else {
    final_compute = compute_seconds;
  }
}

void Participant::Impl::wait_for(const std::function<bool()>& ready, const std::string& what,
                                 std::chrono::duration<double> total, bool broker_liveness) {
  const auto start = Clock::now();
  // While the solver computed, the heartbeat thread kept draining the socket, so
  // last_from_broker is fresh if the broker is alive.
  std::unique_lock lock(io);
  struct Accumulate {
    ParticipantStats& stats;
    Clock::time_point start;
    Clock::time_point& end;
    ~Accumulate() {
      end = Clock::now();
      stats.wait_seconds += seconds_between(start, end);
    }
  } accumulate{stats, start, last_wait_end};
  const auto deadline = start + std::chrono::duration_cast<Clock::duration>(total);
  const auto heartbeat = std::chrono::duration<double>(parameters.heartbeat_interval);
  for (;;) {
    if (abort_reason) throw RunAborted(*abort_reason);
    if (background_error) throw CouplingError(*background_error);
    if (ready()) return;
    if (interrupt_check) {
      if (const auto reason = interrupt_check()) throw CouplingError(*reason);
    }
    const auto now = Clock::now();
    if (broker_liveness && seconds_between(last_from_broker, now) > parameters.liveness_timeout) {
      throw CouplingError("no message from the broker at " + endpoint + " for " +
                          format_seconds(seconds_between(last_from_broker, now)) + " while the " +
                          role_name() + " waited for " + what + " (is fsi still running?)");
    }
    // The peer closed the direct link (it exited): the coordinator ends the run and says why;
    // if that does not come within the liveness timeout, say what is known.
    if (waiting_for_peer && direct_closed_at &&
        seconds_between(*direct_closed_at, now) > parameters.liveness_timeout) {
      throw CouplingError(std::string("the ") + peer_name() + " closed the direct link " +
                          format_seconds(seconds_between(*direct_closed_at, now)) +
                          " ago (did it exit?) while the " + role_name() + " waited for " + what);
    }
    if (now >= deadline) {
      throw CouplingError("the " + std::string(role_name()) + " waited " +
                          format_seconds(seconds_between(start, now)) + " for " + what +
                          " from the broker at " + endpoint + " and gave up");
    }
    if (connected && now - last_sent >= heartbeat) {
      fsi::v1::Envelope beat;
      beat.mutable_heartbeat()->set_wall_time(
          std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch())
              .count());
      send_locked(beat);
    }
    const auto slice = std::min<Clock::duration>(deadline - now, std::chrono::milliseconds(100));
    pump_locked(std::max(std::chrono::milliseconds(1),
                         std::chrono::duration_cast<std::chrono::milliseconds>(slice)));
  }
}

void Participant::Impl::start_heartbeat() {
  heartbeat = std::thread([this] {
    const auto interval = std::chrono::duration<double>(parameters.heartbeat_interval);
    std::unique_lock hl(heartbeat_mutex);
    while (!heartbeat_stop) {
      heartbeat_cv.wait_for(hl, interval / 2);
      if (heartbeat_stop) break;
      // The main thread holds `io` while it waits, and then heartbeats itself.
      std::unique_lock lock(io, std::try_to_lock);
      if (!lock.owns_lock()) continue;
      try {
        pump_locked(std::chrono::milliseconds(0));
        if (Clock::now() - last_sent >= interval) {
          fsi::v1::Envelope beat;
          beat.mutable_heartbeat();
          send_locked(beat);
        }
      } catch (const std::exception& e) {
        if (!background_error) background_error = e.what();
      }
    }
  });
}

void Participant::Impl::stop_heartbeat() {
  {
    std::lock_guard hl(heartbeat_mutex);
    heartbeat_stop = true;
  }
  heartbeat_cv.notify_all();
  if (heartbeat.joinable()) heartbeat.join();
}

void Participant::Impl::attach_queued_proposal(fsi::v1::StepProposal* slot) {
  if (!queued_proposal) return;
  *slot = *queued_proposal;
  queued_proposal.reset();
}

std::optional<fsi::v1::Envelope> Participant::Impl::take_locked(fsi::v1::Envelope::BodyCase body) {
  for (auto it = inbox.begin(); it != inbox.end(); ++it) {
    if (it->body_case() == body) {
      fsi::v1::Envelope e = std::move(*it);
      inbox.erase(it);
      return e;
    }
  }
  return std::nullopt;
}

}  // namespace coupler
