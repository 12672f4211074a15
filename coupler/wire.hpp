// Protocol helpers shared by the participant client and the broker: the version constant,
// message names for logs, structural validation and conversions between the Protobuf messages
// and the plain types of coupling_types.hpp. Internal: solvers never include this.
#pragma once

#include <zmq.h>

#include <chrono>
#include <optional>
#include <string>
#include <string_view>

#include "coupler/coupling_types.hpp"
#include "fsi/v1/fsi.pb.h"

namespace coupler::wire {

inline constexpr std::uint32_t kProtocolVersion = fsi::v1::PROTOCOL_VERSION_CURRENT;
// Still accepted by the broker for the explicit schemes (their messages did not change).
inline constexpr std::uint32_t kOldestProtocolVersion = fsi::v1::PROTOCOL_VERSION_1;

// "proposal", "kinematics", ... ; "empty" when no body is set.
const char* body_name(const fsi::v1::Envelope& envelope);

// Array lengths consistent with the point count and dimension, every number finite. Returns the
// problem ("positions has 5 values, expected 2 * 3 = 6") or nothing. Knows no physics.
std::optional<std::string> check(const fsi::v1::InterfaceKinematics& kinematics);
std::optional<std::string> check(const fsi::v1::InterfaceLoads& loads);

// Whether the kinematics declare interface points of their own (fluid_points) that differ from
// the solid's points, which only a coupling.mapping can couple. Returns the refusal to give
// when the scene has no mapping, or nothing if the points match or none are declared.
std::optional<std::string> unmapped_fluid_points(const fsi::v1::InterfaceKinematics& kinematics);

Grant from_proto(const fsi::v1::StepGrant& grant);
RunParameters from_proto(const fsi::v1::RunParameters& parameters);
void to_proto(const RunParameters& parameters, fsi::v1::RunParameters& out);
void to_proto(const Kinematics& kinematics, fsi::v1::InterfaceKinematics& out);
void to_proto(const Loads& loads, fsi::v1::InterfaceLoads& out);
Kinematics from_proto(const fsi::v1::InterfaceKinematics& kinematics);
Loads from_proto(const fsi::v1::InterfaceLoads& loads);

// zmq::poll on one item that treats an interrupting signal (EINTR) as "nothing arrived", so
// that Ctrl-C is handled by the caller's loop instead of escaping as an exception.
void poll_one(zmq_pollitem_t& item, std::chrono::milliseconds timeout);
void poll_items(zmq_pollitem_t* items, int count, std::chrono::milliseconds timeout);

// How much of a name (role, participant name, run id) or a text (an abort reason) from the wire
// reaches a log line or an error message, escaped by printable_prefix.
inline constexpr std::size_t kMaxLoggedName = 64;
inline constexpr std::size_t kMaxLoggedText = 400;

// Up to `limit` bytes of `bytes` as printable text with \xNN escapes, for error messages and
// logs: nothing a peer sends reaches a terminal unescaped (no control sequences, no newlines).
std::string printable_prefix(std::string_view bytes, std::size_t limit = 32);

}  // namespace coupler::wire
