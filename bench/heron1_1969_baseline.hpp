// BASELINE ONLY -- not part of the library, never used by `heron`.
//
// A straightforward transcription of the 1969 HERON 1 Phase II algorithm
// (HERON 1 report, Wyle Laboratories, USAAVLABS TR 68-61, section 3.2.2: the
// listing's main loop and function SF) in C++, in-process reference of
// kernel_bench. It is not the 1969 program: that is bench/heron1-1969/
// (the listing itself in Fortran, defects kept), 2-2.7 times faster than
// this, and the baseline of bench/heron1-baseline.sh. Here, for every
// observer time, blade and station, the retarded time
// is found by the listing's fixed-point iteration
// tau <- |x_o(t) - y(t - tau)| / c admitting 1, 3, 10, 20 ... position
// harmonics, and EVERY quantity (x', y', z', F_x', F_y', F_z' with their
// first and second time derivatives) is re-synthesised from its Fourier
// series at EVERY iteration, each harmonic's cos(k psi) and sin(k psi) by a
// library call, as SF does. No tables, no recurrences, no precomputed
// rotations. Only the geometry and the Doppler frequency are the corrected
// ones (docs/EQUATIONS.md), exactly as heron1 mode without --as-printed, so
// that it gives the same C_k, S_k as heron1 mode (checked to 1e-9 relative
// by tests/physics/heron1_baseline_test.cpp).
#pragma once

#include <vector>

#include "heron/source/coefficients.hpp"
#include "heron/case/case.hpp"

namespace heron::bench {

// Harmonics of one rotor at every observer of the case, observer-major
// [j * num_harmonics + (k - 1)], as RotorSpectra of heron1 mode.
struct BaselineSpectra {
  int num_harmonics = 0;             // KMAX = floor(M / 2B), less one when M / 2B is whole
  std::vector<double> frequency_hz;  // k B Omega / 2 pi / (1 - M0), M0 physical
  std::vector<double> p_cos_pa;      // C_k, Pa
  std::vector<double> p_sin_pa;      // S_k, Pa
};

// Phase I of the 1969 program (list items 1-7: the M azimuth stations
// analysed into KX and KF harmonics), correct geometry. This is the library's
// ComputeHeron1Coefficients, which is the report's Phase I as written.
Heron1Coefficients Heron1BaselinePhaseOne(const Rotor& rotor);

// Phase II, one rotor, one observer: C and S receive KMAX entries.
void Heron1BaselineObserver(const Rotor& rotor, const Heron1Coefficients& coefficients, double c0,
                            const Vec3& observer, double* C, double* S);

// Phase I then Phase II of rotor `h` at every observer, serially.
BaselineSpectra Heron1BaselineRun(const Case& rotor_case, int h = 0);

}  // namespace heron::bench
