// Numerical damping against hourglass (zero-energy) modes: a Kelvin-Voigt artificial viscosity
// on the Green-Lagrange strain rate, in the spirit of SPHinXsys's damping of TLSPH solids.
//
//   S_visc = eta dE/dt,  dE/dt = sym(F^T dF/dt),  eta = coefficient * rho0 * c * h
//
// A viscous stress damps a mode at a rate proportional to its wavenumber squared, so the
// particle-scale zig-zag of an hourglass mode (wavelength ~2 dx) is damped ~(L/dx)^2 times more
// strongly than a body's bending mode; with the default coefficient the plate's period and
// amplitude change by well under a percent over two periods (bench/solid and
// tests/solid/test_oscillating_plate.cpp show both).
#pragma once

#include "sph/vector_types.hpp"

namespace solid {

using sph::Mat;

struct DampingParameters {
  double coefficient = 0.25;  // dimensionless; eta = coefficient * rho0 * c * h [Pa s]
};

template <int D>
Mat<D> green_lagrange_strain_rate(const Mat<D>& F, const Mat<D>& rate_of_F) {
  const Mat<D> product = F.transpose() * rate_of_F;
  return 0.5 * (product + product.transpose());
}

// First Piola-Kirchhoff part of the viscous stress, P_visc = F S_visc.
template <int D>
Mat<D> kelvin_voigt_first_piola(const Mat<D>& F, const Mat<D>& strain_rate, double viscosity) {
  return F * (viscosity * strain_rate);
}

// Power dissipated per unit reference volume, S_visc : dE/dt >= 0 [W/m^3].
template <int D>
double kelvin_voigt_dissipation_rate(const Mat<D>& strain_rate, double viscosity) {
  return viscosity * strain_rate.squaredNorm();
}

}  // namespace solid
