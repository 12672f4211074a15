// Per-pair weights for the neighbour sums of TLSPH.
//
// Without fracture every reference pair counts fully; with fracture each pair's contribution is
// scaled by its virtual chain factor f_ij (Eq. 24). The sums are templates on the weight so that
// a body without fracture runs the plain loop and allocates no chain field.
#pragma once

#include <cstddef>

namespace solid {

struct FullChains {
  double operator()(std::size_t /*entry*/) const { return 1.0; }
};

struct ChainFactors {
  const double* factor;  // f_ij per neighbour-list entry
  double operator()(std::size_t entry) const { return factor[entry]; }
};

}  // namespace solid
