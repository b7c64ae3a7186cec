// `heron run` on a case with [flight], as a user runs it: the CSV's header
// and rows, the HDF5 file's datasets and track, options a flyover refuses.
// (Bad [flight] inputs are in tests/data/bad/flight-*.toml, run by cli_test.)
#include <gtest/gtest.h>
#include <hdf5.h>
#include <hdf5_hl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <limits>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

namespace {

namespace fs = std::filesystem;

const fs::path kSmall = fs::path(HERON_SOURCE_DIR) / "tests" / "data" / "flyover" / "h34-flyover-small.toml";
// The small case with a tail rotor (the file says why).
const fs::path kTail = fs::path(HERON_SOURCE_DIR) / "tests" / "data" / "flyover" / "h34-tail-flyover-small.toml";
// SEL_A needs 20 harmonics here (the file says why).
const fs::path kFastNear = fs::path(HERON_SOURCE_DIR) / "tests" / "data" / "flyover" / "h34-fast-near.toml";

class FlyoverCli : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("heron_flyover_cli_" +
                                        std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()) +
                                        "_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_ / "work");
  }
  void TearDown() override { fs::remove_all(dir_); }
  // Runs heron in work/ with `arguments`; returns the exit status, stderr in err_.
  int Heron(const std::string& arguments) {
    const std::string command = "cd '" + (dir_ / "work").string() + "' && '" + HERON_EXECUTABLE + "' " + arguments +
                                " </dev/null >/dev/null 2>'" + (dir_ / "stderr").string() + "'";
    const int status = std::system(command.c_str());
    std::ifstream in(dir_ / "stderr");
    std::stringstream text;
    text << in.rdbuf();
    err_ = text.str();
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  }
  std::vector<std::string> Lines(const std::string& name) const {
    std::ifstream in(dir_ / "work" / name);
    std::vector<std::string> lines;
    for (std::string line; std::getline(in, line);) lines.push_back(line);
    return lines;
  }
  fs::path dir_;
  std::string err_;
};

TEST_F(FlyoverCli, CsvHasTheExposureHeaderAndOneRowPerObserverNumberedThroughTheRun) {
  ASSERT_EQ(Heron("run '" + kSmall.string() + "' --csv out.csv -o out.h5 --threads 2"), 0) << err_;
  const std::vector<std::string> lines = Lines("out.csv");
  ASSERT_FALSE(lines.empty());
  EXPECT_EQ(lines[0],
            "observer,x_m,y_m,z_m,sel_a_db,sel_z_db,lasmax_db,lafmax_db,t_lasmax_s,duration_10db_s,"
            "epnl_db,pnltm_db,t_pnltm_s,epnl_clipped");
  // 3 listed observers, then the 17 x 13 grid (50 m over 800 m x 600 m).
  ASSERT_EQ(lines.size(), 1u + 3u + 17u * 13u);
  for (std::size_t i = 1; i < lines.size(); ++i) {
    EXPECT_EQ(lines[i].substr(0, lines[i].find(',')), std::to_string(i)) << "observers numbered 1..J in input order";
  }
  EXPECT_EQ(lines[1].rfind("1,0,0,0,", 0), 0u) << lines[1];
  EXPECT_NE(err_.find("flyover: 224 observers in 2 set(s), 1 leg(s)"), std::string::npos) << err_;
}

TEST_F(FlyoverCli, Hdf5HoldsTheMetricsOnTheSetsDimensionsAndTheTrack) {
  ASSERT_EQ(Heron("run '" + kSmall.string() + "' -o out.h5"), 0) << err_;
  const hid_t file = H5Fopen((dir_ / "work" / "out.h5").c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  ASSERT_GE(file, 0);
  for (const char* name : {"sel_a", "sel_z", "lasmax", "lafmax", "t_lasmax", "duration_10db"}) {
    const std::string path = std::string("/ground/") + name;
    hsize_t dims[2] = {0, 0};
    int rank = 0;
    ASSERT_GE(H5LTget_dataset_ndims(file, path.c_str(), &rank), 0) << path;
    ASSERT_EQ(rank, 2) << path;
    ASSERT_GE(H5LTget_dataset_info(file, path.c_str(), dims, nullptr, nullptr), 0);
    EXPECT_EQ(dims[0], 13u) << path << ": (y, x)";
    EXPECT_EQ(dims[1], 17u) << path;
    char units[16] = {};
    ASSERT_GE(H5LTget_attribute_string(file, path.c_str(), "units", units), 0) << path;
    EXPECT_STREQ(units, name[0] == 't' || name[0] == 'd' ? "s" : "dB") << path;
    int list_rank = 0;
    ASSERT_GE(H5LTget_dataset_ndims(file, (std::string("/points/") + name).c_str(), &list_rank), 0);
    EXPECT_EQ(list_rank, 1) << "a list's metrics are on (observer)";
  }
  double times[2] = {0, 0}, xs[2] = {0, 0};
  ASSERT_GE(H5LTread_dataset_double(file, "/track_time", times), 0);
  ASSERT_GE(H5LTread_dataset_double(file, "/track_x", xs), 0);
  EXPECT_EQ(times[0], 0.0);
  EXPECT_NEAR(times[1], 600.0 / 20.574, 1e-9) << "600 m at 20.574 m/s";
  EXPECT_EQ(xs[0], -300.0);
  EXPECT_EQ(xs[1], 300.0);
  H5Fclose(file);
}

TEST_F(FlyoverCli, EveryMetricCarriesTheFillValueOfTheSnapshotLevels) {
  ASSERT_EQ(Heron("run '" + kSmall.string() + "' -o out.h5"), 0) << err_;
  const hid_t file = H5Fopen((dir_ / "work" / "out.h5").c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  ASSERT_GE(file, 0);
  for (const char* set : {"/points/", "/ground/"}) {
    for (const char* name : {"sel_a", "sel_z", "lasmax", "lafmax", "t_lasmax", "duration_10db"}) {
      const std::string path = set + std::string(name);
      double fill = 0.0;
      ASSERT_GE(H5LTget_attribute_double(file, path.c_str(), "_FillValue", &fill), 0) << path << ": no _FillValue";
      EXPECT_EQ(fill, 9.969209968386869e36) << path << ": netCDF's default for doubles, as docs/OUTPUT-FORMAT.md";
    }
  }
  H5Fclose(file);
}

// The breakdown of a two-rotor case: per rotor the four levels, named as a
// snapshot file's per-source levels (oaspl_rotor1), with the attributes and
// _FillValue of the totals, the group's `sources` naming them; the CSV's
// columns after the totals. A rotor silent everywhere holds the fill (an
// empty CSV field). A one-rotor case writes none (its tests above pin its
// header and variables as before).
TEST_F(FlyoverCli, TwoRotorsWriteEachRotorsLevelsBesideTheTotals) {
  // Rotor 2 silent: the tail rotor's loads removed from a copy of the case.
  std::ifstream in(kTail);
  std::stringstream text;
  text << in.rdbuf();
  std::string silent = text.str();
  silent = std::regex_replace(silent, std::regex(R"(normal_force = \{ cos = \[[0-9.]+, [0-9.]+, [0-9.]+\], sin = \[[0-9.]+, [0-9.]+\] \})"),
                              "normal_force = { cos = [0.0] }");
  silent = std::regex_replace(silent, std::regex(R"(tangential_force = \{ cos = \[-[0-9.]+\] \})"), "");
  ASSERT_NE(silent, text.str());
  std::ofstream(dir_ / "work" / "silent-tail.toml") << silent;
  for (const std::string& case_file : {kTail.string(), std::string("silent-tail.toml")}) {
    SCOPED_TRACE(case_file);
    ASSERT_EQ(Heron("run '" + case_file + "' --csv out.csv -o out.h5 --harmonics 10 --threads 2"), 0) << err_;
    const std::vector<std::string> lines = Lines("out.csv");
    ASSERT_EQ(lines.size(), 1u + 3u + 17u * 13u);
    EXPECT_EQ(lines[0],
              "observer,x_m,y_m,z_m,sel_a_db,sel_z_db,lasmax_db,lafmax_db,t_lasmax_s,duration_10db_s,"
              "epnl_db,pnltm_db,t_pnltm_s,epnl_clipped,"
              "sel_a_rotor1_db,sel_z_rotor1_db,lasmax_rotor1_db,lafmax_rotor1_db,"
              "sel_a_rotor2_db,sel_z_rotor2_db,lasmax_rotor2_db,lafmax_rotor2_db");
    const bool tail_silent = case_file == "silent-tail.toml";
    for (std::size_t i = 1; i < lines.size(); ++i) {
      const std::size_t commas = static_cast<std::size_t>(std::count(lines[i].begin(), lines[i].end(), ','));
      ASSERT_EQ(commas, 21u) << lines[i];
      if (tail_silent) {
        EXPECT_EQ(lines[i].substr(lines[i].size() - 4), ",,,,") << "no level: empty fields";
      }
    }
    const hid_t file = H5Fopen((dir_ / "work" / "out.h5").c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
    ASSERT_GE(file, 0);
    char sources[64] = {};
    ASSERT_GE(H5LTget_attribute_string(file, "/ground", "sources", sources), 0);
    EXPECT_STREQ(sources, "rotor1,rotor2");
    for (const char* set : {"/points/", "/ground/"}) {
      for (const char* level : {"sel_a", "sel_z", "lasmax", "lafmax"}) {
        for (const char* tag : {"rotor1", "rotor2"}) {
          const std::string path = set + std::string(level) + "_" + tag;
          double fill = 0.0;
          ASSERT_GE(H5LTget_attribute_double(file, path.c_str(), "_FillValue", &fill), 0) << path;
          EXPECT_EQ(fill, 9.969209968386869e36) << path;
          char units[8] = {}, long_name[160] = {};
          ASSERT_GE(H5LTget_attribute_string(file, path.c_str(), "units", units), 0) << path;
          EXPECT_STREQ(units, "dB") << path;
          ASSERT_GE(H5LTget_attribute_string(file, path.c_str(), "long_name", long_name), 0) << path;
          EXPECT_NE(std::string(long_name).find(std::string("rotor ") + tag[5] + " alone"), std::string::npos)
              << long_name;
          int rank = 0;
          ASSERT_GE(H5LTget_dataset_ndims(file, path.c_str(), &rank), 0) << path;
          EXPECT_EQ(rank, set[1] == 'g' ? 2 : 1) << path << ": on the set's dimensions";
        }
      }
    }
    std::vector<double> tail(13 * 17), main(13 * 17);
    ASSERT_GE(H5LTread_dataset_double(file, "/ground/sel_a_rotor2", tail.data()), 0);
    ASSERT_GE(H5LTread_dataset_double(file, "/ground/sel_a_rotor1", main.data()), 0);
    for (std::size_t i = 0; i < tail.size(); ++i) {
      if (tail_silent) {
        EXPECT_EQ(tail[i], 9.969209968386869e36) << "a silent rotor holds the fill";
      } else {
        EXPECT_LT(tail[i], 1e3) << "a level";
      }
      EXPECT_LT(main[i], 1e3);
    }
    H5Fclose(file);
  }
  // heron export takes a rotor's level as a snapshot file's: --source TAG.
  EXPECT_EQ(Heron("export out.h5 --level sel_a --source rotor1 --geotiff rotor1.tif"), 0) << err_;
  EXPECT_NE(err_.find("/ground/sel_a_rotor1"), std::string::npos) << err_;
  // One rotor: no breakdown, no `sources`.
  ASSERT_EQ(Heron("run '" + kSmall.string() + "' -o one.h5 --harmonics 10"), 0) << err_;
  EXPECT_EQ(Heron("export one.h5 --level sel_a --source rotor1 --geotiff one.tif"), 2) << err_;
  const hid_t file = H5Fopen((dir_ / "work" / "one.h5").c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  ASSERT_GE(file, 0);
  EXPECT_EQ(H5Lexists(file, "/ground/sel_a_rotor1", H5P_DEFAULT), 0);
  EXPECT_EQ(H5Aexists_by_name(file, "/ground", "sources", H5P_DEFAULT), 0);
  H5Fclose(file);
}

TEST_F(FlyoverCli, ReportIsRefusedBeforeAnyOutputIsWritten) {
  EXPECT_EQ(Heron("run '" + kSmall.string() + "' --report -o out.h5"), 2);
  EXPECT_NE(err_.find("--report: expected a case without [flight]"), std::string::npos) << err_;
  EXPECT_TRUE(fs::is_empty(dir_ / "work")) << "no output file";
}

// Splits a CSV line; empty fields (no level) read as -infinity.
std::vector<double> Fields(const std::string& line) {
  std::vector<double> values;
  std::stringstream in(line);
  for (std::string field; std::getline(in, field, ',');)
    values.push_back(field.empty() ? -std::numeric_limits<double>::infinity() : std::stod(field));
  if (!line.empty() && line.back() == ',') values.push_back(-std::numeric_limits<double>::infinity());
  return values;
}

// Two blade rotors: configs/h34-certification.toml with the README's tail
// rotor (trimmed against the main rotor's torque), its three microphones.
// Each rotor's SEL_A and SEL_Z add up, as energies, to the totals (the two
// turn at different rates: no coherent group); each rotor's own broadband
// is in its breakdown (the default terms against `--terms
// loading,thickness`: the main rotor's levels rise by over 20 dB, the tail
// rotor's at the side microphones by over 3 dB). At the centre microphone
// the tail rotor's broadband is nil: that microphone is in the tail rotor's
// disk plane, which holds every element's velocity and so the section
// frames' x and y (docs/BROADBAND.md, "The rotor sum"), where both BPM
// directivities vanish (sin^2 Phi_e = 0).
TEST_F(FlyoverCli, TwoBladeRotorsEachCarryTheirOwnBroadband) {
  std::ifstream in(fs::path(HERON_SOURCE_DIR) / "configs" / "h34-certification.toml");
  std::stringstream text;
  text << in.rdbuf();
  std::string c = text.str();
  const std::string main_rotor = "main_rotor = \"main\"\n";
  ASSERT_NE(c.find(main_rotor), std::string::npos);
  c.replace(c.find(main_rotor), main_rotor.size(), main_rotor + "tail_rotor = \"tail\"\ntail_arm = 11.0\n");
  c += R"(
[[rotor]]
name = "tail"
rpm = 1100.0
radius = 1.45
blades = 4
hub_position = [-1011.0, 0.0, 150.0]
rotation = "counterclockwise"
shaft_roll = 90.0

[rotor.blade]
azimuths = 36
[[rotor.blade.section]]
r_over_R = 0.2
chord = 0.18
[[rotor.blade.section]]
r_over_R = 1.0
chord = 0.18
)";
  std::ofstream(dir_ / "work" / "tail.toml") << c;
  ASSERT_EQ(Heron("run tail.toml --csv all.csv --threads 2"), 0) << err_;
  ASSERT_EQ(Heron("run tail.toml --csv tonal.csv --terms loading,thickness --threads 2"), 0) << err_;
  const std::vector<std::string> all = Lines("all.csv"), tonal = Lines("tonal.csv");
  ASSERT_EQ(all.size(), 4u);
  ASSERT_EQ(tonal.size(), 4u);
  ASSERT_NE(all[0].find("sel_a_rotor2_db"), std::string::npos) << all[0];
  ASSERT_EQ(all[0], tonal[0]);
  // Columns: 4 sel_a, 5 sel_z, then 14-17 rotor 1's and 18-21 rotor 2's four levels.
  auto energy = [](double db) { return std::pow(10.0, db / 10.0); };
  for (std::size_t i = 1; i < all.size(); ++i) {
    SCOPED_TRACE(all[i]);
    const std::vector<double> a = Fields(all[i]), t = Fields(tonal[i]);
    ASSERT_EQ(a.size(), 22u);
    ASSERT_EQ(t.size(), 22u);
    for (const std::vector<double>* v : {&a, &t}) {
      const std::vector<double>& f = *v;
      EXPECT_NEAR(energy(f[14]) + energy(f[18]), energy(f[4]), 1e-9 * energy(f[4])) << "SEL_A";
      EXPECT_NEAR(energy(f[15]) + energy(f[19]), energy(f[5]), 1e-9 * energy(f[5])) << "SEL_Z";
    }
    EXPECT_GT(a[14], t[14] + 20.0) << "the main rotor's broadband in its SEL_A";
    if (i == 1) {
      EXPECT_NEAR(a[18], t[18], 1e-9) << "the centre microphone, in the tail rotor's disk plane";
    } else {
      EXPECT_GT(a[18], t[18] + 3.0) << "the tail rotor's broadband in its SEL_A";
    }
  }
}

TEST_F(FlyoverCli, HistoryHasThePinnedHeaderAndTheStepsTheExposureWasComputedFrom) {
  // Observer 1 is a listed point (evaluated per observer and time), 114 the
  // grid point at (0, 0, 0) (served by the hub-relative map). The header
  // pinned is K = 10's: --harmonics 10 keeps K as given (without it the run
  // chooses K for SEL_A, 20 here).
  ASSERT_EQ(Heron("run '" + kSmall.string() + "' --harmonics 10 --csv out.csv --history history.csv --observer 114,1"),
            0)
      << err_;
  const std::vector<std::string> lines = Lines("history.csv");
  ASSERT_GT(lines.size(), 2u);
  std::string header = "observer,t_s,t_end_s,dt_s,hub_x_m,hub_y_m,hub_z_m,la_db,las_db,laf_db";
  for (int k = 1; k <= 10; ++k) header += ",l" + std::to_string(k) + "_db,f" + std::to_string(k) + "_hz";
  EXPECT_EQ(lines[0], header) << "docs/OUTPUT-FORMAT.md, \"Flyover histories\"";
  const std::vector<std::string> exposure = Lines("out.csv");
  std::size_t rows_seen = 0;
  for (int observer : {1, 114}) {
    SCOPED_TRACE("observer " + std::to_string(observer));
    const std::vector<double> metrics = Fields(exposure.at(static_cast<std::size_t>(observer)));
    double energy = 0.0, las_max = -1e300, laf_max = -1e300, t_at_max = 0.0, t_previous = -1e300;
    std::size_t rows = 0;
    for (std::size_t i = 1; i < lines.size(); ++i) {
      const std::vector<double> v = Fields(lines[i]);
      if (v[0] != observer) continue;
      ++rows;
      ASSERT_EQ(v.size(), 30u) << lines[i];
      EXPECT_GT(v[1], t_previous) << "rows in time order";
      t_previous = v[1];
      // The step held over [t_end - dt, t_end): within t_s -+ half the
      // largest step (0.5 s), cut at the ends to the window of arrivals.
      EXPECT_LE(v[2], v[1] + 0.25 + 1e-9) << lines[i];
      EXPECT_GE(v[2] - v[3], v[1] - 0.25 - 1e-9) << lines[i];
      // What the hub emitted on the track (y = 0, z = 60.96 m), before t_s.
      EXPECT_EQ(v[5], 0.0);
      EXPECT_EQ(v[6], 60.96);
      EXPECT_LT(v[4], -300.0 + 20.574 * v[1] + 1e-9);
      energy += 4e-10 * std::pow(10.0, v[7] / 10.0) * v[3];
      if (v[8] > las_max) las_max = v[8], t_at_max = v[2];
      laf_max = std::max(laf_max, v[9]);
      // Harmonic k at k times the first's received frequency (one source).
      for (int k = 2; k <= 10; ++k) EXPECT_NEAR(v[9 + 2 * k] / k, v[11], 1e-9 * v[11]) << lines[i];
    }
    rows_seen += rows;
    EXPECT_GT(rows, 50u) << "a step every 0.5 s or less over 29 s";
    // The same sums as the exposure: SEL_A from the held mean squares, LASmax
    // and its time from the same recursion (to the CSV's round-trip digits).
    EXPECT_NEAR(10.0 * std::log10(energy / 4e-10), metrics[4], 1e-9) << "SEL_A = 10 lg sum 10^(LA/10) dt";
    EXPECT_EQ(las_max, metrics[6]) << "max LAS = LASmax, the same doubles";
    EXPECT_EQ(t_at_max, metrics[8]) << "at t_lasmax";
    EXPECT_EQ(laf_max, metrics[7]) << "max LAF = LAFmax";
  }
  EXPECT_EQ(rows_seen + 1, lines.size()) << "only the requested observers";
}

// SEL_A column of a flyover CSV.
std::vector<double> SelA(const std::vector<std::string>& lines) {
  std::vector<double> sel_a;
  for (std::size_t i = 1; i < lines.size(); ++i) sel_a.push_back(Fields(lines[i]).at(4));
  return sel_a;
}

std::string RootAttribute(const fs::path& path, const char* name) {
  const hid_t file = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  if (file < 0) return "(no file)";
  char text[1024] = "";
  hsize_t dims = 0;
  H5T_class_t type_class;
  size_t size = 0;
  std::string value = "(no attribute)";
  if (H5LTget_attribute_info(file, "/", name, &dims, &type_class, &size) >= 0 && size < sizeof text &&
      H5LTget_attribute_string(file, "/", name, text) >= 0)
    value = text;
  H5Fclose(file);
  return value;
}

TEST_F(FlyoverCli, WithoutHarmonicsTheRunRaisesKUntilSelASettles) {
  // At K = 10 SEL_A is short by more than 0.01 dB (0.35 dB at the point 15 m
  // off the track level with the hub); the default run settles at K = 20
  // (harmonics 21..40 add 1e-4 dB) and its SEL_A is within 0.01 dB (the
  // criterion) of a run at 160 harmonics at every observer.
  ASSERT_EQ(Heron("run '" + kFastNear.string() + "' --csv k10.csv --harmonics 10"), 0) << err_;
  ASSERT_EQ(Heron("run '" + kFastNear.string() + "' --csv k160.csv --harmonics 160"), 0) << err_;
  ASSERT_EQ(Heron("run '" + kFastNear.string() + "' --csv default.csv -o default.h5 --history h.csv --observer 1"),
            0)
      << err_;
  EXPECT_NE(err_.find("; K = 40 harmonics, SEL_A settled at K = 20 (within 0.01 dB of K = 40: largest change "),
            std::string::npos)
      << err_;
  EXPECT_NE(err_.find("evaluated at K = 20, 40)"), std::string::npos) << err_;
  EXPECT_EQ(err_.find("warning"), std::string::npos) << err_;
  const std::vector<double> k10 = SelA(Lines("k10.csv")), k160 = SelA(Lines("k160.csv")),
                            settled = SelA(Lines("default.csv"));
  ASSERT_EQ(k10.size(), 3u);
  ASSERT_EQ(settled.size(), 3u);
  ASSERT_EQ(k160.size(), 3u);
  double short_at_10 = 0.0;
  for (std::size_t j = 0; j < 3; ++j) {
    short_at_10 = std::max(short_at_10, k160[j] - k10[j]);
    EXPECT_NEAR(settled[j], k160[j], 0.01) << "observer " << j + 1;
  }
  EXPECT_GT(short_at_10, 0.01) << "K = 10 cuts SEL_A here";
  EXPECT_EQ(RootAttribute(dir_ / "work" / "default.h5", "harmonics"), "1..40");
  EXPECT_EQ(RootAttribute(dir_ / "work" / "default.h5", "harmonics_sel_a_criterion").rfind(
                "SEL_A settled at K = 20 (within 0.01 dB of K = 40: largest change ", 0),
            0u);
  // The history is the chosen evaluation's: 40 harmonics per step.
  const std::vector<std::string> history = Lines("h.csv");
  ASSERT_GT(history.size(), 1u);
  EXPECT_NE(history[0].find(",l40_db,f40_hz"), std::string::npos);
  EXPECT_EQ(history[0].find("l41_db"), std::string::npos);
}

TEST_F(FlyoverCli, TheSmallCaseSettlesAtTenAndAGivenKIsUsedAsGiven) {
  ASSERT_EQ(Heron("run '" + kSmall.string() + "' --csv default.csv"), 0) << err_;
  EXPECT_NE(err_.find("; K = 20 harmonics, SEL_A settled at K = 10 (within 0.01 dB of K = 20"), std::string::npos)
      << err_;
  EXPECT_NE(err_.find("evaluated at K = 20)"), std::string::npos) << err_;
  ASSERT_EQ(Heron("run '" + kSmall.string() + "' --harmonics 10 -o given.h5"), 0) << err_;
  EXPECT_NE(err_.find("; K = 10 harmonics, as given"), std::string::npos) << err_;
  EXPECT_EQ(RootAttribute(dir_ / "work" / "given.h5", "harmonics"), "1..10");
  EXPECT_EQ(RootAttribute(dir_ / "work" / "given.h5", "harmonics_sel_a_criterion"), "as given");
  ASSERT_EQ(Heron("run '" + kFastNear.string() + "' --harmonics 12 --csv given.csv"), 0) << err_;
  EXPECT_NE(err_.find("; K = 12 harmonics, as given"), std::string::npos) << err_;
}

TEST_F(FlyoverCli, HistoryAndWavRefuseBadObserversAndNonFlyoverCasesWritingNothing) {
  const std::string hover = (fs::path(HERON_SOURCE_DIR) / "tests" / "data" / "hover-axis.toml").string();
  const struct {
    std::string arguments, message;
  } cases[] = {
      {"'" + kSmall.string() + "' --history h.csv --observer 0", "--observer: expected observer numbers 1..224"},
      {"'" + kSmall.string() + "' --history h.csv --observer 1,225", "found 225"},
      {"'" + kSmall.string() + "' --history h.csv --observer 2,2", "expected each observer once"},
      {"'" + kSmall.string() + "' --wav s.wav --observer 1,2", "--wav: expected one --observer"},
      {"'" + kSmall.string() + "' --wav s.wav -o out.h5", "--wav: expected --observer"},
      {"'" + kSmall.string() + "' --observer 1 -o out.h5", "--observer: expected --history OUT.csv, --wav OUT.wav or --band-history OUT.csv"},
      {"'" + hover + "' --history h.csv --observer 1", "--history: expected a flyover case"},
      {"'" + hover + "' --wav s.wav --observer 1 --csv out.csv", "--wav: expected a flyover case"},
  };
  for (const auto& c : cases) {
    EXPECT_EQ(Heron("run " + c.arguments), 2) << c.arguments << "\n" << err_;
    EXPECT_NE(err_.find(c.message), std::string::npos) << c.arguments << "\n" << err_;
    EXPECT_TRUE(fs::is_empty(dir_ / "work")) << c.arguments << ": no output file, not even a temporary one";
  }
}

TEST_F(FlyoverCli, FlyoverThatDoesNotConvergeExitsThreeAsASnapshotRunDoes) {
  // 16 samples per revolution cannot resolve harmonics up to K B = 40.
  EXPECT_EQ(Heron("run '" + kSmall.string() + "' --samples 16 --csv out.csv"), 3) << err_;
  EXPECT_NE(err_.find("NOT CONVERGED"), std::string::npos) << err_;
  EXPECT_NE(err_.find("the convergence criterion failed"), std::string::npos) << err_;
  EXPECT_NE(err_.find("exit status 3"), std::string::npos) << err_;
  EXPECT_EQ(Lines("out.csv").size(), 1u + 3u + 17u * 13u) << "the outputs are still written";
  EXPECT_EQ(Heron("run '" + kSmall.string() + "' --csv out.csv"), 0) << "the automatic samples converge: " << err_;
}

TEST_F(FlyoverCli, OutputsThatAreInputsOrEachOtherAreRefusedBeforeAnything) {
  // A copy of the two-leg approach and the deck its second leg flies.
  const fs::path configs = fs::path(HERON_SOURCE_DIR) / "configs";
  fs::copy_file(configs / "h34-approach-legs.toml", dir_ / "work" / "legs.toml");
  fs::copy_file(configs / "h151.deck", dir_ / "work" / "h151.deck");
  const std::string legs = "run legs.toml";
  const struct {
    std::string arguments, message;
  } cases[] = {
      {legs + " --csv h151.deck", "--csv h151.deck: expected an output path other than the inputs, found the case "
                                  "file of flight.leg[1] (legs.toml:"},
      {legs + " -o ./h151.deck", "-o ./h151.deck: expected an output path other than the inputs"},
      {legs + " --history legs.toml --observer 1", "--history legs.toml: expected an output path other than the "
                                                   "inputs, found the case file legs.toml"},
      {legs + " --history h --wav h --observer 1", "--wav h: expected a path of its own for each output, found the "
                                                   "path of --history h"},
  };
  for (const auto& c : cases) {
    EXPECT_EQ(Heron(c.arguments), 2) << c.arguments << "\n" << err_;
    EXPECT_NE(err_.find(c.message), std::string::npos) << c.arguments << "\n" << err_;
    std::vector<std::string> names;
    for (const auto& e : fs::directory_iterator(dir_ / "work")) names.push_back(e.path().filename().string());
    std::sort(names.begin(), names.end());
    EXPECT_EQ(names, (std::vector<std::string>{"h151.deck", "legs.toml"})) << c.arguments;
  }
  std::ifstream deck(dir_ / "work" / "h151.deck"), original(configs / "h151.deck");
  std::stringstream a, b;
  a << deck.rdbuf();
  b << original.rdbuf();
  EXPECT_EQ(a.str(), b.str()) << "the leg's case is untouched";
}

TEST_F(FlyoverCli, SweepRefusesAnOutputThatIsALegsCaseFileBeforeComputingAny) {
  const fs::path configs = fs::path(HERON_SOURCE_DIR) / "configs";
  fs::copy_file(configs / "h34-approach-legs.toml", dir_ / "work" / "legs.toml");
  fs::copy_file(configs / "h151.deck", dir_ / "work" / "h151.deck");
  std::ofstream(dir_ / "work" / "list.txt") << "legs.toml\n";
  EXPECT_EQ(Heron("sweep list.txt -o ./h151.deck"), 2) << err_;
  EXPECT_NE(err_.find("case legs: -o ./h151.deck: expected an output path other than the inputs, found the case "
                      "file "),
            std::string::npos)
      << err_;
  EXPECT_NE(err_.find("of legs.toml:"), std::string::npos) << "the leg is named: " << err_;
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(dir_ / "work")) names.push_back(e.path().filename().string());
  std::sort(names.begin(), names.end());
  EXPECT_EQ(names, (std::vector<std::string>{"h151.deck", "legs.toml", "list.txt"}));
  std::ifstream deck(dir_ / "work" / "h151.deck"), original(configs / "h151.deck");
  std::stringstream a, b;
  a << deck.rdbuf();
  b << original.rdbuf();
  EXPECT_EQ(a.str(), b.str()) << "the leg's case is untouched";
}

// Off a terminal, progress lines on stderr every HERON_PROGRESS_INTERVAL_S
// (0 here: one after every block, so the test never waits on the clock),
// for flyovers (a block a grid row, HERON_FLYOVER_CHUNK_POINTS=1) and
// snapshot runs alike; -q silences them. Only their form and order are
// checked, never a time.
std::vector<std::size_t> ProgressCounts(const std::string& err, std::size_t& total) {
  static const std::regex line(
      "heron: progress: ([0-9,]+) of ([0-9,]+) observers \\(([0-9]+) %\\), [0-9hmins ]+ elapsed"
      "(, about [0-9hmins ]+ left)?");
  std::vector<std::size_t> counts;
  std::istringstream in(err);
  const auto number = [](std::string text) {
    text.erase(std::remove(text.begin(), text.end(), ','), text.end());
    return static_cast<std::size_t>(std::stoull(text));
  };
  for (std::string l; std::getline(in, l);) {
    if (l.rfind("heron: progress:", 0) != 0) continue;
    std::smatch m;
    EXPECT_TRUE(std::regex_match(l, m, line)) << l;
    if (m.empty()) continue;
    const std::size_t done = number(m[1].str());
    total = number(m[2].str());
    EXPECT_LE(done, total) << l;
    EXPECT_EQ(std::stoul(m[3].str()), 100 * done / total) << l;
    EXPECT_EQ(m[4].matched, done > 0 && done < total) << l << ": a time left while observers are left";
    counts.push_back(done);
  }
  return counts;
}

TEST_F(FlyoverCli, ProgressLinesOffATerminalAreWellFormedAndMonotonicAndQuietSilencesThem) {
  // Set for the commands this test runs, unset however it ends.
  struct Environment {
    Environment() {
      ::setenv("HERON_PROGRESS_INTERVAL_S", "0", 1);
      ::setenv("HERON_FLYOVER_CHUNK_POINTS", "1", 1);
    }
    ~Environment() {
      ::unsetenv("HERON_PROGRESS_INTERVAL_S");
      ::unsetenv("HERON_FLYOVER_CHUNK_POINTS");
    }
  } environment;
  const std::string snapshot = "'" + (fs::path(HERON_SOURCE_DIR) / "tests" / "data" / "hover-axis.toml").string() + "'";
  for (const std::string& run : {"run '" + kSmall.string() + "' --csv out.csv", "run " + snapshot + " --csv out.csv"}) {
    SCOPED_TRACE(run);
    ASSERT_EQ(Heron(run), 0) << err_;
    std::size_t total = 0;
    const std::vector<std::size_t> counts = ProgressCounts(err_, total);
    ASSERT_FALSE(counts.empty()) << err_;
    EXPECT_TRUE(std::is_sorted(counts.begin(), counts.end())) << err_;
    EXPECT_EQ(counts.back(), total) << "the last line after the last block";
    if (run.find(kSmall.string()) != std::string::npos) {
      EXPECT_EQ(total, 224u);
      EXPECT_EQ(counts.size(), 3u + 13u) << "a line a block: the three points, then the grid row by row";
    }
    ASSERT_EQ(Heron(run + " -q"), 0) << err_;
    EXPECT_EQ(err_.find("progress"), std::string::npos) << err_;
  }
}

}  // namespace

// The band history of --band-history is what EPNL was computed from:
// `heron metrics epnl` on it gives the flyover's epnl_db and pnltm_db (to
// the 3 decimals it prints), and t_pnltm_s is the centre of a record.
TEST_F(FlyoverCli, BandHistoryReproducesTheFlyoversEpnlThroughHeronMetrics) {
  ASSERT_EQ(Heron("run '" + kSmall.string() + "' --csv out.csv --band-history bands.csv --observer 1"), 0) << err_;
  const std::vector<std::string> csv = Lines("out.csv");
  ASSERT_GT(csv.size(), 1u);
  std::vector<std::string> f;
  {
    std::stringstream row(csv[1] + ",");
    for (std::string x; std::getline(row, x, ',');) f.push_back(x);
  }
  ASSERT_EQ(f.size(), 14u) << csv[1];
  ASSERT_FALSE(f[10].empty()) << "observer 1 has an EPNL: " << csv[1];
  const std::vector<std::string> bands = Lines("bands.csv");
  ASSERT_GT(bands.size(), 10u);
  EXPECT_EQ(bands[0].substr(0, 22), "observer,t_s,L_50,L_63");
  const std::string command = "cd '" + (dir_ / "work").string() + "' && '" + HERON_EXECUTABLE +
                              "' metrics epnl bands.csv >epnl.csv 2>'" + (dir_ / "stderr").string() + "'";
  ASSERT_EQ(std::system(command.c_str()), 0);
  const std::vector<std::string> epnl = Lines("epnl.csv");
  ASSERT_EQ(epnl.size(), 2u);
  std::vector<std::string> e;
  {
    std::stringstream row(epnl[1]);
    for (std::string x; std::getline(row, x, ',');) e.push_back(x);
  }
  EXPECT_NEAR(std::stod(e[0]), std::stod(f[11]), 6e-4) << "pnltm";
  EXPECT_NEAR(std::stod(e[1]), std::stod(f[10]), 6e-4) << "epnl";
  EXPECT_EQ(e[7], f[13]) << "clipped";
  const double t = std::stod(f[12]);
  EXPECT_NEAR(std::fmod(t, 0.5), 0.25, 1e-9) << "PNLTM's record centre";
}

// --aeroplane starts the tone correction at 80 Hz: the flyover's EPNL is
// then `heron metrics epnl --aeroplane` of its band history, which is the
// helicopter run's (the records do not depend on the procedure). Observer 2
// of the small case hears the rotor's 63 Hz band as a tone, corrected from
// 50 Hz only: its EPNL differs between the two.
TEST_F(FlyoverCli, AeroplaneEpnlIsHeronMetricsAeroplaneOfTheSameBandHistory) {
  const std::string run = "run '" + kSmall.string() + "' --harmonics 10 --band-history bands";
  ASSERT_EQ(Heron(run + "-h.csv --observer 2 --csv heli.csv"), 0) << err_;
  ASSERT_EQ(Heron(run + "-a.csv --observer 2 --csv plane.csv --aeroplane -o plane.h5"), 0) << err_;
  EXPECT_EQ(Lines("bands-h.csv"), Lines("bands-a.csv"));
  const auto field = [&](const std::string& file, std::size_t row, std::size_t column) {
    std::stringstream line(Lines(file).at(row) + ",");
    std::vector<std::string> f;
    for (std::string x; std::getline(line, x, ',');) f.push_back(x);
    return f.at(column);
  };
  const double heli = std::stod(field("heli.csv", 2, 10)), plane = std::stod(field("plane.csv", 2, 10));
  EXPECT_GT(std::abs(heli - plane), 0.1) << heli << " " << plane;
  for (const auto& [flag, want] : {std::pair{std::string(" --aeroplane"), plane}, std::pair{std::string(), heli}}) {
    const std::string command = "cd '" + (dir_ / "work").string() + "' && '" + HERON_EXECUTABLE +
                                "' metrics epnl bands-a.csv" + flag + " >epnl.csv 2>'" + (dir_ / "stderr").string() +
                                "'";
    ASSERT_EQ(std::system(command.c_str()), 0);
    EXPECT_NEAR(std::stod(field("epnl.csv", 1, 1)), want, 6e-4) << flag;
  }
}

TEST_F(FlyoverCli, AeroplaneIsRefusedWhereThereIsNoEpnl) {
  const fs::path configs = fs::path(HERON_SOURCE_DIR) / "configs";
  EXPECT_EQ(Heron("run '" + (configs / "h34-level-flight.toml").string() + "' --aeroplane -o x.h5"), 2);
  EXPECT_NE(err_.find("h34-level-flight.toml: --aeroplane: expected a flyover case (with [flight]: EPNL, whose "
                      "tone correction it starts at 80 Hz), found a case without [flight]"),
            std::string::npos)
      << err_;
  EXPECT_EQ(Heron("run '" + (configs / "heliport-day.toml").string() + "' --aeroplane -o x.h5"), 2);
  EXPECT_NE(err_.find("heliport-day.toml: --aeroplane: expected a flyover case"), std::string::npos) << err_;
  EXPECT_NE(err_.find("found an operations file (its day-night metrics have no EPNL)"), std::string::npos) << err_;
  EXPECT_FALSE(fs::exists(dir_ / "work" / "x.h5"));
}

TEST_F(FlyoverCli, BandHistoryNeedsObservers) {
  EXPECT_EQ(Heron("run '" + kSmall.string() + "' --band-history bands.csv"), 2);
  EXPECT_NE(err_.find("--band-history: expected --observer"), std::string::npos) << err_;
}
