// The air between the rotor and the listener: its absorption (the air and
// the ground themselves are the case's data, heron/case/atmosphere.hpp).
#pragma once

#include "heron/case/atmosphere.hpp"

namespace heron {

// ISO 9613-1:1993 pure-tone atmospheric absorption coefficient (eqs. 3-5 and
// annex B's saturation vapour pressure), dB per metre, at f (Hz).
double AbsorptionDbPerM(double frequency_hz, const Air& air);

}  // namespace heron
