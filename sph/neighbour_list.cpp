#include "sph/neighbour_list.hpp"

#include <tbb/parallel_for.h>

#include <algorithm>

namespace sph {

template <int D>
std::size_t NeighbourList<D>::bytes() const {
  return offsets.capacity() * sizeof(std::uint32_t) + index.capacity() * sizeof(std::uint32_t) +
         (distance.capacity() + kernel_value.capacity() + kernel_derivative.capacity()) *
             sizeof(double) +
         direction.capacity() * sizeof(Vec<D>);
}

template <int D>
void build_neighbour_list(NeighbourList<D>& list, const std::vector<Vec<D>>& targets,
                          const std::vector<Vec<D>>& sources, const CellGrid<D>& source_grid,
                          const Kernel<D>& kernel, const PeriodicBox<D>& box, bool same_set) {
  const std::size_t n = targets.size();
  const double cutoff = kernel.support();
  const double cutoff2 = cutoff * cutoff;
  const bool periodic = box.any();

  // Fixed blocks (not TBB's adaptive split) so that the work layout is reproducible.
  constexpr std::size_t block_size = 256;
  const std::size_t blocks = (n + block_size - 1) / block_size;
  auto& found = list.scratch;
  if (found.size() < blocks) found.resize(blocks);

  tbb::parallel_for(std::size_t{0}, blocks, [&](std::size_t b) {
    auto& out = found[b];
    const std::size_t first = b * block_size;
    const std::size_t last = std::min(n, first + block_size);
    out.count.assign(last - first, 0);
    out.index.clear();
    out.displacement.clear();
    out.distance.clear();
    for (std::size_t i = first; i < last; ++i) {
      const Vec<D>& xi = targets[i];
      std::uint32_t c = 0;
      source_grid.for_each_candidate(xi, [&](std::uint32_t j) {
        if (same_set && j == i) return;
        const Vec<D> d = periodic ? box.displacement(xi, sources[j]) : Vec<D>(sources[j] - xi);
        const double r2 = d.squaredNorm();
        if (r2 >= cutoff2 || r2 == 0.0) return;
        out.index.push_back(j);
        out.displacement.push_back(d);
        out.distance.push_back(std::sqrt(r2));
        ++c;
      });
      out.count[i - first] = c;
    }
  });

  list.offsets.assign(n + 1, 0);
  std::vector<std::size_t> block_start(blocks + 1, 0);
  for (std::size_t b = 0; b < blocks; ++b) {
    block_start[b + 1] = block_start[b] + found[b].index.size();
    for (std::size_t k = 0; k < found[b].count.size(); ++k) {
      const std::size_t i = b * block_size + k;
      list.offsets[i + 1] = list.offsets[i] + found[b].count[k];
    }
  }
  const std::size_t pairs = block_start[blocks];
  list.index.resize(pairs);
  list.distance.resize(pairs);
  list.kernel_value.resize(pairs);
  list.kernel_derivative.resize(pairs);
  list.direction.resize(pairs);

  tbb::parallel_for(std::size_t{0}, blocks, [&](std::size_t b) {
    const auto& in = found[b];
    std::size_t p = block_start[b];
    for (std::size_t k = 0; k < in.index.size(); ++k, ++p) {
      const double r = in.distance[k];
      list.index[p] = in.index[k];
      list.distance[p] = r;
      list.kernel_value[p] = kernel.value(r);
      list.kernel_derivative[p] = kernel.derivative(r);
      list.direction[p] = in.displacement[k] * (1.0 / r);
    }
  });
}

template struct NeighbourList<2>;
template struct NeighbourList<3>;
template void build_neighbour_list<2>(NeighbourList<2>&, const std::vector<Vec<2>>&,
                                      const std::vector<Vec<2>>&, const CellGrid<2>&,
                                      const Kernel<2>&, const PeriodicBox<2>&, bool);
template void build_neighbour_list<3>(NeighbourList<3>&, const std::vector<Vec<3>>&,
                                      const std::vector<Vec<3>>&, const CellGrid<3>&,
                                      const Kernel<3>&, const PeriodicBox<3>&, bool);

}  // namespace sph
