// fsi_test_participant: a stand-in fluid or solid for the coupler's integration tests and the
// messaging benchmark. It computes nothing: the solid sends points that move on a circle, the
// fluid answers with forces derived from them, and the solid checks every force it gets back,
// so a message mangled on the way fails the run. Faults are injected by flags.
#include <signal.h>
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>
#include <optional>
#include <thread>
#include <vector>

#include "coupler/participant.hpp"

namespace {

// Wall time of every window, for median and percentiles: robust against a busy machine.
std::vector<double> g_window_us;
std::chrono::steady_clock::time_point g_window_start;

void window_done() {
  const auto now = std::chrono::steady_clock::now();
  g_window_us.push_back(std::chrono::duration<double, std::micro>(now - g_window_start).count());
  g_window_start = now;
}

nlohmann::json percentiles() {
  std::vector<double> v = g_window_us;
  if (v.empty()) return nullptr;
  std::sort(v.begin(), v.end());
  auto at = [&](double q) {
    return v[static_cast<std::size_t>(q * static_cast<double>(v.size() - 1))];
  };
  return {{"p10", at(0.1)}, {"median", at(0.5)}, {"p90", at(0.9)}};
}

struct Options {
  std::string role;
  std::string endpoint;
  std::string token;
  std::string scene;
  std::string out = "out";
  std::vector<std::string> overrides;
  int threads = 0;
  bool quiet = false;
  int points = 100;
  double dt = 0.0;      // 0: 1e-3 for the fluid, 4e-4 for the solid
  long crash_at = -1;   // _Exit(3) at this window, telling nobody
  long abort_at = -1;   // abort() through the client at this window, exit 1
  long freeze_at = -1;  // SIGSTOP itself (heartbeats stop too)
  long hang_at = -1;    // sleep forever in the solver loop (heartbeats go on)
  // Mapping (the broker's, coupler/broker_mapping.hpp): the solid's own points, spread over the
  // arc of the `points` fluid points, which it declares; 0: it sends the fluid's points.
  int own_points = 0;
  bool declare_matching = false;    // solid: declare its own points as the fluid's (no mapping)
  bool tangential_viscous = false;  // fluid: viscous loads 0.5 (-y, x), which have a moment
  bool write_totals = false;        // OUT/load_totals.csv: window, sum fx, sum fy, moment
  double compute_us = 0.0;  // busy wall us per window: a stand-in for a solver's computation
};

// Spins (does not sleep): a computing solver holds its core, and a sleeping one would add a
// wake-up of its own to the window.
void compute_for(double us) {
  if (us <= 0.0) return;
  const auto until =
      std::chrono::steady_clock::now() + std::chrono::duration<double, std::micro>(us);
  while (std::chrono::steady_clock::now() < until) {
  }
}

// Per window, the total force and moment (about the origin) of the loads this participant sent
// (fluid) or received (solid), at full precision: the mapping tests compare the two.
class LoadTotals {
 public:
  LoadTotals(const Options& o) {
    if (o.write_totals) file_.open(std::filesystem::path(o.out) / "load_totals.csv");
    file_.precision(17);
  }
  void add(std::uint64_t window, const std::vector<double>& x, const coupler::Loads& l) {
    if (!file_.is_open()) return;
    double fx = 0.0, fy = 0.0, m = 0.0;
    for (std::size_t i = 0; i < l.size(); ++i) {
      const double px = l.pressure_forces[2 * i] + l.viscous_forces[2 * i];
      const double py = l.pressure_forces[2 * i + 1] + l.viscous_forces[2 * i + 1];
      fx += px;
      fy += py;
      m += x[2 * i] * py - x[2 * i + 1] * px;
    }
    file_ << window << "," << fx << "," << fy << "," << m << "\n";
  }

 private:
  std::ofstream file_;
};

// Point `id` (fractional for a solid's own points between the fluid's) on the unit circle,
// turned by 0.01 rad per window: a rigid rotation, which a linear-reproducing map keeps exact.
double position(double id, std::uint64_t window, int axis) {
  const double phase = 0.01 * static_cast<double>(window) + 0.1 * id;
  return axis == 0 ? std::cos(phase) : std::sin(phase);
}

// Where on the fluid's arc (as a fractional fluid id) own point i of n lies.
double own_point_id(const Options& o, std::size_t i) {
  const double span = static_cast<double>(o.points - 1);
  return 1000.0 + span * static_cast<double>(i) / static_cast<double>(o.own_points - 1);
}

void declare_points(const Options& o, coupler::Kinematics& k) {
  const std::size_t n = static_cast<std::size_t>(o.points);
  for (std::size_t j = 0; j < n; ++j) {
    k.fluid_points.ids.push_back(1000 + j);
    for (int a = 0; a < 2; ++a)
      k.fluid_points.positions.push_back(position(static_cast<double>(1000 + j), 0, a));
    k.fluid_points.volumes.push_back(1e-6);
  }
}

void inject_faults(const Options& o, std::uint64_t window) {
  const auto w = static_cast<long>(window);
  if (w == o.crash_at) std::_Exit(3);
  if (w == o.abort_at) {
    // Through main()'s handler, so the client's destructor flushes the Abort before exit.
    throw std::runtime_error("abort injected at window " + std::to_string(window));
  }
  if (w == o.freeze_at) ::raise(SIGSTOP);
  if (w == o.hang_at) {
    for (;;) std::this_thread::sleep_for(std::chrono::seconds(1));
  }
}

int run_solid(const Options& o, coupler::Participant& p, nlohmann::json& summary) {
  const double dt = o.dt > 0 ? o.dt : 4e-4;
  const bool own = o.own_points > 0;
  coupler::Kinematics k;
  k.dimension = 2;
  std::vector<double> where;  // fractional fluid id of each point
  const int count = own ? o.own_points : o.points;
  for (int i = 0; i < count; ++i) {
    k.ids.push_back(static_cast<std::uint64_t>(own ? 1 + i : 1000 + i));
    where.push_back(own ? own_point_id(o, static_cast<std::size_t>(i)) : 1000.0 + i);
  }
  const std::size_t n = k.ids.size();
  k.velocities.assign(2 * n, 0.0);
  k.accelerations.assign(2 * n, 0.0);
  k.normals.assign(2 * n, 0.0);
  k.volumes.assign(n, own ? 1e-6 * o.points / o.own_points : 1e-6);
  if (own || o.declare_matching) declare_points(o, k);
  LoadTotals totals(o);
  std::uint64_t windows = 0;
  std::uint64_t substeps = 0;
  double t = 0.0;
  for (;;) {
    inject_faults(o, windows);
    k.time = t;
    k.positions.resize(2 * n);
    for (std::size_t i = 0; i < n; ++i) {
      for (int a = 0; a < 2; ++a) k.positions[2 * i + a] = position(where[i], windows, a);
    }
    p.propose(dt, "solid_acoustic");
    p.send_kinematics(k);
    k.fluid_points = {};  // declared in the first kinematics only
    const coupler::Loads loads = p.receive_loads();
    const coupler::Grant g = p.wait_grant();
    compute_for(o.compute_us);  // the sub-steps
    if (loads.ids != k.ids) throw std::runtime_error("loads came back with other ids");
    totals.add(windows, k.positions, loads);
    for (std::size_t i = 0; i < 2 * n && !own; ++i) {
      if (loads.pressure_forces[i] != -k.positions[i] ||
          loads.viscous_forces[i] != 0.5 * k.positions[i]) {
        throw std::runtime_error("load " + std::to_string(i) + " of window " +
                                 std::to_string(windows) + " does not match the kinematics");
      }
    }
    if (g.substep_dt() > dt * (1 + 1e-12)) throw std::runtime_error("sub-step above the limit");
    substeps += static_cast<std::uint64_t>(g.substeps);
    t = g.end;
    ++windows;
    window_done();
    if (g.is_final) break;
  }
  summary["windows"] = windows;
  summary["substeps"] = substeps;
  summary["end_time"] = t;
  return 0;
}

// The stand-in fluid's loads: -position as the pressure force and 0.5 position as the viscous
// one (or, with --tangential-viscous, the tangential field (-y, x) / 2), echoing the
// kinematics' iteration.
coupler::Loads loads_answering(const Options& o, const coupler::Kinematics& k, double time) {
  coupler::Loads l;
  l.dimension = k.dimension;
  l.ids = k.ids;
  l.time = time;
  l.iteration = k.iteration;
  l.pressure_forces.resize(k.positions.size());
  l.viscous_forces.resize(k.positions.size());
  for (std::size_t i = 0; i < k.positions.size(); ++i) {
    l.pressure_forces[i] = -k.positions[i];
    l.viscous_forces[i] = 0.5 * k.positions[i];
  }
  for (std::size_t i = 0; i < k.size() && o.tangential_viscous; ++i) {
    l.viscous_forces[2 * i] = -0.5 * k.positions[2 * i + 1];
    l.viscous_forces[2 * i + 1] = 0.5 * k.positions[2 * i];
  }
  return l;
}

int run_fluid(const Options& o, coupler::Participant& p, nlohmann::json& summary) {
  const double dt = o.dt > 0 ? o.dt : 1e-3;
  // Implicit coupling: the solid may redo a window (same window, iteration > 0); the loads of
  // each evaluation answer that evaluation's kinematics and echo its iteration.
  const bool implicit = p.parameters().scheme == "implicit";
  std::uint64_t windows = 0;
  std::uint64_t redone = 0;
  double t = 0.0;
  double position_error = 0.0;  // largest distance of a point from where the rotation puts it
  LoadTotals totals(o);
  std::optional<coupler::Kinematics> next;  // implicit: what came after a window's loads
  p.propose(dt, "acoustic");
  for (;;) {
    inject_faults(o, windows);
    const coupler::Grant g = p.wait_grant();
    coupler::Kinematics k = next ? std::move(*next) : p.receive_kinematics();
    next.reset();
    if (g.start != t) throw std::runtime_error("grant does not start where the last one ended");
    coupler::Loads l;
    for (;;) {                    // the evaluations of this window (one unless implicit)
      compute_for(o.compute_us);  // the window's steps
      l = loads_answering(o, k, g.end);
      if (!implicit) break;
      if (!g.is_final) p.propose(dt, "acoustic");  // rides on the loads; the last one counts
      p.send_loads(l);
      next = p.receive_kinematics();
      if (next->window != g.window || next->converged) break;  // accepted
      k = std::move(*next);
      next.reset();
      ++redone;
    }
    for (std::size_t i = 0; i < k.size(); ++i) {
      const double x = k.positions[2 * i], y = k.positions[2 * i + 1];
      const double id = static_cast<double>(k.ids[i]);
      position_error = std::max(
          position_error, std::hypot(x - position(id, windows, 0), y - position(id, windows, 1)));
    }
    totals.add(windows, k.positions, l);
    t = g.end;
    ++windows;
    if (!implicit) {
      if (!g.is_final) p.propose(dt, "acoustic");
      p.send_loads(l);
    }
    window_done();
    if (g.is_final) break;
  }
  summary["windows"] = windows;
  summary["end_time"] = t;
  summary["max_position_error"] = position_error;
  if (implicit) summary["redone_evaluations"] = redone;
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"fsi_test_participant: a dummy coupling participant for tests"};
  Options o;
  app.add_option("--role", o.role, "fluid or solid")->required();
  bool check = false;
  app.add_flag("--check", check, "accept the scene and exit 0 (nothing to validate)");
  app.add_option("--coupling", o.endpoint, "broker endpoint");
  app.add_option("--scene", o.scene, "scene file (ignored)");
  app.add_option("--out", o.out, "output directory");
  app.add_option("--set", o.overrides, "ignored");
  app.add_option("--threads", o.threads, "ignored");
  app.add_flag("--quiet", o.quiet, "ignored");
  app.add_option("--points", o.points, "interface points");
  app.add_option("--dt", o.dt, "proposed step");
  app.add_option("--crash-at-window", o.crash_at);
  app.add_option("--abort-at-window", o.abort_at);
  app.add_option("--freeze-at-window", o.freeze_at);
  app.add_option("--hang-at-window", o.hang_at);
  app.add_option("--own-points", o.own_points, "solid: own points, declared (0: the fluid's)")
      ->check(CLI::NonNegativeNumber);
  app.add_flag("--declare-matching", o.declare_matching, "solid: declare the fluid's points");
  app.add_flag("--tangential-viscous", o.tangential_viscous, "fluid: loads with a moment");
  app.add_flag("--write-totals", o.write_totals, "OUT/load_totals.csv per window");
  app.add_option("--compute-us", o.compute_us, "busy wall microseconds per window");
  CLI11_PARSE(app, argc, argv);
  if (check) return 0;
  if (o.own_points == 1 || o.own_points > o.points) {
    std::cerr << "fsi_test_participant: --own-points must be 0 or 2 to --points\n";
    return 2;
  }
  // As every participant: the token from the environment fsi sets, never from argv.
  if (const char* token = std::getenv("FSI_RUN_TOKEN")) o.token = token;
  if (o.endpoint.empty() || o.token.empty()) {
    std::cerr << "fsi_test_participant: --coupling and FSI_RUN_TOKEN are required\n";
    return 2;
  }

  nlohmann::json summary;
  summary["role"] = o.role;
  std::filesystem::create_directories(o.out);
  const auto start = std::chrono::steady_clock::now();
  coupler::Participant p;
  try {
    const coupler::Role role = coupler::parse_role(o.role);
    p.connect(o.endpoint, role, "fsi_test_participant", o.token);
    // The per-window cost is measured from here: registration is a one-off.
    const auto first_window = std::chrono::steady_clock::now();
    g_window_start = first_window;
    const int rc =
        role == coupler::Role::solid ? run_solid(o, p, summary) : run_fluid(o, p, summary);
    const double wall =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    const coupler::ParticipantStats s = p.stats();
    summary["status"] = "completed";
    summary["wall_seconds"] = wall;
    const double loop =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - first_window).count();
    summary["us_per_window"] = 1e6 * loop / summary["windows"].get<double>();
    summary["window_us"] = percentiles();
    summary["coupling"] = {{"messages_sent", s.messages_sent},
                           {"messages_received", s.messages_received},
                           {"bytes_sent", s.bytes_sent},
                           {"wait_seconds", s.wait_seconds},
                           {"send_seconds", s.send_seconds}};
    p.finish(summary.dump());
    std::ofstream(std::filesystem::path(o.out) / "summary.json") << summary.dump(2) << "\n";
    return rc;
  } catch (const std::exception& e) {
    std::cerr << "fsi_test_participant (" << o.role << "): " << e.what() << "\n";
    p.abort(e.what());
    summary["status"] = "aborted";
    summary["abort_reason"] = e.what();
    std::ofstream(std::filesystem::path(o.out) / "summary.json") << summary.dump(2) << "\n";
    return 1;
  }
}
