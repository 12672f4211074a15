// Eq. 13: linear displacement fields, uniform stretch and rigid rotation are reproduced exactly
// at every particle, boundary ones included (that is what B0 buys).
#include <gtest/gtest.h>

#include <cmath>

#include "solid_solver/chain_weight.hpp"
#include "solid_solver/deformation_gradient.hpp"
#include "solid_test_helpers.hpp"

namespace solid {
namespace {

template <int D>
SolidBody<D> lattice_body() {
  BodySetup<D> setup;
  setup.positions = testing::box_lattice<D>(Vec<D>::Zero(), Vec<D>::Constant(0.6), 0.1);
  setup.spacing = 0.1;
  setup.density = 1000.0;
  setup.model =
      testing::model<D>("linear_elastic", {{"youngs_modulus", 1e6}, {"poisson_ratio", 0.3}});
  return SolidBody<D>(std::move(setup));
}

template <int D>
double worst_error(const SolidBody<D>& body, const Mat<D>& gradient, const Vec<D>& shift) {
  std::vector<Vec<D>> displacement(body.size());
  for (std::size_t i = 0; i < body.size(); ++i) {
    const Vec<D>& X = body.reference_position()[i];
    displacement[i] = (gradient - Mat<D>::Identity()) * X + shift;
  }
  double worst = 0.0;
  for (std::size_t i = 0; i < body.size(); ++i) {
    const Mat<D> F = deformation_gradient<D>(i, body.neighbours(), body.volume(), displacement,
                                             body.correction()[i], FullChains{});
    worst = std::max(worst, (F - gradient).cwiseAbs().maxCoeff());
  }
  return worst;
}

// Round-off of a sum of ~20 terms of order one: 1e-12 is 4 orders above double epsilon times
// the condition of B0 at corners, and 10 orders below any real inconsistency.
constexpr double kExact = 1e-12;

TEST(DeformationGradient, ReproducesArbitraryLinearField2D) {
  auto body = lattice_body<2>();
  Mat<2> A;
  A << 1.3, 0.2, -0.4, 0.8;
  EXPECT_LT(worst_error<2>(body, A, Vec<2>(0.3, -0.7)), kExact);
}

TEST(DeformationGradient, ReproducesArbitraryLinearField3D) {
  auto body = lattice_body<3>();
  Mat<3> A;
  A << 1.1, 0.2, 0.0, -0.1, 0.9, 0.3, 0.05, -0.2, 1.2;
  EXPECT_LT(worst_error<3>(body, A, Vec<3>(0.1, 0.2, 0.3)), kExact);
}

TEST(DeformationGradient, UniformStretch) {
  auto body = lattice_body<2>();
  EXPECT_LT(worst_error<2>(body, Vec<2>(1.25, 0.9).asDiagonal(), Vec<2>::Zero()), kExact);
}

TEST(DeformationGradient, RigidRotation) {
  auto body = lattice_body<2>();
  const double angle = 1.0;  // radians: a large rotation, not a small-strain one
  Mat<2> R;
  R << std::cos(angle), -std::sin(angle), std::sin(angle), std::cos(angle);
  EXPECT_LT(worst_error<2>(body, R, Vec<2>(2.0, -1.0)), kExact);
}

}  // namespace
}  // namespace solid
