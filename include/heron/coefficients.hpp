// Phase I of the 1969 discretisation: x', y', z' and F_x', F_y', F_z' of
// every station sampled at the M azimuth stations and harmonically analysed
// (list items 1-7), keeping KX = max(KSX, K1, K2) + 1 harmonics of the
// positions and KF = KSF + 1 of the forces. Computed once, then read-only.
#pragma once

#include <vector>

#include "heron/kinematics.hpp"
#include "heron/rotor_case.hpp"

namespace heron {

struct Heron1Station {
  double r = 0.0;          // m
  AzimuthSeries x[3];      // x', y', z' (m), harmonics 0..KX
  AzimuthSeries F[3];      // F_x', F_y', F_z' on the blade (N), harmonics 0..KF
};

struct Heron1Coefficients {
  int KX = 0;
  int KF = 0;
  std::vector<Heron1Station> stations;
};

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

}  // namespace heron
