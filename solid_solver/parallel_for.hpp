// How the solid solver runs a per-particle loop: serially for small bodies, with oneTBB otherwise.
//
// Why a threshold: a tbb::parallel_for costs a few microseconds to wake the worker threads, which
// for a body of a few hundred particles (the baffle's 180) is as long as the loop itself. Below
// `serial_threshold` particles the loop runs on the calling thread; above it the range is split
// into chunks of `grain_size` particles. Both numbers were measured with bench/solid (see the
// README of bench/solid).
#pragma once

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <cstddef>

namespace solid {

struct LoopPolicy {
  std::size_t serial_threshold = 1024;
  std::size_t grain_size = 256;
};

inline LoopPolicy& loop_policy() {
  static LoopPolicy policy;
  return policy;
}

// Calls body(begin, end) on consecutive ranges that together cover [0, n): one range when the
// loop is serial, the parallel chunks otherwise. For loops that want two passes over a chunk.
template <class Body>
void for_each_block(std::size_t n, const Body& body) {
  const LoopPolicy& policy = loop_policy();
  if (n < policy.serial_threshold) {
    body(std::size_t{0}, n);
    return;
  }
  tbb::parallel_for(
      tbb::blocked_range<std::size_t>(0, n, policy.grain_size),
      [&](const tbb::blocked_range<std::size_t>& range) { body(range.begin(), range.end()); });
}

// Calls body(i) for every i in [0, n).
template <class Body>
void for_each_particle(std::size_t n, const Body& body) {
  for_each_block(n, [&](std::size_t begin, std::size_t end) {
    for (std::size_t i = begin; i != end; ++i) body(i);
  });
}

}  // namespace solid
