// B0 (Eq. 9) on a regular lattice: the identity wherever the kernel support is full.
#include <gtest/gtest.h>

#include <array>
#include <cstdio>

#include "solid_test_helpers.hpp"

namespace solid {
namespace {

// The lattice moment sum_j V_j x_j (x) grad W_j over integer offsets, computed directly (not
// through the neighbour list): on a regular lattice B0 must be exactly its inverse.
template <int D>
double lattice_moment(double smoothing_ratio) {
  const sph::Kernel<D> kernel(sph::KernelType::WendlandC2, smoothing_ratio);
  double sum = 0.0;
  const int reach = 4;
  std::array<int, D> k{};
  const int side = 2 * reach + 1;
  for (int flat = 0; flat < (D == 2 ? side * side : side * side * side); ++flat) {
    int rest = flat;
    Vec<D> x;
    for (int d = 0; d < D; ++d) {
      k[d] = rest % side - reach;
      rest /= side;
      x[d] = k[d];
    }
    const double r = x.norm();
    if (r == 0.0) continue;
    sum += -kernel.derivative(r) * x[0] * x[0] / r;  // unit spacing and volume
  }
  return sum;
}

template <int D>
double worst_interior_deviation(double smoothing_ratio, double* expected_diagonal) {
  const double dx = 0.1;
  const Vec<D> lower = Vec<D>::Zero();
  const Vec<D> upper = Vec<D>::Constant(1.0);
  BodySetup<D> setup;
  setup.positions = testing::box_lattice<D>(lower, upper, dx);
  setup.spacing = dx;
  setup.density = 1000.0;
  setup.smoothing_ratio = smoothing_ratio;
  setup.model =
      testing::model<D>("linear_elastic", {{"youngs_modulus", 1e6}, {"poisson_ratio", 0.3}});
  SolidBody<D> body(std::move(setup));
  const double support = 2.0 * smoothing_ratio * dx;
  *expected_diagonal = 1.0 / lattice_moment<D>(smoothing_ratio);
  int interior_count = 0;
  double from_lattice_value = 0.0, from_identity = 0.0;
  for (std::size_t i = 0; i < body.size(); ++i) {
    const Mat<D>& B = body.correction()[i];
    EXPECT_LT((B - B.transpose()).norm(), 1e-12) << "B0 must be symmetric";
    if (!testing::interior<D>(body.reference_position()[i], lower, upper, support)) continue;
    ++interior_count;
    from_lattice_value = std::max(
        from_lattice_value, (B - *expected_diagonal * Mat<D>::Identity()).cwiseAbs().maxCoeff());
    from_identity = std::max(from_identity, (B - Mat<D>::Identity()).cwiseAbs().maxCoeff());
  }
  EXPECT_GT(interior_count, 0);
  EXPECT_LT(from_lattice_value, 1e-12) << "B0 must be the inverse of the lattice moment";
  std::printf("D=%d h/dx=%.2f: max |B0 - I| on %d interior particles = %.3e\n", D, smoothing_ratio,
              interior_count, from_identity);
  return from_identity;
}

// B0 = I holds up to the lattice-sum error of the kernel: Wendland C2 sampled at h = 1.3 dx
// has a discrete first moment of 0.97392 in 2D (so B0 = 1.0268 I), 0.9979 at h = 1.5 dx.
// Tolerances: 3 % at h = 1.3 dx (the measured 2.68 % 2D / 2.16 % 3D) and 0.5 % at 1.5 dx,
// where a wrong volume, gradient sign or kernel normalisation gives errors of order one.
TEST(CorrectionMatrix, IsIdentityOnRegularInteriorLattice2D) {
  double diagonal = 0.0;
  EXPECT_LT(worst_interior_deviation<2>(1.3, &diagonal), 0.03);
  EXPECT_NEAR(diagonal, 1.026777, 1e-6);  // 1 / 0.9739215, the lattice sum by hand
  EXPECT_LT(worst_interior_deviation<2>(1.5, &diagonal), 0.005);
}

TEST(CorrectionMatrix, IsIdentityOnRegularInteriorLattice3D) {
  double diagonal = 0.0;
  EXPECT_LT(worst_interior_deviation<3>(1.3, &diagonal), 0.03);
  EXPECT_LT(worst_interior_deviation<3>(1.5, &diagonal), 0.005);
}

TEST(CorrectionMatrix, DiffersFromIdentityAtCorners) {
  const double dx = 0.1;
  BodySetup<2> setup;
  setup.positions = testing::box_lattice<2>(Vec<2>::Zero(), Vec<2>::Constant(1.0), dx);
  setup.spacing = dx;
  setup.density = 1000.0;
  setup.model =
      testing::model<2>("linear_elastic", {{"youngs_modulus", 1e6}, {"poisson_ratio", 0.3}});
  SolidBody<2> body(std::move(setup));
  // Particle 0 is the corner (0.05, 0.05): a quarter of its support is filled, so B0 is about
  // 2 on the diagonal; a correction that stayed at I would not be correcting anything.
  EXPECT_GT(body.correction()[0](0, 0), 1.5);
}

}  // namespace
}  // namespace solid
