// A rotor's broadband self-noise far from it: the prepared sum
// (rotor_broadband.hpp) tabulated once over the directions of emission,
// then read at many observers by interpolation.
//
// The mean square of an incoherent energy sum at a fixed observer far from
// the rotor depends on the direction n from the hub at emission to the
// observer (the elements' directivities, their Doppler factors 1 - M_r and
// the window's weights are functions of n alone there) and falls as 1 /
// r_e^2 with the emission distance r_e, to first order in R / r_e: the
// louder side of the disk (the advancing blade's) puts the sound's centre
// off the hub, so that ln(r_e^2 p^2) = A(n) + B(n) / r_e + O((R / r_e)^2)
// (B about 44 dB m, 0.5 dB at 10 R, for the H-34-sized rotor of the tests).
// PrepareBroadbandFarField evaluates RotorBroadbandAtObserver, free field,
// at observers placed at two emission distances along each direction of a
// grid in polar angle theta (from the downward vertical -z of the fixed
// axes) and azimuth phi (from +x toward +y): A from 100 R (blade 1's sum
// times the blade count), B from 10 R (every blade) on every fourth node;
// per direction and band ln(r^2 p^2) summed over the mechanisms.
// BroadbandFarFieldBands then finds, per observer, the hub's emission
// point (RetardHub), r_e and n, interpolates both bilinearly in (theta,
// phi), and divides by r_e^2 with the band's absorption over r_e, for the
// direct path and over a ground for the image path (|Q|^2 of the band), an
// energy sum (rotor_broadband.hpp).
//
// Where it holds (tests/physics/broadband_far_field_test.cpp): more than 10
// degrees from the horizontal, within 0.35 dB per band of the direct sum at
// 11 R and 0.25 dB from 15 R out. Nearer the horizontal the sum has a narrow
// minimum about the disk's plane (D_h vanishes in each element's own plane),
// which a 2.5 degree polar step there does not resolve: on a ground map of
// the H-34 the table read 0.58 dB off the direct sum in the bands' sum 3-5
// degrees from the horizontal and 2.5 dB below 3; with plane_step 1.25
// degrees 0.10 dB from 5 degrees out, 0.21 at 3-5, and still 1 to 6 dB
// below 3; with 0.625 degrees within 5 of the horizontal (plane_fine_step,
// the default) 0.12 at 3-5 from 20 R out (docs/BROADBAND.md, "In snapshot
// maps"). A flyover's exposures, integrated over the pass, are less
// sensitive: with the default steps its SEL_A within 0.1 dB of the direct
// sum at every elevation (docs/BROADBAND.md, "In flyovers"). The minimum
// itself, 0.5-1 degree wide and up to 10 dB deep within 2 degrees of the
// plane, no step tried resolves. An observer
// nearer than `near_radii` R on either path, or outside the tabulated
// polar range, is summed directly (ReceivedRotorBroadband), so the result
// is the direct sum's there; so is one seen within `plane_direct` of the
// horizontal on either path, where that is asked, or within
// plane_fine_band nearer than plane_fine_near_radii R (snapshot maps: 3
// degrees, and within 5 degrees nearer than 20 R, with plane_step 1.25 and
// plane_fine_step 0.625).
//
// Flyovers tabulate the sum over the mechanisms; snapshot runs write each
// mechanism's bands (docs/OUTPUT-FORMAT.md) and tabulate each mechanism
// (`per_mechanism`: six times the table, the same directions and sums).
#pragma once

#include <array>
#include <cstdint>
#include <span>
#include <vector>

#include "heron/acoustics/rotor_broadband.hpp"

namespace heron {

struct BroadbandFarFieldOptions {
  double polar_step = 5.0 * 3.14159265358979323846 / 180.0;    // rad
  double azimuth_step = 5.0 * 3.14159265358979323846 / 180.0;  // rad (rounded to divide 2 pi)
  // Within plane_band of the horizontal the polar step is plane_step: the
  // elements' directivity D_h vanishes in their own plane (sin^2 Phi_e), so
  // the rotor's sum has a narrow minimum near its disk's plane.
  double plane_step = 2.5 * 3.14159265358979323846 / 180.0;   // rad
  double plane_band = 15.0 * 3.14159265358979323846 / 180.0;  // rad
  // Within plane_fine_band (< plane_band; 0: none) of the horizontal the
  // polar step is plane_fine_step, the minimum's flanks being steeper
  // there (2.5 degrees left a flyover map's SEL_A 0.4-0.6 dB and EPNL up to
  // 0.9 dB off the direct sum where receivers see the hub within 6 degrees
  // of the horizontal; 0.625 within 5 degrees, 0.1 and 0.17:
  // docs/BROADBAND.md), and observers seen there on either path nearer
  // than plane_fine_near_radii R are summed directly (the two distances'
  // 1 / r term resolves the minimum's shift with distance less well near
  // the rotor).
  double plane_fine_band = 5.0 * 3.14159265358979323846 / 180.0;    // rad
  double plane_fine_step = 0.625 * 3.14159265358979323846 / 180.0;  // rad
  double plane_fine_near_radii = 0.0;  // r_e / R
  // The polar range tabulated, [0, polar_max] rad from the downward
  // vertical: pi / 2 where every observer is at or below the hub, pi for
  // every direction.
  double polar_max = 3.14159265358979323846;
  double reference_radii = 100.0;  // r_ref / R
  double inner_radii = 10.0;       // r_in / R, the second distance
  double near_radii = 10.0;        // r_e / R below which the sum is direct
  // The sources summed at each distance (RotorBroadbandAtObserver's subset):
  // at the reference distance blade 1's times the blade count; at the inner
  // distance every blade (the blades' sums differ there by their positions,
  // the first-order term in R / r the two distances resolve).
  BroadbandSubset far_subset{true};
  BroadbandSubset inner_subset{false};
  // The inner distance's correction on every inner_stride-th node in polar
  // angle and azimuth (the 1 / r term varies slowly with direction: with
  // every fourth node the far-field test's largest deviation per band from
  // the direct sum stays under 0.2 dB from 11 R, 0.18 with every other, and
  // a flyover map's levels move by 0.002 dB at most; every sixth node reads
  // 0.4-0.7 dB off at 11-15 R: docs/BROADBAND.md, "In flyovers").
  int inner_stride = 4;
  // Each mechanism's bands tabulated and read (out: mechanism x bands, as
  // ReceivedRotorBroadband's), not their sum (out: bands).
  bool per_mechanism = false;
  // Observers seen within this angle (rad) of the horizontal on either path
  // are summed directly (0: none).
  double plane_direct = 0.0;
  // PrepareBroadbandFarField lays the table out and fills no node;
  // FillBroadbandFarField then fills the nodes given observers read.
  bool on_demand = false;
};

struct BroadbandFarField {
  const RotorBroadband* table = nullptr;  // kept by pointer: it outlives the far field
  double reference_distance = 0.0;        // m
  double inner_distance = 0.0;            // m
  double near_distance = 0.0;             // m
  double plane_direct = 0.0;               // rad
  double plane_fine_band = 0.0;            // rad
  double plane_fine_near_distance = 0.0;   // m
  int channels = 1;                       // 1 (the mechanisms' sum) or kSelfNoiseMechanisms
  std::array<bool, kSelfNoiseMechanisms> silent{};  // per channel: the mechanism is off (reads 0)
  int polar_nodes = 0, azimuth_nodes = 0;
  std::vector<double> polar;  // the polar nodes, rad, ascending from 0 to polar_max
  double azimuth_step = 0.0, polar_max = 0.0;  // rad
  // [((i * azimuth_nodes + k) * channels + m) * bands + b]: ln(r^2 p^2 /
  // (1 m^2 Pa^2)) at theta_i = polar[i], phi_k = k azimuth_step and r =
  // reference_distance, of mechanism m (or summed over the mechanisms).
  std::vector<double> log_r2_ms;
  // The inner distance's grid (a subset of the nodes) and per node and band
  // ln(r^2 p^2) there less the reference distance's.
  std::vector<double> inner_polar;
  int inner_azimuth_nodes = 0;
  double inner_azimuth_step = 0.0;
  std::vector<double> inner_correction;
  // The inner grid's rows among the polar nodes, and its azimuth stride in
  // the reference grid's nodes.
  std::vector<int> inner_rows;
  int inner_azimuth_stride = 1;
  // The sources summed at each distance (BroadbandFarFieldOptions').
  BroadbandSubset far_subset{true}, inner_subset{false};
  // Per node (log_r2_ms's and inner_correction's): 1 where filled.
  std::vector<std::uint8_t> far_filled, inner_filled;
  int Bands() const { return table->bands; }
  std::size_t Values() const { return static_cast<std::size_t>(channels) * static_cast<std::size_t>(table->bands); }
};

// Throws std::invalid_argument for non-positive steps or distances. The
// directions are evaluated in parallel, each into its own slots
// (independent of the thread count).
BroadbandFarField PrepareBroadbandFarField(const RotorBroadband& table, const BroadbandFarFieldOptions& options = {});

// Fills the nodes of `far` that BroadbandFarFieldBands reads for these
// observers (through `paths`, each observer's image in the plane z =
// image_plane_z[j], or image_plane_z[0] for all) and that are not filled
// yet: the same values a table filled whole holds, so every observer read
// gets the same bits either way. Returns the direct sums that took
// (BroadbandFarFieldCost's unit). The observers' geometry in parallel, then
// the nodes; not to be called while the table is being read.
double FillBroadbandFarField(BroadbandFarField& far, const BroadbandPropagation& paths, std::span<const Vec3> observers,
                             std::span<const double> image_plane_z);

// What PrepareBroadbandFarField costs, in direct sums at one observer
// (RotorBroadbandAtObserver of every blade): the directions it evaluates
// at each distance, a one-blade subset's counted 1 / blades. A run with
// fewer observers read from the table (BroadbandFarFieldReads) than this
// sums them directly.
double BroadbandFarFieldCost(const RotorBroadband& table, const BroadbandFarFieldOptions& options = {});

// Whether a table with `options` reads `observer` (else BroadbandFarFieldBands
// sums it directly), without building the table.
bool BroadbandFarFieldReads(const RotorBroadband& table, const BroadbandFarFieldOptions& options,
                            const BroadbandPropagation& paths, const Vec3& observer, double image_plane_z);

// The received mean square per band (Pa^2, out.size() == Values(): summed
// over the mechanisms, or per mechanism [m * bands + b]), through `paths` (the air; over a ground the image
// in the plane z = image_plane_z), overwritten. True when read from the
// table, false when summed directly (near the rotor, outside the polar
// range or within plane_direct of the horizontal). Throws
// std::logic_error where a node it reads is not filled
// (FillBroadbandFarField).
bool BroadbandFarFieldBands(const BroadbandFarField& far, const BroadbandPropagation& paths, const Vec3& observer,
                            double image_plane_z, RotorBroadbandScratch& scratch, std::span<double> out);

}  // namespace heron
