#include "sph/neighbour_list.hpp"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>

namespace sph {

template <int D>
std::size_t NeighbourList<D>::bytes() const {
  return offsets.capacity() * sizeof(std::uint32_t) + index.capacity() * sizeof(std::uint32_t) +
         (distance.capacity() + kernel_derivative.capacity()) * sizeof(double) +
         direction.capacity() * sizeof(Vec<D>);
}

namespace {

// x_j - x_i, the nearest image on periodic axes.
template <int D>
Vec<D> separation(const Vec<D>& xi, const Vec<D>& xj, const PeriodicBox<D>& box, bool periodic) {
  return periodic ? box.displacement(xi, xj) : Vec<D>(xj - xi);
}

// Both searches: the pairs closer than `cutoff`, with the kernel data too when `kernel` is given.
template <int D>
void search(NeighbourList<D>& list, const std::vector<Vec<D>>& targets,
            const std::vector<Vec<D>>& sources, const CellGrid<D>& source_grid, double cutoff,
            const Kernel<D>* kernel, const PeriodicBox<D>& box, bool same_set) {
  const std::size_t n = targets.size();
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
    std::size_t used = 0;
    for (std::size_t i = first; i < last; ++i) {
      const Vec<D> xi = targets[i];
      std::uint32_t c = 0;
      source_grid.for_each_candidate_range(
          xi, [&](const std::uint32_t* run, const std::uint32_t* run_end) {
            const std::size_t need = used + static_cast<std::size_t>(run_end - run);
            if (out.index.size() < need) out.index.resize(std::max(need, 2 * out.index.size()));
            std::uint32_t* index = out.index.data();
            for (const std::uint32_t* s = run; s < run_end; ++s) {
              const std::uint32_t j = *s;
              const double r2 = separation<D>(xi, sources[j], box, periodic).squaredNorm();
              index[used] = j;
              // The self pair has r2 == 0 and is left out with any coincident source.
              const bool keep = (r2 < cutoff2) & (r2 != 0.0) & !(same_set & (j == i));
              used += keep;
              c += keep;
            }
          });
      out.count[i - first] = c;
    }
    out.pairs = used;
  });

  list.offsets.assign(n + 1, 0);
  std::vector<std::size_t> block_start(blocks + 1, 0);
  for (std::size_t b = 0; b < blocks; ++b) {
    block_start[b + 1] = block_start[b] + found[b].pairs;
    for (std::size_t k = 0; k < found[b].count.size(); ++k) {
      const std::size_t i = b * block_size + k;
      list.offsets[i + 1] = list.offsets[i] + found[b].count[k];
    }
  }
  const std::size_t pairs = block_start[blocks];
  list.index.resize(pairs);
  list.distance.resize(pairs);
  list.kernel_derivative.resize(kernel ? pairs : 0);
  list.direction.resize(pairs);

  // The kept pairs' geometry is computed again from the positions (the same operations, so the
  // same bits) instead of being kept for every candidate in the first pass: the candidates are
  // about twice the pairs, and their scratch shrinks from 28 to 4 bytes each (the coupled
  // baffle's fluid peak RSS 26.4 -> 22.4 MB; no speed difference measurable, bench/README.md).
  tbb::parallel_for(std::size_t{0}, blocks, [&](std::size_t b) {
    const auto& in = found[b];
    std::size_t p = block_start[b];
    std::size_t k = 0;
    for (std::size_t t = 0; t < in.count.size(); ++t) {
      const Vec<D> xi = targets[b * block_size + t];
      for (std::uint32_t c = 0; c < in.count[t]; ++c, ++k, ++p) {
        const std::uint32_t j = in.index[k];
        const Vec<D> d = separation<D>(xi, sources[j], box, periodic);
        const double r = std::sqrt(d.squaredNorm());
        list.index[p] = j;
        list.distance[p] = r;
        list.direction[p] = d * (1.0 / r);
        // W is not stored: the sums that need it (once per advection step) take it from the
        // distance, the same operations on the same bits, for 8 B a pair less.
        if (kernel) list.kernel_derivative[p] = kernel->derivative(r);
      }
    }
  });
}

}  // namespace

template <int D>
void build_neighbour_list(NeighbourList<D>& list, const std::vector<Vec<D>>& targets,
                          const std::vector<Vec<D>>& sources, const CellGrid<D>& source_grid,
                          const Kernel<D>& kernel, const PeriodicBox<D>& box, bool same_set) {
  search(list, targets, sources, source_grid, kernel.support(), &kernel, box, same_set);
}

template <int D>
void find_neighbours(NeighbourList<D>& list, const std::vector<Vec<D>>& targets,
                     const std::vector<Vec<D>>& sources, const CellGrid<D>& source_grid,
                     double radius, const PeriodicBox<D>& box, bool same_set) {
  search<D>(list, targets, sources, source_grid, radius, nullptr, box, same_set);
}

template struct NeighbourList<2>;
template struct NeighbourList<3>;
template void build_neighbour_list<2>(NeighbourList<2>&, const std::vector<Vec<2>>&,
                                      const std::vector<Vec<2>>&, const CellGrid<2>&,
                                      const Kernel<2>&, const PeriodicBox<2>&, bool);
template void build_neighbour_list<3>(NeighbourList<3>&, const std::vector<Vec<3>>&,
                                      const std::vector<Vec<3>>&, const CellGrid<3>&,
                                      const Kernel<3>&, const PeriodicBox<3>&, bool);
template void find_neighbours<2>(NeighbourList<2>&, const std::vector<Vec<2>>&,
                                 const std::vector<Vec<2>>&, const CellGrid<2>&, double,
                                 const PeriodicBox<2>&, bool);
template void find_neighbours<3>(NeighbourList<3>&, const std::vector<Vec<3>>&,
                                 const std::vector<Vec<3>>&, const CellGrid<3>&, double,
                                 const PeriodicBox<3>&, bool);

}  // namespace sph
