// Delany-Bazley and Chien-Soroka against a second evaluation of the same
// formulas (tests/unit/reflection_reference.py: scipy.special.wofz for the
// Faddeeva function, the one independent part; a transcription cannot find
// an error of the formula itself, such as its phase, which
// tests/physics/impedance_ground_exact_test.cpp checks against the exact
// field), the rigid limit, and Miki's impedance: the formula worked by hand,
// passivity, and its causal phase.

#include <gtest/gtest.h>

#include <cmath>
#include <complex>

#include "heron/acoustics/reflection.hpp"
#include "heron/base/units.hpp"

namespace heron {
namespace {

struct Reference {
  double f, sigma, r2, cos_theta;
  std::complex<double> beta, q;
};

// Printed by tests/unit/reflection_reference.py (c = 340 m/s).
const Reference kReferences[] = {
    {14.5, 200.0, 150.0, 0.45, {6.061879746904861e-03, -7.424092653383011e-03}, {9.770794993870117e-01, 3.401999315642307e-02}},
    {58.0, 200.0, 300.0, 0.2, {1.667542202802415e-02, -2.043074195792360e-02}, {8.412021857870571e-01, 1.835710848132999e-01}},
    {145.0, 300.0, 80.0, 0.8, {2.425483147762446e-02, -2.944880075087564e-02}, {9.391452418721399e-01, 6.970660692383644e-02}},
    {300.0, 30.0, 500.0, 0.05, {2.225886545088384e-01, -1.886391461847407e-01}, {-7.571994068613747e-01, 1.743382471207588e-01}},
    {1000.0, 20000.0, 50.0, 0.6, {4.625199488881791e-03, -5.643425778727212e-03}, {9.845824083948079e-01, 1.856938337503706e-02}},
    {72.0, 1000.0, 1200.0, 0.02, {6.031405123378632e-03, -7.386326985397167e-03}, {7.317753762038431e-01, 5.205291487579676e-01}},
};

TEST(Reflection, MatchesAnIndependentEvaluationWithinOneMillionth) {
  for (const Reference& r : kReferences) {
    const std::complex<double> beta = DelanyBazleyAdmittance(r.f, r.sigma);
    EXPECT_LT(std::abs(beta - r.beta), 1e-12) << r.f << " Hz, sigma " << r.sigma << ": Delany-Bazley admittance";
    const std::complex<double> q = SphericalReflectionCoefficient(2.0 * kPi * r.f / 340.0, r.r2, r.cos_theta, beta);
    // 1e-6: both sides evaluate the same formula in double precision; the
    // Faddeeva functions (libcerf, scipy) agree to about 1e-13.
    EXPECT_LT(std::abs(q - r.q), 1e-6) << r.f << " Hz, sigma " << r.sigma << ", R2 " << r.r2 << ", cos "
                                       << r.cos_theta << ": expected scipy's Chien-Soroka Q " << r.q
                                       << ", found " << q;
  }
}

TEST(Reflection, AHardGroundReflectsLikeARigidOne) {
  // beta -> 0: Q -> 1 (a concrete-like sigma at a rotor harmonic).
  const std::complex<double> beta = DelanyBazleyAdmittance(58.0, 1e6);
  const std::complex<double> q = SphericalReflectionCoefficient(2.0 * kPi * 58.0 / 340.0, 300.0, 0.3, beta);
  EXPECT_LT(std::abs(20.0 * std::log10(std::abs(q))), 0.01) << "|Q| within 0.01 dB of 1, found " << q;
  EXPECT_LT(std::abs(std::arg(q)), 0.01) << "phase of Q near 0, found " << q;
}

// Miki's Z / (rho0 c) = 1 + 5.50 X^-0.632 + i 8.43 X^-0.632 (e^{-i omega t}),
// written out by hand at four X = f / sigma (Hz per kPa s/m^2), the powers
// as decimal exponents: 1^-0.632 = 1; 0.01^-0.632 = 10^1.264 = 18.36538;
// 100^-0.632 = 10^-1.264 = 0.05445027; (1e-4)^-0.632 = 10^2.528 = 337.2873.
TEST(Reflection, MikiImpedanceMatchesTheFormulaWorkedByHand) {
  struct Row {
    double f, sigma;
    std::complex<double> z;
  };
  const Row rows[] = {
      {200.0, 200.0, {6.50, 8.43}},                              // X = 1
      {2.0, 200.0, {1.0 + 5.50 * 18.36538, 8.43 * 18.36538}},    // X = 0.01: 102.0096 + 154.8202 i
      {2000.0, 20.0, {1.0 + 5.50 * 0.05445027, 8.43 * 0.05445027}},  // X = 100: 1.299476 + 0.459016 i
      {2.0, 2.0e4, {1.0 + 5.50 * 337.2873, 8.43 * 337.2873}},    // X = 1e-4 (a rotor harmonic over asphalt)
  };
  for (const Row& r : rows) {
    const std::complex<double> z = 1.0 / MikiAdmittance(r.f, r.sigma);
    // 1e-6: the powers above are written to 7 significant figures.
    EXPECT_LT(std::abs(z - r.z) / std::abs(r.z), 1e-6)
        << r.f << " Hz, sigma " << r.sigma << ": expected Z / rho0 c = " << r.z << ", found " << z;
  }
}

TEST(Reflection, BothImpedanceModelsArePassiveAtEveryFrequency) {
  // Re Z > 0 (and so Re beta > 0): the ground absorbs, never gives, energy;
  // Im Z > 0 is the e^{-i omega t} sign of a porous ground's stiffness-like
  // reactance. X = f / sigma over 1e-6..1e4, far beyond both fitted ranges.
  for (double x = 1e-6; x <= 1e4; x *= 1.5) {
    for (const ImpedanceModel model : {ImpedanceModel::kDelanyBazley, ImpedanceModel::kMiki}) {
      const std::complex<double> beta = GroundAdmittance(model, 100.0 * x, 100.0);
      const std::complex<double> z = 1.0 / beta;
      EXPECT_GT(z.real(), 0.0) << ImpedanceModelKey(model) << ", X = " << x;
      EXPECT_GT(z.imag(), 0.0) << ImpedanceModelKey(model) << ", X = " << x;
      EXPECT_GT(beta.real(), 0.0) << ImpedanceModelKey(model) << ", X = " << x;
    }
  }
  EXPECT_EQ(GroundAdmittance(ImpedanceModel::kDelanyBazley, 58.0, 200.0), DelanyBazleyAdmittance(58.0, 200.0));
  EXPECT_EQ(GroundAdmittance(ImpedanceModel::kMiki, 58.0, 200.0), MikiAdmittance(58.0, 200.0));
}

TEST(Reflection, MikiImpedanceIsACausalPowerLawInTheCodesTimeConvention) {
  // Z - 1 = A (-i omega)^-0.632 with A > 0 is analytic and of positive real
  // part for Re(-i omega) > 0, the impedance of a causal passive ground in
  // e^{-i omega t}: its argument is 0.632 pi / 2 = 0.99274 at every
  // frequency. Miki's 8.43 / 5.50 gives atan 0.99271; tolerance 1e-3 rad,
  // what rounding the two coefficients to three figures allows (7e-4). A
  // conjugated Miki impedance (the e^{+j omega t} form) would give -0.99.
  for (double x = 1e-4; x <= 1e3; x *= 10.0) {
    const std::complex<double> excess = 1.0 / MikiAdmittance(x * 100.0, 100.0) - 1.0;
    EXPECT_NEAR(std::arg(excess), 0.632 * kPi / 2.0, 1e-3) << "X = " << x;
  }
}

}  // namespace
}  // namespace heron
