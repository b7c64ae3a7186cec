// The flyover run's hub-relative map against evaluating every observer and
// time on its own, the map on a leg along Y against the same flight turned
// from X, thread independence, the reception time step's effect, and legs
// with their own rotor states; the harmonic count a flyover chooses for
// SEL_A (FlyoverOptions::settle_sel_a).

#include "heron/flyover/flyover.hpp"

#include <gtest/gtest.h>

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <memory>
#include <string>
#include <vector>

#include "heron/flyover/history.hpp"
#include "heron/input/config_reader.hpp"

namespace heron {
namespace {

const std::string kSmall = std::string(HERON_SOURCE_DIR) + "/tests/data/flyover/h34-flyover-small.toml";
// A case whose SEL_A needs 20 harmonics (the file says why).
const std::string kFastNear = std::string(HERON_SOURCE_DIR) + "/tests/data/flyover/h34-fast-near.toml";

// Keeps every set's exposures (a set in one or more blocks, in order).
class Keep final : public ExposureSink {
 public:
  void BeginSet(const ObserverSet&, bool) override { sets.emplace_back(); }
  void WriteBlock(const ExposureBlock& block) override {
    EXPECT_EQ(block.first, sets.back().size()) << "the blocks of a set arrive in order";
    sets.back().insert(sets.back().end(), block.exposures.begin(), block.exposures.end());
    ++blocks;
  }
  std::size_t blocks = 0;
  void Finish(const ConvergenceSummary&) override {}
  std::vector<std::vector<Exposure>> sets;
};

std::vector<std::vector<Exposure>> Fly(const Case& rc, int threads, const FlyoverOptions& fo = {},
                                       FlyoverSummary* summary = nullptr, std::size_t* blocks = nullptr) {
  RunOptions options;
  options.threads = threads;
  Keep keep;
  ExposureSink* sinks[] = {&keep};
  FlyoverSummary s;
  RunFlyover(rc, options, sinks, &s, {}, fo);
  if (summary != nullptr) *summary = s;
  if (blocks != nullptr) *blocks = keep.blocks;
  return keep.sets;
}

// The largest difference of each metric between two runs, dB (s for times).
struct Differences {
  double sel_a = 0, sel_z = 0, lasmax = 0, lafmax = 0, t_lasmax = 0, duration = 0;
};
Differences Compare(const std::vector<Exposure>& a, const std::vector<Exposure>& b) {
  Differences d;
  for (std::size_t j = 0; j < a.size(); ++j) {
    d.sel_a = std::max(d.sel_a, std::abs(a[j].sel_a_db - b[j].sel_a_db));
    d.sel_z = std::max(d.sel_z, std::abs(a[j].sel_z_db - b[j].sel_z_db));
    d.lasmax = std::max(d.lasmax, std::abs(a[j].lasmax_db - b[j].lasmax_db));
    d.lafmax = std::max(d.lafmax, std::abs(a[j].lafmax_db - b[j].lafmax_db));
    d.t_lasmax = std::max(d.t_lasmax, std::abs(a[j].t_lasmax_s - b[j].t_lasmax_s));
    d.duration = std::max(d.duration, std::abs(a[j].duration_10db_s - b[j].duration_10db_s));
  }
  return d;
}

TEST(Flyover, HubRelativeMapGivesWhatEachObserverEvaluatedAloneGets) {
  const Case rc = ReadConfig(kSmall);
  FlyoverSummary mapped, direct;
  const auto a = Fly(rc, 2, {}, &mapped);
  FlyoverOptions per_observer;
  per_observer.per_observer = true;
  const auto b = Fly(rc, 2, per_observer, &direct);
  ASSERT_EQ(mapped.mapped_legs, 1u) << "the grid under a leg along +X is served by one map";
  ASSERT_EQ(direct.mapped_legs, 0u);
  ASSERT_EQ(a.size(), 2u);
  // The grid: the same hub-relative points (to the rounding of their
  // coordinates) at the same reception times.
  const Differences d = Compare(a[1], b[1]);
  EXPECT_LT(d.sel_a, 1e-9);
  EXPECT_LT(d.sel_z, 1e-9);
  EXPECT_LT(d.lasmax, 1e-9);
  EXPECT_LT(d.lafmax, 1e-9);
  EXPECT_LT(d.t_lasmax, 1e-9);
  EXPECT_LT(d.duration, 1e-6);
  EXPECT_LT(mapped.hub_relative_points * 3, direct.hub_relative_points)
      << "the map evaluates fewer points than the observers times the steps";
}

TEST(Flyover, ResultsDoNotDependOnTheThreadCount) {
  const Case rc = ReadConfig(kSmall);
  const auto one = Fly(rc, 1), two = Fly(rc, 2);
  ASSERT_EQ(one.size(), two.size());
  for (std::size_t s = 0; s < one.size(); ++s) {
    for (std::size_t j = 0; j < one[s].size(); ++j) {
      EXPECT_EQ(one[s][j].sel_a_db, two[s][j].sel_a_db) << "set " << s << " observer " << j;
      EXPECT_EQ(one[s][j].lasmax_db, two[s][j].lasmax_db);
      EXPECT_EQ(one[s][j].lafmax_db, two[s][j].lafmax_db);
      EXPECT_EQ(one[s][j].duration_10db_s, two[s][j].duration_10db_s);
    }
  }
}

// A square grid under a leg along +X and the same grid under a leg along +Y:
// the rotor's flight-path axes turn with the heading, so the second field is
// the first turned by 90 degrees: the point (x, y) of the first hears what
// (-y, x) of the second hears.
TEST(Flyover, LegAlongYIsTheLegAlongXTurned) {
  Case along_x = ReadConfig(kSmall);
  along_x.observers.clear();
  ObserverSet& grid = along_x.observer_sets.at(0);
  grid.x.clear();
  grid.y.clear();
  for (int i = -6; i <= 6; ++i) {
    grid.x.push_back(50.0 * i);
    grid.y.push_back(50.0 * i);
  }
  Case along_y = along_x;
  along_y.flight->waypoints = {{0.0, -300.0, 60.96}, {0.0, 300.0, 60.96}};
  FlyoverSummary sx, sy;
  const auto a = Fly(along_x, 2, {}, &sx)[0];
  const auto b = Fly(along_y, 2, {}, &sy)[0];
  ASSERT_EQ(sx.mapped_legs, 1u);
  ASSERT_EQ(sy.mapped_legs, 1u) << "a leg along the grid's Y axis is served by a map too";
  const std::size_t n = grid.x.size();
  double worst = 0.0;
  for (std::size_t r = 0; r < n; ++r) {
    for (std::size_t c = 0; c < n; ++c) {
      const Exposure& ea = a[r * n + c];                 // (x_c, y_r)
      const Exposure& eb = b[c * n + (n - 1 - r)];       // (-y_r, x_c)
      worst = std::max({worst, std::abs(ea.sel_a_db - eb.sel_a_db), std::abs(ea.lasmax_db - eb.lasmax_db),
                        std::abs(ea.lafmax_db - eb.lafmax_db)});
    }
  }
  // Only the rounding of the turned geometry (cos 90 deg = 6e-17) differs.
  EXPECT_LT(worst, 1e-6) << "largest difference between the flight along X and the same along Y, dB";
}

// The default step (0.5 s at most; 0.486 s here: 10 m of a 50 m spacing...)
// against a step four times finer: the quasi-steady history is smooth, so
// SEL (a sum of the history) barely moves; the maxima move with the
// sampling of their peaks.
TEST(Flyover, ReceptionStepOfHalfASecondAgreesWithAQuarterOfIt) {
  const Case rc = ReadConfig(kSmall);
  FlyoverOptions fine;
  fine.max_time_step_s = 0.125;
  const auto a = Fly(rc, 2), b = Fly(rc, 2, fine);
  for (std::size_t s = 0; s < a.size(); ++s) {
    const Differences d = Compare(a[s], b[s]);
    std::printf("set %zu: SEL_A %.4f SEL_Z %.4f LASmax %.4f LAFmax %.4f dB\n", s, d.sel_a, d.sel_z, d.lasmax,
                d.lafmax);
    EXPECT_LT(d.sel_a, 0.02);
    EXPECT_LT(d.sel_z, 0.02);
    EXPECT_LT(d.lasmax, 0.05);
    EXPECT_LT(d.lafmax, 0.3);
  }
}

// Legs with their own rotor states ([[flight.leg]]): a path split into legs
// that all fly the case's own rotors is the single [flight] path, number for
// number; an observer hears a leg's own loads there (a leg flown with loads
// 1e-8 of the case's is silent to 160 dB below, so what the observers hear
// is the other leg alone); and, loading noise being linear in the loads
// (compact F1A), the energy a leg with doubled loads adds is four times that
// leg's energy at the case's loads.

// The small case's observers (three points and the grid under the path),
// here under an L-shaped path: along +X to the corner, then turned 45 deg.
const Vec3 kA{-300.0, 0.0, 60.96}, kB{0.0, 0.0, 60.96}, kC{200.0, 200.0, 60.96};

// The case with every station's loads times `factor`.
std::shared_ptr<const Case> Loads(const Case& rc, double factor) {
  auto scaled = std::make_shared<Case>(rc);
  for (Rotor& r : scaled->rotors) {
    for (BladeStation& s : r.stations) {
      s.F_N = s.F_N.Scaled(factor);
      s.F_T = s.F_T.Scaled(factor);
    }
  }
  return scaled;
}

Case TwoLegs(const Case& rc, std::shared_ptr<const Case> first, std::shared_ptr<const Case> second) {
  Case two = rc;
  Flight& f = *two.flight;
  f.stages = {FlightStage{{kA, kB}, f.speed, std::move(first), "leg 1"},
              FlightStage{{kB, kC}, f.speed, std::move(second), "leg 2"}};
  f.waypoints = {kA, kB, kC};
  return two;
}

double Energy(double level_db) { return std::pow(10.0, level_db / 10.0); }

TEST(FlyoverLegs, LegsFlyingTheCaseItselfAreTheSingleFlight) {
  Case single = ReadConfig(kSmall);
  single.flight->waypoints = {kA, kB, kC};
  const auto a = Fly(single, 2);
  const auto b = Fly(TwoLegs(single, std::make_shared<Case>(single), nullptr), 2);
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t s = 0; s < a.size(); ++s) {
    ASSERT_EQ(a[s].size(), b[s].size());
    for (std::size_t j = 0; j < a[s].size(); ++j) {
      // The same legs, times, hub-relative points and rotor state: the same
      // numbers, bit for bit.
      EXPECT_EQ(a[s][j].sel_a_db, b[s][j].sel_a_db) << "set " << s << " observer " << j;
      EXPECT_EQ(a[s][j].sel_z_db, b[s][j].sel_z_db) << "set " << s << " observer " << j;
      EXPECT_EQ(a[s][j].lasmax_db, b[s][j].lasmax_db) << "set " << s << " observer " << j;
      EXPECT_EQ(a[s][j].lafmax_db, b[s][j].lafmax_db) << "set " << s << " observer " << j;
      EXPECT_EQ(a[s][j].t_lasmax_s, b[s][j].t_lasmax_s) << "set " << s << " observer " << j;
      EXPECT_EQ(a[s][j].duration_10db_s, b[s][j].duration_10db_s) << "set " << s << " observer " << j;
    }
  }
}

// A silent first leg: the observers hear the second leg's case alone, as a
// single flight of that case along the second leg (started with the blades
// at the azimuth they reach at the corner, times shifted by the first leg's
// duration). Only rounding of the shifted times (1e-16 of 15 s) and the
// silent leg's 1e-16 of the energy differ: 1e-9 dB, 1e-9 s, and 1e-6 s for
// the 10 dB-down duration (a crossing time interpolated in the history).
TEST(FlyoverLegs, ObserversHearTheSecondLegsOwnCase) {
  const Case rc = ReadConfig(kSmall);
  const std::shared_ptr<const Case> loud = Loads(rc, 2.0);
  const Case two = TwoLegs(rc, Loads(rc, 1e-8), loud);
  const std::vector<FlightLeg> legs = two.flight->Legs();
  ASSERT_EQ(legs.size(), 2u);
  const double corner = legs[1].t_start;
  Case single = *loud;
  single.flight->waypoints = {kB, kC};
  for (Rotor& r : single.rotors) r.psi0 += r.omega * corner;
  // The case's own loads along the second leg: 20 lg 2 dB below (the
  // second leg flies its own case, not the file's rotors).
  Case quieter = single;
  quieter.rotors = rc.rotors;
  for (Rotor& r : quieter.rotors) r.psi0 += r.omega * corner;
  const auto a = Fly(two, 2), b = Fly(single, 2), c = Fly(quieter, 2);
  ASSERT_EQ(a.size(), b.size());
  const double six = 20.0 * std::log10(2.0);
  for (std::size_t s = 0; s < a.size(); ++s) {
    for (std::size_t j = 0; j < a[s].size(); ++j) {
      EXPECT_NEAR(a[s][j].sel_a_db, b[s][j].sel_a_db, 1e-9) << "set " << s << " observer " << j;
      EXPECT_NEAR(a[s][j].sel_z_db, b[s][j].sel_z_db, 1e-9) << "set " << s << " observer " << j;
      EXPECT_NEAR(a[s][j].lasmax_db, b[s][j].lasmax_db, 1e-9) << "set " << s << " observer " << j;
      EXPECT_NEAR(a[s][j].lafmax_db, b[s][j].lafmax_db, 1e-9) << "set " << s << " observer " << j;
      EXPECT_NEAR(a[s][j].t_lasmax_s, b[s][j].t_lasmax_s + corner, 1e-9) << "set " << s << " observer " << j;
      EXPECT_NEAR(a[s][j].duration_10db_s, b[s][j].duration_10db_s, 1e-6) << "set " << s << " observer " << j;
      EXPECT_NEAR(a[s][j].sel_a_db - c[s][j].sel_a_db, six, 1e-9) << "set " << s << " observer " << j;
    }
  }
}

// Loads times 2 on the second leg: its energy at every observer is 4 times
// what the same leg gives at the case's loads (p linear in F: 20 lg 2 dB),
// so E(case, 2 case) = E(case, silent) + 4 E(silent, case), to the rounding
// of the levels' logarithms (1e-12 relative).
TEST(FlyoverLegs, ALegsEnergyScalesWithTheSquareOfItsLoads) {
  const Case rc = ReadConfig(kSmall);
  const auto own = std::make_shared<Case>(rc);
  const auto silent = Loads(rc, 1e-8), doubled = Loads(rc, 2.0);
  const auto first = Fly(TwoLegs(rc, own, silent), 2), second = Fly(TwoLegs(rc, silent, own), 2);
  const auto both = Fly(TwoLegs(rc, own, doubled), 2);
  for (std::size_t s = 0; s < both.size(); ++s) {
    for (std::size_t j = 0; j < both[s].size(); ++j) {
      for (const auto level : {&Exposure::sel_a_db, &Exposure::sel_z_db}) {
        const double expected = Energy(first[s][j].*level) + 4.0 * Energy(second[s][j].*level);
        EXPECT_NEAR(Energy(both[s][j].*level) / expected, 1.0, 1e-12) << "set " << s << " observer " << j;
      }
    }
  }
}

// The stream: a set cut into chunks of grid rows (here one row a chunk)
// gives every observer the exposure, and every history, the whole set gives,
// bit for bit: a chunk's part of a map holds the points of the whole map its
// observers read, with the same coordinates (on a leg along Y the band of
// lattice rows, shared with the chunk before), and a leg evaluated per
// observer the same points.
class KeepHistories final : public HistorySink {
 public:
  void Write(const ObserverHistory& history) override { histories.push_back(history); }
  void Finish() override {}
  std::vector<ObserverHistory> histories;
};

void ExpectSameExposures(const std::vector<std::vector<Exposure>>& a, const std::vector<std::vector<Exposure>>& b) {
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t s = 0; s < a.size(); ++s) {
    ASSERT_EQ(a[s].size(), b[s].size());
    for (std::size_t j = 0; j < a[s].size(); ++j) {
      EXPECT_EQ(a[s][j].sel_a_db, b[s][j].sel_a_db) << "set " << s << " observer " << j;
      EXPECT_EQ(a[s][j].sel_z_db, b[s][j].sel_z_db) << "set " << s << " observer " << j;
      EXPECT_EQ(a[s][j].lasmax_db, b[s][j].lasmax_db) << "set " << s << " observer " << j;
      EXPECT_EQ(a[s][j].lafmax_db, b[s][j].lafmax_db) << "set " << s << " observer " << j;
      EXPECT_EQ(a[s][j].t_lasmax_s, b[s][j].t_lasmax_s) << "set " << s << " observer " << j;
      EXPECT_EQ(a[s][j].duration_10db_s, b[s][j].duration_10db_s) << "set " << s << " observer " << j;
    }
  }
}

TEST(FlyoverStream, ChunksOfRowsGiveTheExposuresOfTheWholeSet) {
  Case along_y = ReadConfig(kSmall);
  along_y.flight->waypoints = {{0.0, -250.0, 60.96}, {0.0, 250.0, 60.96}};
  Case backwards = along_y;
  backwards.flight->waypoints = {{0.0, 250.0, 60.96}, {0.0, -250.0, 60.96}};
  Case legs = TwoLegs(ReadConfig(kSmall), nullptr, nullptr);
  const std::vector<std::pair<const char*, Case>> cases{
      {"along +X", ReadConfig(kSmall)}, {"along +Y", along_y}, {"along -Y", backwards}, {"two legs", legs}};
  for (const auto& [name, rc] : cases) {
    SCOPED_TRACE(name);
    FlyoverOptions rows;
    rows.chunk_points = 1;
    std::size_t whole_blocks = 0, row_blocks = 0;
    FlyoverSummary whole_summary, row_summary;
    const auto whole = Fly(rc, 2, {}, &whole_summary, &whole_blocks);
    const auto chunked = Fly(rc, 2, rows, &row_summary, &row_blocks);
    EXPECT_EQ(whole_blocks, whole.size()) << "a small set is one chunk";
    EXPECT_EQ(row_blocks, 3u + 13u) << "the three points one by one, the grid row by row";
    ExpectSameExposures(whole, chunked);
    EXPECT_EQ(whole_summary.hub_relative_points, row_summary.hub_relative_points)
        << "no point evaluated twice";
  }
}

TEST(FlyoverStream, HistoriesInChunksAreTheHistoriesOfTheWholeSet) {
  Case along_y = ReadConfig(kSmall);
  along_y.flight->waypoints = {{0.0, -250.0, 60.96}, {0.0, 250.0, 60.96}};
  for (const Case& rc : {ReadConfig(kSmall), along_y}) {
    std::vector<std::vector<ObserverHistory>> runs;
    std::vector<std::vector<std::vector<Exposure>>> exposures;
    for (std::size_t chunk_points : {std::size_t{0}, std::size_t{1}}) {
      KeepHistories keep;
      FlyoverOptions fo;
      fo.chunk_points = chunk_points;
      fo.history.observers = {2, 4, 60, 224};  // a point, the grid's first, a middle and the last observer
      fo.history.sinks = {&keep};
      exposures.push_back(Fly(rc, 2, fo));
      runs.push_back(keep.histories);
    }
    ExpectSameExposures(exposures[0], exposures[1]);
    ASSERT_EQ(runs[0].size(), 4u);
    ASSERT_EQ(runs[1].size(), 4u);
    for (std::size_t h = 0; h < 4; ++h) {
      const ObserverHistory &a = runs[0][h], &b = runs[1][h];
      EXPECT_EQ(a.observer, b.observer);
      ASSERT_EQ(a.steps.size(), b.steps.size());
      for (std::size_t n = 0; n < a.steps.size(); ++n) {
        EXPECT_EQ(a.steps[n].t_s, b.steps[n].t_s);
        EXPECT_EQ(a.steps[n].sample.ms_a, b.steps[n].sample.ms_a);
        EXPECT_EQ(a.steps[n].spl_db, b.steps[n].spl_db);
        EXPECT_EQ(a.steps[n].phase_rad, b.steps[n].phase_rad);
      }
    }
  }
}

// A sink whose Finish fails, as a full disk at the end would.
class FailsAtTheEnd final : public ExposureSink {
 public:
  void WriteBlock(const ExposureBlock&) override {}
  void Finish(const ConvergenceSummary&) override { throw std::runtime_error("cannot write the last output"); }
};

TEST(FlyoverOutputs, ASinkThatFailsAtTheEndCommitsNoOtherOutput) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() / ("heron_flyover_all_or_nothing_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  const Case rc = ReadCase(kSmall);
  RunOptions options;
  options.threads = 2;
  {
    FlyoverHdf5Sink hdf5((dir / "out.h5").string(), rc, options, "test", 1);
    FlyoverCsvSink csv((dir / "out.csv").string());
    FlyoverHistoryCsvSink history((dir / "history.csv").string());
    FailsAtTheEnd last;
    ExposureSink* sinks[] = {&hdf5, &csv, &last};
    FlyoverOptions fo;
    fo.history.observers = {1};
    fo.history.sinks = {&history};
    FlyoverSummary summary;
    EXPECT_THROW(RunFlyover(rc, options, sinks, &summary, {}, fo), std::runtime_error);
  }
  EXPECT_TRUE(fs::is_empty(dir)) << "no output committed, no temporary file left";
  fs::remove_all(dir);
}

// Settling: SEL_A at 10 harmonics is short of the settled value by far more
// than 0.01 dB on the fast rotor near its plane; the run evaluates at 20 and
// 40 and settles at K = 20, and its outputs are those of an explicit run at
// K = 40 bit for bit (the same evaluation).
TEST(FlyoverHarmonics, TheFastRotorSettlesAtTwentyAndGivesTheOutputsOfForty) {
  const Case rc = ReadConfig(kFastNear);
  FlyoverOptions settle;
  settle.settle_sel_a = true;
  FlyoverSummary s;
  const auto settled = Fly(rc, 2, settle, &s);
  EXPECT_EQ(s.harmonics, 40);
  EXPECT_EQ(s.settled_harmonics, 20);
  EXPECT_TRUE(s.warnings.empty());
  EXPECT_LT(s.sel_a_change_db, 0.01);
  EXPECT_NE(s.harmonics_criterion.find("SEL_A settled at K = 20 (within 0.01 dB of K = 40"), std::string::npos)
      << s.harmonics_criterion;
  EXPECT_NE(s.harmonics_criterion.find("evaluated at K = 20, 40)"), std::string::npos) << s.harmonics_criterion;
  EXPECT_NE(s.BriefReport().find("K = 40 harmonics, SEL_A settled at K = 20"), std::string::npos) << s.BriefReport();

  RunOptions options;
  options.threads = 2;
  Keep at10, at40;
  ExposureSink* sinks10[] = {&at10};
  ExposureSink* sinks40[] = {&at40};
  FlyoverSummary given;
  RunFlyover(rc, options, sinks10, &given, {}, {});
  EXPECT_EQ(given.harmonics, 10);
  EXPECT_EQ(given.harmonics_criterion, "as given");
  options.harmonics = 40;
  RunFlyover(rc, options, sinks40, &given, {}, {});
  ASSERT_EQ(settled.size(), 1u);
  ASSERT_EQ(settled[0].size(), 3u);
  for (std::size_t j = 0; j < 3; ++j) {
    EXPECT_EQ(settled[0][j].sel_a_db, at40.sets[0][j].sel_a_db) << j;
    EXPECT_EQ(settled[0][j].lafmax_db, at40.sets[0][j].lafmax_db) << j;
  }
  // The point 15 m off the track level with the hub: 0.35 dB short at K = 10.
  EXPECT_GT(settled[0][0].sel_a_db - at10.sets[0][0].sel_a_db, 0.1);
}

// The cap: with at most 20 harmonics the fast rotor's SEL_A has not settled
// (harmonics 11..20 add 0.35 dB); the outputs are K = 20's, with a warning
// naming the change and the observer.
TEST(FlyoverHarmonics, TheCapWarnsWhenSelAHasNotSettled) {
  const Case rc = ReadConfig(kFastNear);
  FlyoverOptions capped;
  capped.settle_sel_a = true;
  capped.settle_max_harmonics = 20;
  FlyoverSummary s;
  Fly(rc, 2, capped, &s);
  EXPECT_EQ(s.harmonics, 20);
  EXPECT_EQ(s.settled_harmonics, 0);
  EXPECT_GT(s.sel_a_change_db, 0.1);
  ASSERT_EQ(s.warnings.size(), 1u);
  EXPECT_EQ(s.warnings[0].rfind("SEL_A did not settle within 0.01 dB by K = 20 (largest change 0.3", 0), 0u)
      << s.warnings[0];
  EXPECT_NE(s.warnings[0].find(" dB at observer 1)"), std::string::npos) << s.warnings[0];
  EXPECT_NE(s.harmonics_criterion.find("SEL_A NOT settled at K = 10"), std::string::npos) << s.harmonics_criterion;
}

// The H-34 at its own 217 rpm on the small case settles at K = 10: one
// evaluation, at 20.
TEST(FlyoverHarmonics, TheSmallCaseSettlesAtTen) {
  const Case rc = ReadConfig(kSmall);
  FlyoverOptions settle;
  settle.settle_sel_a = true;
  FlyoverSummary s;
  Fly(rc, 2, settle, &s);
  EXPECT_EQ(s.settled_harmonics, 10);
  EXPECT_EQ(s.harmonics, 20);
  EXPECT_NE(s.harmonics_criterion.find("evaluated at K = 20)"), std::string::npos) << s.harmonics_criterion;
}

}  // namespace
}  // namespace heron
