#include "heron/levels/exposure.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "heron/base/units.hpp"

namespace heron {
namespace {

// 10 lg(x / p0^2), p0 = 20 uPa; -infinity for no energy.
double LevelDb(double x) {
  const double p0 = kReferencePressurePa;
  return x > 0.0 ? 10.0 * std::log10(x / (p0 * p0)) : -std::numeric_limits<double>::infinity();
}

}  // namespace

Exposure ComputeExposure(std::span<const ExposureSample> history, std::vector<double>& s_history) {
  s_history.resize(history.size());
  double energy_a = 0.0, energy_z = 0.0;  // Pa^2 s
  double y_s = 0.0, y_f = 0.0, max_s = 0.0, max_f = 0.0;
  Exposure e;
  for (std::size_t n = 0; n < history.size(); ++n) {
    const ExposureSample& h = history[n];
    energy_a += h.ms_a * h.dt;
    energy_z += h.ms_z * h.dt;
    y_s = TimeWeightingStep(y_s, h.ms_a, std::exp(-h.dt / kTauSlow));
    y_f = TimeWeightingStep(y_f, h.ms_a, std::exp(-h.dt / kTauFast));
    s_history[n] = y_s;
    if (y_s > max_s) {
      max_s = y_s;
      e.t_lasmax_s = h.t_end;
    }
    if (y_f > max_f) max_f = y_f;
  }
  // SEL = 10 lg( int p^2 dt / (p0^2 1 s) ).
  e.sel_a_db = LevelDb(energy_a);
  e.sel_z_db = LevelDb(energy_z);
  e.lasmax_db = LevelDb(max_s);
  e.lafmax_db = LevelDb(max_f);
  // Within a step y_S moves monotonically from y_{n-1} toward the held mean
  // square m: y(s) = m + (y_{n-1} - m) e^{-s/tau}, so its maximum is at a
  // step's end and the part of a step within 10 dB ends or starts where
  // y(s) = y_max / 10, s = tau ln((y_{n-1} - m) / (y_max / 10 - m)).
  const double threshold = 0.1 * max_s;
  double previous = 0.0;
  for (std::size_t n = 0; n < history.size() && max_s > 0.0; ++n) {
    const double y = s_history[n], m = history[n].ms_a, dt = history[n].dt;
    const bool start_in = previous >= threshold, end_in = y >= threshold;
    if (start_in && end_in) {
      e.duration_10db_s += dt;
    } else if (start_in != end_in) {
      const double s = std::clamp(kTauSlow * std::log((previous - m) / (threshold - m)), 0.0, dt);
      e.duration_10db_s += end_in ? dt - s : s;
    }
    previous = y;
  }
  return e;
}

}  // namespace heron
