// Broadband self-noise of a whole rotor at one observer: the section model of
// self_noise.hpp for every blade element, azimuth step and blade, at the
// element's emission position, summed in energy and averaged over the
// observer time one revolution of emission occupies.
//
// Formulation (Brooks and Burley, "Rotor Broadband Noise Prediction with
// Comparison to Model Data", AIAA 2001-2210; the same as AcousticAnalogies.jl's):
// - Each (element, blade, step m) is a compact source at the source time tau
//   when that blade is at the loads' azimuth psi_m = 2 pi m / azimuths, taken
//   in the revolution centred on the hub's emission time for reception at
//   t = 0 (RetardHub). Iterating over source time needs no retarded-time
//   solve: the signal emitted at tau from y(tau) arrives at tau + r / c0.
// - The section frame: x along the flow over the section (minus the element's
//   velocity through the air, less its spanwise part), y along the span (the
//   blade axis), z normal to both. Theta_e, Phi_e and r_e are those of the
//   line from the emission position to the observer.
// - Convective amplification is in the directivity: D_h's 1 / ((1 - M cos xi)
//   (1 - (M - M_c) cos xi)^2) and D_l's 1 / (1 - M cos xi)^4 (B&B eqs. 19-20,
//   RP-1218 B1-B2), with M the element's Mach number through the air. No
//   further (1 - M_r)^-2 factor is applied: that would count it twice.
// - Each step stands for the span of source time of its azimuth step, the
//   section's state held: D_h takes the mean of its fast factor sin^2 Phi_e
//   over that span (options.step_mean_directivity), the other factors the
//   step's centre.
// - Doppler (options.doppler): the energy received in the band centred at f
//   is the energy emitted in the band centred at f (1 - M_r) (a proportional
//   band maps onto a proportional band), and each emission step lasts
//   (1 - M_r) dtau at the observer, so the time average over the received
//   window is sum (1 - M_r) p^2 / sum (1 - M_r) per element and blade.
//   M_r = v . (x_obs - y) / (c0 |x_obs - y|) for an observer at rest.
//   Without it: no frequency shift and equal weights (BPM.jl's and the
//   report's wind-tunnel form).
#pragma once

#include <array>
#include <span>
#include <vector>

#include "heron/acoustics/self_noise.hpp"
#include "heron/base/vec3.hpp"
#include "heron/case/blade.hpp"
#include "heron/case/case.hpp"

namespace heron {

struct RotorSelfNoiseOptions {
  // One for every element, or one per element (index as BladeAerodynamics).
  std::vector<BoundaryLayer> boundary_layer{BoundaryLayer::kTripped};
  double te_thickness = 0.0;  // h, m; 0: no bluntness noise
  double te_angle = 0.0;      // Psi, rad
  BladeTip tip = BladeTip::kNone;  // the outermost element's tip; kNone: no tip noise
  double tip_alpha_factor = 1.0;   // alpha_tip' / alpha_tip (RP-1218 section 5.3)
  std::array<bool, kSelfNoiseMechanisms> mechanisms{true, true, true, true, true, true};
  bool doppler = true;
  double convection_ratio = 0.8;  // M_c / M
  // D_h's edge-on lobe averaged over each azimuth step (element_frame.hpp,
  // StepMeanSin2Phi); false: D_h at the step's centre, the midpoint rule,
  // which an observer within a few degrees of the elements' plane needs far
  // more azimuth steps for (docs/BROADBAND.md, "Near the disk's plane").
  bool step_mean_directivity = true;
};

// Per mechanism and band (index [mechanism * bands + band]), the mean square
// received at the observer, Pa^2, time-averaged over a revolution.
struct RotorSelfNoise {
  int bands = 0;
  std::vector<double> mean_square;
  double Band(SelfNoiseMechanism m, int band) const {
    return mean_square[static_cast<std::size_t>(static_cast<int>(m) * bands + band)];
  }
};

// aero: the blade's state per element and azimuth step (the loads stage's, or
// one built by hand); rotor: its kinematics (hub position and velocity at
// t = 0, attitude, flapping and lag series, sense of rotation); observer at
// rest in the fixed axes, m; c0 m/s; nu m^2/s; band_hz the band centres, Hz.
// Throws std::invalid_argument on arrays of the wrong size or a non-positive
// Omega, R, c0 or nu (the readers refuse those first).
RotorSelfNoise RotorSelfNoiseAtObserver(const Rotor& rotor, const BladeAerodynamics& aero,
                                        const Vec3& observer, double c0, double nu,
                                        std::span<const double> band_hz,
                                        const RotorSelfNoiseOptions& options);

}  // namespace heron
