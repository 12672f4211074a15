// Inter-particle acoustic Riemann solver with the low-dissipation limiter of Zhang, Hu & Adams
// (2017a), seed paper Eq. 4.
//
// Left state is particle i, right state is particle j, and velocities are projected on the unit
// vector e_ij pointing from i to j, so U_L - U_R > 0 means the pair is approaching.
#pragma once

#include <algorithm>

#include "fluid_solver/pair_pack.hpp"

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace fluid {

// T is double, or Pack2 (two pairs side by side, fluid_solver/pair_pack.hpp).
template <class T>
struct BasicRiemannState {
  T density;
  T velocity;  // v . e_ij
  T pressure;
};
using RiemannState = BasicRiemannState<double>;

class LowDissipationRiemannSolver {
 public:
  explicit LowDissipationRiemannSolver(double sound_speed)
      : c_(sound_speed), inv_c_(1.0 / sound_speed) {}

  // Limiter beta = min(3 max(U_L - U_R, 0) / c, 1): no dissipation in expansion, full acoustic
  // dissipation only for strong compression (Zhang et al. 2017a, Eq. 20 there).
  // Branch-free: the sign of the jump is random from pair to pair, and the compiler's branches
  // for std::min/max mispredicted about half the time (the pressure pass took 2.5 times the
  // density pass; perf annotate in bench/README.md). The same value as std::min/max for every
  // finite input.
  template <class T>
  T limiter(T velocity_jump) const {
    return branchless_min(3.0 * branchless_max(velocity_jump, 0.0) * inv_c_, 1.0);
  }

  // Eq. 4, second line, with the limiter on the dissipative term:
  // P* = (P_L + P_R)/2 + 1/2 beta rho_bar c (U_L - U_R).
  template <class T>
  T interface_pressure(const BasicRiemannState<T>& left, const BasicRiemannState<T>& right) const {
    const T jump = left.velocity - right.velocity;
    const T rho_bar = 0.5 * (left.density + right.density);
    return 0.5 * (left.pressure + right.pressure) + 0.5 * limiter(jump) * rho_bar * c_ * jump;
  }
  double interface_pressure(const RiemannState& left, const RiemannState& right) const {
    return interface_pressure<double>(left, right);
  }

  // Eq. 4, first line: U* = (U_L + U_R)/2 + 1/2 (P_L - P_R) / (rho_bar c).
  template <class T>
  T interface_velocity(const BasicRiemannState<T>& left, const BasicRiemannState<T>& right) const {
    const T rho_bar = 0.5 * (left.density + right.density);
    return 0.5 * (left.velocity + right.velocity) +
           0.5 * (left.pressure - right.pressure) / (rho_bar * c_);
  }
  double interface_velocity(const RiemannState& left, const RiemannState& right) const {
    return interface_velocity<double>(left, right);
  }

  double sound_speed() const { return c_; }

 private:
  static double branchless_max(double a, double b) {
#if defined(__SSE2__)
    return _mm_cvtsd_f64(_mm_max_sd(_mm_set_sd(a), _mm_set_sd(b)));
#else
    return std::max(a, b);
#endif
  }
  static double branchless_min(double a, double b) {
#if defined(__SSE2__)
    return _mm_cvtsd_f64(_mm_min_sd(_mm_set_sd(a), _mm_set_sd(b)));
#else
    return std::min(a, b);
#endif
  }
  static Pack2 branchless_max(Pack2 a, double b) {
    return lane_max(a, b);
  }
  static Pack2 branchless_min(Pack2 a, double b) {
    return lane_min(a, b);
  }

  double c_;
  double inv_c_;
};

}  // namespace fluid
