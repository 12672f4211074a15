// The broker's forwarding: step proposals turned into grants (StepPolicy), interface data
// checked for shape and finiteness and forwarded with the grant of its window riding on it
// (broker_state.hpp).
#include "coupler/broker_state.hpp"

namespace coupler::broker_detail {

namespace {

void to_proto(const WindowGrant& g, const std::string& role, fsi::v1::StepGrant& out) {
  out.set_window(g.window);
  out.set_window_start(g.start);
  out.set_window_end(g.end);
  out.set_window_dt(g.dt);
  out.set_substeps(static_cast<std::uint32_t>(g.substeps_for(role)));
  out.set_solid_substeps(static_cast<std::uint32_t>(g.solid_substeps));
  out.set_is_output_time(g.is_output_time);
  out.set_is_final(g.is_final);
  out.set_limited_by(g.limited_by);
  out.set_criterion(g.criterion);
}

}  // namespace

void BrokerState::handle_proposal(Peer& peer, const fsi::v1::StepProposal& p, bool standalone) {
  // Over the direct link the broker sees no data: the compute rides on the proposal after it.
  if (direct && standalone && p.compute_seconds() > 0.0) {
    account_compute(peer.role, p.compute_seconds());
  }
  if (direct && peer.role == "solid" && settle_solid(peer, p)) return;
  if (policy.finished()) return;  // a proposal riding on the final data: nothing to grant
  if (p.window() != policy.windows()) {
    throw Violation{"proposed a step for window " + std::to_string(p.window()) +
                    ", but the next window is " + std::to_string(policy.windows())};
  }
  if (pending.count(peer.role) > 0) {
    // Implicit coupling: each iteration's loads carry the fluid's proposal for the next
    // window, and the last one counts (the window's state is the converged iteration's).
    if (implicit() && !standalone && !pending.at(peer.role).second) {
      pending[peer.role].first = RoleProposal{peer.role, p.max_dt(), p.criterion()};
      peer.last_progress = Clock::now();
      return;
    }
    throw Violation{"proposed twice for window " + std::to_string(p.window())};
  }
  peer.last_progress = Clock::now();
  pending[peer.role] = {RoleProposal{peer.role, p.max_dt(), p.criterion()}, standalone};
  if (pending.size() < config.roles.size()) {
    if (direct) grant_fluid_alone();
    return;
  }

  std::vector<RoleProposal> proposals;
  for (const std::string& role : config.roles) proposals.push_back(pending.at(role).first);
  const std::optional<WindowGrant> granted = grant_window(proposals);
  if (!granted) return;
  const WindowGrant& grant = *granted;
  for (const std::string& role : config.roles) {
    if (!pending.at(role).second) continue;  // its grant rides on the data it receives next
    send_grant(grant, role);
  }
  pending.clear();
  for (PendingData& data : ungranted) deliver(data, grant);
  ungranted.clear();
  if (on_grant) on_grant(grant);
}

std::optional<WindowGrant> BrokerState::grant_window(const std::vector<RoleProposal>& proposals) {
  WindowGrant grant;
  try {
    grant = policy.next(proposals);
  } catch (const std::exception& err) {
    abort_run(std::string("no window can be granted: ") + err.what());
    return std::nullopt;
  }
  grants[grant.window] = grant;
  while (grants.size() > 4) grants.erase(grants.begin());
  return grant;
}

void BrokerState::send_grant(const WindowGrant& grant, const std::string& role) {
  fsi::v1::Envelope e;
  to_proto(grant, role, *e.mutable_grant());
  send(peers.at(role), e);
}

// Subcycled over the direct link: the window is the fluid's proposal (clipped to the output and
// end times), whatever the solid proposes, so the fluid gets its grant at once, while the solid
// still computes the previous window; the grant is then off the fluid's critical path. Its
// solid_substeps is 0 (not known yet).
void BrokerState::grant_fluid_alone() {
  const auto fluid = pending.find("fluid");
  if (fluid == pending.end() || pending.count("solid") > 0 || policy.finished()) return;
  const std::optional<WindowGrant> granted = grant_window({fluid->second.first});
  if (!granted) return;
  const WindowGrant& grant = *granted;
  awaiting_solid[grant.window] = grant;
  pending.erase(fluid);
  WindowGrant to_fluid = grant;
  to_fluid.solid_substeps = 0;
  send_grant(to_fluid, "fluid");
  if (on_grant) on_grant(grant);
}

// The solid's proposal for a window already granted to the fluid: its sub-steps, and its grant.
bool BrokerState::settle_solid(Peer& peer, const fsi::v1::StepProposal& p) {
  if (awaiting_solid.empty()) return false;
  const auto first = awaiting_solid.begin();
  if (p.window() != first->first) {
    throw Violation{"proposed a step for window " + std::to_string(p.window()) + ", but window " +
                    std::to_string(first->first) + " awaits its proposal"};
  }
  peer.last_progress = Clock::now();
  WindowGrant grant = first->second;
  awaiting_solid.erase(first);
  try {
    policy.settle_solid_substeps(grant, RoleProposal{peer.role, p.max_dt(), p.criterion()});
  } catch (const std::exception& err) {
    abort_run(std::string("no window can be granted: ") + err.what());
    return true;
  }
  if (grants.count(grant.window) > 0) grants[grant.window] = grant;
  send_grant(grant, "solid");
  return true;
}

void BrokerState::handle_data(Peer& peer, const fsi::v1::Envelope& e, const char* from_role,
                              const char* to_role) {
  const char* kind = wire::body_name(e);
  if (direct) {
    throw Violation{std::string("sent ") + kind +
                    " to the broker, but this run's interface data go over the direct link"};
  }
  if (peer.role != from_role) {
    throw Violation{std::string("sent ") + kind + ", which only the " + from_role + " sends"};
  }
  const bool is_kinematics = e.has_kinematics();
  std::uint64_t window = 0;
  std::uint32_t iteration = 0;
  bool has_grant = false;
  if (is_kinematics) {
    const auto& k = e.kinematics();
    iteration = k.iteration() + (k.converged() ? 1u : 0u);
    if (k.has_next_proposal()) handle_proposal(peer, k.next_proposal(), false);
    if (auto problem = wire::check(k)) throw Violation{std::string(kind) + ": " + *problem};
    window = k.window();
    has_grant = k.has_grant();
  } else {
    const auto& l = e.loads();
    iteration = l.iteration();
    if (l.has_next_proposal()) handle_proposal(peer, l.next_proposal(), false);
    if (auto problem = wire::check(l)) throw Violation{std::string(kind) + ": " + *problem};
    window = l.window();
    has_grant = l.has_grant();
  }
  if (done) return;  // the riding proposal aborted the run
  if (has_grant) throw Violation{std::string(kind) + " carries a grant; only the broker sets it"};
  if (iteration > 0 && !implicit()) {
    throw Violation{std::string("sent ") + kind + " of iteration " + std::to_string(iteration) +
                    ", but the scheme " + std::string(to_string(config.policy.scheme)) +
                    " does not iterate windows"};
  }
  const bool redo = iteration > 0;  // a repeat of the window whose data came last
  if (redo && window + 1 != peer.data_windows) {
    throw Violation{std::string("sent ") + kind + " of iteration " + std::to_string(iteration) +
                    " for window " + std::to_string(window) + ", but its last window was " +
                    std::to_string(peer.data_windows) + " - 1"};
  }
  if (!redo && window != peer.data_windows) {
    throw Violation{std::string("sent ") + kind + " for window " + std::to_string(window) +
                    ", expected window " + std::to_string(peer.data_windows)};
  }
  const bool negotiating = window == policy.windows() && !policy.finished();
  if (negotiating && pending.count(peer.role) == 0) {
    throw Violation{std::string("sent ") + kind + " for window " + std::to_string(window) +
                    " before proposing a step for it"};
  }
  if (!redo) ++peer.data_windows;
  peer.last_progress = Clock::now();
  account_compute(peer.role,
                  is_kinematics ? e.kinematics().compute_seconds() : e.loads().compute_seconds());
  PendingData data{to_role, mapped_payload(e), is_kinematics};
  if (negotiating) {
    // The other participant has not proposed yet (typically window 0, before it registered):
    // forwarded with the grant as soon as there is one.
    ungranted.push_back(std::move(data));
    return;
  }
  const auto granted = grants.find(window);
  if (granted == grants.end()) {
    throw Violation{std::string("sent ") + kind + " for window " + std::to_string(window) +
                    ", which is not the window being granted (" + std::to_string(policy.windows()) +
                    ")"};
  }
  deliver(data, granted->second);
}

std::string BrokerState::mapped_payload(const fsi::v1::Envelope& e) {
  const bool declares = e.has_kinematics() && e.kinematics().has_fluid_points();
  if (declares) {
    if (mapper) {
      throw Violation{"kinematics of window " + std::to_string(e.kinematics().window()) +
                      " declare fluid_points again; only the first kinematics declare them"};
    }
    try {
      mapper.emplace(config.mapping, e.kinematics());
    } catch (const std::exception& err) {
      throw Violation{std::string("kinematics: ") + err.what()};
    }
  }
  if (!declares && (!mapper || mapper->identity())) return std::string(current_payload);
  fsi::v1::Envelope out;
  out.set_protocol_version(e.protocol_version());
  out.set_run_id(e.run_id());
  out.set_sender(e.sender());
  out.set_sequence(e.sequence());
  try {
    if (e.has_kinematics()) {
      mapper->to_fluid(e.kinematics(), *out.mutable_kinematics());
    } else {
      mapper->to_solid(e.loads(), *out.mutable_loads());
    }
  } catch (const std::exception& err) {
    throw Violation{err.what()};
  }
  return out.SerializeAsString();
}

// Forwards interface data with the grant of its window riding on it. The sender's bytes go
// out as they came (its next_proposal included: recipients ignore it), followed by a patch.
void BrokerState::deliver(PendingData& data, const WindowGrant& grant) {
  fsi::v1::Envelope patch;
  to_proto(grant, data.to_role,
           data.kinematics ? *patch.mutable_kinematics()->mutable_grant()
                           : *patch.mutable_loads()->mutable_grant());
  const auto dest = peers.find(data.to_role);
  if (dest == peers.end()) {
    held[data.to_role].emplace_back(std::move(data.bytes), std::move(patch));
  } else {
    send(dest->second, patch, data.bytes);
  }
}

}  // namespace coupler::broker_detail
