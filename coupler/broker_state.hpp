// The broker without its socket (internal to the coupler; broker.hpp is the interface): the
// participants it registered, the windows it negotiates, the data in flight and its accounts.
// Everything arrives through receive() and leaves through the Transmit callback, so the whole
// message handling can be driven without ZeroMQ (tests/coupler/test_wire_fuzz.cpp).
//
// Its methods live in three files along the seams of the work:
//   broker_registry.cpp    registration, dispatch of what arrives, liveness and deadlines, the end
//   broker_forwarding.cpp  proposals into grants, interface data forwarded with its grant
//   broker_accounting.cpp  where the wall time went, the message counts, the rejected messages
#pragma once

#include <chrono>
#include <cstdint>
#include <deque>
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "coupler/broker.hpp"
#include "coupler/broker_mapping.hpp"
#include "coupler/rejection_log.hpp"
#include "coupler/wire.hpp"

namespace coupler::broker_detail {

using Clock = std::chrono::steady_clock;

double seconds_between(Clock::time_point a, Clock::time_point b);
std::string fixed(double value, int digits = 1);
std::string general(double value);

// A registered participant broke the protocol: the run cannot go on safely.
struct Violation {
  std::string what;
};

struct Peer {
  std::string identity;  // ROUTER routing id
  std::string role;
  std::string name;  // as registered, escaped and cut to kMaxLoggedName
  std::uint32_t pid = 0;
  Clock::time_point last_received;
  Clock::time_point last_sent;
  Clock::time_point last_progress;  // last proposal, data or Finished
  std::uint64_t last_sequence = 0;
  std::uint64_t sent_sequence = 0;
  std::uint64_t data_windows = 0;  // windows whose data was received (iterations count once)
  std::uint32_t version = wire::kProtocolVersion;  // the peer's protocol version
  bool finished = false;
  bool direct_capable = false;  // Registration.direct_link

  std::string describe() const;
};

// Interface data on its way: the sender's bytes, and whether they are kinematics.
struct PendingData {
  std::string to_role;
  std::string bytes;
  bool kinematics = false;
};

struct BrokerState {
  // Puts one payload on the wire to a ROUTER identity; false if it could not be delivered.
  using Transmit = std::function<bool(const std::string& identity, const std::string& bytes)>;

  BrokerState(BrokerConfig config, Transmit transmit);

  // --- broker_registry.cpp
  // Handles one message. Never throws: a registered peer's violation aborts the run, anything
  // from an unregistered peer is answered with an error and counted.
  void receive(const std::string& identity, std::string_view payload, bool extra_frames);
  void check_deadlines();
  void abort_run(const std::string& reason, const Peer* except = nullptr);
  std::string where() const;

  // --- broker_accounting.cpp
  void account_compute(const std::string& role, double seconds);
  // The policy's summary with the messaging statistics and the timing (BrokerResult::coupling).
  nlohmann::json coupling_summary() const;

  BrokerConfig config;
  StepPolicy policy;
  Transmit transmit_bytes;
  std::function<void(const WindowGrant&)> on_grant;

  std::map<std::string, Peer> peers;                             // by role
  std::map<std::string, std::string> role_of;                    // identity -> role
  std::map<std::string, std::pair<RoleProposal, bool>> pending;  // role -> proposal, standalone
  std::map<std::uint64_t, WindowGrant> grants;                   // recent windows
  std::vector<PendingData> ungranted;  // data of the window still being negotiated
  // For roles not registered yet: a message, or the original bytes of forwarded data.
  std::map<std::string, std::deque<std::pair<std::string, fsi::v1::Envelope>>> held;
  std::string_view current_payload;  // the message being handled
  std::optional<Clock::time_point> first_data;
  Clock::time_point last_data;
  std::map<std::string, double> compute_seconds;  // role -> reported compute
  // Built from the solid's first kinematics if they declare fluid points (broker_mapping.hpp).
  std::optional<InterfaceMapper> mapper;
  // The data path, chosen once every role registered (decide_link): over the direct link the
  // broker grants the fluid's window from its proposal alone and settles the solid's sub-steps
  // when the solid's proposal for that window arrives (awaiting_solid).
  bool link_decided = false;
  bool direct = false;
  std::map<std::uint64_t, WindowGrant> awaiting_solid;

  Clock::time_point started = Clock::now();
  bool done = false;
  BrokerResult result;
  std::uint64_t messages_in = 0, messages_out = 0, bytes_in = 0, bytes_out = 0;
  std::uint64_t largest_in = 0;  // bytes of the largest message received
  RejectionLog rejections;
  double busy_seconds = 0.0;

 private:
  // --- broker_registry.cpp
  bool transmit(const std::string& identity, const std::string& prefix, fsi::v1::Envelope& e,
                std::uint64_t sequence, const std::string& to, std::uint32_t version);
  void send_raw(const std::string& identity, fsi::v1::Envelope& e);
  void send(Peer& peer, fsi::v1::Envelope& e, const std::string& prefix = {});
  void reject(const std::string& kind, const std::string& identity, std::uint64_t sequence,
              const std::string& what);
  void handle(const std::string& identity, std::string_view payload, bool extra_frames);
  void handle_registration(const std::string& identity, const fsi::v1::Envelope& e);
  void handle_finished(Peer& peer, const fsi::v1::Finished& f);
  void decide_link();

  // --- broker_forwarding.cpp
  void handle_proposal(Peer& peer, const fsi::v1::StepProposal& p, bool standalone);
  // Direct link: grants what can be granted from the proposals in hand (see awaiting_solid).
  // The policy's next window for these proposals, kept among the recent grants; nothing (and
  // the run aborted) if none can be granted.
  std::optional<WindowGrant> grant_window(const std::vector<RoleProposal>& proposals);
  void grant_fluid_alone();
  bool settle_solid(Peer& peer, const fsi::v1::StepProposal& p);
  void send_grant(const WindowGrant& grant, const std::string& role);
  void handle_data(Peer& peer, const fsi::v1::Envelope& e, const char* from_role,
                   const char* to_role);
  void deliver(PendingData& data, const WindowGrant& grant);
  // The bytes to forward: the sender's, or the data re-encoded onto the other side's points.
  std::string mapped_payload(const fsi::v1::Envelope& e);
  bool implicit() const { return config.policy.scheme == Scheme::implicit; }

  // --- broker_accounting.cpp
  nlohmann::json timing() const;
};

}  // namespace coupler::broker_detail
