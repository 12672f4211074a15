// Fragments of a fracturing body: connected components of the particles through the chains
// that are not broken. Reported in summary.json so a run says whether a body broke apart.
#pragma once

#include <cstddef>
#include <vector>

#include "solid_solver/solid_body.hpp"

namespace solid {

struct FragmentCount {
  std::size_t fragments = 0;  // components with at least `minimum_size` particles
  std::size_t isolated = 0;   // particles with no unbroken chain left
  std::size_t largest = 0;    // particles in the largest component
};

// Component label of every particle (0, 1, ...); all one component without fracture.
template <int D>
std::vector<int> fragment_labels(const SolidBody<D>& body);

template <int D>
FragmentCount count_fragments(const SolidBody<D>& body, std::size_t minimum_size = 10);

}  // namespace solid
