// The hourglass force (hourglass_control.hpp) of two pairs at once in SSE2 registers, one pair
// per lane, for 2D bodies: the same operations on the same operands in the same order as
// hourglass_force<2>, so the same bits.
//
// Why: the profile of the beam with hourglass control (bench/solid/README.md) puts half of the
// pair pass's samples behind the division, whose latency the out-of-order window cannot hide
// when each pair is a long chain of its own; two pairs per packed division halve the chains.
#pragma once

#if defined(__SSE2__)
#include <emmintrin.h>

#include "sph/vector_types.hpp"

namespace solid {

// Forces on particle i from its pairs a and b: F_i, F_a, F_b, X_ia, X_ib, x_ia, x_ib, and the
// two scales (contiguous), as hourglass_force<2> takes them.
[[gnu::always_inline]] inline void hourglass_force_two(
    const sph::Mat<2>& F_i, const sph::Mat<2>& F_a, const sph::Mat<2>& F_b, const sph::Vec<2>& X_a,
    const sph::Vec<2>& X_b, const sph::Vec<2>& x_a, const sph::Vec<2>& x_b, const double* scale,
    sph::Vec<2>& f_a, sph::Vec<2>& f_b) {
  // Column-major 2 x 2: data() = (F00, F10, F01, F11).
  const __m128d col0_a = _mm_loadu_pd(F_a.data()), col1_a = _mm_loadu_pd(F_a.data() + 2);
  const __m128d col0_b = _mm_loadu_pd(F_b.data()), col1_b = _mm_loadu_pd(F_b.data() + 2);
  const __m128d M00 = _mm_add_pd(_mm_unpacklo_pd(col0_a, col0_b), _mm_set1_pd(F_i(0, 0)));
  const __m128d M10 = _mm_add_pd(_mm_unpackhi_pd(col0_a, col0_b), _mm_set1_pd(F_i(1, 0)));
  const __m128d M01 = _mm_add_pd(_mm_unpacklo_pd(col1_a, col1_b), _mm_set1_pd(F_i(0, 1)));
  const __m128d M11 = _mm_add_pd(_mm_unpackhi_pd(col1_a, col1_b), _mm_set1_pd(F_i(1, 1)));
  const __m128d Xa = _mm_loadu_pd(X_a.data()), Xb = _mm_loadu_pd(X_b.data());
  const __m128d X0 = _mm_unpacklo_pd(Xa, Xb), X1 = _mm_unpackhi_pd(Xa, Xb);
  const __m128d xa = _mm_loadu_pd(x_a.data()), xb = _mm_loadu_pd(x_b.data());
  const __m128d x0 = _mm_unpacklo_pd(xa, xb), x1 = _mm_unpackhi_pd(xa, xb);
  // |x|^2, then e = (F_i + F_j) X - 2 x row by row, e . x, and -scale (e . x) / |x|^2.
  const __m128d length2 = _mm_add_pd(_mm_mul_pd(x0, x0), _mm_mul_pd(x1, x1));
  const __m128d e0 =
      _mm_sub_pd(_mm_add_pd(_mm_mul_pd(M00, X0), _mm_mul_pd(M01, X1)), _mm_add_pd(x0, x0));
  const __m128d e1 =
      _mm_sub_pd(_mm_add_pd(_mm_mul_pd(M10, X0), _mm_mul_pd(M11, X1)), _mm_add_pd(x1, x1));
  const __m128d dot = _mm_add_pd(_mm_mul_pd(e0, x0), _mm_mul_pd(e1, x1));
  const __m128d minus_scale = _mm_xor_pd(_mm_loadu_pd(scale), _mm_set1_pd(-0.0));
  const __m128d c = _mm_div_pd(_mm_mul_pd(minus_scale, dot), length2);
  // Coincident particles: +0, as hourglass_force's early return.
  const __m128d coincident = _mm_cmpeq_pd(length2, _mm_setzero_pd());
  const __m128d f0 = _mm_andnot_pd(coincident, _mm_mul_pd(c, x0));
  const __m128d f1 = _mm_andnot_pd(coincident, _mm_mul_pd(c, x1));
  _mm_storeu_pd(f_a.data(), _mm_unpacklo_pd(f0, f1));
  _mm_storeu_pd(f_b.data(), _mm_unpackhi_pd(f0, f1));
}

}  // namespace solid
#endif
