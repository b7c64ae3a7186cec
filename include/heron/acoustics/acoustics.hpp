// Phase II kernels: the harmonics of the acoustic pressure of one rotor at one
// observer that moves with the hub and passes its nominal position at
// mid-period, X_0'(t) = X_0 + V (t - T/2), t in [0, T), T = 2 pi / (Omega B)
// (report 3.2.1, eq. 18). C_k, S_k are defined by
//   p(t) = sum_k [C_k cos(2 pi k t / T) + S_k sin(2 pi k t / T)].
// Kernels do no allocation, throw nothing and flag trouble in
// KernelDiagnostics, which the caller turns into an error naming the observer.
#pragma once

#include <cmath>
#include <limits>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "heron/source/coefficients.hpp"
#include "heron/source/kinematics.hpp"
#include "heron/case/case.hpp"
#include "heron/source/source_table.hpp"
#include "heron/base/units.hpp"

namespace heron {

struct KernelDiagnostics {
  double min_doppler = std::numeric_limits<double>::infinity();  // min of 1 - M_r
  int min_doppler_station = -1;
  double min_distance = std::numeric_limits<double>::infinity();  // propagation distance, m
  int min_distance_station = -1;
  bool non_finite = false;
  bool emission_failed = false;  // retarded time not found
  int emission_failed_station = -1;

  void Note(int station, double doppler, double distance) {
    if (doppler < min_doppler) { min_doppler = doppler; min_doppler_station = station; }
    if (distance < min_distance) { min_distance = distance; min_distance_station = station; }
  }
};

// Compact F1A (Lowson) pressure of a point force on the air l at source
// velocity v, acceleration a, seen along r_vec (source -> observer) of length
// r (EQUATIONS.md; report eqs. 1 + 2):
//   4 pi p = ldot_r / (c r D^2) + (l_r (1 - M^2) / D - l_M) / (r^2 D^2)
//            + l_r Mdot_r / (c r D^3),       D = 1 - M_r.
// Returns p (Pa); *doppler receives D. The vectorised kernels evaluate the
// same terms (src/acoustics/simd/compact_f1a.hpp).
double CompactLoadingPressure(const double r_vec[3], double r, const double v[3], const double a[3],
                              const double l[3], const double ld[3], double c0, double* doppler);

// Thickness pressure of a compact element of displaced air mass rho0 V (kg)
// at source velocity v, acceleration a and jerk j, seen along r_vec of
// length r from a fixed observer point (Farassat 1A's monopole, compact):
//   p_T = (rho0 V / 4 pi) d^2/dt^2 [1 / (r |1 - M_r|)]_ret,   d/dt = (1 / (1 - M_r)) d/dtau,
// written out in src/acoustics/simd/compact_f1a.hpp (ThicknessSum), which the
// vectorised kernel evaluates too. Returns p_T (Pa).
double CompactThicknessPressure(const double r_vec[3], double r, const double v[3], const double a[3],
                                const double j[3], double displaced_mass, double c0);

// The hub's propagation time tau_0 to the nominal observer, its retarded
// position and Mach number toward the observer (list items 8-14 with
// c^2 - V^2). mach is the physical M0 = V.(X0 - X_H,ret) / (c |X0 - X_H,ret|);
// mach_1969 is the program's -M0 + 2 V^2 / c^2 (EQUATIONS.md, "Doppler").
struct HubRetardation {
  double tau0 = 0.0;
  double retarded_hub[3] = {0, 0, 0};
  double mach = 0.0;
  double mach_1969 = 0.0;
};
HubRetardation RetardHub(const Rotor& rotor, const Vec3& observer, double c0);

// tau0 >= 0 with |xbar + V tau0| = c0 tau0: how long before reception a hub
// moving at V (subsonic) emitted what reaches an observer at hub - xbar now
// (list item 11, the quadratic's root written without cancellation).
double HubEmissionDelay(const double xbar[3], const double V[3], double c0);

// Exact mode, source-time dominant (periodic rotors only). With the observer
// moving with the hub, c (t - tau) = |X_0'(t) - y(tau)| is a quadratic in t
// for each tabulated source time, solved in closed form, and
//   C_k - i S_k = (2 / T) sum over blades of the integral over [0, T) of p e^{-i k w t} dt
//               = (2 / T) integral over one revolution of blade 0 of p (dt/dtau) e^{-i k w t(tau)} dtau,
// dt/dtau = (1 - M_r) / (1 - M_o,r) with M_o,r = n.V / c for the observer
// moving with the hub velocity V; a periodic integrand, so the trapezoidal rule on the table's samples
// converges spectrally. The even-numbered samples alone give the estimate with
// half the samples (C_half, S_half) for the convergence check. Arrays have K
// entries (k = 1..K); K = 0 only scans the limits into `diagnostics`.
// `scratch` holds at least SourceTimeScratchSize(K) doubles. With the
// thickness term in `terms`, the table must hold the jerk.
std::size_t SourceTimeScratchSize(int K);
void SourceTimeSpectrum(const Rotor& rotor, const SourceTable& table, double c0,
                        const Vec3& observer, int K, double* C, double* S, double* C_half,
                        double* S_half, std::span<double> scratch, KernelDiagnostics& diagnostics,
                        const SourceTerms& terms = {});

// The vectorised loops of SourceTimeSpectrum and Heron1Spectrum exist once
// per instruction-set level compiled in (x86-64: sse2, the baseline, avx2,
// avx512; or "native" alone in a HERON_NATIVE build) and the best level the
// CPU supports is used. Every level gives bitwise identical results (no FMA,
// the same order of operations), so the choice changes the speed only.
std::vector<std::string> SimdLevels();  // the supported levels, best last
std::string ActiveSimdLevel();
// "auto" (or empty) = the best supported level; otherwise one of
// SimdLevels(), else std::invalid_argument naming the choices. Call before
// the kernels run, not concurrently with them.
void UseSimdLevel(std::string_view name);

// Exact kinematics, observer-time dominant: at each observer time node the
// emission time of every blade and station is solved by Newton's method to
// 1e-12 relative, and the harmonics are the quadrature
// (2 / T) sum_i w_i p(t_i) cos|sin(2 pi k t_i / T). `nodes` and `weights`
// span [0, T). Used for rotors with pitch or roll rates, and as the
// independent reference of SourceTimeSpectrum in the tests.
void RetardedTimeSpectrum(const Rotor& rotor, const std::vector<StationModel>& stations,
                          Geometry geometry, double c0, const Vec3& observer,
                          std::span<const double> nodes, std::span<const double> weights, int K,
                          double* C, double* S, KernelDiagnostics& diagnostics,
                          const SourceTerms& terms = {});

// Observer-time nodes and weights on [0, T): uniform (periodic trapezoid) or
// Gauss-Legendre (for histories that are not periodic).
void UniformNodes(double T, int count, std::vector<double>& nodes, std::vector<double>& weights);
void GaussLegendreNodes(double T, int count, std::vector<double>& nodes,
                        std::vector<double>& weights);

// heron1 mode: M / B observer-time samples, fixed-point retarded time
// admitting 1, 3, 10, 20 ... position harmonics as it converges (tolerance
// 1e-5 s, at most 50 iterations), then eq. (1) + (2) with the truncated model,
// and list item 38. `history` is scratch of at least M / B entries; C and S
// receive Heron1HarmonicCount(M, B) entries.
void Heron1Spectrum(const Rotor& rotor, const Heron1Coefficients& coefficients, double c0,
                    const Vec3& observer, std::span<double> history, double* C, double* S,
                    KernelDiagnostics& diagnostics);

}  // namespace heron
