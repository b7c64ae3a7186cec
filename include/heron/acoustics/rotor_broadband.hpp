// Broadband self-noise of a rotor at many observers: the rotor sum of
// rotor_self_noise.hpp with its observer-independent work done once.
//
// PrepareRotorBroadband finds, once per rotor state, every (element, blade,
// azimuth step) source's emission frame (position, velocity, section axes,
// Mach number) and every (element, step) section's spectrum for unit
// directivity at 1 m, per mechanism, tabulated at the band centres times
// each of a ladder of Doppler factors 10^(k h), h = (band spacing) /
// points_per_band, over the factors the rotor's sources can have
// (1 - M_r for |M_r| up to the fastest element's Mach number). Rung r + n
// of band i is rung r of band i + 1 (n = points_per_band): each row holds
// its spectrum once on the grid h apart, about 5.6 times fewer values than
// rungs x bands for the one-third-octave bands. The table is read-only:
// threads share it.
//
// RotorBroadbandAtObserver is then, per source, the line to the observer
// (distance, D_h, D_l, M_r), the emission revolution (the same centring on
// the hub's emission time as RotorSelfNoiseAtObserver, by a whole number of
// periods: the hub's translation; rotors with attitude rates are not
// periodic and compute their frames per observer), and per mechanism row a
// linear interpolation between two ladder rungs for all bands (contiguous
// arrays, no allocation).
//
// The interpolation is linear in mean square between rungs h apart in log10
// f; with the default 8 points per one-third-octave band (h = 0.0125
// decade) it departs from the exact shapes by (a h)^2 / 8 for a spectrum
// of slope a (nepers per decade): 0.004 dB at 30 dB per decade, 0.05 dB at
// 100; at most 0.06 dB in tests/physics/bpm_rotor_fast_test.cpp (LBL-VS's
// peak). points_per_band = 0 keeps
// the exact shapes (RotorSelfNoiseAtObserver's arithmetic, to rounding;
// slow).
#pragma once

#include <cmath>
#include <complex>
#include <cstdint>
#include <optional>
#include <span>
#include <vector>

#include "heron/acoustics/rotor_self_noise.hpp"
#include "heron/case/atmosphere.hpp"

namespace heron {

// One blade element's emission state at a source time: position y and
// velocity v in the fixed axes; the section frame x (the flow over the
// section), s (the span), z = x cross s; the Mach number of its speed
// normal to the span. valid: the element moves through the air.
struct ElementFrame {
  double y[3] = {0, 0, 0};
  double v[3] = {0, 0, 0};
  double x[3] = {0, 0, 0}, s[3] = {0, 0, 0}, z[3] = {0, 0, 0};
  double mach = 0.0;
  bool valid = false;
};

struct RotorBroadband {
  const Rotor* rotor = nullptr;  // kept by pointer: the case outlives the table
  double c0 = 0.0;
  double convection_ratio = 0.8;
  bool doppler = true;
  bool periodic = true;  // no attitude rates: sources repeat with the hub's translation
  int elements = 0, azimuths = 0, blades = 0, bands = 0;
  std::vector<double> log_band;  // log10 of the band centres
  double period = 0.0;           // 2 pi / Omega, s
  // Per source s = (e * blades + b) * azimuths + m: the raw source time
  // (2 pi m / A - psi_b) / Omega and the element's frame at it.
  std::vector<double> tau;
  std::vector<ElementFrame> frame;
  // Per source, with step_mean_directivity (periodic rotors): the element's
  // position, span axis and section normal at the step's ends,
  // tau -+ (period / azimuths) / 2.
  struct StepEndAxes {
    double y_first[3], s_first[3], z_first[3], y_last[3], s_last[3], z_last[3];
  };
  bool step_mean_directivity = true;
  std::vector<StepEndAxes> step_ends;
  std::vector<double> radius;  // per element, m
  std::vector<double> psi;     // per blade, rad
  // Per (e, m): rows [row_begin[e * A + m], row_begin[e * A + m + 1]).
  std::vector<std::uint32_t> row_begin;
  struct Row {
    int mechanism = 0;
    bool low = false;  // the stalled separation: D_l, not D_h
    std::size_t offset = 0;
  };
  std::vector<Row> rows;
  // Interpolated: per row the spectrum (float, Pa^2 at 1 m) on the grid
  // log10 f = log_band[0] + rung_first + k h, k = j points_per_band + p
  // stored at p phase_length + j (rung r of band i is node k = i
  // points_per_band + r); exact: one SelfNoisePrepared per (e, m).
  int points_per_band = 8;
  double rung_step = 0.0;   // h, decades
  double rung_first = 0.0;  // log10 of the lowest Doppler factor
  int rungs = 0;
  int phase_length = 0;
  std::vector<float> table;
  std::vector<SelfNoisePrepared> exact;
  bool mechanisms[kSelfNoiseMechanisms] = {};
};

// band_hz: centres equally spaced in log10 f (one-third-octave bands), at
// least two. Throws std::invalid_argument as RotorSelfNoiseAtObserver, and
// for unequal spacing or a negative points_per_band.
RotorBroadband PrepareRotorBroadband(const Rotor& rotor, const BladeAerodynamics& aero, double c0, double nu,
                                     std::span<const double> band_hz, const RotorSelfNoiseOptions& options,
                                     int points_per_band = 8);

// Per worker: sized once by the first call.
struct RotorBroadbandScratch {
  std::vector<double> amp_h, amp_l, frac;
  std::vector<int> rung;
  std::vector<double> image;
  std::vector<double> mechanisms;  // kSelfNoiseMechanisms x bands (the far field's direct fallback)
};

// A part of the sources that stands for the whole far from the rotor (the
// far-field table's, heron/acoustics/broadband_far_field.hpp): one_blade,
// blade 1's sum times the blade count (the blades are identical and repeat
// blade 1's states a fraction of a period later). (Every other azimuth step
// instead of all was tried for the table too: 1-1.7 dB off the full sum on
// a rotor of 36 steps, so the revolution average keeps every step.)
struct BroadbandSubset {
  bool one_blade = false;
};

// out[mechanism * bands + band] = the mean square received (Pa^2), as
// RotorSelfNoiseAtObserver's, overwritten.
void RotorBroadbandAtObserver(const RotorBroadband& table, const Vec3& observer, RotorBroadbandScratch& scratch,
                              std::span<double> out, const BroadbandSubset& subset = {});

// The propagation of a table's bands through the case's air and over its
// ground, prepared once (per band at its centre frequency, as the tonal
// harmonics' propagation per harmonic): the ISO 9613-1 absorption as an
// energy attenuation per metre, and the ground's admittance.
struct BroadbandPropagation {
  std::optional<Ground> ground;       // none: free field
  std::vector<double> frequency_hz;   // per band
  std::vector<double> attenuation;    // per band, 1/m: energy factor exp(-attenuation d); empty without air
  std::vector<std::complex<double>> admittance;  // per band; empty for a rigid ground or none
  double c0 = 0.0;
  // The energy factor of band i over d metres: 10^(-a d / 10), a the
  // ISO 9613-1 coefficient (dB/m) at the band centre; 1 without air.
  double Absorption(int i, double d) const { return attenuation.empty() ? 1.0 : std::exp(-attenuation[i] * d); }
  // |Q|^2 of band i on an image path of length d2 (m) arriving at
  // cos(theta) = (h_s + h_r) / d2 (Chien and Soroka; 1 for a rigid ground).
  double Reflection(int i, double d2, double cos_theta) const;
};
BroadbandPropagation PrepareBroadbandPropagation(const RotorBroadband& table, const std::optional<Air>& air,
                                                 const std::optional<Ground>& ground);

// The image observer of `observer` in the plane z = plane_z (m), and the
// cosine of its ray's incidence, (h_s + h_r) / d2, from the hub at emission
// `hub` (fixed axes, m) over the path's length d2 (m).
Vec3 ImageObserver(const Vec3& observer, double plane_z);
double ImageIncidenceCosine(const double hub[3], const Vec3& observer, double plane_z, double d2);

// The same as received through the case's air and over its ground, per band
// at its centre frequency (the tonal harmonics' propagation, per band):
// ISO 9613-1 absorption along the line from the hub at emission to the
// observer (air: none without), and over a ground plane the image
// observer's broadband (the same sum at the observer's mirror image in the
// plane z = image_plane_z: the ground's height, or on a flyover's sloped
// leg the ground as seen from the hub) times |Q|^2 of the band centre
// (Chien and Soroka's spherical-wave coefficient, 1 for rigid ground) with
// its own absorption, added in energy: an incoherent sum of the direct and
// the reflected paths (broadband noise in a one-third-octave band has no
// fixed phase between them; the coherent interference of low bands near the
// ground is not modelled).
void ReceivedRotorBroadband(const RotorBroadband& table, const BroadbandPropagation& paths, const Vec3& observer,
                            double image_plane_z, RotorBroadbandScratch& scratch, std::span<double> out);

}  // namespace heron
