// Broadband self-noise in snapshot maps through the far-field tables
// (run/broadband.hpp: PrepareSnapshotFarFields, EvaluateBroadband) against
// the direct prepared sum at every observer (RunOptions::broadband_direct,
// the path before the tables): configs/h34-trimmed.toml (the H-34 trimmed,
// 20 elements x 72 steps, hub 200 ft up) with a 41 x 41 ground grid 4000 ft
// square under the hub (BENCHMARKS.md's map: seen from 4 degrees below the
// horizontal at its corners to straight down), free field as the case is,
// and through air with absorption over a grass ground (the image path);
// and a 6000 ft map over grass, most of it seen 3-5 degrees below.
// - Where an observer is read from the table (11 R and more from the hub's
//   emission point on both paths, more than 3 degrees from the horizontal,
//   20 R and more within 5 degrees):
//   each mechanism's bands and their sum within the far-field test's
//   tolerances (tests/physics/broadband_far_field_test.cpp: 0.35 dB per
//   band from 11 R, 0.25 dB from 15 R out, bands within 60 dB of the
//   observer's strongest), the residual being the table's bilinear
//   interpolation over its steps and its two distances' 1 / r term. Found
//   0.10 dB for the bands' sum and 0.18 dB for one mechanism's band on the
//   4000 ft maps (176 observers 3-5 degrees and 1100 5-10 degrees from the
//   horizontal), 0.12 and 0.13 dB on the 6000 ft map (890 at 3-5 degrees);
//   the snapshot's polar steps of 1.25 degrees within 15 of the horizontal
//   and 0.625 within 5 are what hold them there (2.5 degrees: 0.58 and 1.1
//   dB at 3-5 degrees; 1.25: 0.21 and 0.43). The table reads there since
//   the direct sum converged (docs/BROADBAND.md, "Near the disk's plane").
// - Everywhere else the direct sum itself, bit for bit (the same function).
// - Some observers of the grid are read from the table (the comparison is
//   not empty), and a set of the report's two observers builds no table
//   (cheaper summed directly: the count of BroadbandFarFieldCost).
// - The table and the levels it gives do not depend on the thread count
//   (1 and 3 threads, bit for bit).
#include <gtest/gtest.h>
#include <tbb/task_arena.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <optional>
#include <string>
#include <vector>

#include "heron/acoustics/acoustics.hpp"
#include "heron/acoustics/broadband_far_field.hpp"
#include "heron/base/units.hpp"
#include "heron/base/vec3.hpp"
#include "heron/case/observers.hpp"
#include "heron/levels/bands.hpp"
#include "heron/levels/levels.hpp"
#include "heron/loads/case_loads.hpp"
#include "run/broadband.hpp"

namespace heron {
namespace {

constexpr double kFt = 0.3048;

const Case& H34() {
  static const Case rc = LoadCase(std::string(HERON_SOURCE_DIR) + "/configs/h34-trimmed.toml");
  return rc;
}

Case OverGrass() {
  Case rc = H34();
  rc.air = Air{288.15, 70.0, 101.325};
  Ground g;
  g.height = 0.0;
  g.flow_resistivity_kpa_s_m2 = 200.0;
  rc.ground = g;
  return rc;
}

// A 41 x 41 grid on the ground under the hub, `side` ft square (4000 ft:
// BENCHMARKS.md's map).
ObserverSet Grid(double side = 4000.0) {
  ObserverSet set;
  set.kind = ObserverSetKind::kList;
  const double half = 0.5 * side, step = side / 40.0;
  for (int i = 0; i < 41; ++i)
    for (int k = 0; k < 41; ++k)
      set.points.push_back(Vec3{(-half + step * k) * kFt, (-half + step * i) * kFt, 0.0});
  return set;
}

// The block's broadband with the tables (direct = false) or without, at `threads`.
BroadbandBlock Evaluate(const Case& rc, const std::vector<ObserverSet>& sets, bool direct, int threads,
                        std::optional<BroadbandStage>& stage) {
  RunOptions options;
  options.broadband_direct = direct;
  BroadbandBlock out;
  tbb::task_arena arena(threads);
  arena.execute([&] {
    stage = PrepareBroadband(rc, options);
    PrepareSnapshotFarFields(*stage, rc, sets, options);
    EvaluateBroadband(*stage, sets[0].points, out);
  });
  return out;
}

// The counts of observers read from the table 3-5 and 5-10 degrees from the
// horizontal that the grid must give (the comparison covers those bands).
void ExpectTheTableMatchesTheDirectSum(const Case& rc, double side, std::size_t least_3_to_5,
                                       std::size_t least_5_to_10) {
  const std::vector<ObserverSet> sets{Grid(side)};
  std::optional<BroadbandStage> direct_stage, stage;
  const BroadbandBlock direct = Evaluate(rc, sets, true, 2, direct_stage);
  const BroadbandBlock table = Evaluate(rc, sets, false, 2, stage);
  ASSERT_FALSE(direct_stage->far[0].has_value()) << "broadband_direct builds no table";
  ASSERT_TRUE(stage->far[0].has_value()) << "the table pays";
  const BroadbandFarField& far = *stage->far[0];
  const RotorBroadband& t = *stage->rotors[0];
  const BroadbandPropagation& paths = stage->paths[0];
  const double plane = paths.ground ? paths.ground->height : 0.0;
  const std::size_t nb = kNumBands, per = kBroadbandMechanisms * nb;
  const std::vector<double>& a = table.rotors[0];
  const std::vector<double>& d = direct.rotors[0];
  ASSERT_EQ(a.size(), d.size());
  RotorBroadbandScratch w;
  std::vector<double> scratch(per);
  std::size_t read = 0, near_plane = 0, nearer_plane = 0;
  double worst_sum = 0.0, worst_mechanism = 0.0;
  for (std::size_t j = 0; j < sets[0].size(); ++j) {
    const Vec3 x = sets[0].Position(j);
    const bool from_table = BroadbandFarFieldBands(far, paths, x, plane, w, scratch);
    if (!from_table) {
      for (std::size_t v = 0; v < per; ++v) ASSERT_EQ(a[j * per + v], d[j * per + v]) << "observer " << j;
      continue;
    }
    ++read;
    const HubRetardation retarded = RetardHub(*t.rotor, x, t.c0);
    const double* hub = retarded.retarded_hub;
    const double r_e = Distance(x.data(), hub);
    const double elevation = std::atan2(hub[2] - x[2], std::hypot(hub[0] - x[0], hub[1] - x[1]));
    if (elevation < 5.0 * kRadPerDeg)
      ++nearer_plane;
    else if (elevation < 10.0 * kRadPerDeg)
      ++near_plane;
    const double limit = r_e < 15.0 * t.rotor->radius ? 0.35 : 0.25;
    std::vector<double> sa(nb, 0.0), sd(nb, 0.0);
    double peak = 0.0;
    for (std::size_t m = 0; m < kBroadbandMechanisms; ++m)
      for (std::size_t b = 0; b < nb; ++b) {
        sa[b] += a[j * per + m * nb + b];
        sd[b] += d[j * per + m * nb + b];
        peak = std::max(peak, d[j * per + m * nb + b]);
      }
    for (std::size_t b = 0; b < nb; ++b)
      if (sd[b] > 1e-6 * peak) {
        const double e = std::abs(10.0 * std::log10(sa[b] / sd[b]));
        worst_sum = std::max(worst_sum, e);
        EXPECT_LT(e, limit) << "observer " << j << " band " << b << " at " << r_e / t.rotor->radius << " R";
      }
    for (std::size_t v = 0; v < per; ++v) {
      const double dv = d[j * per + v], av = a[j * per + v];
      if (dv > 1e-6 * peak) {
        const double e = std::abs(10.0 * std::log10(av / dv));
        worst_mechanism = std::max(worst_mechanism, e);
        EXPECT_LT(e, limit) << "observer " << j << " mechanism " << v / nb << " band " << v % nb;
      } else if (dv == 0.0) {
        EXPECT_EQ(av, 0.0) << "observer " << j << " mechanism " << v / nb << " band " << v % nb << ": silent";
      }
    }
  }
  EXPECT_GT(read, 800u) << "observers read from the table";
  EXPECT_GE(nearer_plane, least_3_to_5) << "observers 3-5 degrees from the horizontal read from the table";
  EXPECT_GE(near_plane, least_5_to_10) << "observers 5-10 degrees from the horizontal read from the table";
  std::printf("%zu of %zu observers from the table (%zu of them 3-5 and %zu 5-10 degrees from the horizontal); "
              "worst %.3f dB (sum), %.3f dB (a mechanism)\n",
              read, sets[0].size(), nearer_plane, near_plane, worst_sum, worst_mechanism);
}

TEST(SnapshotBroadband, TheTableMatchesTheDirectSumFreeField) {
  ExpectTheTableMatchesTheDirectSum(H34(), 4000.0, 100, 400);
}

TEST(SnapshotBroadband, TheTableMatchesTheDirectSumOverGrass) {
  ExpectTheTableMatchesTheDirectSum(OverGrass(), 4000.0, 100, 400);
}

// A map 1.5 times as wide: most of it seen 3-5 degrees from the horizontal.
TEST(SnapshotBroadband, TheTableMatchesTheDirectSumNearTheDisksPlane) {
  ExpectTheTableMatchesTheDirectSum(OverGrass(), 6000.0, 600, 100);
}

// The report's two observers, and a 9 x 9 map 4000 ft square (81
// observers, fewer than the table's cost of about 1135 direct sums): no
// table; BENCHMARKS.md's 41 x 41 map of the same extent (1662 observers in
// the table's range): a table.
TEST(SnapshotBroadband, AFewObserversAreSummedDirectly) {
  const std::vector<ObserverSet> sets = RunSets(H34());
  ASSERT_EQ(sets.size(), 1u);
  ASSERT_EQ(sets[0].size(), 2u);
  RunOptions options;
  std::optional<BroadbandStage> stage = PrepareBroadband(H34(), options);
  PrepareSnapshotFarFields(*stage, H34(), sets, options);
  EXPECT_FALSE(stage->far[0].has_value());
  ObserverSet coarse;
  coarse.kind = ObserverSetKind::kList;
  for (int i = 0; i < 9; ++i)
    for (int k = 0; k < 9; ++k) coarse.points.push_back(Vec3{(-2000.0 + 500.0 * k) * kFt, (-2000.0 + 500.0 * i) * kFt, 0.0});
  PrepareSnapshotFarFields(*stage, H34(), {coarse}, options);
  EXPECT_FALSE(stage->far[0].has_value());
  PrepareSnapshotFarFields(*stage, H34(), {Grid()}, options);
  EXPECT_TRUE(stage->far[0].has_value());
}

TEST(SnapshotBroadband, ResultsDoNotDependOnTheThreadCount) {
  const Case rc = OverGrass();
  const std::vector<ObserverSet> sets{Grid()};
  std::optional<BroadbandStage> one_stage, three_stage;
  const BroadbandBlock one = Evaluate(rc, sets, false, 1, one_stage);
  const BroadbandBlock three = Evaluate(rc, sets, false, 3, three_stage);
  ASSERT_TRUE(one_stage->far[0].has_value());
  EXPECT_EQ(one_stage->far[0]->log_r2_ms, three_stage->far[0]->log_r2_ms);
  EXPECT_EQ(one_stage->far[0]->inner_correction, three_stage->far[0]->inner_correction);
  EXPECT_EQ(one.rotors[0], three.rotors[0]);
}

}  // namespace
}  // namespace heron
