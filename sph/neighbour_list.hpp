// Compressed (CSR) neighbour lists with the kernel quantities each pair needs, computed once
// per neighbour rebuild and reused by every pair loop until the next rebuild.
#pragma once

#include <cstdint>
#include <vector>

#include "sph/cell_grid.hpp"
#include "sph/kernel.hpp"
#include "sph/periodic_box.hpp"
#include "sph/vector_types.hpp"

namespace sph {

template <int D>
struct NeighbourList {
  std::vector<std::uint32_t> offsets;  // size targets + 1; pairs of i are offsets[i]..offsets[i+1]
  std::vector<std::uint32_t> index;    // source particle j
  std::vector<double> distance;        // |x_j - x_i|; W(r_ij) is Kernel::value(distance[p])
  std::vector<double> kernel_derivative;  // dW/dr (r_ij), <= 0
  std::vector<Vec<D>> direction;          // e_ij = (x_j - x_i) / r_ij, unit vector from i to j

  std::size_t targets() const { return offsets.empty() ? 0 : offsets.size() - 1; }
  std::size_t pairs() const { return index.size(); }
  std::uint32_t begin(std::size_t i) const { return offsets[i]; }
  std::uint32_t end(std::size_t i) const { return offsets[i + 1]; }
  std::size_t bytes() const;

  // Per-block scratch reused by every rebuild, so a rebuild allocates nothing once the lists
  // have reached their working size.
  // Candidates are written unconditionally and kept by advancing `pairs` (no branch on the
  // distance test, which a neighbour search fails for about half its candidates), so the
  // arrays are longer than `pairs`.
  struct BlockScratch {
    std::vector<std::uint32_t> count;
    std::vector<std::uint32_t> index;
    std::size_t pairs = 0;
  };
  std::vector<BlockScratch> scratch;
};

// Finds, for every target position, the sources within the kernel support. When `same_set`
// is true, targets and sources are the same particles and the self pair is left out. Pairs of
// each target are in the grid's cell order, so the lists (and every sum over them) do not
// depend on the number of threads.
template <int D>
void build_neighbour_list(NeighbourList<D>& list, const std::vector<Vec<D>>& targets,
                          const std::vector<Vec<D>>& sources, const CellGrid<D>& source_grid,
                          const Kernel<D>& kernel, const PeriodicBox<D>& box, bool same_set);

// The same search for any radius (the grid must have been built for at least that radius),
// without the kernel data: offsets, index, distance and direction only, kernel_derivative
// left empty. For pairings that are not kernel sums: the solid's reference
// pairs and its contact candidates.
template <int D>
void find_neighbours(NeighbourList<D>& list, const std::vector<Vec<D>>& targets,
                     const std::vector<Vec<D>>& sources, const CellGrid<D>& source_grid,
                     double radius, const PeriodicBox<D>& box, bool same_set);

}  // namespace sph
