#include "heron/levels/ripple.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "heron/levels/exposure.hpp"

namespace heron {
namespace {

// The pole frequencies of IEC 61672-1 Annex E (Hz), as in AWeightingDb.
constexpr double kF1 = 20.598997, kF2 = 107.65265, kF3 = 737.86223, kF4 = 12194.217;
constexpr double kA1000 = -2.000;

// (x + i y) (u + i v) into (x, y).
inline void Multiply(double& x, double& y, double u, double v) {
  const double re = x * u - y * v;
  y = x * v + y * u;
  x = re;
}

// The denominator (i f + f1)^2 (i f + f2) (i f + f3) (i f + f4)^2 at f.
void Denominator(double f, double& re, double& im) {
  re = kF1;
  im = f;
  Multiply(re, im, kF1, f);
  Multiply(re, im, kF2, f);
  Multiply(re, im, kF3, f);
  Multiply(re, im, kF4, f);
  Multiply(re, im, kF4, f);
}

// H_A(i f) = 10^(2/20) f4^2 (i f)^4 / denominator: (i f)^4 = f^4.
void AWeightingGain(double f, double& re, double& im) {
  double dr = 0.0, di = 0.0;
  Denominator(f, dr, di);
  static const double kNormalisation = std::pow(10.0, -kA1000 / 20.0);
  const double num = kNormalisation * kF4 * kF4 * (f * f) * (f * f);
  const double d2 = dr * dr + di * di;
  re = num * dr / d2;
  im = -num * di / d2;
}

// The tail below which the ripple's components are left out: their summed
// amplitudes after the F weighting, relative to the mean square. 1e-5 of the
// mean square moves a level by at most 4e-5 dB.
constexpr double kTail = 1e-5;
// The top left out of the coarse search for the peak's neighbourhood: a
// peak it could misrank is within twice that of the other (and both are
// refined).
constexpr double kCoarse = 1e-3;

// A value of g and its phase.
struct Sampled {
  double value = 0.0;
  double theta = 0.0;
};

// g, g' and g'' at theta (n = 1..N), by the powers of e^{i theta}.
void Derivatives(const double* b_re, const double* b_im, std::size_t N, double theta, double& g, double& g1,
                 double& g2) {
  const double c = std::cos(theta), s = std::sin(theta);
  double zr = 1.0, zi = 0.0;
  g = g1 = g2 = 0.0;
  for (std::size_t n = 1; n <= N; ++n) {
    Multiply(zr, zi, c, s);
    const double nn = static_cast<double>(n);
    const double re = b_re[n - 1] * zr - b_im[n - 1] * zi, im = b_re[n - 1] * zi + b_im[n - 1] * zr;  // b_n z^n
    g += re;
    g1 -= nn * im;
    g2 -= nn * nn * re;
  }
}

// The maximum near `start` (within `h` of it): Newton's method on g' = 0,
// the largest value met kept (the start's own included).
Sampled Refine(const double* b_re, const double* b_im, std::size_t N, double start, double h) {
  Sampled best{-std::numeric_limits<double>::infinity(), start};
  double theta = start;
  for (int iteration = 0; iteration < 4; ++iteration) {
    double g = 0.0, g1 = 0.0, g2 = 0.0;
    Derivatives(b_re, b_im, N, theta, g, g1, g2);
    if (g > best.value) best = {g, theta};
    if (!(g2 < 0.0)) break;
    const double step = g1 / g2;
    if (!(std::abs(theta - step - start) <= h)) break;
    if (std::abs(step) < 1e-6) {
      // Converged (quadratically): the remaining rise is g'^2 / (2 |g''|),
      // to the cube of the step.
      const double top = g - 0.5 * g1 * step;
      if (top > best.value) best = {top, theta - step};
      break;
    }
    theta -= step;
  }
  return best;
}

// How many of the components n = 1..N are kept: the fewest whose left-out
// top (their summed amplitudes, a bound on what they add anywhere) is at
// most `tail`.
std::size_t Kept(const double* b_re, const double* b_im, std::size_t N, double tail) {
  double sum = 0.0;
  for (std::size_t n = N; n >= 1; --n) {
    sum += std::sqrt(b_re[n - 1] * b_re[n - 1] + b_im[n - 1] * b_im[n - 1]);
    if (sum > tail) return n;
  }
  return 0;
}

// The two largest local maxima of g's first `coarse` components over the
// table's M phases, by Clenshaw's recurrence (u_n = b_n + 2 cos u_{n+1} -
// u_{n+2}; sum b_n cos(n t) = u_1 cos - u_2, sum b_n sin(n t) = u_1 sin).
void Candidates(const double* b_re, const double* b_im, std::size_t coarse, const std::vector<double>& cos_m,
                const std::vector<double>& sin_m, std::vector<double>& samples, double h, Sampled& first,
                Sampled& second) {
  const std::size_t M = cos_m.size();
  first = second = {-std::numeric_limits<double>::infinity(), 0.0};
  // Two phases at a time (independent recurrences, for the pipeline).
  auto pair = [&](std::size_t m, double& ga, double& gb) {
    const double ca = cos_m[m], sa = sin_m[m], cb = cos_m[m + 1], sb = sin_m[m + 1];
    const double ca2 = 2.0 * ca, cb2 = 2.0 * cb;
    double ar1 = 0.0, ai1 = 0.0, ar2 = 0.0, ai2 = 0.0, br1 = 0.0, bi1 = 0.0, br2 = 0.0, bi2 = 0.0;
    for (std::size_t n = coarse; n >= 1; --n) {
      const double ar = b_re[n - 1] + ca2 * ar1 - ar2, ai = b_im[n - 1] + ca2 * ai1 - ai2;
      const double br = b_re[n - 1] + cb2 * br1 - br2, bi = b_im[n - 1] + cb2 * bi1 - bi2;
      ar2 = ar1;
      ai2 = ai1;
      ar1 = ar;
      ai1 = ai;
      br2 = br1;
      bi2 = bi1;
      br1 = br;
      bi1 = bi;
    }
    ga = ar1 * ca - ar2 - ai1 * sa;
    gb = br1 * cb - br2 - bi1 * sb;
  };
  std::vector<double>& g = samples;
  for (std::size_t m = 0; m < M; m += 2) pair(m, g[m], g[m + 1]);
  // Sample m is a local maximum when it is >= both (periodic) neighbours.
  for (std::size_t m = 0; m < M; ++m) {
    const double here_g = g[m], before = g[m == 0 ? M - 1 : m - 1], after = g[m + 1 == M ? 0 : m + 1];
    if (here_g >= before && here_g >= after) {
      const Sampled here{here_g, h * static_cast<double>(m)};
      if (here.value > first.value) {
        second = first;
        first = here;
      } else if (here.value > second.value) {
        second = here;
      }
    }
  }
}

}  // namespace

double AWeightingPhaseRad(double frequency_hz) {
  double re = 0.0, im = 0.0;
  AWeightingGain(frequency_hz, re, im);
  return std::atan2(im, re);
}

double AWeightingGainMagnitude(double frequency_hz) {
  double re = 0.0, im = 0.0;
  AWeightingGain(frequency_hz, re, im);
  return std::hypot(re, im);
}

RipplePeak RipplePeaks(std::span<const double> cos_pa, std::span<const double> sin_pa,
                       std::span<const double> frequency_hz, RippleScratch& w) {
  RipplePeak peak;
  const std::size_t K = cos_pa.size();
  if (K < 1 || !(frequency_hz[0] > 0.0) || !std::isfinite(frequency_hz[0])) return peak;
  const std::size_t N = 2 * K;
  if (w.a_re.size() < K) {
    w.a_re.resize(K);
    w.a_im.resize(K);
  }
  if (w.r_re.size() < N) {
    w.r_re.resize(N);
    w.r_im.resize(N);
    w.b_re.resize(2 * N);
    w.b_im.resize(2 * N);
  }
  // a_k = H_A(f_k) (C_k - i S_k), and the mean square sum |a_k|^2 / 2.
  double mean_square = 0.0;
  for (std::size_t k = 0; k < K; ++k) {
    double hr = 0.0, hi = 0.0;
    AWeightingGain(frequency_hz[k], hr, hi);
    w.a_re[k] = hr * cos_pa[k] + hi * sin_pa[k];
    w.a_im[k] = hi * cos_pa[k] - hr * sin_pa[k];
    mean_square += 0.5 * (w.a_re[k] * w.a_re[k] + w.a_im[k] * w.a_im[k]);
  }
  if (!(mean_square > 0.0)) return peak;
  // R_n, harmonic numbers 1..K at [k - 1].
  for (std::size_t n = 1; n <= N; ++n) {
    double re = 0.0, im = 0.0;
    for (std::size_t l = 1; l + n <= K; ++l) {  // a_{l+n} conj(a_l)
      const double xr = w.a_re[l + n - 1], xi = w.a_im[l + n - 1], yr = w.a_re[l - 1], yi = -w.a_im[l - 1];
      re += xr * yr - xi * yi;
      im += xr * yi + xi * yr;
    }
    for (std::size_t j = std::max<std::size_t>(1, n > K ? n - K : 1); 2 * j <= n; ++j) {  // j <= l = n - j
      const std::size_t l = n - j;
      const double scale = j == l ? 0.5 : 1.0;  // 1/2 sum over ordered pairs
      const double xr = w.a_re[j - 1], xi = w.a_im[j - 1], yr = w.a_re[l - 1], yi = w.a_im[l - 1];
      re += scale * (xr * yr - xi * yi);
      im += scale * (xr * yi + xi * yr);
    }
    w.r_re[n - 1] = re;
    w.r_im[n - 1] = im;
  }
  // b_n = R_n / (1 + i n w tau), F in [0, N), S in [N, 2N); the F
  // components' tail bounds how many take part.
  const double omega = 2.0 * std::numbers::pi * frequency_hz[0];
  double* bf_re = w.b_re.data();
  double* bf_im = w.b_im.data();
  double* bs_re = w.b_re.data() + N;
  double* bs_im = w.b_im.data() + N;
  for (std::size_t n = 1; n <= N; ++n) {
    const double rr = w.r_re[n - 1], ri = w.r_im[n - 1];
    for (int which = 0; which < 2; ++which) {
      const double x = static_cast<double>(n) * omega * (which == 0 ? kTauFast : kTauSlow);
      const double d = 1.0 + x * x;
      double* br = which == 0 ? bf_re : bs_re;
      double* bi = which == 0 ? bf_im : bs_im;
      br[n - 1] = (rr + ri * x) / d;  // (rr + i ri)(1 - i x) / (1 + x^2)
      bi[n - 1] = (ri - rr * x) / d;
    }
  }
  // The components kept (the left-out top below kTail of the mean square),
  // and the fewer that find the peak's neighbourhood (below kCoarse).
  const std::size_t used_f = Kept(bf_re, bf_im, N, kTail * mean_square);
  const std::size_t used_s = Kept(bs_re, bs_im, N, kTail * mean_square);
  if (used_f == 0) return peak;  // the whole ripple is below the tail (S's is smaller)
  const std::size_t coarse = std::max<std::size_t>(1, Kept(bf_re, bf_im, used_f, kCoarse * mean_square));
  // The coarse components sampled at M >= 4 per period of the highest (a
  // power of two, at least 16), phases 2 pi m / M. (At 2 per period the F
  // peak of H-34 spectra was missed by up to 1.3 % of the mean square; at 4
  // and 8 every one of 2091 hub-relative points is within the tail's 1e-5
  // of a search over 4096 phases.)
  std::size_t M = 16;
  while (M < 4 * coarse) M *= 2;
  if (w.cos_m.size() != M) {
    w.cos_m.resize(M);
    w.sin_m.resize(M);
    w.g_m.resize(M);
    for (std::size_t m = 0; m < M; ++m) {
      const double theta = 2.0 * std::numbers::pi * static_cast<double>(m) / static_cast<double>(M);
      w.cos_m[m] = std::cos(theta);
      w.sin_m[m] = std::sin(theta);
    }
  }
  const double h = 2.0 * std::numbers::pi / static_cast<double>(M);
  // Each weighting's two best samples refined with every component kept
  // (where two peaks are nearly equal the coarse samples may rank them
  // wrongly). S has its own: its peak is not where F's is (its components'
  // phases differ from F's by up to atan(1 / (n w tau_F)), and refining S
  // from F's peak missed S's by up to 1e-3 of the mean square).
  auto peak_of = [&](const double* b_re, const double* b_im, std::size_t used) {
    Sampled first, second;
    Candidates(b_re, b_im, std::min(coarse, used), w.cos_m, w.sin_m, w.g_m, h, first, second);
    double best = Refine(b_re, b_im, used, first.theta, h).value;
    if (second.value > -std::numeric_limits<double>::infinity())
      best = std::max(best, Refine(b_re, b_im, used, second.theta, h).value);
    return std::max(0.0, best);
  };
  peak.fast = peak_of(bf_re, bf_im, used_f);
  if (used_s > 0) peak.slow = peak_of(bs_re, bs_im, used_s);
  return peak;
}

}  // namespace heron
