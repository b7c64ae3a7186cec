// The thrust a rotor's blade loads add up to.
#pragma once

#include "heron/case/case.hpp"

namespace heron {

// The vertical component of the rotor's mean thrust, N: B times the azimuth
// mean of sum_n F_N,n(psi) cos beta(psi) (each station's load in the sense of
// lift, tilted by the flap angle), times cos theta0 cos phi0 for the shaft
// (at t = 0). In steady level flight it is the weight the rotor carries.
double MeanVerticalThrust(const Rotor& rotor);

}  // namespace heron
