// The ripple of p_A^2(t) within a blade passage and what the exponential
// time weightings leave of it.
//
// A step of a flyover history holds one source's harmonics, p(t) =
// sum_k C_k cos(k w t) + S_k sin(k w t), k = 1..K, w = 2 pi f_1 (the received
// fundamental; harmonic k is received at k f_1). A-weighted as a filter, each
// harmonic takes the complex gain H_A(i 2 pi f_k) of IEC 61672-1 Annex E (its
// magnitude is the A-weighting the levels apply, its phase shifts the
// harmonic): p_A(t) = Re sum_k a_k e^{i k w t}, a_k = H_A(f_k) (C_k - i S_k).
// Its square is its mean square plus a periodic ripple of zero mean,
//   p_A^2(t) = sum_k |a_k|^2 / 2 + Re sum_{n=1}^{2K} R_n e^{i n w t},
//   R_n = sum_{l=1}^{K-n} a_{l+n} conj(a_l) + 1/2 sum_{j+l=n} a_j a_l,
// and the exponential time weighting y' = (p_A^2 - y) / tau passes component n
// in steady state as R_n / (1 + i n w tau). The peak of that steady response
// over a period is what a held mean square misses: at a blade-passage
// frequency of 10-20 Hz, some 10 % of the mean square for F (0.125 s), a
// tenth of that for S (1 s).
#pragma once

#include <span>
#include <vector>

namespace heron {

// IEC 61672-1 Annex E's A-weighting as a complex gain at f (Hz): the analog
// transfer function with four zeros at s = 0, double poles at -2 pi f1 and
// -2 pi f4 and single poles at -2 pi f2, -2 pi f3, normalised as
// AWeightingDb (levels.hpp) is, so |gain| = 10^(AWeightingDb(f) / 20). Phase
// in rad.
double AWeightingPhaseRad(double frequency_hz);
double AWeightingGainMagnitude(double frequency_hz);  // |gain|, for the tests

// Scratch for RipplePeaks, reused from call to call (sized on first use for
// a number of harmonics, no allocation after).
struct RippleScratch {
  std::vector<double> a_re, a_im;    // a_k, k = 1..K at [k - 1]
  std::vector<double> r_re, r_im;    // R_n, n = 1..2K at [n - 1]
  std::vector<double> b_re, b_im;    // R_n / (1 + i n w tau)
  std::vector<double> cos_m, sin_m;  // the sample phases of one period
  std::vector<double> g_m;           // the samples
};

// The steady responses' peaks of the two time weightings to the ripple, Pa^2
// (each >= 0: the ripple has zero mean).
struct RipplePeak {
  double fast = 0.0;  // tau = kTauFast
  double slow = 0.0;  // tau = kTauSlow
};

// One source's peaks from its harmonics k = 1..K: C_k (cos_pa[k - 1]), S_k
// (sin_pa), received frequencies frequency_hz (harmonic k at k times the
// first's). The components n whose F-weighted amplitudes sum to less than
// 1e-5 of the mean square are left out from the top (a level moves by
// < 5e-5 dB); the peak over a period of the rest is found by sampling it at
// 8 points per period of the highest component kept (a power of two, at
// least 64) and refining the largest sample by Newton's method on the
// derivative (ripple_test.cpp checks it against a sampled signal run through
// the exponential weighting). No allocation once `scratch` has grown to K.
// A source without a finite, positive fundamental has no ripple (0).
RipplePeak RipplePeaks(std::span<const double> cos_pa, std::span<const double> sin_pa,
                       std::span<const double> frequency_hz, RippleScratch& scratch);

}  // namespace heron
