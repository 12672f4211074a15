// Smoothing kernels. Both have compact support 2h; h = 1.3 dx by default (DESIGN.md).
#pragma once

#include <numbers>
#include <stdexcept>
#include <string>

namespace sph {

enum class KernelType { WendlandC2, CubicSpline };

KernelType kernel_type_from_name(const std::string& name);  // throws std::invalid_argument
std::string kernel_name(KernelType type);

// Kernel W(r, h) and its radial derivative dW/dr in D dimensions.
template <int D>
class Kernel {
  static_assert(D == 2 || D == 3, "kernels are defined for 2D and 3D");

 public:
  Kernel(KernelType type, double smoothing_length)
      : type_(type), h_(smoothing_length), inv_h_(1.0 / smoothing_length) {
    if (!(smoothing_length > 0.0)) throw std::invalid_argument("smoothing length must be > 0");
    const double pi = std::numbers::pi;
    const double hd = D == 2 ? h_ * h_ : h_ * h_ * h_;
    if (type_ == KernelType::WendlandC2) {
      norm_ = (D == 2 ? 7.0 / (4.0 * pi) : 21.0 / (16.0 * pi)) / hd;
    } else {
      norm_ = (D == 2 ? 10.0 / (7.0 * pi) : 1.0 / pi) / hd;
    }
  }

  double h() const { return h_; }
  double support() const { return 2.0 * h_; }
  KernelType type() const { return type_; }

  // W(r): kernel value at distance r >= 0.
  double value(double r) const {
    const double q = r * inv_h_;
    if (q >= 2.0) return 0.0;
    if (type_ == KernelType::WendlandC2) {
      // Wendland C2: (1 - q/2)^4 (2q + 1).
      const double a = 1.0 - 0.5 * q;
      const double a2 = a * a;
      return norm_ * a2 * a2 * (2.0 * q + 1.0);
    }
    // Cubic B-spline (Monaghan & Lattanzio 1985).
    if (q < 1.0) return norm_ * (1.0 - 1.5 * q * q + 0.75 * q * q * q);
    const double b = 2.0 - q;
    return norm_ * 0.25 * b * b * b;
  }

  // dW/dr: radial derivative at distance r >= 0 (non-positive).
  double derivative(double r) const {
    const double q = r * inv_h_;
    if (q >= 2.0) return 0.0;
    if (type_ == KernelType::WendlandC2) {
      // d/dq [(1 - q/2)^4 (2q + 1)] = -5 q (1 - q/2)^3.
      const double a = 1.0 - 0.5 * q;
      return -5.0 * norm_ * q * a * a * a * inv_h_;
    }
    if (q < 1.0) return norm_ * (-3.0 * q + 2.25 * q * q) * inv_h_;
    const double b = 2.0 - q;
    return -0.75 * norm_ * b * b * inv_h_;
  }

 private:
  KernelType type_;
  double h_;
  double inv_h_;  // multiplications instead of divisions: these run once per pair per rebuild
  double norm_;
};

}  // namespace sph
