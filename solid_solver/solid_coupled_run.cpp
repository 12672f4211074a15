#include "solid_solver/solid_coupled_run.hpp"

#include <algorithm>
#include <iostream>
#include <limits>

#include "coupler/interface_acceleration.hpp"
#include "coupler/interface_energy.hpp"
#include "coupler/participant.hpp"
#include "solid_solver/solid_coupled_run_damping.hpp"
#include "solid_solver/solid_interface.hpp"
#include "solid_solver/solid_run_base.hpp"
#include "sph/solver_run.hpp"

namespace solid {

namespace {

template <int D>
class CoupledSolidRun : public SolidRun<D> {
  using Base = SolidRun<D>;
  using Base::check_state;
  using Base::limiter_counts_;
  using Base::limiting_bodies_;
  using Base::load_checkpoint;
  using Base::open_probe_file;
  using Base::options_;
  using Base::resume_;
  using Base::sample_probes;
  using Base::scene_;
  using Base::schedule_;
  using Base::start_;
  using Base::summary_;
  using Base::system_;
  using Base::write_checkpoint;
  using Base::write_final_summary;
  using Base::write_output;
  using Base::write_static_summary;

 public:
  CoupledSolidRun(SolidScene<D> scene, const RunOptions& options,
                  const sph::CheckpointReader* resume, KinematicsOptions kinematics,
                  ImplicitOptions implicit)
      : Base(std::move(scene), options, resume),
        kinematics_options_(std::move(kinematics)),
        implicit_options_(std::move(implicit)) {}

  coupler::Participant& participant() { return participant_; }

  // The solid as a participant of a coupled run (serial-staggered): send the interface
  // kinematics at the window start, receive the fluid's loads over the window, then take the
  // granted sub-steps with the loads held constant (Eq. 15). docs/protocol.md states which time
  // level the kinematics belong to (`coupling.interface_velocity`, `interface_acceleration`).
  int execute() {
    const auto start = start_;
    // The `running` summary exists before the broker is reached: a run ended at any point
    // leaves it `aborted` (record_abort).
    write_static_summary();
    summary_.write();
    participant_.set_interrupt_check(&sph::SignalGuard::interruption);
    const coupler::RunParameters params = participant_.connect(
        options_.coupling_endpoint, coupler::Role::solid, "solid_solver", options_.run_token);
    kinematics_options_ = kinematics_options_.with_scheme_defaults(params.scheme);
    summary_.json()["coupling"] = {{"scheme", params.scheme},
                                   {"interface_velocity", kinematics_options_.velocity},
                                   {"interface_acceleration", kinematics_options_.acceleration}};
    summary_.write();
    if (resume_)
      participant_.resume_at_window(resume_->template value<std::uint64_t>("loop/windows"));
    // The interface at t = 0 (its ids, start positions and velocities).
    interface_.emplace(system_);
    previous_mean_velocity_ = interface_->velocities();
    last_mean_velocity_ = interface_->velocities();
    older_mean_velocity_ = interface_->velocities();
    damping_.emplace(system_, *interface_);
    mean_acceleration_.assign(interface_->size(), Vec<D>::Zero());
    double next_probe = scene_.probe_interval;
    std::size_t windows = 0;
    double previous_window_dt = 0.0;
    if (resume_) {
      // A fresh implicit history: bit-identical only without IQN reuse across windows.
      load_checkpoint();
      next_probe = resume_->template value<double>("loop/next_probe");
      windows = resume_->template value<std::uint64_t>("loop/windows");
      previous_window_dt = resume_->template value<double>("loop/previous_window_dt");
      mean_acceleration_ = resume_->template array<Vec<D>>("coupling/mean_acceleration");
      previous_mean_velocity_ = resume_->template array<Vec<D>>("coupling/previous_mean_velocity");
      last_mean_velocity_ = resume_->template array<Vec<D>>("coupling/last_mean_velocity");
      older_mean_velocity_ = resume_->template array<Vec<D>>("coupling/older_mean_velocity");
      window_centres_ = resume_->template value<double>("coupling/window_centres");
      ledger_ = resume_->template value<coupler::EnergyLedger>("coupling/energy_ledger");
      if (mean_acceleration_.size() != interface_->size() ||
          previous_mean_velocity_.size() != interface_->size() ||
          last_mean_velocity_.size() != interface_->size() ||
          older_mean_velocity_.size() != interface_->size())
        resume_->fail("the interface has another number of points");
    } else {
      system_.initialise();
      sample_probes();
      write_output();
    }
    sph::ProbeCsv energy_csv =
        open_probe_file("coupling_energy", {"window", "dt", "work_on_solid", "work_on_fluid",
                                            "created", "cumulative_created", "impulse_x",
                                            "impulse_y", "impulse_z", "interface_damping_work"});
    if (params.scheme == "implicit")
      iterations_csv_.emplace(open_probe_file(
          "implicit_iterations", {"iterations", "residual_displacement", "residual_loads"}));
    std::optional<std::string> failure;
    while (true) {
      const SystemStepProposal proposal = system_.propose_step();
      participant_.propose(proposal.limit.step, proposal.limit.criterion);
      const coupler::Kinematics sent = interface_kinematics(previous_window_dt);
      participant_.send_kinematics(sent);
      const coupler::Loads loads = participant_.receive_loads();
      interface_->apply_loads(loads);
      const coupler::Grant grant = participant_.wait_grant();
      ++windows;
      const std::vector<double> start_positions = interface_->positions();
      const std::vector<Vec<D>> start_velocities = interface_->velocities();
      const bool implicit = params.scheme == "implicit";
      coupler::Kinematics accepted = sent;
      coupler::Loads accepted_loads = loads;
      if (implicit) {
        iterate_window(proposal, grant, start_positions, sent, loads, accepted, accepted_loads);
      } else {
        damping_->begin_window(*interface_, loads, grant.substep_dt(), last_mean_velocity_,
                               older_mean_velocity_, previous_window_dt, window_centres_);
        advance_window(proposal, grant);
        damping_work_ = damping_->end_window(*interface_);
      }
      // The mean acceleration over the window (velocity change / window): the next window's
      // predictor. The instantaneous acceleration carries the solid's stress waves, whose
      // frequency the fluid's window cannot resolve.
      const std::vector<Vec<D>> end_velocities = interface_->velocities();
      for (std::size_t n = 0; n < interface_->size(); ++n)
        mean_acceleration_[n] = (end_velocities[n] - start_velocities[n]) / grant.dt;
      account_energy(accepted_loads, accepted, start_positions, grant, windows - 1, energy_csv,
                     previous_window_dt);
      window_centres_ = 0.5 * (previous_window_dt + grant.dt);
      previous_window_dt = grant.dt;
      older_mean_velocity_ = last_mean_velocity_;
      for (std::size_t n = 0; n < interface_->size(); ++n)
        for (int d = 0; d < D; ++d)
          last_mean_velocity_[n][d] =
              (interface_->position(n, d) - start_positions[n * D + d]) / grant.dt;
      if (implicit && grant.is_final) {
        coupler::Kinematics done;
        done.iteration = accepted.iteration + 1;
        done.converged = true;
        participant_.send_kinematics(done);
      }

      // Checked every window, so a coupled run stops at the window where a state first went
      // bad (as a standalone run stops at its step), with that window's probes and snapshot.
      failure = check_state();
      if (!failure) failure = sph::SignalGuard::interruption();
      if (failure || system_.time() >= next_probe - 1e-9 * scene_.end_time || grant.is_final) {
        while (next_probe <= system_.time() + 1e-9 * scene_.end_time)
          next_probe += scene_.probe_interval;
        sample_probes();
        if (failure) break;
      }
      if (grant.is_output_time || grant.is_final) write_output();
      if (grant.is_final) break;
      // Decided on the granted window end, as the fluid and the broker decide it.
      if (schedule_.due(grant.end))
        write_checkpoint(grant.end, [&](sph::CheckpointWriter& w) {
          w.put_value("loop/next_probe", next_probe);
          w.put_value("loop/windows", static_cast<std::uint64_t>(windows));
          w.put_value("loop/previous_window_dt", previous_window_dt);
          w.put_array("coupling/mean_acceleration", mean_acceleration_);
          w.put_array("coupling/previous_mean_velocity", previous_mean_velocity_);
          w.put_array("coupling/last_mean_velocity", last_mean_velocity_);
          w.put_array("coupling/older_mean_velocity", older_mean_velocity_);
          w.put_value("coupling/window_centres", window_centres_);
          w.put_value("coupling/energy_ledger", ledger_);
          w.put_value("probes/coupling_energy", energy_csv.bytes());
          if (iterations_csv_) w.put_value("probes/implicit_iterations", iterations_csv_->bytes());
        });
    }
    const double wall =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    summary_.json()["coupling"]["windows"] = windows;
    summary_.json()["coupling"]["energy"] = energy_summary();
    if (params.scheme == "implicit") summary_.json()["coupling"]["implicit"] = implicit_summary();
    write_final_summary(wall, failure);
    if (failure) {
      write_output();
      participant_.abort("solid: " + *failure);
      std::cerr << "aborted: " << *failure << "\n";
      return 1;
    }
    participant_.finish(summary_.json().dump());
    return 0;
  }

 private:
  void advance_window(const SystemStepProposal& proposal, const coupler::Grant& grant) {
    for (int k = 0; k < grant.substeps; ++k) {
      damping_->before_substep(*interface_, k);
      system_.step(grant.substep_dt());
      damping_->after_substep(*interface_);
      ++limiter_counts_[grant.limited_by == "solid" ? proposal.limit.criterion : "window"];
      ++limiting_bodies_[proposal.body];
    }
    system_.set_time(grant.end);
  }

  // Implicit coupling: the window's fixed point u = S(F(u)) in the interface displacements u at
  // the window end (from the reference positions). Each evaluation: the fluid advances the
  // window with the interface moving from x^n at (x(u) - x^n) / dt, the solid advances it under
  // the loads, u~ is where it ends. Converged when the residual of u (coupling.implicit
  // .convergence) and the change of the loads since the last evaluation are both below the
  // tolerance; otherwise both participants restore the window start and redo it with the
  // accelerated u (coupler/interface_acceleration.hpp).
  void iterate_window(const SystemStepProposal& proposal, const coupler::Grant& grant,
                      const std::vector<double>& start_positions, const coupler::Kinematics& first,
                      coupler::Loads loads, coupler::Kinematics& accepted,
                      coupler::Loads& accepted_loads) {
    for (const auto& body : system_.bodies())
      if (body->fracture())
        throw coupler::CouplingError("coupling.scheme implicit cannot redo a window of body '" +
                                     body->name() +
                                     "' with fracture (its chain state is not checkpointed); "
                                     "use subcycled");
      else if (body->model().has_plastic_strain())
        throw coupler::CouplingError("coupling.scheme implicit cannot redo a window of body '" +
                                     body->name() + "' with material model '" +
                                     body->model().name() +
                                     "' (its plastic state is not checkpointed); use subcycled");
    const typename SolidSystem<D>::Checkpoint checkpoint = system_.checkpoint();
    // The step statistics count the accepted evaluation only, like the restored step count.
    const auto limiter_counts = limiter_counts_;
    const auto limiting_bodies = limiting_bodies_;
    if (!accelerator_) accelerator_.emplace(implicit_options_.acceleration);
    accelerator_->begin_window();
    // The first evaluation's input: the displacement the sent velocity implies.
    std::vector<double> u(start_positions.size());
    for (std::size_t i = 0; i < u.size(); ++i)
      u[i] =
          start_positions[i] + first.velocities[i] * grant.dt - interface_->initial_positions()[i];
    coupler::Kinematics current = first;
    std::vector<double> previous_force;
    int evaluations = 0;
    double residual_u = 0.0, residual_f = 0.0;
    while (true) {
      interface_->apply_loads(loads);
      advance_window(proposal, grant);
      ++evaluations;
      std::vector<double> u_tilde = interface_->positions();
      for (std::size_t i = 0; i < u_tilde.size(); ++i)
        u_tilde[i] -= interface_->initial_positions()[i];
      const std::vector<double> force = SolidInterface<D>::total_force(loads);
      residual_u = coupler::residual_norm(implicit_options_.measure, u, u_tilde);
      residual_f = previous_force.empty()
                       ? std::numeric_limits<double>::infinity()
                       : coupler::residual_norm(implicit_options_.measure, previous_force, force);
      const bool converged =
          residual_u < implicit_options_.tolerance && residual_f < implicit_options_.tolerance;
      if (converged || evaluations >= implicit_options_.max_iterations) {
        if (!converged) ++unconverged_windows_;
        break;
      }
      previous_force = force;
      u = accelerator_->next(u, u_tilde);
      system_.restore(checkpoint);
      limiter_counts_ = limiter_counts;
      limiting_bodies_ = limiting_bodies;
      coupler::Kinematics redo = first;
      redo.iteration = evaluations;
      for (std::size_t n = 0; n < interface_->size(); ++n)
        for (int d = 0; d < D; ++d) {
          const std::size_t i = n * D + d;
          const double v =
              (u[i] + interface_->initial_positions()[i] - start_positions[i]) / grant.dt;
          redo.velocities[i] = v;
          redo.accelerations[i] = kinematics_options_.acceleration == "zero"
                                      ? 0.0
                                      : (v - last_mean_velocity_[n][d]) / grant.dt;
        }
      participant_.send_kinematics(redo);
      loads = participant_.receive_loads();
      current = std::move(redo);
    }
    accelerator_->end_window();
    accepted = current;
    accepted_loads = loads;
    iterations_.push_back(evaluations);
    final_residuals_u_.push_back(residual_u);
    final_residuals_f_.push_back(residual_f);
    if (iterations_csv_)
      iterations_csv_->write(system_.time(),
                             {static_cast<double>(evaluations), residual_u, residual_f});
  }

  nlohmann::json implicit_summary() const {
    nlohmann::json j;
    j["acceleration"] = std::string(coupler::to_string(implicit_options_.acceleration.kind));
    j["tolerance"] = implicit_options_.tolerance;
    j["max_iterations"] = implicit_options_.max_iterations;
    j["windows"] = iterations_.size();
    j["unconverged_windows"] = unconverged_windows_;
    if (!iterations_.empty()) {
      double sum = 0.0;
      for (int k : iterations_) sum += k;
      j["iterations_per_window"] = {
          {"mean", sum / static_cast<double>(iterations_.size())},
          {"max", *std::max_element(iterations_.begin(), iterations_.end())},
          {"min", *std::min_element(iterations_.begin(), iterations_.end())}};
      j["final_residual_displacement_max"] =
          *std::max_element(final_residuals_u_.begin(), final_residuals_u_.end());
      j["final_residual_loads_max"] =
          *std::max_element(final_residuals_f_.begin(), final_residuals_f_.end());
    }
    return j;
  }

  // Positions at the window start t^n (the fluid builds its pair geometry from them). Velocity:
  // `start` v^n; `predicted` v^n + a dt_prev / 2, the mean velocity over the window predicted
  // with the last window's mean acceleration a (dt_prev stands in for the window, which is
  // granted only after the kinematics are sent); `previous_mean` the mean over the previous
  // window, (x^n - x^n-1) / dt_prev (a window behind the positions, but free of the solid's
  // motion within a window, which the fluid's window cannot resolve; the explicit default).
  // Acceleration (the dv_a/dt of Eq. 18): the last window's mean, or zero. No normals: the
  // fluid's dummy pressure projects along each pair and needs none.
  coupler::Kinematics interface_kinematics(double previous_window_dt) {
    coupler::Kinematics k;
    k.time = system_.time();
    k.dimension = D;
    k.ids = interface_->ids();
    const bool zero_acceleration = kinematics_options_.acceleration == "zero";
    for (std::size_t n = 0; n < interface_->size(); ++n) {
      const auto& body = interface_->body(n);
      const std::size_t i = interface_->particle(n);
      Vec<D> v = body.velocity()[i];
      if (kinematics_options_.velocity == "predicted")
        v += 0.5 * previous_window_dt * mean_acceleration_[n];
      else if (kinematics_options_.velocity == "previous_mean")
        v = previous_mean_velocity_[n];
      for (int d = 0; d < D; ++d) {
        k.positions.push_back(body.position()[i][d]);
        k.velocities.push_back(v[d]);
        k.accelerations.push_back(zero_acceleration ? 0.0 : mean_acceleration_[n][d]);
      }
      k.volumes.push_back(body.volume()[i]);
    }
    return k;
  }

  // The window's energy and momentum account (coupler/interface_energy.hpp), one CSV row.
  void account_energy(const coupler::Loads& loads, const coupler::Kinematics& sent,
                      const std::vector<double>& start_positions, const coupler::Grant& grant,
                      std::size_t window, sph::ProbeCsv& csv, double previous_window_dt) {
    const std::vector<double> force = SolidInterface<D>::total_force(loads);
    std::vector<double> displacement = interface_->positions();
    for (std::size_t i = 0; i < displacement.size(); ++i) displacement[i] -= start_positions[i];
    // The loads come in the order of the ids sent (the fluid echoes them).
    coupler::WindowEnergy e =
        coupler::window_energy(D, force, displacement, sent.velocities, grant.dt);
    // The interface damping's work is work of the interface loads on the solid that no fluid
    // work balances: part of what the coupling creates (or, mostly, removes).
    e.work_on_solid += damping_work_;
    damping_total_ += damping_work_;
    ledger_.add(e);
    csv.write(system_.time(),
              {static_cast<double>(window), grant.dt, e.work_on_solid, e.work_on_fluid, e.created(),
               ledger_.total.created(), e.impulse_on_solid[0], e.impulse_on_solid[1],
               e.impulse_on_solid[2], damping_work_});
    damping_work_ = 0.0;
    // The previous-mean scheme needs this window's mean velocity next time, and the displacement
    // the fluid was shown too much or too little: its velocity was meant for a window as long as
    // the last one (the grant comes after the kinematics), held over this one. Paid back over the
    // next window, so that the fluid's interface moves by the solid's displacement of the
    // previous window whatever the windows' lengths (previous_mean_velocity).
    if (kinematics_options_.velocity == "previous_mean")
      previous_mean_velocity_ =
          previous_mean_velocity(displacement, sent.velocities, grant.dt, previous_window_dt);
  }

  // (dx + v_sent (dt_prev - dt)) / dt: this window's mean velocity plus the displacement the
  // fluid missed because v_sent, meant for a window dt_prev, was held over dt (dt_prev = dt for
  // the first window, whose velocity stands for one as long). With steady windows the mean
  // velocity dx / dt. Without the payback the fluid's interface drifts from the solid's by
  // sum (dt / dt_prev - 1) dx_prev under changing windows, and a load times that drift is
  // energy the coupling creates: on the aluminium baffle with windows alternating 0.48 / 0.25 ms,
  // 0.0158 J/m by 0.4 s without, 0.0019 J/m with (steady windows: -1.2e-4 J/m).
  std::vector<Vec<D>> previous_mean_velocity(const std::vector<double>& displacement,
                                             const std::vector<double>& sent, double dt,
                                             double previous_dt) const {
    const double held = previous_dt > 0.0 ? previous_dt : dt;
    std::vector<Vec<D>> v(interface_->size());
    for (std::size_t n = 0; n < v.size(); ++n)
      for (int d = 0; d < D; ++d)
        v[n][d] = (displacement[n * D + d] + sent[n * D + d] * (held - dt)) / dt;
    return v;
  }

  nlohmann::json energy_summary() const {
    const coupler::WindowEnergy& t = ledger_.total;
    return {{"work_on_solid", t.work_on_solid},
            {"work_on_fluid", t.work_on_fluid},
            {"created", t.created()},
            {"created_in_windows_that_created", ledger_.created_positive},
            {"max_window_created", ledger_.max_window_created},
            {"interface_damping_work", damping_total_},
            {"impulse_on_solid",
             std::vector<double>(t.impulse_on_solid.begin(), t.impulse_on_solid.begin() + D)},
            {"windows", ledger_.windows}};
  }

  coupler::Participant participant_;
  std::optional<SolidInterface<D>> interface_;  // from the connection on
  std::vector<Vec<D>> previous_mean_velocity_;
  std::vector<Vec<D>> mean_acceleration_;
  KinematicsOptions kinematics_options_;
  ImplicitOptions implicit_options_;
  std::optional<coupler::InterfaceAccelerator> accelerator_;
  std::optional<sph::ProbeCsv> iterations_csv_;
  std::vector<int> iterations_;
  std::vector<double> final_residuals_u_, final_residuals_f_;
  std::size_t unconverged_windows_ = 0;
  std::vector<Vec<D>> last_mean_velocity_;   // over the last accepted window
  std::vector<Vec<D>> older_mean_velocity_;  // over the one before it
  double window_centres_ = 0.0;              // between those two windows' centres, s
  std::optional<InterfaceDamping<D>> damping_;
  double damping_work_ = 0.0, damping_total_ = 0.0;  // this window's, and the run's
  coupler::EnergyLedger ledger_;
};

}  // namespace

template <int D>
int run_coupled(SolidScene<D> scene, const RunOptions& options, const sph::CheckpointReader* resume,
                const KinematicsOptions& kinematics, const ImplicitOptions& implicit) {
  CoupledSolidRun<D> run(std::move(scene), options, resume, kinematics, implicit);
  try {
    return run.execute();
  } catch (const coupler::RunAborted& e) {
    std::cerr << "solid: " << e.what() << "\n";
    run.record_abort(e.what());
    return sph::kAborted;
  } catch (const std::exception& e) {
    std::cerr << "solid: coupling failed: " << e.what() << "\n";
    run.participant().abort(std::string("solid: ") + e.what());
    run.record_abort(e.what());
    return sph::kAborted;
  }
}

template int run_coupled<2>(SolidScene<2>, const RunOptions&, const sph::CheckpointReader*,
                            const KinematicsOptions&, const ImplicitOptions&);
template int run_coupled<3>(SolidScene<3>, const RunOptions&, const sph::CheckpointReader*,
                            const KinematicsOptions&, const ImplicitOptions&);

}  // namespace solid
