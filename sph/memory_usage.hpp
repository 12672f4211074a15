// Process memory, for the memory-per-particle figures of summaries and benchmarks.
#pragma once

#include <cstddef>

namespace sph {

// Peak resident set size of this process in bytes (VmHWM), or 0 where unavailable.
std::size_t peak_resident_bytes();

}  // namespace sph
