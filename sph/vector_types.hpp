// Fixed-size vectors and tensors used by all physics. Dimension is a template parameter so that
// 2D and 3D share one code path (DESIGN.md, "Numerics").
#pragma once

#include <Eigen/Core>
#include <Eigen/LU>

namespace sph {

template <int D>
using Vec = Eigen::Matrix<double, D, 1>;

template <int D>
using Mat = Eigen::Matrix<double, D, D>;

using Vec2 = Vec<2>;
using Vec3 = Vec<3>;

// Standard-library containers of fixed-size Eigen types need no special allocator from C++17 on
// (aligned new), so std::vector<Vec<D>> is safe.

}  // namespace sph
