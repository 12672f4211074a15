// Two doubles in one SSE2 register, for the fluid pair loops: two pairs' scalar terms (Riemann
// states, P*, U*, the kernel factors) evaluated side by side with the same IEEE operations as
// one pair's, so the results are the same bits; only the instruction count halves. The pair
// loops spent about 45 instructions a pair, nearly all on those scalars (valgrind
// --tool=cachegrind, bench/README.md); SSE2 is part of x86-64, the fallback is two doubles.
#pragma once

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace fluid {

#if defined(__SSE2__)
struct Pack2 {
  __m128d v;
  static Pack2 of(double a, double b) { return {_mm_set_pd(b, a)}; }
  static Pack2 load(const double* p) { return {_mm_loadu_pd(p)}; }
  double first() const { return _mm_cvtsd_f64(v); }
  double second() const { return _mm_cvtsd_f64(_mm_unpackhi_pd(v, v)); }
};
inline Pack2 operator+(Pack2 a, Pack2 b) {
  return {_mm_add_pd(a.v, b.v)};
}
inline Pack2 operator-(Pack2 a, Pack2 b) {
  return {_mm_sub_pd(a.v, b.v)};
}
inline Pack2 operator*(Pack2 a, Pack2 b) {
  return {_mm_mul_pd(a.v, b.v)};
}
inline Pack2 operator/(Pack2 a, Pack2 b) {
  return {_mm_div_pd(a.v, b.v)};
}
inline Pack2 operator*(double a, Pack2 b) {
  return {_mm_mul_pd(_mm_set1_pd(a), b.v)};
}
inline Pack2 operator*(Pack2 a, double b) {
  return {_mm_mul_pd(a.v, _mm_set1_pd(b))};
}
// maxpd/minpd: per lane exactly maxsd/minsd (the second operand when they compare equal or
// either is NaN), the riemann solver's branch-free limiter.
inline Pack2 lane_max(Pack2 a, double b) {
  return {_mm_max_pd(a.v, _mm_set1_pd(b))};
}
inline Pack2 lane_min(Pack2 a, double b) {
  return {_mm_min_pd(a.v, _mm_set1_pd(b))};
}
#else
struct Pack2 {
  double a, b;
  static Pack2 of(double x, double y) { return {x, y}; }
  static Pack2 load(const double* p) { return {p[0], p[1]}; }
  double first() const { return a; }
  double second() const { return b; }
};
inline Pack2 operator+(Pack2 x, Pack2 y) {
  return {x.a + y.a, x.b + y.b};
}
inline Pack2 operator-(Pack2 x, Pack2 y) {
  return {x.a - y.a, x.b - y.b};
}
inline Pack2 operator*(Pack2 x, Pack2 y) {
  return {x.a * y.a, x.b * y.b};
}
inline Pack2 operator/(Pack2 x, Pack2 y) {
  return {x.a / y.a, x.b / y.b};
}
inline Pack2 operator*(double x, Pack2 y) {
  return {x * y.a, x * y.b};
}
inline Pack2 operator*(Pack2 x, double y) {
  return {x.a * y, x.b * y};
}
inline Pack2 lane_max(Pack2 x, double y) {
  return {x.a > y ? x.a : y, x.b > y ? x.b : y};
}
inline Pack2 lane_min(Pack2 x, double y) {
  return {x.a < y ? x.a : y, x.b < y ? x.b : y};
}
#endif

}  // namespace fluid
