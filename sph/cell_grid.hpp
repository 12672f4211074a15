// Cell-linked list: particles binned into cells no smaller than the kernel support, stored
// sorted by cell (counting sort) so that neighbour candidates are contiguous in memory.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "sph/periodic_box.hpp"
#include "sph/vector_types.hpp"

namespace sph {

template <int D>
class CellGrid {
 public:
  // Bins `positions` into cells of at least `min_cell_size`. Non-periodic axes span the
  // particles' bounding box; periodic axes span the periodic box exactly.
  void build(const std::vector<Vec<D>>& positions, double min_cell_size,
             const PeriodicBox<D>& box);

  // Particle indices ordered by cell; `cell_begin(c)..cell_end(c)` index into it.
  const std::vector<std::uint32_t>& sorted() const { return sorted_; }
  const std::vector<std::uint32_t>& cell_of_particle() const { return cell_of_; }

  // Calls visit(j) for every particle j in the 3^D cells around position x (each cell once,
  // wrapped on periodic axes). Candidates only: the caller checks the distance.
  template <class Visit>
  void for_each_candidate(const Vec<D>& x, Visit&& visit) const {
    std::array<int, D> centre;
    for (int k = 0; k < D; ++k) centre[k] = axis_cell(x[k], k);
    std::array<int, D> offset;
    offset.fill(-1);
    while (true) {
      bool skip = false;
      std::int64_t cell = 0;
      for (int k = D - 1; k >= 0; --k) {
        int c = centre[k] + offset[k];
        if (periodic_[k]) {
          c = (c + counts_[k]) % counts_[k];
        } else if (c < 0 || c >= counts_[k]) {
          skip = true;
          break;
        }
        cell = cell * counts_[k] + c;
      }
      if (!skip) {
        const std::uint32_t end = cell_start_[cell + 1];
        for (std::uint32_t s = cell_start_[cell]; s < end; ++s) visit(sorted_[s]);
      }
      int k = 0;
      while (k < D && offset[k] == 1) offset[k++] = -1;
      if (k == D) break;
      ++offset[k];
    }
  }

  std::size_t cell_count() const { return cell_start_.empty() ? 0 : cell_start_.size() - 1; }

 private:
  int axis_cell(double coordinate, int k) const {
    int c = static_cast<int>((coordinate - lower_[k]) * inverse_size_[k]);
    if (periodic_[k]) return ((c % counts_[k]) + counts_[k]) % counts_[k];
    return c < 0 ? 0 : (c >= counts_[k] ? counts_[k] - 1 : c);
  }

  Vec<D> lower_ = Vec<D>::Zero();
  Vec<D> inverse_size_ = Vec<D>::Ones();
  std::array<int, D> counts_{};
  std::array<bool, D> periodic_{};
  std::vector<std::uint32_t> cell_start_;
  std::vector<std::uint32_t> sorted_;
  std::vector<std::uint32_t> cell_of_;
};

}  // namespace sph
