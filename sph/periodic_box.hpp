// Periodicity of the domain along each axis, applied as a minimum-image displacement.
#pragma once

#include <array>
#include <cmath>

#include "sph/vector_types.hpp"

namespace sph {

template <int D>
struct PeriodicBox {
  Vec<D> lower = Vec<D>::Zero();
  Vec<D> upper = Vec<D>::Zero();
  std::array<bool, D> periodic{};

  bool any() const {
    for (bool p : periodic)
      if (p) return true;
    return false;
  }

  // Displacement b - a under the minimum-image convention on periodic axes.
  Vec<D> displacement(const Vec<D>& a, const Vec<D>& b) const {
    Vec<D> d = b - a;
    for (int k = 0; k < D; ++k) {
      if (!periodic[k]) continue;
      const double length = upper[k] - lower[k];
      d[k] -= length * std::nearbyint(d[k] / length);
    }
    return d;
  }

  // Maps a position back into [lower, upper) on periodic axes.
  void wrap(Vec<D>& x) const {
    for (int k = 0; k < D; ++k) {
      if (!periodic[k]) continue;
      const double length = upper[k] - lower[k];
      x[k] -= length * std::floor((x[k] - lower[k]) / length);
      if (x[k] >= upper[k]) x[k] = lower[k];  // guards the round-off case x == upper
    }
  }
};

}  // namespace sph
