#include "heron/acoustics/reflection.hpp"

#include <cmath>

// libcerf's Faddeeva function by real and imaginary parts; its header
// declares C99 complex functions too, which ISO C++ does not parse.
extern "C" double re_w_of_z(double x, double y);
extern "C" double im_w_of_z(double x, double y);

namespace heron {

std::complex<double> DelanyBazleyAdmittance(double f, double sigma) {
  const double x = f / sigma;
  const std::complex<double> z(1.0 + 9.08 * std::pow(x, -0.75), 11.9 * std::pow(x, -0.73));
  return 1.0 / z;
}

std::complex<double> MikiAdmittance(double f, double sigma) {
  const double power = std::pow(f / sigma, -0.632);
  const std::complex<double> z(1.0 + 5.50 * power, 8.43 * power);
  return 1.0 / z;
}

std::complex<double> GroundAdmittance(ImpedanceModel model, double f, double sigma) {
  return model == ImpedanceModel::kMiki ? MikiAdmittance(f, sigma) : DelanyBazleyAdmittance(f, sigma);
}

std::complex<double> SphericalReflectionCoefficient(double k, double r2, double cos_theta,
                                                    std::complex<double> beta) {
  using namespace std::complex_literals;
  const std::complex<double> rp = (cos_theta - beta) / (cos_theta + beta);
  const std::complex<double> w = std::sqrt(1i * k * r2 / (2.0 * (1.0 + beta * cos_theta))) * (cos_theta + beta);
  const std::complex<double> faddeeva(re_w_of_z(w.real(), w.imag()), im_w_of_z(w.real(), w.imag()));
  const std::complex<double> f = 1.0 + 1i * std::sqrt(M_PI) * w * faddeeva;
  return rp + (1.0 - rp) * f;
}

}  // namespace heron
