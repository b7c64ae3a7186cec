#include <cmath>

#include "heron/case/case.hpp"
#include "heron/base/units.hpp"

namespace heron {

double AzimuthSeries::operator()(double psi) const {
  double f, df, ddf;
  Evaluate(psi, f, df, ddf);
  return f;
}

void AzimuthSeries::Evaluate(double psi, double& f, double& df, double& ddf) const {
  f = cos[0];
  df = 0.0;
  ddf = 0.0;
  const int K = NumHarmonics();
  for (int k = 1; k <= K; ++k) {
    const double c = std::cos(k * psi), s = std::sin(k * psi);
    const double a = cos[k], b = sin[k];
    f += a * c + b * s;
    df += k * (b * c - a * s);
    ddf -= static_cast<double>(k) * k * (a * c + b * s);
  }
}

AzimuthSeries AzimuthSeries::Scaled(double factor) const {
  AzimuthSeries out = *this;
  for (auto& v : out.cos) v *= factor;
  for (auto& v : out.sin) v *= factor;
  return out;
}

AzimuthSeries AzimuthSeries::Constant(double value) {
  AzimuthSeries s;
  s.cos = {value};
  s.sin = {0.0};
  return s;
}

void FourierSums(std::span<const double> samples, int k, double& c, double& d) {
  const int M = static_cast<int>(samples.size());
  c = 0.0;
  d = 0.0;
  for (int m = 0; m < M; ++m) {
    const double arg = 2.0 * kPi * static_cast<double>((static_cast<long>(k) * m) % M) / M;
    c += samples[m] * std::cos(arg);
    d += samples[m] * std::sin(arg);
  }
}

AzimuthSeries AzimuthSeries::FromSamples(std::span<const double> samples) {
  const int M = static_cast<int>(samples.size());
  AzimuthSeries s;
  if (M == 0) return s;
  const int K = M / 2;
  s.cos.assign(K + 1, 0.0);
  s.sin.assign(K + 1, 0.0);
  for (int k = 0; k <= K; ++k) {
    double c = 0.0, d = 0.0;
    FourierSums(samples, k, c, d);
    const bool edge = (k == 0) || (2 * k == M);
    s.cos[k] = (edge ? 1.0 : 2.0) * c / M;
    s.sin[k] = (edge ? 0.0 : 2.0 * d / M);
  }
  return s;
}

}  // namespace heron
