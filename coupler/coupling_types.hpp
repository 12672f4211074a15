// The values a participant exchanges with the broker, as plain C++ (no Protobuf in sight), so
// that solvers include this and participant.hpp only.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace coupler {

enum class Role { fluid, solid };

const char* to_string(Role role);          // "fluid" / "solid"
Role parse_role(const std::string& text);  // throws std::invalid_argument

// What the broker tells a participant at registration (see RunParameters in fsi.proto).
struct RunParameters {
  std::string run_id;
  std::string scheme;               // "lockstep", "subcycled" or "implicit"
  double start_time = 0.0;          // s
  double end_time = 0.0;            // s
  double output_interval = 0.0;     // s
  double heartbeat_interval = 0.5;  // wall s
  double liveness_timeout = 5.0;    // wall s
  double window_timeout = 120.0;    // wall s
  bool piggyback = true;
  std::vector<std::string> roles;
  double max_window = 0.0;  // s; 0: none
};

// The coupling window a participant must advance by.
struct Grant {
  std::uint64_t window = 0;
  double start = 0.0;  // s
  double end = 0.0;    // s: set the clock to exactly this after the window
  double dt = 0.0;     // s
  int substeps = 1;    // steps this participant takes in the window (solid: n, fluid: 1)
  int solid_substeps = 1;
  bool is_output_time = false;
  bool is_final = false;
  std::string limited_by;  // role or "output_time" / "end_time" / "max_window"
  std::string criterion;

  double substep_dt() const { return dt / substeps; }
};

// The points the fluid is to see when the solid's own interface points are not them (a beam's
// nodes, a mesh's vertices): set in the first kinematics only, and the broker maps between the
// two (scene key coupling.mapping; docs/protocol.md, "Mapping"). Empty: no mapping.
struct FluidPoints {
  std::vector<std::uint64_t> ids;
  std::vector<double> positions;  // m, dimension per point, at the first kinematics' time
  std::vector<double> volumes;    // m^3 (2D: m^2), one per point
};

// Solid -> fluid at the window start. Vector arrays are packed point-major, `dimension` doubles
// per point: x0 y0 x1 y1 ... (2D). Units: m, m/s, m/s^2, m^3 (2D: m^2).
struct Kinematics {
  std::uint64_t window = 0;  // filled in by the client on send
  int iteration = 0;         // implicit: 0 first evaluation of the window, k its k-th redo
  bool converged = false;    // implicit: the final window's last loads were accepted
  double time = 0.0;         // s
  int dimension = 2;
  std::vector<std::uint64_t> ids;
  std::vector<double> positions;
  std::vector<double> velocities;  // averaged over the solid's sub-steps of the last window
  std::vector<double> accelerations;
  std::vector<double>
      normals;  // optional (may be empty), unit, out of the solid; unused by our fluid
  std::vector<double> volumes;  // one per point
  FluidPoints fluid_points;     // optional, first kinematics only (above)

  std::size_t size() const { return ids.size(); }
};

// Fluid -> solid at the window end: force on each point, N, packed like Kinematics.
struct Loads {
  std::uint64_t window = 0;  // filled in by the client on send
  int iteration = 0;         // implicit: the iteration of the kinematics these answer
  double time = 0.0;         // s
  int dimension = 2;
  std::vector<std::uint64_t> ids;
  std::vector<double> pressure_forces;
  std::vector<double> viscous_forces;  // may be left empty: zeros
  // Per point the fluid's acoustic response dF/dv, D x D row-major (N s/m); may be left empty:
  // the solid damps nothing (solid_solver/solid_coupled_run_damping.hpp).
  std::vector<double> impedance;

  std::size_t size() const { return ids.size(); }
};

// Where a participant's coupling time went, for its summary and the benchmarks.
struct ParticipantStats {
  std::uint64_t messages_sent = 0;
  std::uint64_t messages_received = 0;
  std::uint64_t bytes_sent = 0;
  std::uint64_t bytes_received = 0;
  double wait_seconds = 0.0;  // wall time blocked in wait_grant() / receive_*() / finish()
  double send_seconds = 0.0;  // wall time in serialising and sending
};

}  // namespace coupler
