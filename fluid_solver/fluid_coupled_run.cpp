#include "fluid_solver/fluid_coupled_run.hpp"

#include <spdlog/spdlog.h>

#include "coupler/participant.hpp"
#include "fluid_solver/fluid_checkpoint.hpp"
#include "fluid_solver/fluid_coupled_run_impedance.hpp"
#include "fluid_solver/fluid_driver.hpp"
#include "sph/pvd_series.hpp"
#include "sph/signal_guard.hpp"
#include "sph/vtp_writer.hpp"

namespace fluid {

namespace {

// Interface points arrive packed point-major (x0 y0 x1 y1 ...).
template <int D>
Vec<D> point(const std::vector<double>& packed, std::size_t i) {
  Vec<D> v;
  for (int k = 0; k < D; ++k) v[k] = packed[i * D + k];
  return v;
}

template <int D>
std::unique_ptr<BoundaryBody<D>> make_interface(const coupler::Kinematics& k) {
  if (k.dimension != D)
    throw coupler::CouplingError("the solid sends " + std::to_string(k.dimension) +
                                 "D interface points to a " + std::to_string(D) + "D fluid");
  const std::size_t n = k.size();
  if (k.positions.size() != n * D || k.volumes.size() != n)
    throw coupler::CouplingError("interface kinematics: array sizes do not match the ids");
  auto body = std::make_unique<BoundaryBody<D>>("solid_interface");
  body->moving = true;
  body->particles.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    body->particles.ids()[i] = k.ids[i];
    body->volume[i] = k.volumes[i];
  }
  return body;
}

template <int D>
void update_interface(BoundaryBody<D>& body, const coupler::Kinematics& k) {
  const std::size_t n = body.size();
  if (k.size() != n || k.positions.size() != n * D || k.velocities.size() != n * D)
    throw coupler::CouplingError("interface kinematics changed size during the run");
  for (std::size_t i = 0; i < n; ++i) {
    body.position[i] = point<D>(k.positions, i);
    body.velocity[i] = point<D>(k.velocities, i);
    body.acceleration[i] =
        k.accelerations.size() == n * D ? point<D>(k.accelerations, i) : Vec<D>::Zero();
    // Normals, if sent, are not used: the dummy pressure (Eq. 18) projects along each pair.
  }
}

template <int D>
class CoupledFluid {
 public:
  CoupledFluid(FluidCase<D>& c, const RunOptions& options) : case_(c), options_(options) {}

  int execute() {
    FluidCheckpoints<D> checkpoints(case_, options_);
    const std::optional<sph::CheckpointReader> resume = checkpoints.open_resume();
    if (case_.time.checkpoint_interval > 0.0 && !window_on_advection())
      throw coupler::CouplingError(
          "time.checkpoint_interval needs coupling.window: advection (an acoustic window keeps "
          "the pair lists of an older configuration, which a checkpoint does not hold)");
    // The driver (and its `running` summary) exists before the broker is reached, so that a run
    // ended at any point leaves an `aborted` summary (record_abort).
    driver_.emplace(case_, options_, resume ? &*resume : nullptr);
    FluidDriver<D>& driver = *driver_;
    participant_.set_interrupt_check(&sph::SignalGuard::interruption);
    const coupler::RunParameters params = participant_.connect(
        options_.coupling_endpoint, coupler::Role::fluid, "fluid_solver", options_.run_token);
    spdlog::info("fluid: joined run {} ({})", params.run_id, params.scheme);
    if (resume) participant_.resume_at_window(resume->value<std::uint64_t>("loop/windows"));
    driver.summary().json()["coupling"] = {
        {"window", window_on_advection() ? "advection" : "acoustic"}, {"scheme", params.scheme}};
    FluidSystem<D>& system = driver.system();
    const double probe_dt = case_.time.probe_interval;
    int next_probe = 1;
    bool configured = false;
    double configuration_age = 0.0;
    double advection_limit = 0.0;

    // Implicit coupling redoes a window from its start: these are the loop's own state.
    struct WindowStart {
      typename FluidSystem<D>::Checkpoint system;
      bool configured;
      double configuration_age, advection_limit, time, work_on_fluid;
      Vec<D> impulse_on_fluid;
      std::vector<Vec<D>> viscous_reaction;
    };
    const bool implicit = params.scheme == "implicit";
    if (implicit && case_.open_boundaries)
      throw coupler::CouplingError(
          "coupling.scheme implicit is not supported with inlets or outlets yet (a window's redo "
          "does not restore the buffers' state); use lockstep or subcycled");
    if (implicit && case_.time.checkpoint_interval > 0.0)
      throw coupler::CouplingError(
          "time.checkpoint_interval is not supported with coupling.scheme implicit yet (a "
          "window's first kinematics ride on the previous window's exchange)");
    if (resume) {  // the state after the checkpoint's window, before the next one's stages
      checkpoints.restore(*resume, system);
      next_probe = resume->value<int>("loop/next_probe");
      configured = true;
      work_on_fluid_ = resume->value<double>("coupling/work_on_fluid");
      impulse_on_fluid_ = resume->value<Vec<D>>("coupling/impulse_on_fluid");
      interface_snapshots_ = resume->value<int>("coupling/interface_snapshots");
      initial_output_written_ = true;
    }

    propose(system);
    coupler::Grant grant = participant_.wait_grant();
    coupler::Kinematics kinematics = participant_.receive_kinematics();
    while (true) {
      if (const auto signal = sph::SignalGuard::interruption())
        throw coupler::CouplingError(*signal);
      if (!interface_) {
        interface_ = &system.add_boundary(make_interface<D>(kinematics));
        interface_series_.emplace(options_.out / "solid_interface.pvd");
        if (resume) {
          resume->restore_storage("interface", interface_->particles);
          resume->restore_series("series/interface", *interface_series_);
        }
      }
      std::optional<WindowStart> start;
      if (implicit) {
        start =
            WindowStart{system.checkpoint(), configured,     configuration_age, advection_limit,
                        driver.time(),       work_on_fluid_, impulse_on_fluid_, viscous_reaction_};
      }
      std::vector<Vec<D>> load;
      std::optional<coupler::Kinematics> next;  // implicit: what came after this window's loads
      while (true) {  // the evaluations of this window (one unless implicit)
        update_interface(*interface_, kinematics);
        // The advection-step stages run at every window on the advection step, and on the
        // acoustic window whenever the configuration is an advection step old.
        if (!configured || window_on_advection() || configuration_age >= advection_limit) {
          driver.advection_stages();
          if (!initial_output_written_) {
            driver.write_snapshot();
            driver.sample_probes();
            write_interface(driver.time());
            initial_output_written_ = true;
          }
          configured = true;
          configuration_age = 0.0;
          advection_limit = system.advection_time_step().value;
          driver.count_advection_step(grant.limited_by);
          // The viscous reaction: the viscosity effect's boundary term, from the states it was
          // evaluated with (it is held over the advection step, and so is its reaction).
          viscous_reaction_.assign(interface_->size(), Vec<D>::Zero());
          if (system.fluid().dynamic_viscosity > 0.0) {
            system.compute_boundary_loads(*interface_, /*viscous_only=*/true);
            viscous_reaction_ = interface_->force;
          }
          // For the explicit schemes' interface damping, from the pairs just built.
          if (!implicit) impedance_ = interface_impedance(system, *interface_);
        }

        // Loads as the time average over the window's acoustic steps of the exact reaction of
        // the fluid's momentum update (of the gauge pressure, below): the impulse the fluid gave
        // the solid during the window, divided by the window. The fluid-side energy account uses
        // the same forces.
        load.assign(interface_->size(), Vec<D>::Zero());
        driver.acoustic_steps(grant.dt, [&](double dt) {
          // The gauge pressure's load: the background pressure's share of the reaction is left
          // out (it is the fluid's numerical device; with a root held in a wall it would push
          // on the free end's face, measured -p_b t on the channel flag's tip, 74 N/m).
          const std::vector<Vec<D>>& reaction = system.momentum_reaction(*interface_);
          const std::vector<Vec<D>>& background = system.background_pressure_reaction(*interface_);
          for (std::size_t a = 0; a < load.size(); ++a) {
            const Vec<D> f = reaction[a] - background[a] + viscous_reaction_[a];
            load[a] += f * dt;
            work_on_fluid_ -= f.dot(interface_->velocity[a]) * dt;
            impulse_on_fluid_ -= f * dt;
          }
        });
        for (auto& f : load) f /= grant.dt;
        driver.set_time(grant.end);
        configuration_age += grant.dt;

        if (const auto failure = driver.find_unhealthy_particle()) {
          driver.finish(failure);
          driver.write_snapshot();
          participant_.abort("fluid: " + *failure);
          spdlog::error("fluid: aborted at t = {:.6g} s: {}", driver.time(), *failure);
          return 1;
        }
        if (!implicit) break;
        if (!grant.is_final) propose(system);  // rides on the loads; the last one counts
        send_loads(load, driver.time(), kinematics.iteration);
        next = participant_.receive_kinematics();
        if (next->window != grant.window || next->converged) break;  // accepted
        // The solid redoes the window: so does the fluid, from the window's start.
        system.restore(start->system);
        configured = start->configured;
        configuration_age = start->configuration_age;
        advection_limit = start->advection_limit;
        driver.set_time(start->time);
        work_on_fluid_ = start->work_on_fluid;
        impulse_on_fluid_ = start->impulse_on_fluid;
        viscous_reaction_ = start->viscous_reaction;
        kinematics = std::move(*next);
        ++redone_windows_evaluations_;
      }

      if (driver.time() >= next_probe * probe_dt - 1e-12) {
        driver.sample_probes();
        while (next_probe * probe_dt <= driver.time() + 1e-12) ++next_probe;
      }
      if (grant.is_output_time || grant.is_final) {
        driver.write_snapshot();
        write_interface(driver.time());
      }

      if (!implicit) {
        if (!grant.is_final) propose(system);  // rides on the loads below
        send_loads(load, driver.time(), 0);
      }
      if (grant.is_final) {
        auto& coupling = driver.summary().json()["coupling"];
        coupling["energy"]["work_on_fluid"] = work_on_fluid_;
        coupling["energy"]["impulse_on_fluid"] =
            std::vector<double>(impulse_on_fluid_.data(), impulse_on_fluid_.data() + D);
        if (implicit) coupling["redone_evaluations"] = redone_windows_evaluations_;
        driver.finish(std::nullopt);
        participant_.finish(driver.summary().json().dump());
        spdlog::info("fluid: completed at t = {:.6g} s", driver.time());
        return 0;
      }
      if (checkpoints.due(grant.end))  // decided on the window end, as the solid and broker do
        checkpoints.write(driver, system.checkpoint(), [&](sph::CheckpointWriter& w) {
          w.put_value("loop/next_probe", next_probe);
          w.put_value("loop/windows", grant.window + 1);
          w.put_value("coupling/work_on_fluid", work_on_fluid_);
          w.put_value("coupling/impulse_on_fluid", impulse_on_fluid_);
          w.put_value("coupling/interface_snapshots", interface_snapshots_);
          w.put_storage("interface", interface_->particles);
          w.put_series("series/interface", *interface_series_);
        });
      grant = participant_.wait_grant();
      kinematics = implicit ? std::move(*next) : participant_.receive_kinematics();
    }
  }

  coupler::Participant& participant() { return participant_; }

  // The summary of a run that ended early by an exception: `aborted`, the reason, the time
  // reached.
  void record_abort(const std::string& reason) {
    if (driver_) driver_->finish(reason);
  }

 private:
  bool window_on_advection() const { return case_.coupling_window == "advection"; }

  void propose(FluidSystem<D>& system) {
    const TimeStepLimit limit =
        window_on_advection() ? system.advection_time_step() : system.acoustic_time_step();
    participant_.propose(limit.value, limit.criterion);
  }

  void send_loads(const std::vector<Vec<D>>& load, double time, int iteration) {
    coupler::Loads loads;
    loads.iteration = iteration;
    loads.time = time;
    loads.dimension = D;
    loads.ids.assign(interface_->particles.ids().begin(), interface_->particles.ids().end());
    loads.pressure_forces.reserve(load.size() * D);
    for (const auto& f : load)
      for (int k = 0; k < D; ++k) loads.pressure_forces.push_back(f[k]);
    loads.impedance = impedance_;
    participant_.send_loads(loads);
  }

  void write_interface(double time) {
    char name[48];
    std::snprintf(name, sizeof name, "solid_interface_%05d.vtp", interface_snapshots_++);
    sph::write_vtp(options_.out / "vtk" / name, interface_->particles);
    interface_series_->add(time, std::string("vtk/") + name);
  }

  FluidCase<D>& case_;
  const RunOptions& options_;
  std::optional<FluidDriver<D>> driver_;
  coupler::Participant participant_;
  BoundaryBody<D>* interface_ = nullptr;
  std::vector<Vec<D>> viscous_reaction_;
  std::vector<double> impedance_;  // interface_impedance of the current configuration
  bool initial_output_written_ = false;
  std::uint64_t redone_windows_evaluations_ = 0;
  double work_on_fluid_ = 0.0;  // by the interface on the fluid, J (2D: per m)
  Vec<D> impulse_on_fluid_ = Vec<D>::Zero();
  std::optional<sph::PvdSeries> interface_series_;
  int interface_snapshots_ = 0;
};

}  // namespace

template <int D>
int run_coupled(FluidCase<D>& c, const RunOptions& options) {
  CoupledFluid<D> run(c, options);
  try {
    return run.execute();
  } catch (const coupler::RunAborted& e) {
    spdlog::error("fluid: {}", e.what());
    run.record_abort(e.what());
    return 1;
  } catch (const std::exception& e) {
    spdlog::error("fluid: coupling failed: {}", e.what());
    run.participant().abort(std::string("fluid: ") + e.what());
    run.record_abort(e.what());
    return 1;
  }
}

template int run_coupled<2>(FluidCase<2>&, const RunOptions&);
template int run_coupled<3>(FluidCase<3>&, const RunOptions&);

}  // namespace fluid
