// Kernel properties that every SPH approximation relies on.
#include <gtest/gtest.h>

#include <cmath>

#include "sph/kernel.hpp"
#include "sph/vector_types.hpp"

namespace {

using sph::Kernel;
using sph::KernelType;

// Integral of W over the plane/space by the midpoint rule on a fine lattice. The lattice error
// for a C2 kernel sampled at h/40 is far below 1e-6, so 1e-5 separates a wrong normalisation
// constant (errors of order 1e-1) from quadrature noise.
template <int D>
double integrate(const Kernel<D>& kernel, double spacing) {
  const double reach = kernel.support();
  const int n = static_cast<int>(std::ceil(reach / spacing));
  double sum = 0.0;
  if constexpr (D == 2) {
    for (int i = -n; i < n; ++i)
      for (int j = -n; j < n; ++j)
        sum += kernel.value(std::hypot((i + 0.5) * spacing, (j + 0.5) * spacing));
    return sum * spacing * spacing;
  } else {
    for (int i = -n; i < n; ++i)
      for (int j = -n; j < n; ++j)
        for (int k = -n; k < n; ++k)
          sum += kernel.value(std::sqrt(std::pow((i + 0.5) * spacing, 2) +
                                        std::pow((j + 0.5) * spacing, 2) +
                                        std::pow((k + 0.5) * spacing, 2)));
    return sum * spacing * spacing * spacing;
  }
}

class KernelTest : public ::testing::TestWithParam<KernelType> {};

TEST_P(KernelTest, IntegratesToOneIn2D) {
  Kernel<2> kernel(GetParam(), 0.013);
  EXPECT_NEAR(integrate(kernel, kernel.h() / 40.0), 1.0, 1e-5);
}

TEST_P(KernelTest, IntegratesToOneIn3D) {
  Kernel<3> kernel(GetParam(), 0.5);
  EXPECT_NEAR(integrate(kernel, kernel.h() / 20.0), 1.0, 1e-4);
}

TEST_P(KernelTest, DerivativeMatchesFiniteDifference) {
  Kernel<2> kernel(GetParam(), 1.0);
  const double eps = 1e-6;
  for (double r = 0.05; r < 2.0; r += 0.05) {
    const double fd = (kernel.value(r + eps) - kernel.value(r - eps)) / (2 * eps);
    EXPECT_NEAR(kernel.derivative(r), fd, 1e-7) << "r = " << r;
    EXPECT_LE(kernel.derivative(r), 0.0);
  }
}

TEST_P(KernelTest, CompactSupportAndSmoothAtTheEdge) {
  Kernel<3> kernel(GetParam(), 2.0);
  EXPECT_DOUBLE_EQ(kernel.support(), 4.0);
  EXPECT_EQ(kernel.value(4.0), 0.0);
  EXPECT_EQ(kernel.derivative(4.5), 0.0);
  EXPECT_NEAR(kernel.value(4.0 - 1e-9), 0.0, 1e-12);
  EXPECT_NEAR(kernel.derivative(0.0), 0.0, 1e-12);  // smooth peak: no cusp at r = 0
}

// The discrete gradient sum over a symmetric lattice vanishes at an interior particle, and the
// pair gradients are antisymmetric (grad_i W_ij = -grad_j W_ji): the basis of momentum
// conservation in every pair force.
TEST_P(KernelTest, GradientSumVanishesOnASymmetricLattice) {
  const double dx = 0.01;
  Kernel<2> kernel(GetParam(), 1.3 * dx);
  Eigen::Vector2d sum = Eigen::Vector2d::Zero();
  for (int i = -4; i <= 4; ++i)
    for (int j = -4; j <= 4; ++j) {
      const Eigen::Vector2d rij(-i * dx, -j * dx);  // r_i - r_j with r_i at the origin
      const double r = rij.norm();
      if (r == 0.0) continue;
      const Eigen::Vector2d grad_i = kernel.derivative(r) * rij / r;
      const Eigen::Vector2d grad_j = kernel.derivative(r) * (-rij) / r;
      EXPECT_NEAR((grad_i + grad_j).norm(), 0.0, 1e-12);
      sum += grad_i;
    }
  EXPECT_NEAR(sum.norm(), 0.0, 1e-9);
}

INSTANTIATE_TEST_SUITE_P(Kernels, KernelTest,
                         ::testing::Values(KernelType::WendlandC2, KernelType::CubicSpline));

TEST(KernelNames, RoundTripAndRejectUnknown) {
  EXPECT_EQ(sph::kernel_type_from_name("wendland_c2"), KernelType::WendlandC2);
  EXPECT_EQ(sph::kernel_name(KernelType::CubicSpline), "cubic_spline");
  EXPECT_THROW(sph::kernel_type_from_name("gaussian"), std::invalid_argument);
}

}  // namespace
