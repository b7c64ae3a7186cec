// Reflection of a spherical wave at a locally reacting ground.
#pragma once

#include <complex>

#include "heron/case/atmosphere.hpp"

namespace heron {

// The normalised admittance beta = rho0 c / Z of a semi-infinite porous
// ground of flow resistivity sigma (kPa s/m^2) at f (Hz), its characteristic
// impedance Z standing for the surface impedance of a locally reacting
// ground; time convention e^{-i omega t} (a passive ground has Re Z > 0 and,
// in this convention, Im Z > 0). X = f / sigma, in Hz per kPa s/m^2.
//
// Delany and Bazley (1970), M. E. Delany and E. N. Bazley, "Acoustical
// properties of fibrous absorbent materials", Applied Acoustics 3, 105-116:
//   Z / (rho0 c) = 1 + 9.08 X^-0.75 + i 11.9 X^-0.73.
std::complex<double> DelanyBazleyAdmittance(double frequency_hz, double flow_resistivity_kpa_s_m2);

// Miki (1990), Y. Miki, "Acoustical properties of porous materials -
// Modifications of Delany-Bazley models", J. Acoust. Soc. Jpn. (E) 11(1),
// 19-24, refitted to Delany and Bazley's data with one exponent:
//   Z / (rho0 c) = 1 + 5.50 X^-0.632 + i 8.43 X^-0.632.
// Miki writes 1 + 0.0699 (f/sigma)^-0.632 - j 0.107 (f/sigma)^-0.632 with
// sigma in Pa s/m^2 and e^{+j omega t}: 0.0699 and 0.107 times
// 1000^0.632 = 78.7 are 5.50 and 8.43, and e^{-i omega t} turns -j into +i.
std::complex<double> MikiAdmittance(double frequency_hz, double flow_resistivity_kpa_s_m2);

// The admittance of `model` (one of the two above).
std::complex<double> GroundAdmittance(ImpedanceModel model, double frequency_hz, double flow_resistivity_kpa_s_m2);

// Chien and Soroka (1975): the spherical-wave reflection coefficient
// Q = R_p + (1 - R_p) F(w) of an image path of length r2 (m) arriving at
// cos(theta) = (h_s + h_r) / r2 from the normal, wavenumber k (1/m), for a
// ground of admittance beta (time convention e^{-i omega t}); F(w) = 1 + i
// sqrt(pi) w W(w) with W the Faddeeva function (libcerf).
std::complex<double> SphericalReflectionCoefficient(double wavenumber, double r2, double cos_theta,
                                                    std::complex<double> beta);

}  // namespace heron
