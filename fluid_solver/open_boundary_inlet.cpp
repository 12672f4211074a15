// The inlet buffer (open_boundary.hpp): particles on the lattice moving rigidly with the
// prescribed velocity, released into the fluid at the face and re-emitted one buffer length
// upstream; optionally non-reflecting (acoustic_characteristics.hpp).
#include "fluid_solver/open_boundary_inlet.hpp"

#include <array>
#include <cmath>

#include "fluid_solver/acoustic_characteristics.hpp"

namespace fluid {
namespace open_boundary {
namespace {

template <int D>
class Inlet : public FluidEffect<D>, public OpenBoundaryState {
 public:
  Inlet(std::string name, Buffer<D> buffer, std::vector<sph::Formula> velocity,
        std::optional<double> relaxation_time, FluidSystem<D>& system)
      : name_(std::move(name)), buffer_(buffer), velocity_(std::move(velocity)) {
    FluidBody<D>& f = system.fluid();
    auto& zone = f.particles.add_scalar(kZoneField);
    auto& anchor = f.particles.add_vector(kAnchorField, false);
    shift_ = std::round(buffer_.length() / system.particle_spacing()) * system.particle_spacing();
    reach_ = system.kernel().support();
    dx_ = system.particle_spacing();
    impedance_ = f.eos.reference_density * f.eos.sound_speed;
    entering_.tau = relaxation_time.value_or(0.0);
    face_points_ = buffer_.face_points(buffer_.downstream(), dx_);
    pressure_ = f.eos.background_pressure;  // the fluid at rest, until the first extrapolation
    between_steps_.pressure = pressure_;
    for (std::size_t i = 0; i < f.size(); ++i) {
      if (!buffer_.inside(f.position[i])) continue;
      zone[i] = buffer_.id;
      anchor[i] = f.position[i];
      f.velocity[i] = velocity_at(f.position[i], 0.0);
    }
  }
  std::string name() const override { return "inlet " + name_; }
  std::map<std::string, double> parameters() const override {
    std::map<std::string, double> p = {{"buffer_length", shift_},
                                       {"emitted", static_cast<double>(emitted_)}};
    if (entering_.on()) p["relaxation_time"] = entering_.tau;
    return p;
  }
  // As after the last acoustic step, the instant a checkpoint's particles are taken (before the
  // advection stages that a resume redoes; the standalone run writes the file after them, the
  // coupled run at the window's end). The pressure is what the next emitted particles start
  // with, until impose() extrapolates it again after the density summation (a resume that
  // skipped it still wrote identical probes in tests/restart's channel; saved so that no use of
  // it can differ). A non-reflecting inlet adds its velocity offset and entering invariant.
  std::map<std::string, double> state() const override {
    std::map<std::string, double> s = {{"emitted", static_cast<double>(between_steps_.emitted)},
                                       {"pressure", between_steps_.pressure}};
    if (entering_.on()) {
      s["velocity_offset"] = between_steps_.offset;
      between_steps_.entering.save(s);
    }
    return s;
  }
  void restore_state(const std::map<std::string, double>& values) override {
    emitted_ = static_cast<std::size_t>(values.at("emitted"));
    pressure_ = values.at("pressure");
    if (entering_.on()) {
      offset_ = values.at("velocity_offset");
      entering_.restore(values);
    }
    remember_between_steps();
  }

  // Emission and release, before the neighbour search of an advection step.
  void before_configuration(FluidSystem<D>& system, double time) override {
    time_ = time;
    FluidBody<D>& f = system.fluid();
    auto& zone = f.particles.scalar(kZoneField);
    auto& anchor = f.particles.vector(kAnchorField);
    std::vector<Vec<D>> emit;
    std::vector<double> emit_mass;
    std::vector<char> keep(f.size(), 1);
    bool removed = false;
    for (std::size_t i = 0; i < f.size(); ++i) {
      if (zone[i] == buffer_.id) {
        if (buffer_.along(anchor[i]) >= buffer_.downstream()) {
          zone[i] = 0.0;  // released: from now on an ordinary fluid particle
          emit.push_back(anchor[i] - buffer_.sign * shift_ * buffer_.unit());
          emit_mass.push_back(f.mass[i]);
        }
      } else if (zone[i] == 0.0 && buffer_.inside(f.position[i]) &&
                 buffer_.along(f.position[i]) < buffer_.downstream() - 0.5 * dx_) {
        // A fluid particle carried back into the buffer (by a backflow, not by the small shifts
        // of particle regularisation next to the face) would overlap the buffer's lattice.
        keep[i] = 0;
        removed = true;
      }
    }
    if (removed) remove_particles(f, keep);
    if (emit.empty()) return;
    const std::size_t n0 = f.size();
    std::uint64_t id = next_free_id(f);
    f.particles.resize(n0 + emit.size());
    const double rho = f.eos.density(pressure_);
    for (std::size_t k = 0; k < emit.size(); ++k) {
      const std::size_t i = n0 + k;
      f.position[i] = emit[k];
      anchor[i] = emit[k];
      zone[i] = buffer_.id;
      f.velocity[i] = buffer_velocity(emit[k], time);
      f.mass[i] = emit_mass[k];
      f.density[i] = rho;
      f.pressure[i] = pressure_;
      f.volume[i] = emit_mass[k] / rho;
      f.particles.ids()[i] = id++;
    }
    emitted_ += emit.size();
  }

  void after_density_summation(FluidSystem<D>& system) override { impose(system); }

  void after_acoustic_step(FluidSystem<D>& system, double time, double dt) override {
    FluidBody<D>& f = system.fluid();
    auto& zone = f.particles.scalar(kZoneField);
    auto& anchor = f.particles.vector(kAnchorField);
    // Rigid motion on the lattice with the prescribed velocity (midpoint rule): whatever
    // acceleration the pair passes computed for a buffer particle is discarded.
    for (std::size_t i = 0; i < f.size(); ++i) {
      if (zone[i] != buffer_.id) continue;
      anchor[i] += buffer_velocity(anchor[i], time - 0.5 * dt) * dt;
      f.position[i] = anchor[i];
      f.velocity[i] = buffer_velocity(anchor[i], time);
    }
    time_ = time;
    if (impose(system) && entering_.on()) {
      // Towards the invariant that meets the prescribed velocity with the arriving one.
      entering_.value = relax_towards(
          entering_.value, arriving_ + 2.0 * impedance_ * entering_.target, dt, entering_.tau);
    }
    remember_between_steps();
  }

 private:
  void remember_between_steps() { between_steps_ = {emitted_, pressure_, offset_, entering_}; }
  Vec<D> velocity_at(const Vec<D>& x, double t) const {
    const std::array<double, 4> args = formula_arguments(x.data(), D, t);
    Vec<D> v;
    for (int k = 0; k < D; ++k) v[k] = velocity_[k].evaluate(args);
    return v;
  }
  // The prescribed velocity, plus a non-reflecting inlet's offset along the flow.
  Vec<D> buffer_velocity(const Vec<D>& x, double t) const {
    return velocity_at(x, t) + (offset_ * buffer_.sign) * buffer_.unit();
  }
  // The prescribed velocity along the flow, averaged over the face.
  double face_target(double t) const {
    double sum = 0.0;
    for (const Vec<D>& x : face_points_) sum += buffer_.sign * velocity_at(x, t)[buffer_.axis];
    return sum / static_cast<double>(face_points_.size());
  }
  // The buffer's pressure: the section mean of the fluid's pressure within one kernel support
  // downstream of the face (zero-order extrapolation); kept if no fluid particle is there yet.
  // Non-reflecting: the same fluid's mean pressure and velocity along the flow give the
  // invariant arriving from the fluid, J_up; with the entering invariant J_down the buffer's
  // pressure and mean velocity are the state of the two, so that an arriving wave passes into
  // the buffer as into more fluid. Returns whether the section held fluid.
  bool impose(FluidSystem<D>& system) {
    FluidBody<D>& f = system.fluid();
    const auto& zone = f.particles.scalar(kZoneField);
    double pressure_sum = 0.0, velocity_sum = 0.0;
    std::size_t n = 0;
    const double face = buffer_.downstream();
    for (std::size_t i = 0; i < f.size(); ++i) {
      if (zone[i] != 0.0) continue;
      const double a = buffer_.along(f.position[i]);
      if (a >= face && a < face + reach_ && buffer_.across(f.position[i])) {
        // From the density (Eq. 2): after the density summation the stored pressure is still
        // the last step's (at the first step, none yet).
        pressure_sum += f.eos.pressure(f.density[i]);
        velocity_sum += buffer_.sign * f.velocity[i][buffer_.axis];
        ++n;
      }
    }
    if (n > 0) {
      pressure_ = pressure_sum / static_cast<double>(n);
      if (entering_.on()) {
        const double velocity = velocity_sum / static_cast<double>(n);
        const double target = face_target(time_);
        arriving_ = upstream_invariant(pressure_, velocity, impedance_);
        entering_.follow_target(arriving_ + 2.0 * impedance_ * target, target, impedance_);
        pressure_ = pressure_of_invariants(entering_.value, arriving_);
        offset_ = velocity_of_invariants(entering_.value, arriving_, impedance_) - target;
      }
    }
    const double rho = f.eos.density(pressure_);
    for (std::size_t i = 0; i < f.size(); ++i) {
      if (zone[i] != buffer_.id) continue;
      f.pressure[i] = pressure_;
      f.density[i] = rho;
      f.volume[i] = f.mass[i] / rho;
    }
    return n > 0;
  }

  std::string name_;
  Buffer<D> buffer_;
  std::vector<sph::Formula> velocity_;  // u_k(x, y, z, t)
  double shift_ = 0.0;                  // emission distance: the buffer's whole columns
  double reach_ = 0.0;                  // kernel support
  double dx_ = 0.0;
  double impedance_ = 0.0;  // rho_0 c
  double time_ = 0.0;
  double pressure_ = 0.0;
  std::size_t emitted_ = 0;
  // Non-reflecting: the entering invariant J_down, the last arriving one J_up, the face's
  // sampling points and the velocity added along the flow to the prescribed one.
  EnteringInvariant entering_;
  double arriving_ = 0.0;
  std::vector<Vec<D>> face_points_;
  double offset_ = 0.0;
  struct {
    std::size_t emitted = 0;
    double pressure = 0.0;
    double offset = 0.0;
    EnteringInvariant entering;
  } between_steps_;  // state(): as after the last acoustic step
};

}  // namespace

template <int D>
std::unique_ptr<FluidEffect<D>> make_inlet(std::string name, Buffer<D> buffer,
                                           std::vector<sph::Formula> velocity,
                                           std::optional<double> relaxation_time,
                                           FluidSystem<D>& system) {
  return std::make_unique<Inlet<D>>(std::move(name), buffer, std::move(velocity), relaxation_time,
                                    system);
}

template std::unique_ptr<FluidEffect<2>> make_inlet<2>(std::string, Buffer<2>,
                                                       std::vector<sph::Formula>,
                                                       std::optional<double>, FluidSystem<2>&);
template std::unique_ptr<FluidEffect<3>> make_inlet<3>(std::string, Buffer<3>,
                                                       std::vector<sph::Formula>,
                                                       std::optional<double>, FluidSystem<3>&);

}  // namespace open_boundary
}  // namespace fluid
