// Interface damping of the explicit coupling schemes (`lockstep`, `subcycled`): within a window
// the solid's interface points feel, besides the fluid's constant load F_a, the fluid's acoustic
// answer to their departure from the smooth interface velocity of the windows,
//   R_a(t) = -Z_a (v_a(t) - v_ref,a(t)),
// with Z_a the fluid's impedance sent with the loads (fluid_solver/fluid_coupled_run_impedance
// .hpp: rho_0 c distributed over the points as Eq. 20 distributes the pressure).
//
// Why: the fluid sees the solid only through the velocity of the previous window (docs/
// protocol.md, "Time levels"), a window late. A solid mode that the window does not resolve
// (the aluminium baffle's first bending mode, ~1.5 kHz, against 0.48 ms windows: 0.73 periods
// per window) then meets a damper delayed by one window, which pumps energy into it whenever
// cos(omega dt) < 0 (measured on that baffle: steady windows of 0.41, 0.33 and 0.25 ms created
// 6.1, 11.4 and 7.6 J/m by 0.4 s and rang at 140-180 um; 0.48 and 0.1 ms did not; the window's
// length, not its changes, sets it). The real fluid would answer such motion at once, with its
// impedance; R_a gives the solid that answer within the window, as a Robin interface condition
// does.
//
// The reference v_ref is the straight line through the last window's mean velocity vbar (the
// velocity the fluid was sent, `previous_mean`) with half the slope s between the last two
// window means: v_ref(t) = vbar + beta s (t - t_c), t_c the last window's centre, beta = 1/2.
// With beta = 0 the damping drags resolved motion back towards a velocity a window old, a
// first-order added mass of about Z dt per point: the seed's baffle (dx = 5 mm) peaked at 0.2391
// s against 0.2323 s with `implicit`. With beta = 1 a point held by its damping repeats the last
// windows' trend, vbar_k+1 = 2 vbar_k - vbar_k-1, a double root at 1 that the fluid's feedback
// makes grow: that baffle's coupling created 2.8 % of the work exchanged. With beta = 3/4 the
// light flap (density 500) created 1.84 J/m, 170 % of it. beta = 1/2 leaves roots 1 and 1/2 in
// that limit and halves the added mass: the peak at 0.2323 s, 0.57 % and 1.3 % created
// (coupler/README.md).
//
// Each sub-step applies the impulse the damping alone would give over it, exactly:
// R_a = -(m_a / h) (I - exp(-Z_a h / m_a)) (v_a - v_ref), stable for any Z_a h / m_a. Its work
// goes into the window's energy account as work of the interface loads on the solid.
#pragma once

#include <Eigen/Eigenvalues>
#include <cmath>
#include <vector>

#include "coupler/coupling_types.hpp"
#include "solid_solver/solid_interface.hpp"

namespace solid {

template <int D>
class InterfaceDamping {
 public:
  static constexpr double kSlopeShare = 0.5;  // beta above

  // The bodies behind the interface's points, writable (the interface hands out const ones).
  InterfaceDamping(SolidSystem<D>& system, const SolidInterface<D>& interface) {
    for (std::size_t n = 0; n < interface.size(); ++n)
      for (auto& body : system.bodies())
        if (body.get() == &interface.body(n)) bodies_.push_back(body.get());
  }

  // The window's gains and references. `mean`, `older_mean`: the interface's mean velocities
  // over the last and the one before it; `last_dt` the last window, `centres` the time between
  // the two windows' centres (0: no slope yet). False when the loads carry no impedance.
  bool begin_window(const SolidInterface<D>& interface, const coupler::Loads& loads, double h,
                    const std::vector<Vec<D>>& mean, const std::vector<Vec<D>>& older_mean,
                    double last_dt, double centres) {
    const std::size_t n = interface.size();
    active_ = loads.impedance.size() == n * D * D && h > 0.0;
    work_ = 0.0;
    if (!active_) return false;
    h_ = h;
    half_last_dt_ = 0.5 * last_dt;
    gain_.assign(n, Mat<D>::Zero());
    load_.resize(n);
    mean_ = mean;
    slope_.assign(n, Vec<D>::Zero());
    before_.resize(n);
    for (std::size_t a = 0; a < n; ++a) {
      const std::size_t i = interface.particle(a);
      load_[a] = (*bodies_[a]->fluid_force())[i];
      if (centres > 0.0) slope_[a] = kSlopeShare * (mean[a] - older_mean[a]) / centres;
      Mat<D> z;
      for (int r = 0; r < D; ++r)
        for (int c = 0; c < D; ++c) z(r, c) = loads.impedance[(a * D + r) * D + c];
      if (z.squaredNorm() == 0.0) continue;
      const double m = bodies_[a]->mass()[i];
      const Eigen::SelfAdjointEigenSolver<Mat<D>> eigen(0.5 * (z + z.transpose()));
      Vec<D> g;
      for (int d = 0; d < D; ++d)
        g[d] = (m / h) * (1.0 - std::exp(-std::max(eigen.eigenvalues()[d], 0.0) * h / m));
      gain_[a] = eigen.eigenvectors() * g.asDiagonal() * eigen.eigenvectors().transpose();
    }
    return true;
  }

  // Before sub-step k of the window: the load F_a + R_a at the sub-step's middle time.
  void before_substep(const SolidInterface<D>& interface, int k) {
    if (!active_) return;
    const double t = (k + 0.5) * h_ + half_last_dt_;  // from the last window's centre
    for (std::size_t a = 0; a < gain_.size(); ++a) {
      const std::size_t i = interface.particle(a);
      before_[a] = bodies_[a]->position()[i];
      const Vec<D> reference = mean_[a] + slope_[a] * t;
      (*bodies_[a]->fluid_force())[i] =
          load_[a] - gain_[a] * (bodies_[a]->velocity()[i] - reference);
    }
  }

  void after_substep(const SolidInterface<D>& interface) {
    if (!active_) return;
    for (std::size_t a = 0; a < gain_.size(); ++a) {
      const std::size_t i = interface.particle(a);
      const Vec<D> damping = (*bodies_[a]->fluid_force())[i] - load_[a];
      work_ += damping.dot(bodies_[a]->position()[i] - before_[a]);
    }
  }

  // Puts the fluid's load back (the probes report it) and returns the damping's work [J, 2D:
  // J/m] over the window.
  double end_window(const SolidInterface<D>& interface) {
    if (!active_) return 0.0;
    for (std::size_t a = 0; a < gain_.size(); ++a)
      (*bodies_[a]->fluid_force())[interface.particle(a)] = load_[a];
    active_ = false;
    return work_;
  }

 private:
  std::vector<SolidBody<D>*> bodies_;  // per interface point
  bool active_ = false;
  double h_ = 0.0, half_last_dt_ = 0.0, work_ = 0.0;
  std::vector<Mat<D>> gain_;
  std::vector<Vec<D>> load_, mean_, slope_, before_;
};

}  // namespace solid
