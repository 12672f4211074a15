// Small builders shared by the solid tests: regular lattices and bodies made of them.
#pragma once

#include <cmath>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "solid_solver/constitutive_registry.hpp"
#include "solid_solver/solid_body.hpp"

namespace solid::testing {

// Points (k + 1/2) dx inside [lower, upper], the lattice convention of the project.
template <int D>
std::vector<Vec<D>> box_lattice(const Vec<D>& lower, const Vec<D>& upper, double dx) {
  std::vector<Vec<D>> points;
  std::array<int, D> count{};
  for (int d = 0; d < D; ++d) count[d] = static_cast<int>(std::round((upper[d] - lower[d]) / dx));
  int total = 1;
  for (int d = 0; d < D; ++d) total *= count[d];
  for (int k = 0; k < total; ++k) {
    Vec<D> x;
    int rest = k;
    for (int d = 0; d < D; ++d) {
      x[d] = lower[d] + (rest % count[d] + 0.5) * dx;
      rest /= count[d];
    }
    points.push_back(x);
  }
  return points;
}

template <int D>
std::unique_ptr<ConstitutiveModel<D>> model(const std::string& name,
                                            std::map<std::string, double> parameters) {
  MapParameters reader(std::move(parameters));
  return make_constitutive_model<D>(name, reader);
}

// True if the particle's whole kernel support lies inside the box (no boundary deficiency).
template <int D>
bool interior(const Vec<D>& x, const Vec<D>& lower, const Vec<D>& upper, double support) {
  for (int d = 0; d < D; ++d)
    if (x[d] - lower[d] < support || upper[d] - x[d] < support) return false;
  return true;
}

}  // namespace solid::testing
