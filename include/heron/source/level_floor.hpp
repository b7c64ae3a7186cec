// Which computed harmonic amplitudes are levels. A harmonic that is zero by
// symmetry (a hovering rotor with axisymmetric loads seen from its axis) or
// that decays far below the rounding of the kernel's sums comes out of the
// quadrature as rounding noise, some 300 dB below the pressure at the
// observer; it is "no level": the sinks write their missing-value marker
// and no sum (OASPL, dB(A), the convergence criterion) counts it.
//
// The floor is relative to the pressure scale of the rotor's loads at the
// observer, P (below), and not to the loudest harmonic of the run: the
// rounding of the kernel is relative to the pressure it sums at that
// observer, and this scale is known before any observer is evaluated (the
// convergence criterion needs it per observer) and is a function of the case
// and the observer's position only, so it is the same at any thread count,
// block size or MPI rank layout.
//
//   P = B L / (4 pi) (1 / d^2 + Omega / (c0 d)),   d = max(|X0 - X_H|, R),
//
// L = sum over stations of the largest |F| over azimuth (N per blade,
// bounded by |a_0| + sum_k hypot(a_k, b_k) of F_N and F_T): the size of the
// compact F1A terms (acoustics.hpp) with 1 - M_r = 1, the near-field
// l_r / r^2 and the far-field ldot_r / (c r) with ldot ~ Omega l.
//
// The fraction, 1e-10 (-200 dB), sits between two bounds. Rounding: a
// harmonic is a sum of N <= 4096 samples per station over <= ~100 stations
// of terms each computed to a few ulp, with phases k w t good to 2 pi k
// ulp, so its error is below (sqrt(N stations) + 2 pi K) eps max|p|
// ~ 1.2e-13 max|p| (eps = 2.2e-16, K = 40), and max|p| <= P / D^3 with
// D = 1 - M_r >= 0.2 for any run whose Doppler factor stays below 125:
// 1.5e-11 P, a factor 7 below the floor. Measured: the H-34's harmonics
// 29..40 at the report's observers, pure rounding, are 2e-16..2e-15 P (the
// true harmonics fall by 10 dB per k down to there); the hover axis gives
// 5e-17 P. Relevance: an amplitude 200 dB below the pressure scale is below
// -90 dB re 20 uPa wherever P is below 110 dB.
#pragma once

#include "heron/case/case.hpp"

namespace heron {

inline constexpr double kNoLevelFraction = 1e-10;

// L: the sum over the rotor's stations of the bound on the force magnitude
// over azimuth, N (per blade).
double LoadBoundN(const Rotor& rotor);

// P of the rotor at the observer (m, fixed axes), Pa; `load_bound_n` is
// LoadBoundN(rotor), computed once per run by the evaluator's callers (it
// does not depend on the observer).
double LoadingPressureScalePa(const Rotor& rotor, double load_bound_n, const Vec3& observer, double c0);
double LoadingPressureScalePa(const Rotor& rotor, const Vec3& observer, double c0);

// kNoLevelFraction P: a harmonic amplitude hypot(C, S) below it is no level.
double NoLevelFloorPa(const Rotor& rotor, double load_bound_n, const Vec3& observer, double c0);
double NoLevelFloorPa(const Rotor& rotor, const Vec3& observer, double c0);

}  // namespace heron
