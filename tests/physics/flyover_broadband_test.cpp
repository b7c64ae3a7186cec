// Broadband self-noise in flyovers (src/flyover/broadband.cpp): the trimmed
// H-34 (10 elements x 24 steps) in a short level flyover at 150 m over
// grass, with absorption (tests/data/flyover/h34-trimmed-broadband-small.toml),
// at three listed observers (each evaluated per observer and time) and a
// 3 x 3 grid (one hub-relative map).
//
// - The broadband A-weighted exposure, SEL_A's energy less that of the
//   harmonics alone (sel_a_tonal_db), against an independent time integral
//   of the snapshot path's sum: at reception times 0.25 s apart across the
//   window of arrivals from the leg (its own emission-time bookkeeping: the
//   hub's arrival times at the leg's ends), the prepared sum at the fixed
//   observer (ReceivedRotorBroadband: the observer at rest, absorption, the
//   grass image) with no far-field table, summed over bands A-weighted at
//   their centres, times the step (midpoint rule). Tolerance 0.05 dB (found
//   0.007-0.016 dB): the far-field table's interpolation (these observers
//   are 17 R and more from the hub, seen more than 10 degrees below the
//   horizontal: within 0.2 dB per band, broadband_far_field_test.cpp, and
//   much less in a band sum) and the flyover's 0.5 s steps against 0.25 s
//   (a history varying over seconds).
// - The same flyover with the broadband summed directly at every point
//   (FlyoverOptions::broadband_direct): SEL_A, LASmax and EPNL within 0.05
//   dB (found at most 0.018 dB).
// - The broadband is most of SEL_A here (the H-34's harmonics are low in
//   frequency, where the A-weighting takes 20-50 dB off): SEL_A 35-54 dB
//   above the harmonics alone (at least 3 asserted), so the comparisons
//   above test the broadband.
// - The tonal companion: with broadband, sel_a_tonal_db equals SEL_A of
//   the same flyover with --terms loading,thickness (the harmonics alone) to 1e-9 dB
//   (the same mean squares summed in a different place); that run has no
//   companion (NaN).
// - Results at 1 and 3 threads are equal, bit for bit.
#include "heron/flyover/flyover.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "heron/acoustics/rotor_broadband.hpp"
#include "heron/levels/bands.hpp"
#include "heron/levels/levels.hpp"
#include "heron/levels/mean_square.hpp"
#include "heron/loads/case_loads.hpp"
#include "heron/loads/trim.hpp"
#include "run/broadband.hpp"

namespace heron {
namespace {

const std::string kCase = std::string(HERON_SOURCE_DIR) + "/tests/data/flyover/h34-trimmed-broadband-small.toml";

class Keep final : public ExposureSink {
 public:
  void BeginSet(const ObserverSet&, bool) override { sets.emplace_back(); }
  void WriteBlock(const ExposureBlock& block) override {
    sets.back().insert(sets.back().end(), block.exposures.begin(), block.exposures.end());
    for (const Vec3& x : block.positions) positions.push_back(x);
  }
  void Finish(const ConvergenceSummary&) override {}
  std::vector<std::vector<Exposure>> sets;
  std::vector<Vec3> positions;  // every set's, in run order
};

Keep Fly(const Case& rc, int threads, Terms terms = Terms::kCaseDefault, bool direct = false) {
  RunOptions options;
  options.threads = threads;
  options.harmonics = 10;
  options.terms = terms;
  Keep keep;
  ExposureSink* sinks[] = {&keep};
  FlyoverSummary s;
  FlyoverOptions fo;
  fo.broadband_direct = direct;
  RunFlyover(rc, options, sinks, &s, {}, fo);
  return keep;
}

const Case& TheCase() {
  static const Case rc = LoadCase(kCase);
  return rc;
}

// The A-weighted broadband exposure (Pa^2 s) at the fixed observer x_o:
// the snapshot path's sum at reception times across the window of arrivals.
double DirectBroadbandExposure(const Case& rc, const Vec3& x_o) {
  const FlightLeg leg = rc.flight->Legs().at(0);
  const Case lc = LegCase(rc, leg);  // rotor 1's hub at the leg's start at time 0
  const Rotor& rotor = lc.rotors[0];
  std::vector<double> centres;
  for (int b = 0; b < kNumBands; ++b) centres.push_back(BandCentreHz(b));
  const double nu = RotorFlightCondition(lc, rotor).kinematic_viscosity;
  const RotorBroadband table =
      PrepareRotorBroadband(rotor, *rotor.aerodynamics, lc.c0, nu, centres, SelfNoiseOptions(*rotor.blade));
  const BroadbandPropagation paths = PrepareBroadbandPropagation(table, lc.air, lc.ground);
  // What the hub emits at the leg's start and end arrives at these times.
  const double c0 = rc.c0;
  const double t_a = leg.t_start + Distance(x_o, leg.start) / c0, t_b = leg.t_end + Distance(x_o, leg.end) / c0;
  const int steps = static_cast<int>(std::ceil((t_b - t_a) / 0.25));
  const double dt = (t_b - t_a) / steps;
  RotorBroadbandScratch w;
  std::vector<double> out(static_cast<std::size_t>(kSelfNoiseMechanisms) * kNumBands);
  double energy = 0.0;
  for (int n = 0; n < steps; ++n) {
    const double t = t_a + (n + 0.5) * dt;
    // The fixed observer at reception time t is, in the leg's case (hub at
    // the start at time 0, moving at V), the observer at rest at x_o - V t
    // that receives at time 0.
    const Vec3 x{x_o[0] - leg.velocity[0] * t, x_o[1] - leg.velocity[1] * t, x_o[2] - leg.velocity[2] * t};
    ReceivedRotorBroadband(table, paths, x, rc.ground->height, w, out);
    double ms_a = 0.0;
    for (int m = 0; m < kSelfNoiseMechanisms; ++m)
      for (int b = 0; b < kNumBands; ++b) ms_a += out[m * kNumBands + b] * PowerRatio(AWeightingDb(BandCentreHz(b)));
    energy += ms_a * dt;
  }
  return energy;
}

TEST(FlyoverBroadband, ExposureMatchesADirectTimeIntegralOfTheSnapshotSum) {
  const Case& rc = TheCase();
  const Keep run = Fly(rc, 2);
  std::vector<Exposure> all;
  for (const auto& set : run.sets) all.insert(all.end(), set.begin(), set.end());
  ASSERT_EQ(all.size(), 12u);  // 3 listed observers and the 3 x 3 grid
  for (std::size_t j = 0; j < all.size(); ++j) {
    const Exposure& e = all[j];
    ASSERT_TRUE(std::isfinite(e.sel_a_tonal_db));
    EXPECT_GT(e.sel_a_db - e.sel_a_tonal_db, 3.0) << "observer " << j;
    const double flyover = MeanSquareFromLevel(e.sel_a_db) - MeanSquareFromLevel(e.sel_a_tonal_db);
    const double direct = DirectBroadbandExposure(rc, run.positions[j]);
    EXPECT_NEAR(10.0 * std::log10(flyover / direct), 0.0, 0.05)
        << "observer " << j << " at " << run.positions[j][0] << ", " << run.positions[j][1];
  }
}

TEST(FlyoverBroadband, TheFarFieldTablesAgreeWithTheDirectSumAtEveryPoint) {
  const Case& rc = TheCase();
  const Keep table = Fly(rc, 2), direct = Fly(rc, 2, Terms::kCaseDefault, true);
  for (std::size_t s = 0; s < table.sets.size(); ++s)
    for (std::size_t j = 0; j < table.sets[s].size(); ++j) {
      const Exposure &a = table.sets[s][j], &b = direct.sets[s][j];
      EXPECT_NEAR(a.sel_a_db, b.sel_a_db, 0.05) << "set " << s << " observer " << j;
      EXPECT_NEAR(a.lasmax_db, b.lasmax_db, 0.05) << "set " << s << " observer " << j;
      EXPECT_NEAR(a.epnl_db, b.epnl_db, 0.05) << "set " << s << " observer " << j;
      EXPECT_EQ(a.sel_a_tonal_db, b.sel_a_tonal_db);
    }
}

// Receivers 0.6 to 3 km to the side of the 150 m pass see the hub 3 to 14
// degrees above their horizon, where the rotor sum has its narrow minimum
// about the disk's plane: the tables' 0.625 degree polar step within 5
// degrees of the plane keeps SEL_A and LASmax within 0.1 dB of the direct sum
// (found 0.071 at most) and EPNL within 0.2 (found 0.13; its records' tone
// correction moves in steps). With 2.5 degrees there these receivers read
// SEL_A 0.28 dB and EPNL 1.5 dB off.
TEST(FlyoverBroadband, ReceiversSeeingTheHubLowReadTheTablesNearTheDirectSum) {
  Case rc = TheCase();
  rc.observer_sets.clear();
  rc.observers.clear();
  for (const Vec3& x : {Vec3{0.0, 600.0, 1.2}, Vec3{0.0, 1200.0, 1.2}, Vec3{-300.0, 1600.0, 1.2},
                        Vec3{0.0, 2000.0, 1.2}, Vec3{100.0, -3000.0, 1.2}})
    rc.observers.push_back({x, "far receiver"});
  const Keep table = Fly(rc, 2), direct = Fly(rc, 2, Terms::kCaseDefault, true);
  ASSERT_EQ(table.sets.size(), 1u);
  ASSERT_EQ(table.sets[0].size(), rc.observers.size());
  int with_epnl = 0;
  for (std::size_t j = 0; j < rc.observers.size(); ++j) {
    const Exposure &a = table.sets[0][j], &b = direct.sets[0][j];
    EXPECT_NEAR(a.sel_a_db, b.sel_a_db, 0.1) << "observer " << j;
    EXPECT_NEAR(a.lasmax_db, b.lasmax_db, 0.1) << "observer " << j;
    ASSERT_EQ(std::isfinite(a.epnl_db), std::isfinite(b.epnl_db)) << "observer " << j;
    if (!std::isfinite(b.epnl_db)) continue;
    ++with_epnl;
    EXPECT_NEAR(a.epnl_db, b.epnl_db, 0.2) << "observer " << j;
  }
  EXPECT_GE(with_epnl, 3) << "the case should give EPNL out to 2 km";
}

TEST(FlyoverBroadband, TheTonalCompanionIsTheHarmonicsAlone) {
  const Case& rc = TheCase();
  const Keep with = Fly(rc, 2), tonal = Fly(rc, 2, Terms::kLoadingAndThickness);
  ASSERT_EQ(with.sets.size(), tonal.sets.size());
  for (std::size_t s = 0; s < with.sets.size(); ++s)
    for (std::size_t j = 0; j < with.sets[s].size(); ++j) {
      EXPECT_NEAR(with.sets[s][j].sel_a_tonal_db, tonal.sets[s][j].sel_a_db, 1e-9);
      EXPECT_TRUE(std::isnan(tonal.sets[s][j].sel_a_tonal_db));
      // Broadband adds to every A-weighted and unweighted metric.
      EXPECT_GT(with.sets[s][j].lasmax_db, tonal.sets[s][j].lasmax_db);
      EXPECT_GT(with.sets[s][j].lafmax_db, tonal.sets[s][j].lafmax_db);
      EXPECT_GT(with.sets[s][j].sel_z_db, tonal.sets[s][j].sel_z_db);
      EXPECT_GT(with.sets[s][j].pnltm_db, tonal.sets[s][j].pnltm_db);
    }
}

TEST(FlyoverBroadband, ResultsDoNotDependOnTheThreadCount) {
  const Case& rc = TheCase();
  const Keep one = Fly(rc, 1), three = Fly(rc, 3);
  ASSERT_EQ(one.sets.size(), three.sets.size());
  for (std::size_t s = 0; s < one.sets.size(); ++s)
    for (std::size_t j = 0; j < one.sets[s].size(); ++j) {
      const Exposure &a = one.sets[s][j], &b = three.sets[s][j];
      EXPECT_EQ(a.sel_a_db, b.sel_a_db);
      EXPECT_EQ(a.sel_a_tonal_db, b.sel_a_tonal_db);
      EXPECT_EQ(a.sel_z_db, b.sel_z_db);
      EXPECT_EQ(a.lasmax_db, b.lasmax_db);
      EXPECT_EQ(a.lafmax_db, b.lafmax_db);
      EXPECT_EQ(a.epnl_db, b.epnl_db);
    }
}

}  // namespace
}  // namespace heron
