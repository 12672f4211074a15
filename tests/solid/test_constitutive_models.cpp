// Each constitutive model against a stress computed by hand, and objectivity under rotation.
#include <gtest/gtest.h>

#include <cmath>

#include "solid_solver/j2_plasticity.hpp"
#include "solid_solver/linear_elastic.hpp"
#include "solid_solver/neo_hookean.hpp"
#include "solid_solver/unknown_name_error.hpp"
#include "solid_test_helpers.hpp"

namespace solid {
namespace {

// E = 1, nu = 0.25 gives lambda = mu = 0.4, which keeps the hand arithmetic short.
const ElasticConstants kUnit = ElasticConstants::from_youngs_poisson(1.0, 0.25);

Mat<2> rotation(double angle) {
  Mat<2> R;
  R << std::cos(angle), -std::sin(angle), std::sin(angle), std::cos(angle);
  return R;
}

TEST(ElasticConstants, LameFromYoungsAndPoisson) {
  EXPECT_NEAR(kUnit.lame_lambda, 0.4, 1e-15);
  EXPECT_NEAR(kUnit.shear_modulus, 0.4, 1e-15);
  EXPECT_NEAR(kUnit.bulk_modulus, 2.0 / 3.0, 1e-15);
}

// F = diag(1.1, 1): E = diag(0.105, 0); S = 0.4 * 0.105 I + 0.8 diag(0.105, 0)
// = diag(0.126, 0.042); P = F S = diag(0.1386, 0.042).
TEST(LinearElastic, HandComputedUniaxialStretch) {
  LinearElasticModel<2> model(kUnit);
  const Mat<2> P = model.first_piola_stress(0, Vec<2>(1.1, 1.0).asDiagonal());
  EXPECT_NEAR(P(0, 0), 0.1386, 1e-14);
  EXPECT_NEAR(P(1, 1), 0.042, 1e-14);
  EXPECT_NEAR(P(0, 1), 0.0, 1e-15);
  EXPECT_NEAR(P(1, 0), 0.0, 1e-15);
  // psi = lambda/2 tr(E)^2 + mu E:E = 0.2 * 0.011025 + 0.4 * 0.011025 = 0.006615.
  EXPECT_NEAR(model.stored_energy_density(0, Vec<2>(1.1, 1.0).asDiagonal()), 0.006615, 1e-15);
}

// F = diag(1.1, 1): J = 1.1, F^-T = diag(1/1.1, 1);
// P_xx = 0.4 (1.1 - 1/1.1) + 0.4 ln(1.1) / 1.1 = 0.0763636 + 0.0346582 = 0.1110219,
// P_yy = 0.4 ln(1.1) = 0.0381241.
TEST(NeoHookean, HandComputedUniaxialStretch) {
  NeoHookeanModel<2> model(kUnit);
  const Mat<2> P = model.first_piola_stress(0, Vec<2>(1.1, 1.0).asDiagonal());
  EXPECT_NEAR(P(0, 0), 0.4 * (1.1 - 1.0 / 1.1) + 0.4 * std::log(1.1) / 1.1, 1e-14);
  EXPECT_NEAR(P(0, 0), 0.1110219, 1e-7);
  EXPECT_NEAR(P(1, 1), 0.0381241, 1e-7);
}

// Both finite-strain models: a rigid rotation gives no stress, and a rotated stretch gives the
// rotated stress, P(R F) = R P(F).
template <class Model>
void expect_objective() {
  Model model(kUnit);
  for (double angle : {0.3, 1.0, 2.5}) {
    const Mat<2> R = rotation(angle);
    EXPECT_LT(model.first_piola_stress(0, R).norm(), 1e-14) << "angle " << angle;
    const Mat<2> stretch = Vec<2>(1.2, 0.95).asDiagonal();
    const Mat<2> expected = R * model.first_piola_stress(0, stretch);
    EXPECT_LT((model.first_piola_stress(0, R * stretch) - expected).norm(), 1e-14);
    EXPECT_LT(model.stored_energy_density(0, R), 1e-15);
  }
}

TEST(Objectivity, LinearElasticInGreenLagrangeStrain) {
  expect_objective<LinearElasticModel<2>>();
}
TEST(Objectivity, NeoHookean) {
  expect_objective<NeoHookeanModel<2>>();
}
TEST(Objectivity, J2PlasticityStaysElasticUnderRotation) {
  J2PlasticityModel<2> model(kUnit, 0.01, 0.1);
  sph::ParticleStorage<2> storage;
  storage.resize(1);
  model.allocate_state(storage);
  EXPECT_LT(model.first_piola_stress(0, rotation(1.2)).norm(), 1e-14);
  EXPECT_EQ(model.state(0).effective_plastic_strain, 0.0);
}

// The contrast that motivates Green-Lagrange strain: the small-strain law
// sigma = lambda tr(eps) I + 2 mu eps with eps = sym(F) - I is not objective; a rotation by one
// radian "stresses" it to the order of the modulus.
TEST(Objectivity, SmallStrainLawIsNotObjective) {
  const Mat<2> F = rotation(1.0);
  const Mat<2> eps = 0.5 * (F + F.transpose()) - Mat<2>::Identity();
  const Mat<2> sigma =
      kUnit.lame_lambda * eps.trace() * Mat<2>::Identity() + 2.0 * kUnit.shear_modulus * eps;
  EXPECT_GT(sigma.norm(), 0.1);
}

// Plane-strain J2 in 2D keeps out-of-plane components internally; below yield it equals the
// linear elastic model exactly.
TEST(J2Plasticity, EqualsLinearElasticBelowYield) {
  J2PlasticityModel<2> plastic(kUnit, 1.0, 0.1);
  LinearElasticModel<2> elastic(kUnit);
  sph::ParticleStorage<2> storage;
  storage.resize(1);
  plastic.allocate_state(storage);
  Mat<2> F;
  F << 1.01, 0.003, -0.002, 0.995;
  EXPECT_LT((plastic.first_piola_stress(0, F) - elastic.first_piola_stress(0, F)).norm(), 1e-15);
}

// Pure shear by hand: strain e_xy = e_yx = 0.05 is deviatoric, so with mu = 0.4 the trial
// deviator has s_xy = s_yx = 0.04 and norm |s_tr| = 0.04 sqrt(2) = 0.0565685. With
// sigma_y = 0.01, H = 0.1: radius sqrt(2/3) 0.01 = 0.0081650, f = 0.0484036,
// multiplier = f / (2 mu + 2H/3) = 0.0484036 / 0.8666667 = 0.0558503,
// alpha = sqrt(2/3) * 0.0558503 = 0.0456016, final shear stress
// s_xy = (|s_tr| - 2 mu multiplier) / sqrt(2) = (0.0565685 - 0.0446802) / sqrt(2) = 0.0084063.
TEST(J2Plasticity, HandComputedPureShearReturn) {
  const J2Parameters p{kUnit.bulk_modulus, kUnit.shear_modulus, 0.01, 0.1};
  J2State state;
  Eigen::Matrix3d strain = Eigen::Matrix3d::Zero();
  strain(0, 1) = strain(1, 0) = 0.05;
  const Eigen::Matrix3d stress = radial_return(strain, p, state);
  EXPECT_NEAR(state.effective_plastic_strain, 0.0456016, 1e-7);
  EXPECT_NEAR(stress(0, 1), 0.0084063, 1e-7);
  EXPECT_NEAR(stress(0, 0), 0.0, 1e-15);
  // The returned stress lies on the hardened yield surface: sqrt(3 J2) = sigma_y + H alpha.
  const double von_mises = std::sqrt(1.5) * stress.norm();
  EXPECT_NEAR(von_mises, 0.01 + 0.1 * state.effective_plastic_strain, 1e-12);
}

// Uniaxial stress (lateral stresses zero, found by bisection on the lateral strain) through the
// radial return must follow the bilinear curve: sigma = E eps up to yield, then slope
// E_t = E H / (E + H); unloading is elastic with slope E. Aluminium of the notched beam.
TEST(J2Plasticity, RadialReturnFollowsBilinearUniaxialCurve) {
  const double E = 68.95e9, nu = 0.33, yield = 277.8e6, H = 0.466e9;
  const ElasticConstants c = ElasticConstants::from_youngs_poisson(E, nu);
  const J2Parameters p{c.bulk_modulus, c.shear_modulus, yield, H};
  J2State state;

  auto uniaxial = [&](double axial, J2State& committed) {
    double low = -axial, high = axial;  // lateral strain bracket (|lateral| < |axial|)
    if (low > high) std::swap(low, high);
    Eigen::Matrix3d stress;
    for (int iteration = 0; iteration < 200; ++iteration) {
      const double lateral = 0.5 * (low + high);
      J2State trial = committed;
      stress = radial_return(Eigen::Vector3d(axial, lateral, lateral).asDiagonal(), p, trial);
      if (stress(1, 1) > 0.0)
        high = lateral;
      else
        low = lateral;
    }
    const double lateral = 0.5 * (low + high);
    stress = radial_return(Eigen::Vector3d(axial, lateral, lateral).asDiagonal(), p, committed);
    return stress(0, 0);
  };

  const double tangent = E * H / (E + H);
  const double yield_strain = yield / E;
  double peak_strain = 0.0, peak_stress = 0.0;
  for (int k = 1; k <= 100; ++k) {
    const double axial = 0.0005 * k;  // to 5 %, 12 times the yield strain
    const double stress = uniaxial(axial, state);
    const double expected =
        axial <= yield_strain ? E * axial : yield + tangent * (axial - yield_strain);
    // Bisection to 200 halvings leaves ~1e-12 relative error in the stress.
    EXPECT_NEAR(stress, expected, 1e-9 * yield) << "axial strain " << axial;
    peak_strain = axial;
    peak_stress = stress;
  }
  // Effective plastic strain equals the axial plastic strain in uniaxial stress.
  EXPECT_NEAR(state.effective_plastic_strain, peak_strain - peak_stress / E, 1e-12);
  // Unloading by 0.2 % strain is elastic.
  const double unloaded = uniaxial(peak_strain - 0.002, state);
  EXPECT_NEAR(unloaded, peak_stress - E * 0.002, 1e-9 * yield);
}

TEST(ConstitutiveRegistry, BuildsEachModelByName) {
  for (const std::string name : {"linear_elastic", "neo_hookean", "j2_plasticity"}) {
    auto m = testing::model<2>(
        name, {{"youngs_modulus", 1e6}, {"poisson_ratio", 0.3}, {"yield_stress", 1e4}});
    EXPECT_EQ(m->name(), name);
  }
}

TEST(ConstitutiveRegistry, UnknownNameListsKnownModels) {
  try {
    testing::model<2>("hookean", {{"youngs_modulus", 1e6}, {"poisson_ratio", 0.3}});
    FAIL() << "expected an UnknownNameError";
  } catch (const UnknownNameError& error) {
    const std::string message = error.what();
    EXPECT_NE(message.find("hookean"), std::string::npos);
    EXPECT_NE(message.find("linear_elastic"), std::string::npos);
    EXPECT_NE(message.find("j2_plasticity"), std::string::npos);
  }
}

}  // namespace
}  // namespace solid
