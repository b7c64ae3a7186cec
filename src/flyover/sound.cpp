// The flyover's sound at one observer from its history (heron/flyover/sound.hpp).

#include "heron/flyover/sound.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include "heron/base/units.hpp"
#include "heron/levels/mean_square.hpp"
#include "base/parallel_for.hpp"

namespace heron {
namespace {

// Slopes of the monotone piecewise cubic Hermite interpolant through
// (x_i, y_i) (Fritsch and Carlson 1980; the weighted harmonic mean of the
// neighbouring secants of Fritsch and Butland, zero at a local extremum;
// the end slopes are the end secants, within the monotonicity region).
std::vector<double> MonotoneSlopes(const std::vector<double>& x, const std::vector<double>& y) {
  const std::size_t n = x.size();
  std::vector<double> m(n, 0.0);
  if (n < 2) return m;
  std::vector<double> h(n - 1), d(n - 1);
  for (std::size_t i = 0; i + 1 < n; ++i) {
    h[i] = x[i + 1] - x[i];
    d[i] = (y[i + 1] - y[i]) / h[i];
  }
  m[0] = d[0];
  m[n - 1] = d[n - 2];
  for (std::size_t i = 1; i + 1 < n; ++i) {
    if (d[i - 1] * d[i] <= 0.0) continue;
    const double w1 = 2.0 * h[i] + h[i - 1], w2 = h[i] + 2.0 * h[i - 1];
    m[i] = (w1 + w2) / (w1 / d[i - 1] + w2 / d[i]);
  }
  return m;
}

// The cubic Hermite on [x_i, x_i + h] at u = (x - x_i) / h, and its
// integral from x_i (the antiderivatives of the basis functions h00, h10,
// h01, h11 in u, times h).
double Hermite(double y0, double y1, double m0, double m1, double h, double u) {
  const double u2 = u * u, u3 = u2 * u;
  return (2 * u3 - 3 * u2 + 1) * y0 + (u3 - 2 * u2 + u) * h * m0 + (-2 * u3 + 3 * u2) * y1 + (u3 - u2) * h * m1;
}
double HermiteIntegral(double y0, double y1, double m0, double m1, double h, double u) {
  const double u2 = u * u, u3 = u2 * u, u4 = u3 * u;
  return h * ((0.5 * u4 - u3 + u) * y0 + (0.25 * u4 - 2.0 / 3.0 * u3 + 0.5 * u2) * h * m0 +
              (-0.5 * u4 + u3) * y1 + (0.25 * u4 - u3 / 3.0) * h * m1);
}

// One harmonic of one source over the knots: the mean square and received
// frequency interpolated, the phase integrated.
struct Channel {
  std::vector<double> ms, ms_slope, f, f_slope, phase;  // phase: Phi at the knots, rad
};

}  // namespace

FlyoverSound SynthesiseFlyover(const ObserverHistory& history, double sample_rate_hz) {
  FlyoverSound sound;
  sound.sample_rate_hz = sample_rate_hz;
  const std::vector<HistoryStep>& steps = history.steps;
  if (steps.empty()) return sound;
  const std::size_t I = steps.size();
  // Knots at the centres of the held intervals.
  std::vector<double> x(I);
  std::size_t loudest = 0;
  for (std::size_t i = 0; i < I; ++i) {
    x[i] = steps[i].sample.t_end - 0.5 * steps[i].sample.dt;
    if (i > 0 && !(x[i] > x[i - 1])) throw std::logic_error("SynthesiseFlyover: steps out of time order");
    if (steps[i].sample.ms_a > steps[loudest].sample.ms_a) loudest = i;
  }
  const double two_pi = 2.0 * std::numbers::pi;
  const double nyquist = 0.5 * sample_rate_hz;
  const std::size_t C = history.sources.size() * static_cast<std::size_t>(history.harmonics);
  std::vector<Channel> channels;
  std::vector<double> theta;
  for (std::size_t c = 0; c < C; ++c) {
    Channel ch;
    ch.ms.resize(I);
    ch.f.resize(I);
    double f_max = 0.0, ms_max = 0.0;
    for (std::size_t i = 0; i < I; ++i) {
      const double L = steps[i].spl_db[c];
      ch.ms[i] = MeanSquareFromLevel(L);
      ch.f[i] = steps[i].frequency_hz[c];
      f_max = std::max(f_max, ch.f[i]);
      ms_max = std::max(ms_max, ch.ms[i]);
    }
    if (ms_max == 0.0) continue;
    if (f_max >= nyquist) {
      ++sound.dropped_harmonics;
      continue;
    }
    ch.ms_slope = MonotoneSlopes(x, ch.ms);
    ch.f_slope = MonotoneSlopes(x, ch.f);
    ch.phase.assign(I, 0.0);
    for (std::size_t i = 0; i + 1 < I; ++i) {
      ch.phase[i + 1] =
          ch.phase[i] + two_pi * HermiteIntegral(ch.f[i], ch.f[i + 1], ch.f_slope[i], ch.f_slope[i + 1], x[i + 1] - x[i], 1.0);
    }
    const double at_peak = ch.phase[loudest];
    for (double& phi : ch.phase) phi -= at_peak;
    theta.push_back(steps[loudest].phase_rad[c]);
    channels.push_back(std::move(ch));
  }

  sound.t_start_s = steps.front().sample.t_end - steps.front().sample.dt;
  const double t_stop = steps.back().sample.t_end;
  const std::size_t N = static_cast<std::size_t>(std::ceil((t_stop - sound.t_start_s) * sample_rate_hz));
  sound.pressure_pa.assign(N, 0.0);
  // Blocks of samples in parallel: each sample's value is the same sum in
  // the same channel order whatever the threads.
  ParallelFor(N, 8192, [&](const IndexRange& r) {
    for (std::size_t c = 0; c < channels.size(); ++c) {
      const Channel& ch = channels[c];
      // The interval [x_i, x_{i+1}) holding the block's first sample.
      const double t_first = sound.t_start_s + static_cast<double>(r.begin()) / sample_rate_hz;
      std::size_t i = static_cast<std::size_t>(std::upper_bound(x.begin(), x.end(), t_first) - x.begin());
      i = i == 0 ? 0 : std::min(i - 1, I - 1);
      for (std::size_t n = r.begin(); n != r.end(); ++n) {
        const double t = sound.t_start_s + static_cast<double>(n) / sample_rate_hz;
        double ms, phi;
        if (t <= x[0] || I == 1) {
          ms = ch.ms[0];
          phi = ch.phase[0] + two_pi * ch.f[0] * (t - x[0]);
        } else if (t >= x[I - 1]) {
          ms = ch.ms[I - 1];
          phi = ch.phase[I - 1] + two_pi * ch.f[I - 1] * (t - x[I - 1]);
        } else {
          while (t >= x[i + 1]) ++i;
          const double h = x[i + 1] - x[i], u = (t - x[i]) / h;
          ms = std::max(0.0, Hermite(ch.ms[i], ch.ms[i + 1], ch.ms_slope[i], ch.ms_slope[i + 1], h, u));
          phi = ch.phase[i] + two_pi * HermiteIntegral(ch.f[i], ch.f[i + 1], ch.f_slope[i], ch.f_slope[i + 1], h, u);
        }
        // Peak amplitude sqrt(2) x rms.
        sound.pressure_pa[n] += std::sqrt(2.0 * ms) * std::cos(phi - theta[c]);
      }
    }
  });
  const double duration = static_cast<double>(N) / sample_rate_hz;
  if (duration > 2.0 * kWavFadeS) {
    const std::size_t F = static_cast<std::size_t>(kWavFadeS * sample_rate_hz);
    for (std::size_t n = 0; n < F; ++n) {
      const double w = 0.5 * (1.0 - std::cos(std::numbers::pi * static_cast<double>(n) / static_cast<double>(F)));
      sound.pressure_pa[n] *= w;
      sound.pressure_pa[N - 1 - n] *= w;
    }
  }
  for (double p : sound.pressure_pa) sound.peak_pa = std::max(sound.peak_pa, std::abs(p));
  return sound;
}

}  // namespace heron
