// The far-field table of a rotor's broadband (PrepareBroadbandFarField,
// BroadbandFarFieldBands) against the direct prepared sum
// (ReceivedRotorBroadband, validated against RotorSelfNoiseAtObserver in
// bpm_rotor_fast_test.cpp) at observers in random directions around a
// four-bladed rotor of the H-34's size (R = 8.5 m, 12 elements x 36 steps) in
// 60 kt forward flight with every mechanism on: free field, and through air
// with absorption over a grass ground (the image path, |Q|^2 per band).
// - Bands within 60 dB of the strongest, directions more than 10 degrees
//   from the horizontal, the default table (5 degree steps, 2.5 degrees
//   within 15 of the horizontal, at 100 R; the 10 R correction on every
//   other node): within 0.35 dB at 11 R (found 0.32 free, 0.27 over grass)
//   and 0.25 dB from 15 R out (found at most 0.24, over grass at 15 R;
//   0.13 at 50 and 200 R). The residual is the bilinear interpolation of
//   ln(p^2) over the steps (the 10 R correction's coarser grid adds up to
//   0.15 dB at 11 R: 0.18 free with it on every node) and the rotor's size
//   beyond the two distances' 1 / r term ((R / r)^2).
// - Within 10 degrees of the horizontal no tolerance: the direct sum is
//   converged there (its step mean of D_h, broadband_step_mean_test.cpp),
//   but its narrow minimum about the disk's plane is not resolved by the
//   default table. Measured on this rotor at 11-200 R, free field: 4-10 dB
//   in some band, 1.5-2.1 dB in dB(A) 0-10 degrees from the horizontal and
//   4.7-6.3 dB(A) within 3 degrees (docs/BROADBAND.md, "In flyovers").
// - Nearer than 10 R, or outside the tabulated polar range, the direct sum
//   itself: equal to rounding (1e-12 relative).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include "heron/acoustics/broadband_far_field.hpp"
#include "heron/base/units.hpp"
#include "bpm_rotor_fixture.hpp"

namespace heron {
namespace {

using bpm_test::Fixture;
using bpm_test::MakeRotor;

Air TestAir() {
  return Air{288.15, 70.0, 101.325};
}

Ground Grass() {
  Ground g;
  g.height = 0.0;
  g.flow_resistivity_kpa_s_m2 = 200.0;
  return g;
}

// The largest |dB| between the table and the direct sum over bands within 60
// dB of the strongest, at observers at `distance` from the hub in random
// directions below it (polar angle from the downward vertical up to
// `polar_max`).
double LargestDeviationDb(const BroadbandFarField& far, const BroadbandPropagation& paths, double distance,
                          double polar_min, double polar_max, int count, unsigned seed) {
  const RotorBroadband& t = *far.table;
  const int nb = t.bands;
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  RotorBroadbandScratch w;
  std::vector<double> direct(kSelfNoiseMechanisms * static_cast<std::size_t>(nb)), table(nb);
  double worst = 0.0;
  int checked = 0;
  for (int c = 0; c < count; ++c) {
    const double theta = polar_min + (polar_max - polar_min) * u(rng), phi = 2.0 * kPi * u(rng);
    const Vec3 o{t.rotor->hub_position[0] + distance * std::sin(theta) * std::cos(phi),
                 t.rotor->hub_position[1] + distance * std::sin(theta) * std::sin(phi),
                 t.rotor->hub_position[2] - distance * std::cos(theta)};
    if (paths.ground && o[2] < paths.ground->height) continue;
    ++checked;
    const bool from_table = BroadbandFarFieldBands(far, paths, o, paths.ground ? paths.ground->height : 0.0, w, table);
    EXPECT_TRUE(from_table) << "observer " << o[0] << " " << o[1] << " " << o[2];
    ReceivedRotorBroadband(t, paths, o, paths.ground ? paths.ground->height : 0.0, w, direct);
    std::vector<double> sum(nb, 0.0);
    double peak = 0.0;
    for (int i = 0; i < nb; ++i) {
      for (int j = 0; j < kSelfNoiseMechanisms; ++j) sum[i] += direct[j * nb + i];
      peak = std::max(peak, sum[i]);
    }
    for (int i = 0; i < nb; ++i)
      if (sum[i] > 1e-6 * peak) {
        const double e = std::abs(10.0 * std::log10(table[i] / sum[i]));
        worst = std::max(worst, e);
      }
  }
  EXPECT_GT(checked, 0) << "no observer at " << distance << " m";
  return worst;
}

const RotorBroadband& Table() {
  static const Fixture x = MakeRotor();
  static const RotorBroadband t = PrepareRotorBroadband(x.rotor, x.aero, 340.0, 1.5e-5, bpm_test::Bands(), x.options);
  return t;
}

const BroadbandFarField& Far() {
  static const BroadbandFarField far = PrepareBroadbandFarField(Table());  // the default steps
  return far;
}

TEST(BroadbandFarField, TheTableAgreesWithTheDirectSumAwayFromTheDiskPlane) {
  const BroadbandPropagation free = PrepareBroadbandPropagation(Table(), std::nullopt, std::nullopt);
  const BroadbandPropagation grass = PrepareBroadbandPropagation(Table(), TestAir(), Grass());
  for (double radii : {11.0, 15.0, 20.0, 50.0, 200.0}) {
    const double r = radii * 8.5, limit = radii < 15.0 ? 0.35 : 0.25;
    EXPECT_LT(LargestDeviationDb(Far(), free, r, 0.0, 80.0 * kRadPerDeg, 40, 1), limit) << radii << " R, below";
    EXPECT_LT(LargestDeviationDb(Far(), free, r, 100.0 * kRadPerDeg, kPi, 40, 2), limit) << radii << " R, above";
    // Observers above the ground (the hub 150 m up): from the direction that
    // meets the ground at r to 80 degrees from the vertical.
    const double ground = std::acos(std::min(1.0, 150.0 / r));
    if (ground < 80.0 * kRadPerDeg) {
      EXPECT_LT(LargestDeviationDb(Far(), grass, r, ground, 80.0 * kRadPerDeg, 40, 3), limit) << radii << " R, grass";
    }
  }
}

// Nearer than 10 R, or where the table has no directions: the direct sum.
TEST(BroadbandFarField, NearTheRotorOrOutsideTheTableTheSumIsDirect) {
  const RotorBroadband& t = Table();
  const int nb = t.bands;
  const BroadbandPropagation grass = PrepareBroadbandPropagation(t, TestAir(), Grass());
  BroadbandFarFieldOptions lower;
  lower.polar_max = 0.5 * kPi;
  lower.polar_step = lower.azimuth_step = 30.0 * kRadPerDeg;  // small: only its range matters here
  const BroadbandFarField below = PrepareBroadbandFarField(t, lower);
  RotorBroadbandScratch w;
  std::vector<double> direct(kSelfNoiseMechanisms * static_cast<std::size_t>(nb)), bands(nb);
  const Vec3 near{20.0, 30.0, 100.0};    // 60 m from the hub: 7 R
  const Vec3 above{-300.0, 200.0, 400.0};  // above the hub
  for (const auto& [far, o] : {std::pair{&Far(), near}, std::pair{&below, above}}) {
    EXPECT_FALSE(BroadbandFarFieldBands(*far, grass, o, 0.0, w, bands));
    ReceivedRotorBroadband(t, grass, o, 0.0, w, direct);
    for (int i = 0; i < nb; ++i) {
      double sum = 0.0;
      for (int j = 0; j < kSelfNoiseMechanisms; ++j) sum += direct[j * nb + i];
      EXPECT_NEAR(bands[i], sum, 1e-12 * sum) << "band " << i;
    }
  }
}

// A table filled on demand (FillBroadbandFarField) for a ground patch
// below the rotor, over grass: every observer of it reads the whole
// table's values bit for bit, the fill costs part of the whole table's
// direct sums and a second fill for the same observers none; an observer
// whose nodes were not filled is refused, and filling for it reads it.
TEST(BroadbandFarField, OnDemandNodesReadAsTheWholeTable) {
  const RotorBroadband& t = Table();
  const int nb = t.bands;
  const BroadbandPropagation grass = PrepareBroadbandPropagation(t, TestAir(), Grass());
  BroadbandFarFieldOptions o;
  o.on_demand = true;
  BroadbandFarField lazy = PrepareBroadbandFarField(t, o);
  std::vector<Vec3> patch;
  for (int i = 0; i < 9; ++i)
    for (int j = 0; j < 9; ++j)
      patch.push_back(Vec3{t.rotor->hub_position[0] + 100.0 + 40.0 * i, t.rotor->hub_position[1] - 160.0 + 40.0 * j, 0.0});
  const double plane = 0.0;
  const double cost = FillBroadbandFarField(lazy, grass, patch, std::span<const double>(&plane, 1));
  EXPECT_GT(cost, 0.0);
  EXPECT_LT(cost, 0.5 * BroadbandFarFieldCost(t, o)) << "a patch reads a small part of the directions";
  EXPECT_EQ(FillBroadbandFarField(lazy, grass, patch, std::span<const double>(&plane, 1)), 0.0);
  EXPECT_EQ(FillBroadbandFarField(lazy, grass, {}, {}), 0.0);  // no observers: nothing to fill
  EXPECT_THROW(FillBroadbandFarField(lazy, grass, patch, std::span<const double>(&plane, 0)), std::invalid_argument);
  RotorBroadbandScratch w;
  std::vector<double> whole(nb), part(nb);
  int read = 0;
  for (const Vec3& x : patch) {
    const bool a = BroadbandFarFieldBands(Far(), grass, x, plane, w, whole);
    const bool b = BroadbandFarFieldBands(lazy, grass, x, plane, w, part);
    EXPECT_EQ(a, b);
    read += a;
    for (int i = 0; i < nb; ++i) EXPECT_EQ(part[i], whole[i]) << "band " << i;
  }
  EXPECT_GT(read, 70) << "the patch should be read from the table";
  // Behind the rotor, on the other side: directions the patch did not read.
  const Vec3 behind{t.rotor->hub_position[0] - 300.0, t.rotor->hub_position[1] + 250.0, 0.0};
  EXPECT_THROW(BroadbandFarFieldBands(lazy, grass, behind, plane, w, part), std::logic_error);
  EXPECT_GT(FillBroadbandFarField(lazy, grass, std::span<const Vec3>(&behind, 1), std::span<const double>(&plane, 1)), 0.0);
  EXPECT_TRUE(BroadbandFarFieldBands(lazy, grass, behind, plane, w, part));
  BroadbandFarFieldBands(Far(), grass, behind, plane, w, whole);
  for (int i = 0; i < nb; ++i) EXPECT_EQ(part[i], whole[i]) << "band " << i;
}

TEST(BroadbandFarField, BadStepsAreRefused) {
  BroadbandFarFieldOptions o;
  o.polar_step = 0.0;
  EXPECT_THROW(PrepareBroadbandFarField(Table(), o), std::invalid_argument);
  o = {};
  o.inner_radii = o.reference_radii;
  EXPECT_THROW(PrepareBroadbandFarField(Table(), o), std::invalid_argument);
  o = {};
  o.plane_fine_band = 5.0 * kRadPerDeg;  // a fine band without its step
  o.plane_fine_step = 0.0;
  EXPECT_THROW(PrepareBroadbandFarField(Table(), o), std::invalid_argument);
}

// The polar nodes of the lower half with the snapshot maps' steps: 5 degrees
// to 75, 1.25 to 85, 0.625 to 90 (the fine band), and the inner distance's
// rows every fourth node (the default stride) with the last kept; without
// the fine band, 1.25 degrees from 75 to 90 (the same nodes as before the
// fine band existed).
TEST(BroadbandFarField, TheFineBandHalvesThePolarStepNearThePlane) {
  BroadbandFarFieldOptions o;
  o.polar_max = 0.5 * kPi;
  o.plane_step = 1.25 * kRadPerDeg;
  o.plane_fine_band = 0.0;  // none (the default has one)
  o.azimuth_step = 90.0 * kRadPerDeg;  // small: only the polar nodes matter here
  BroadbandFarFieldOptions fine = o;
  fine.plane_fine_band = 5.0 * kRadPerDeg;
  fine.plane_fine_step = 0.625 * kRadPerDeg;
  std::vector<double> expected;
  for (int q = 0; q <= 15; ++q) expected.push_back(5.0 * q);
  for (int q = 1; q <= 8; ++q) expected.push_back(75.0 + 1.25 * q);
  for (int q = 1; q <= 8; ++q) expected.push_back(85.0 + 0.625 * q);
  const BroadbandFarField f = PrepareBroadbandFarField(Table(), fine);
  ASSERT_EQ(f.polar.size(), expected.size());
  for (std::size_t i = 0; i < expected.size(); ++i) EXPECT_NEAR(f.polar[i] / kRadPerDeg, expected[i], 1e-9) << i;
  EXPECT_EQ(f.inner_polar.size(), 9u);  // nodes 0, 4, ..., 28 and 31
  EXPECT_EQ(f.inner_azimuth_nodes, f.azimuth_nodes);  // 4 azimuths: too few to stride
  const BroadbandFarField plain = PrepareBroadbandFarField(Table(), o);
  ASSERT_EQ(plain.polar.size(), 28u);
  for (std::size_t i = 16; i < plain.polar.size(); ++i)
    EXPECT_NEAR(plain.polar[i] / kRadPerDeg, 75.0 + 1.25 * static_cast<double>(i - 15), 1e-9) << i;
  EXPECT_GT(BroadbandFarFieldCost(Table(), fine), BroadbandFarFieldCost(Table(), o));
}

// Which observers a snapshot-style table reads: seen 4 degrees below the
// horizontal (in the fine band, beyond plane_direct) only from
// plane_fine_near_radii out; 2 degrees below (within plane_direct) never;
// 8 degrees below from near_radii out. Free field: the direct path alone.
TEST(BroadbandFarField, NearThePlaneTheTableReadsOnlyFarEnoughOut) {
  const RotorBroadband& t = Table();
  const BroadbandPropagation free = PrepareBroadbandPropagation(t, std::nullopt, std::nullopt);
  BroadbandFarFieldOptions o;
  o.polar_max = 0.5 * kPi;
  o.near_radii = 11.0;
  o.plane_direct = 3.0 * kRadPerDeg;
  o.plane_fine_band = 5.0 * kRadPerDeg;
  o.plane_fine_step = 0.625 * kRadPerDeg;
  o.plane_fine_near_radii = 20.0;
  // The observer that hears at t = 0 what the hub emitted `radii` R away,
  // `below` degrees under the horizontal, toward +y (across the flight).
  auto at = [&](double radii, double below) {
    const double r = radii * t.rotor->radius, e = below * kRadPerDeg, tau = -r / t.c0;
    const Rotor& rotor = *t.rotor;
    return Vec3{rotor.hub_position[0] + rotor.hub_velocity[0] * tau, rotor.hub_position[1] + r * std::cos(e),
                rotor.hub_position[2] - r * std::sin(e)};
  };
  EXPECT_FALSE(BroadbandFarFieldReads(t, o, free, at(15.0, 4.0), 0.0));
  EXPECT_TRUE(BroadbandFarFieldReads(t, o, free, at(25.0, 4.0), 0.0));
  EXPECT_FALSE(BroadbandFarFieldReads(t, o, free, at(100.0, 2.0), 0.0));
  EXPECT_TRUE(BroadbandFarFieldReads(t, o, free, at(15.0, 8.0), 0.0));
  EXPECT_FALSE(BroadbandFarFieldReads(t, o, free, at(10.0, 8.0), 0.0));
  o.plane_fine_near_radii = 0.0;
  EXPECT_TRUE(BroadbandFarFieldReads(t, o, free, at(15.0, 4.0), 0.0));
}

}  // namespace
}  // namespace heron
