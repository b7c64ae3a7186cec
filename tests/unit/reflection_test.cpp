// Delany-Bazley and Chien-Soroka against an independent evaluation
// (tests/unit/reflection_reference.py: scipy.special.wofz for the Faddeeva
// function), and the rigid limit.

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

}  // namespace
}  // namespace heron
