#include "solid_solver/reference_neighbours.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <unordered_map>

namespace solid {

namespace {

template <int D>
std::array<std::int64_t, D> cell_of(const Vec<D>& x, const Vec<D>& lower, double cell_size) {
  std::array<std::int64_t, D> c{};
  for (int d = 0; d < D; ++d)
    c[d] = static_cast<std::int64_t>(std::floor((x[d] - lower[d]) / cell_size));
  return c;
}

template <int D>
std::uint64_t cell_key(const std::array<std::int64_t, D>& c) {
  // Cells are non-negative and below 2^21 per axis for any body this solver handles.
  std::uint64_t key = 0;
  for (int d = 0; d < D; ++d) key = (key << 21) | static_cast<std::uint64_t>(c[d] & 0x1FFFFF);
  return key;
}

}  // namespace

template <int D>
ReferenceNeighbours<D> build_reference_neighbours(const std::vector<Vec<D>>& reference_positions,
                                                  const sph::Kernel<D>& kernel,
                                                  const PairVisibility<D>& visible) {
  const std::size_t n = reference_positions.size();
  ReferenceNeighbours<D> list;
  list.offsets.assign(n + 1, 0);
  if (n == 0) return list;

  const double support = kernel.support();
  Vec<D> lower = reference_positions[0];
  for (const auto& x : reference_positions) lower = lower.cwiseMin(x);
  lower.array() -= support;

  std::unordered_map<std::uint64_t, std::vector<std::uint32_t>> cells;
  for (std::uint32_t i = 0; i < n; ++i)
    cells[cell_key<D>(cell_of<D>(reference_positions[i], lower, support))].push_back(i);

  std::vector<std::vector<std::uint32_t>> rows(n);
  for (std::uint32_t i = 0; i < n; ++i) {
    const auto c = cell_of<D>(reference_positions[i], lower, support);
    std::array<std::int64_t, D> probe{};
    const int stencil = D == 2 ? 9 : 27;
    for (int s = 0; s < stencil; ++s) {
      int rest = s;
      for (int d = 0; d < D; ++d) {
        probe[d] = c[d] + rest % 3 - 1;
        rest /= 3;
      }
      const auto it = cells.find(cell_key<D>(probe));
      if (it == cells.end()) continue;
      for (std::uint32_t j : it->second) {
        if (j == i) continue;
        const double r = (reference_positions[j] - reference_positions[i]).norm();
        if (r >= support) continue;
        if (visible && !visible(reference_positions[i], reference_positions[j])) continue;
        rows[i].push_back(j);
      }
    }
    std::sort(rows[i].begin(), rows[i].end());
  }

  for (std::size_t i = 0; i < n; ++i) list.offsets[i + 1] = list.offsets[i] + rows[i].size();
  list.neighbour.reserve(list.offsets[n]);
  list.gradient.reserve(list.offsets[n]);
  list.separation.reserve(list.offsets[n]);
  for (std::size_t i = 0; i < n; ++i) {
    for (std::uint32_t j : rows[i]) {
      const Vec<D> separation = reference_positions[j] - reference_positions[i];
      list.neighbour.push_back(j);
      list.separation.push_back(separation);
      list.gradient.push_back(reference_kernel_gradient<D>(separation, kernel));
    }
  }
  return list;
}

template ReferenceNeighbours<2> build_reference_neighbours<2>(const std::vector<Vec<2>>&,
                                                              const sph::Kernel<2>&,
                                                              const PairVisibility<2>&);
template ReferenceNeighbours<3> build_reference_neighbours<3>(const std::vector<Vec<3>>&,
                                                              const sph::Kernel<3>&,
                                                              const PairVisibility<3>&);

}  // namespace solid
