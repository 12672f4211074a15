#include "sph/kernel.hpp"

namespace sph {

KernelType kernel_type_from_name(const std::string& name) {
  if (name == "wendland_c2") return KernelType::WendlandC2;
  if (name == "cubic_spline") return KernelType::CubicSpline;
  throw std::invalid_argument("unknown kernel '" + name + "' (known: wendland_c2, cubic_spline)");
}

std::string kernel_name(KernelType type) {
  return type == KernelType::WendlandC2 ? "wendland_c2" : "cubic_spline";
}

}  // namespace sph
