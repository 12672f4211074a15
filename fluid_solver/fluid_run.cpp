#include "fluid_solver/fluid_run.hpp"

#include <spdlog/spdlog.h>
#include <tbb/blocked_range.h>
#include <tbb/global_control.h>
#include <tbb/info.h>
#include <tbb/parallel_reduce.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <csignal>
#include <fstream>
#include <iostream>
#include <map>
#include <optional>
#include <sstream>

#include "fluid_solver/fluid_case.hpp"
#include "sph/memory_usage.hpp"
#include "sph/probe_csv.hpp"
#include "sph/progress_line.hpp"
#include "sph/pvd_series.hpp"
#include "sph/stage_timers.hpp"
#include "sph/summary.hpp"
#include "sph/vtp_writer.hpp"

namespace fluid {

namespace {

std::atomic<bool> interrupted{false};
extern "C" void on_signal(int) {
  interrupted = true;
}

// Failure of the numerical state: the first particle with a non-finite value or outside the
// domain on a non-periodic axis. Checked every advection step; cheap next to a pair loop.
template <int D>
std::optional<std::string> find_unhealthy_particle(const FluidCase<D>& c) {
  const FluidBody<D>& f = c.system->fluid();
  const auto& bounds = c.domain.bounds;
  const std::size_t bad = tbb::parallel_reduce(
      tbb::blocked_range<std::size_t>(0, f.size(), 4096), f.size(),
      [&](const auto& r, std::size_t first) {
        for (std::size_t i = r.begin(); i != r.end() && i < first; ++i) {
          bool ok =
              std::isfinite(f.density[i]) && f.velocity[i].allFinite() && f.position[i].allFinite();
          for (int k = 0; k < D && ok; ++k) {
            if (c.domain.periodic.periodic[k]) continue;
            ok = f.position[i][k] >= bounds.lower[k] && f.position[i][k] <= bounds.upper[k];
          }
          if (!ok) return i;
        }
        return first;
      },
      [](std::size_t a, std::size_t b) { return std::min(a, b); });
  if (bad == f.size()) return std::nullopt;
  std::ostringstream msg;
  msg << "fluid particle id " << f.particles.ids()[bad] << " ";
  if (!std::isfinite(f.density[bad]) || !f.velocity[bad].allFinite() ||
      !f.position[bad].allFinite()) {
    msg << "has a non-finite state (density " << f.density[bad] << ")";
  } else {
    msg << "left the domain at (" << f.position[bad].transpose() << ")";
  }
  return msg.str();
}

std::string vtp_name(const std::string& body, int index) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "_%05d.vtp", index);
  return body + buffer;
}

template <int D>
class FluidRun {
 public:
  FluidRun(FluidCase<D>& c, const RunOptions& options)
      : case_(c), options_(options), summary_(options.out / "summary.json") {}

  int execute() {
    namespace fs = std::filesystem;
    fs::create_directories(options_.out / "vtk");
    fs::create_directories(options_.out / "probes");
    FluidSystem<D>& system = *case_.system;
    write_static_summary();
    summary_.write();

    fluid_series_.emplace(options_.out / (system.fluid().particles.name() + ".pvd"));
    for (const auto& wall : system.boundaries()) {
      const std::string file = vtp_name(wall->particles.name(), 0);
      sph::write_vtp(options_.out / "vtk" / file, wall->particles);
      sph::PvdSeries(options_.out / (wall->particles.name() + ".pvd")).add(0.0, "vtk/" + file);
    }
    for (const auto& probe : case_.probes) {
      csv_.emplace_back(options_.out / "probes" / (probe->name() + ".csv"), probe->columns());
    }

    const double t_end = case_.time.end;
    const double output_dt = case_.time.output_interval;
    const double probe_dt = case_.time.probe_interval;
    sph::ProgressLine progress(t_end, std::cerr, options_.progress && sph::stderr_is_terminal());

    double t = 0.0;
    int next_output = 1;
    int next_probe = 1;
    std::optional<std::string> failure;
    const auto wall_start = std::chrono::steady_clock::now();

    advection_stages();  // the state at t = 0 for the first output and probes
    write_output(t);
    sample_probes(t);

    // Small slack so round-off in accumulated time never adds a sliver step at an output time.
    const double eps = 1e-12 * t_end;
    while (t < t_end - eps) {
      if (interrupted) {
        failure = "interrupted by signal";
        break;
      }
      TimeStepLimit advection = system.advection_time_step();
      const double next_stop = std::min({t_end, next_output * output_dt, next_probe * probe_dt});
      if (t + advection.value >= next_stop - eps) advection = {next_stop - t, "output"};
      ++limiter_counts_[advection.criterion];

      // Inner acoustic steps (pressure then density relaxation) fill the advection step.
      double relaxed = 0.0;
      {
        auto scope = timers_.scope("acoustic_steps");
        while (relaxed < advection.value - 1e-12 * advection.value) {
          double dt = system.acoustic_time_step().value;
          dt = std::min(dt, advection.value - relaxed);
          system.pressure_relaxation(dt);
          system.density_relaxation(dt);
          relaxed += dt;
          for (auto& effect : case_.effects) effect->after_acoustic_step(system, t + relaxed, dt);
          ++acoustic_steps_;
          pair_visits_ += 2 * pairs_per_step_;  // pressure and density relaxation
          last_acoustic_dt_ = dt;
        }
      }
      // An output-limited step lands exactly on the output time, whatever the round-off.
      t = advection.criterion == "output" ? next_stop : t + relaxed;
      ++advection_steps_;

      if ((failure = find_unhealthy_particle(case_))) break;
      advection_stages();

      if (t >= next_probe * probe_dt - eps) {
        sample_probes(t);
        while (next_probe * probe_dt <= t + eps) ++next_probe;
      }
      if (t >= next_output * output_dt - eps) {
        write_output(t);
        while (next_output * output_dt <= t + eps) ++next_output;
        summary_.json()["end_time"] = t;
        summary_.write();
      }
      if (options_.progress) progress.update(t, last_acoustic_dt_, "acoustic");
    }
    if (options_.progress) progress.finish();
    const double wall_seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
    if (!failure && t < t_end - eps) failure = "stopped before the end time";
    write_final_summary(t, wall_seconds, failure);
    if (failure) {
      write_output(t);
      spdlog::error("run aborted at t = {:.6g} s: {}", t, *failure);
      return 1;
    }
    spdlog::info("completed {} to t = {:.6g} s in {:.2f} s wall ({} advection, {} acoustic steps)",
                 case_.scene_name, t, wall_seconds, advection_steps_, acoustic_steps_);
    return 0;
  }

 private:
  // Neighbour rebuild, density re-initialisation, prior forces and per-step effects: the part
  // of the flow chart done once per advection step.
  void advection_stages() {
    FluidSystem<D>& system = *case_.system;
    {
      auto scope = timers_.scope("neighbour_search");
      system.update_configuration();
    }
    auto scope = timers_.scope("advection_stages");
    system.density_summation();
    for (auto& effect : case_.effects) effect->after_density_summation(system);
    system.reset_prior_acceleration();
    for (auto& effect : case_.effects) effect->add_prior_acceleration(system);
    pairs_per_step_ = system.pair_count();
  }

  void sample_probes(double t) {
    auto scope = timers_.scope("probes");
    for (std::size_t p = 0; p < case_.probes.size(); ++p)
      csv_[p].write(t, case_.probes[p]->sample(*case_.system));
  }

  void write_output(double t) {
    auto scope = timers_.scope("output");
    const auto& particles = case_.system->fluid().particles;
    const std::string file = vtp_name(particles.name(), output_index_++);
    sph::write_vtp(options_.out / "vtk" / file, particles);
    fluid_series_->add(t, "vtk/" + file);
  }

  void write_static_summary() {
    auto& j = summary_.json();
    const FluidSystem<D>& system = *case_.system;
    j["scene"] = case_.scene_name;
    j["scene_file"] = options_.scene.string();
    j["solver"] = "fluid_solver";
    j["version"] = FSI_VERSION;
    j["dimension"] = D;
    j["end_time_requested"] = case_.time.end;
    j["end_time"] = 0.0;
    j["threads"] = tbb::global_control::active_value(tbb::global_control::max_allowed_parallelism);
    j["overrides"] = options_.overrides;
    j["resolution"] = {{"dx", case_.resolution.dx},
                       {"h", system.kernel().h()},
                       {"kernel", sph::kernel_name(case_.resolution.kernel)}};
    j["fluid"] = {{"sound_speed", system.fluid().eos.sound_speed},
                  {"reference_density", system.fluid().eos.reference_density}};
    nlohmann::json particles;
    particles[system.fluid().particles.name()] = system.fluid().size();
    for (const auto& wall : case_.system->boundaries())
      particles[wall->particles.name()] = wall->size();
    j["particles"] = particles;
    nlohmann::json effects = nlohmann::json::object();
    for (const auto& e : case_.effects) effects[e->name()] = e->parameters();
    j["effects"] = effects;
  }

  void write_final_summary(double t, double wall_seconds,
                           const std::optional<std::string>& failure) {
    auto& j = summary_.json();
    const FluidSystem<D>& system = *case_.system;
    const double fluid_n = static_cast<double>(system.fluid().size());
    j["end_time"] = t;
    j["wall_seconds"] = wall_seconds;
    j["steps"] = {{"advection", advection_steps_}, {"acoustic", acoustic_steps_}};
    j["stages_seconds"] = timers_.to_json();
    const double search = timers_.seconds("neighbour_search");
    nlohmann::json limits = nlohmann::json::object();
    for (const auto& [criterion, count] : limiter_counts_)
      limits[criterion] = static_cast<double>(count) / std::max<std::int64_t>(1, advection_steps_);
    j["advection_step_limited_by"] = limits;
    j["acoustic_step_limited_by"] = {{"acoustic", 1.0}};
    const double particle_steps = fluid_n * static_cast<double>(acoustic_steps_);
    j["performance"] = {
        {"fluid_particle_steps_per_second", wall_seconds > 0 ? particle_steps / wall_seconds : 0.0},
        {"pair_interactions_per_second",
         wall_seconds > 0 ? static_cast<double>(pair_visits_) / wall_seconds : 0.0},
        {"neighbour_search_share", wall_seconds > 0 ? search / wall_seconds : 0.0},
        {"solver_bytes_per_particle", system.bytes() / fluid_n},
        {"peak_rss_bytes", sph::peak_resident_bytes()}};
    if (failure) {
      summary_.set_status_aborted(*failure);
    } else {
      summary_.set_status_completed();
    }
    summary_.write();
  }

  FluidCase<D>& case_;
  const RunOptions& options_;
  sph::Summary summary_;
  sph::StageTimers timers_;
  std::optional<sph::PvdSeries> fluid_series_;
  std::vector<sph::ProbeCsv> csv_;
  std::map<std::string, std::int64_t> limiter_counts_;
  std::int64_t advection_steps_ = 0;
  std::int64_t acoustic_steps_ = 0;
  std::size_t pairs_per_step_ = 0;
  std::int64_t pair_visits_ = 0;  // pair evaluations in the acoustic steps
  double last_acoustic_dt_ = 0.0;
  int output_index_ = 0;
};

template <int D>
int run_dimension(const sph::SceneDocument& document, const RunOptions& options) {
  FluidCase<D> c = build_fluid_case<D>(document);
  return FluidRun<D>(c, options).execute();
}

}  // namespace

int run_fluid_scene(const RunOptions& options) {
  std::optional<tbb::global_control> threads;
  if (options.threads > 0)
    threads.emplace(tbb::global_control::max_allowed_parallelism, options.threads);
  std::signal(SIGINT, on_signal);
  std::signal(SIGTERM, on_signal);
  try {
    const sph::SceneDocument document = sph::SceneDocument::load(options.scene, options.overrides);
    const int dimension = sph::scene_dimension(document.root());
    return dimension == 2 ? run_dimension<2>(document, options)
                          : run_dimension<3>(document, options);
  } catch (const sph::SceneError& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 1;
  }
}

}  // namespace fluid
