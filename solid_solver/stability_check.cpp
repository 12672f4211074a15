#include "solid_solver/stability_check.hpp"

#include <cmath>
#include <sstream>

namespace solid {

template <int D>
std::optional<Instability> first_instability(const SolidBody<D>& body, double time,
                                             const sph::BoundingBox<D>& domain) {
  const auto& x = body.position();
  const auto& v = body.velocity();
  const auto& F = body.deformation_gradient();
  const auto& B = body.correction();
  const std::vector<double>* damage =
      body.storage().has_scalar("damage") ? &body.storage().scalar("damage") : nullptr;
  for (std::size_t i = 0; i < body.size(); ++i) {
    // Cheap tests first; the message is built only for the particle that fails. Whether the
    // particle carries stress (B0's fuzzy zero test, its damage) matters only when det F <= 0,
    // which a running body almost never has, so it is asked only then.
    const bool finite = x[i].allFinite() && v[i].allFinite();
    const bool inside = finite && domain.contains(x[i]);
    const double J = F[i].determinant();
    if (finite && inside && (J > 0.0 || B[i].isZero() || (damage && !((*damage)[i] < 1.0))))
      continue;
    std::ostringstream message;
    message.precision(6);
    message << "body '" << body.name() << "' particle id " << body.storage().ids()[i]
            << " at t = " << time << ": ";
    if (!x[i].allFinite())
      message << "non-finite position (" << x[i].transpose() << ")";
    else if (!v[i].allFinite())
      message << "non-finite velocity (" << v[i].transpose() << ")";
    else if (!inside)
      message << "left the domain at (" << x[i].transpose() << ")";
    else
      message << "det F = " << J << " <= 0 on an unbroken particle";
    return Instability{i, message.str()};
  }
  return std::nullopt;
}

template std::optional<Instability> first_instability<2>(const SolidBody<2>&, double,
                                                         const sph::BoundingBox<2>&);
template std::optional<Instability> first_instability<3>(const SolidBody<3>&, double,
                                                         const sph::BoundingBox<3>&);

}  // namespace solid
