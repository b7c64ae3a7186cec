// Reflection of a spherical wave at a locally reacting ground.
#pragma once

#include <complex>

namespace heron {

// Delany and Bazley (1970): the normalised admittance beta = rho0 c / Z of a
// porous ground of flow resistivity sigma (kPa s/m^2) at f (Hz), time
// convention e^{-i omega t}: Z / (rho0 c) = 1 + 9.08 X^-0.75 + i 11.9 X^-0.73,
// X = f / sigma.
std::complex<double> DelanyBazleyAdmittance(double frequency_hz, double flow_resistivity_kpa_s_m2);

// Chien and Soroka (1975): the spherical-wave reflection coefficient
// Q = R_p + (1 - R_p) F(w) of an image path of length r2 (m) arriving at
// cos(theta) = (h_s + h_r) / r2 from the normal, wavenumber k (1/m), for a
// ground of admittance beta (time convention e^{-i omega t}); F(w) = 1 + i
// sqrt(pi) w W(w) with W the Faddeeva function (libcerf).
std::complex<double> SphericalReflectionCoefficient(double wavenumber, double r2, double cos_theta,
                                                    std::complex<double> beta);

}  // namespace heron
