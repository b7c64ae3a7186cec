// Phase I of the 1969 discretisation: x', y', z' and F_x', F_y', F_z' of
// every station sampled at the M azimuth stations and harmonically analysed
// (list items 1-7), keeping KX = max(KSX, K1, K2) + 1 harmonics of the
// positions and KF = KSF + 1 of the forces. Computed once, then read-only.
#pragma once

#include <vector>

#include "heron/source/kinematics.hpp"
#include "heron/case/case.hpp"

namespace heron {

struct Heron1Station {
  double r = 0.0;          // m
  AzimuthSeries x[3];      // x', y', z' (m), harmonics 0..KX
  AzimuthSeries F[3];      // F_x', F_y', F_z' on the blade (N), harmonics 0..KF
};

// Periodic rotors (no pitch or roll rate): shaft -> fixed axes is one
// constant rotation, so the series are rotated once in Phase I. Harmonics
// 0..K, K = max(KX, KF), zero beyond KX (positions) or KF (forces); entry
// [(n * (K + 1) + k) * 6 + j] is the cos coefficient of fixed-axes component
// j (X, Y, Z) for j < 3 and the sin coefficient of component j - 3 otherwise.
struct Heron1FixedAxes {
  int num_stations = 0;  // 0: not computed (rotor not periodic)
  int K = 0;
  std::vector<double> position;  // source position relative to the hub, m
  std::vector<double> force;     // force on the air (minus the blade load), N
  // d/dpsi of the two series, the same layout (k b_k, -k a_k for the cos and
  // sin coefficients a_k, b_k): the kernel's velocities and force rates are
  // Omega times these sums, without a multiplication by k in the loop.
  std::vector<double> position_rate;  // m/rad
  std::vector<double> force_rate;     // N/rad
};

struct Heron1Coefficients {
  int KX = 0;
  int KF = 0;
  std::vector<Heron1Station> stations;
  Heron1FixedAxes fixed;  // the stations' series in fixed axes (periodic rotors)
};

// The constant shaft -> fixed rotation of a periodic rotor (eq. 4 at theta0
// and phi'0, then eq. 5): X - X_H(tau) = R x'.
void ConstantShaftRotation(const Rotor& rotor, double R[3][3]);

Heron1Coefficients ComputeHeron1Coefficients(const Rotor& rotor, Geometry geometry);

// Station n of the blade with azimuth offset psi_b at source time tau, from
// the truncated series: positions with kx harmonics, forces with kf; the
// velocities, accelerations and force rates are exact derivatives of that
// truncated model (list items 19, 29 corrected).
SourceState EvaluateHeron1Source(const Rotor& rotor, const Heron1Coefficients& coefficients,
                                 int n, double psi_b, double tau, int kx, int kf);

// Fixed-axes position only, with kk position harmonics: the right-hand side
// of the 1969 fixed-point iteration (function SF of the listing).
void Heron1Position(const Rotor& rotor, const Heron1Coefficients& coefficients, int n,
                    double psi_b, double tau, int kk, double y[3]);

// The 1969 discretisation: KMAX = floor(M / 2B), less one when M / 2B is whole.
int Heron1HarmonicCount(int M, int B);

}  // namespace heron
