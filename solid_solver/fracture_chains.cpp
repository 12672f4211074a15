#include "solid_solver/fracture_chains.hpp"

#include <algorithm>

#include "solid_solver/parallel_for.hpp"

namespace solid {

double particle_damage(double effective_plastic_strain, const FractureParameters& p) {
  if (effective_plastic_strain >= p.max_plastic_strain) return 1.0;
  if (p.damage_onset_strain >= p.max_plastic_strain) return 0.0;
  if (effective_plastic_strain <= p.damage_onset_strain) return 0.0;
  return (effective_plastic_strain - p.damage_onset_strain) /
         (p.max_plastic_strain - p.damage_onset_strain);
}

template <int D>
FractureChains<D>::FractureChains(const ReferenceNeighbours<D>& neighbours,
                                  const FractureParameters& parameters,
                                  const std::vector<Vec<D>>& reference_positions, double spacing)
    : neighbours_(&neighbours), parameters_(parameters), factor_(neighbours.entry_count(), 1.0) {
  const std::size_t n = neighbours.particle_count();
  crossed_offsets_.assign(neighbours.entry_count() + 1, 0);
  const double half_cell = 0.5 * spacing;
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t k = neighbours.offsets[i]; k < neighbours.offsets[i + 1]; ++k) {
      const std::uint32_t j = neighbours.neighbour[k];
      const Vec<D> segment = reference_positions[j] - reference_positions[i];
      const double length2 = segment.squaredNorm();
      // Crossed particles are neighbours of i strictly between i and j along the segment.
      for (std::size_t m = neighbours.offsets[i]; m < neighbours.offsets[i + 1]; ++m) {
        const std::uint32_t c = neighbours.neighbour[m];
        if (c == j) continue;
        const Vec<D> to_c = reference_positions[c] - reference_positions[i];
        const double along = to_c.dot(segment) / length2;
        if (along <= 0.0 || along >= 1.0) continue;
        if ((to_c - along * segment).norm() < half_cell) crossed_.push_back(c);
      }
      crossed_offsets_[k + 1] = static_cast<std::uint32_t>(crossed_.size());
    }
  }
}

template <int D>
std::vector<std::uint32_t> FractureChains<D>::update(
    const std::vector<double>& effective_plastic_strain, std::vector<double>& damage) {
  const std::size_t n = neighbours_->particle_count();
  // Chain damage depends only on particle damage, so the chain pass (the expensive one) is
  // needed only if some particle's damage rose since the last call.
  std::vector<char> raised(n, 0);
  for_each_particle(n, [&](std::size_t i) {
    const double d = particle_damage(effective_plastic_strain[i], parameters_);
    if (d > damage[i]) {
      damage[i] = d;
      raised[i] = 1;
    }
  });
  bool any_raised = externally_raised_;
  externally_raised_ = false;
  for (std::size_t i = 0; i < n && !any_raised; ++i) any_raised = raised[i] != 0;
  if (!any_raised) return {};
  std::vector<char> changed(n, 0);
  for_each_particle(n, [&](std::size_t i) {
    for (std::size_t k = neighbours_->offsets[i]; k < neighbours_->offsets[i + 1]; ++k) {
      double chain = chain_damage(damage[i], damage[neighbours_->neighbour[k]]);
      for (std::uint32_t c = crossed_offsets_[k]; c < crossed_offsets_[k + 1]; ++c)
        chain = std::max(chain, damage[crossed_[c]]);
      const double f = 1.0 - chain;
      if (f < factor_[k]) {
        factor_[k] = f;  // chains only ever weaken
        changed[i] = 1;
      }
    }
  });
  std::vector<std::uint32_t> list;
  for (std::uint32_t i = 0; i < n; ++i)
    if (changed[i]) list.push_back(i);
  return list;
}

template <int D>
void FractureChains<D>::break_chain(std::uint32_t i, std::uint32_t j) {
  const auto ij = neighbours_->find(i, j);
  const auto ji = neighbours_->find(j, i);
  if (ij >= 0) factor_[ij] = 0.0;
  if (ji >= 0) factor_[ji] = 0.0;
}

template <int D>
ChainCounts FractureChains<D>::counts() const {
  ChainCounts counts;
  const std::size_t n = neighbours_->particle_count();
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t k = neighbours_->offsets[i]; k < neighbours_->offsets[i + 1]; ++k) {
      if (neighbours_->neighbour[k] < i) continue;
      if (factor_[k] >= 1.0)
        ++counts.intact;
      else if (factor_[k] > 0.0)
        ++counts.damaged;
      else
        ++counts.broken;
    }
  }
  return counts;
}

template class FractureChains<2>;
template class FractureChains<3>;

}  // namespace solid
