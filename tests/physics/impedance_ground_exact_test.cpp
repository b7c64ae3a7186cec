// The impedance ground's reflection coefficient, magnitude and phase,
// against the exact field of a point source over a locally reacting plane,
// computed here by numerical integration and sharing nothing with
// src/acoustics/reflection.cpp but the admittance beta it is given.
//
// The exact field (time convention e^{-i omega t}, k real, source and
// receiver at heights z_s, z_r above the plane, horizontal range r,
// H = z_s + z_r, R2 = sqrt(r^2 + H^2)) is the Sommerfeld (Weyl-van der Pol)
// integral over the horizontal wavenumber kappa, k_z = sqrt(k^2 - kappa^2)
// with Im k_z >= 0:
//
//   p = e^{ikR1}/R1 + p_r,
//   p_r = i int_0^inf (kappa / k_z) R_p(kappa) J0(kappa r) e^{i k_z H} dkappa,
//   R_p = (k_z / k - beta) / (k_z / k + beta),
//
// the plane-wave reflection coefficient (cos theta - beta)/(cos theta + beta)
// of every plane wave the point source is made of. It is evaluated on the
// real axis in two parts, kappa = k sin t (t in [0, pi/2], the propagating
// waves) and kappa = k cosh u (u >= 0, the evanescent ones, decaying as
// e^{-kH sinh u}): the substitutions remove the 1/k_z branch point, and the
// panels are graded toward it, where the surface-wave pole k_z = -k beta
// lies at a distance |beta| from the path; every panel spans at most a
// quarter of an oscillation of J0 and of e^{i k_z H}, with 20-point
// Gauss-Legendre on each.
//
// A second exact form checks the quadrature: with
// 1/(k_z + k beta) = int_0^inf e^{-(k_z + k beta) s} ds (Re beta > 0) the
// same integral becomes a line of complex image sources,
//
//   p_r = e^{ikR2}/R2 - 2 k beta int_0^inf e^{-k beta s} e^{ikR(s)}/R(s) ds,
//   R(s) = sqrt(r^2 + (H + i s)^2)  (principal root, Im R >= 0),
//
// which has no Bessel function and no pole. The two agree to about 1e-14 in
// Q; the test requires 1e-9, far below the smallest asymptotic error
// compared (6e-6), so the quadrature cannot blur the comparison.
//
// What HERON implies is p = e^{ikR1}/R1 + Q e^{ikR2}/R2, so its error is
// exactly (Q - Q_exact) e^{ikR2}/R2 with Q_exact = p_r R2 e^{-ikR2}: the
// comparison is of Q. Chien and Soroka's Q is the leading term of an
// asymptotic expansion for large kR2; the terms it drops fall with kR2,
// as about 1/kR2 at steep incidence and more slowly near grazing over soft
// ground. Tolerance: |Q - Q_exact| <= 0.08 / sqrt(kR2), which holds every
// error measured here (worst 0.059 at kR2 = 1, 0.0094 at kR2 = 10, 0.0016
// at kR2 = 100) with margin. The geometries are chosen so that a
// conjugated Q (the other time convention's phase, which passes every test
// that only checks magnitudes or a transcription of the same formula) is at
// least twice the tolerance away from the exact one, and the test requires
// that of each row, so it discriminates by construction. Checked: with
// SphericalReflectionCoefficient returning std::conj of its value, every
// row fails (errors 0.080 to 1.9 against tolerances 0.008 to 0.08).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <complex>
#include <cstdio>
#include <string>
#include <vector>

#include "heron/acoustics/reflection.hpp"
#include "heron/base/units.hpp"

namespace heron {
namespace {

using cplx = std::complex<double>;
using namespace std::complex_literals;

// 20-point Gauss-Legendre nodes and weights on [-1, 1], by Newton's method
// on the Legendre polynomial.
struct GaussLegendre {
  static constexpr int kN = 20;
  double x[kN], w[kN];
  GaussLegendre() {
    for (int i = 0; i < kN; ++i) {
      double z = std::cos(kPi * (i + 0.75) / (kN + 0.5)), dp = 0.0;
      for (int iteration = 0; iteration < 100; ++iteration) {
        double p0 = 1.0, p1 = 0.0;
        for (int n = 1; n <= kN; ++n) {
          const double p2 = p1;
          p1 = p0;
          p0 = ((2.0 * n - 1.0) * z * p1 - (n - 1.0) * p2) / n;
        }
        dp = kN * (z * p0 - p1) / (z * z - 1.0);
        const double step = p0 / dp;
        z -= step;
        if (std::abs(step) < 1e-15) break;
      }
      x[i] = z;
      w[i] = 2.0 / ((1.0 - z * z) * dp * dp);
    }
  }
};

const GaussLegendre kGauss;

// The sum of g over the panels between consecutive edges.
template <class G>
cplx Panels(const std::vector<double>& edges, G g) {
  cplx sum = 0.0;
  for (std::size_t p = 0; p + 1 < edges.size(); ++p) {
    const double half = 0.5 * (edges[p + 1] - edges[p]), mid = 0.5 * (edges[p + 1] + edges[p]);
    for (int i = 0; i < GaussLegendre::kN; ++i) sum += half * kGauss.w[i] * g(mid + half * kGauss.x[i]);
  }
  return sum;
}

// Edges from `from` toward `to`, the first width `first`, growing by 1.5
// up to max_width(position).
template <class W>
std::vector<double> GradedEdges(double from, double to, double first, W max_width) {
  std::vector<double> edges = {from};
  const double direction = to > from ? 1.0 : -1.0;
  double width = std::min(first, max_width(from));
  while (direction * (to - edges.back()) > width) {
    edges.push_back(edges.back() + direction * width);
    width = std::min(1.5 * width, max_width(edges.back() + direction * width));
  }
  edges.push_back(to);
  if (direction < 0) std::reverse(edges.begin(), edges.end());
  return edges;
}

// The reflected field p_r by the Sommerfeld integral.
cplx SommerfeldReflected(double k, double r, double H, cplx beta) {
  const auto rp = [beta](cplx cos_theta) { return (cos_theta - beta) / (cos_theta + beta); };
  const double first = std::abs(beta) / 8.0;
  // Propagating: kappa = k sin t, (kappa / k_z) dkappa = k sin t dt.
  const std::vector<double> a =
      GradedEdges(kPi / 2.0, 0.0, first, [&](double) { return 0.5 * kPi / (k * (r + H) + 1.0); });
  const cplx propagating = Panels(a, [&](double t) {
    const double c = std::cos(t);
    return 1i * k * std::sin(t) * rp(c) * std::cyl_bessel_j(0.0, k * r * std::sin(t)) * std::exp(1i * k * H * c);
  });
  // Evanescent: kappa = k cosh u, k_z = i k sinh u, up to e^{-kH sinh u} = e^{-40}.
  const double u_max = std::asinh(40.0 / (k * H));
  const std::vector<double> b = GradedEdges(
      0.0, u_max, first, [&](double u) { return 0.5 * kPi / (k * (r + H) * std::cosh(u) + 1.0); });
  const cplx evanescent = Panels(b, [&](double u) {
    return k * std::cosh(u) * rp(1i * std::sinh(u)) * std::cyl_bessel_j(0.0, k * r * std::cosh(u)) *
           std::exp(-k * H * std::sinh(u));
  });
  return propagating + evanescent;
}

// The reflected field p_r by the line of complex image sources.
cplx ComplexImageReflected(double k, double r, double H, cplx beta) {
  const double r2 = std::hypot(r, H);
  // The integrand decays as e^{-k s} beyond s = R2 and oscillates at most
  // once per wavelength before: panels of a sixth of a wavelength to R2 + 60/k.
  const double s_max = r2 + 60.0 / k;
  const int n = static_cast<int>(std::ceil(s_max * k * 6.0 / (2.0 * kPi))) + 20;
  std::vector<double> edges(n + 1);
  for (int i = 0; i <= n; ++i) edges[i] = s_max * i / n;
  const cplx line = Panels(edges, [&](double s) {
    const cplx big_r = std::sqrt(r * r + (H + 1i * s) * (H + 1i * s));
    return std::exp(-k * beta * s) * std::exp(1i * k * big_r) / big_r;
  });
  return std::exp(1i * k * r2) / r2 - 2.0 * k * beta * line;
}

struct Geometry {
  const char* model;  // the admittance's model
  double kr2, cos_theta, f, sigma;
};

// Steep and grazing, near (kR2 = 1) and far (kR2 = 100), soft (20) to hard
// (2000 kPa s/m^2), f / sigma from 0.05 to 5 Hz per kPa s/m^2.
const Geometry kGeometries[] = {
    {"delany_bazley", 1.0, 0.9, 100.0, 20.0},   {"miki", 1.0, 0.3, 100.0, 20.0},
    {"delany_bazley", 3.0, 0.9, 100.0, 200.0},  {"delany_bazley", 10.0, 0.02, 30.0, 20.0},
    {"delany_bazley", 10.0, 0.5, 50.0, 200.0},  {"delany_bazley", 30.0, 0.05, 100.0, 2000.0},
    {"miki", 30.0, 0.05, 100.0, 2000.0},        {"delany_bazley", 30.0, 0.1, 50.0, 200.0},
    {"delany_bazley", 100.0, 0.9, 50.0, 200.0}, {"miki", 100.0, 0.01, 50.0, 200.0},
    {"delany_bazley", 100.0, 0.2, 50.0, 20.0},  {"miki", 100.0, 0.05, 15.0, 200.0},
};

TEST(ImpedanceGround, SphericalReflectionCoefficientMatchesTheExactFieldInMagnitudeAndPhase) {
  double worst_ratio = 0.0;
  for (const Geometry& g : kGeometries) {
    const std::string model = g.model;
    const cplx beta = model == "miki" ? MikiAdmittance(g.f, g.sigma) : DelanyBazleyAdmittance(g.f, g.sigma);
    const double k = 2.0 * kPi * g.f / 340.0, r2 = g.kr2 / k, H = r2 * g.cos_theta;
    const double r = r2 * std::sqrt(1.0 - g.cos_theta * g.cos_theta);
    const cplx to_q = r2 * std::exp(-1i * k * r2);
    const cplx exact = SommerfeldReflected(k, r, H, beta) * to_q;
    const cplx check = ComplexImageReflected(k, r, H, beta) * to_q;
    const cplx q = SphericalReflectionCoefficient(k, r2, g.cos_theta, beta);
    const double tolerance = 0.08 / std::sqrt(g.kr2);
    const double error = std::abs(q - exact), conjugate_error = std::abs(std::conj(q) - exact);
    std::printf("%-13s kR2 %5.1f cos %4.2f f/sigma %6.3f: Q_exact %.5f%+.5fi, Q %.5f%+.5fi, |error| %.2e "
                "(tolerance %.2e), conjugated Q %.2e\n",
                g.model, g.kr2, g.cos_theta, g.f / g.sigma, exact.real(), exact.imag(), q.real(), q.imag(), error,
                tolerance, conjugate_error);
    const std::string where = std::string(g.model) + ", kR2 " + std::to_string(g.kr2) + ", cos theta " +
                              std::to_string(g.cos_theta) + ", f " + std::to_string(g.f) + " Hz, sigma " +
                              std::to_string(g.sigma);
    EXPECT_LT(std::abs(exact - check), 1e-9) << where << ": the two exact quadratures disagree";
    EXPECT_LT(error, tolerance) << where << ": expected Q_exact " << exact << ", found Chien-Soroka's " << q;
    EXPECT_GT(std::abs(std::conj(exact) - exact), 2.0 * tolerance)
        << where << ": the exact Q is too nearly real for this row to tell a conjugated Q";
    worst_ratio = std::max(worst_ratio, error / tolerance);
  }
  RecordProperty("worst_error_over_tolerance", std::to_string(worst_ratio));
}

}  // namespace
}  // namespace heron
