#include "source/rotor_thrust.hpp"

#include <cmath>

#include "heron/base/units.hpp"

namespace heron {

double MeanVerticalThrust(const Rotor& rotor) {
  // The azimuth mean by equally spaced samples: exact for the loads times a
  // trigonometric polynomial of degree below kSamples - K; cos beta's terms
  // beyond that fall off as beta^n / n! (a few degrees of flap).
  constexpr int kSamples = 720;
  double sum = 0.0;
  for (int m = 0; m < kSamples; ++m) {
    const double psi = 2.0 * kPi * m / kSamples;
    double load = 0.0;
    for (const BladeStation& station : rotor.stations) load += station.F_N(psi);
    sum += load * std::cos(rotor.beta(psi));
  }
  return rotor.num_blades * sum / kSamples * std::cos(rotor.theta0) * std::cos(rotor.phi0);
}

}  // namespace heron
