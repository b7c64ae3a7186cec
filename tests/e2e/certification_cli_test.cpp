// The certification microphones as a user runs them: the shipped example
// (configs/h34-certification.toml) gives every microphone a finite EPNL
// whose 10 dB-down window the path holds, prints them with the flight's
// certification level (the mean of the three), and the centre microphone's
// EPNL is what `heron metrics epnl` finds in its own --band-history (an
// independent path: the records written out as text, read back and put
// through the metrics command; within 6e-4 dB, the 3 decimals it prints).
// And each flyover observer's band spectrum at PNLTM (HDF5
// band_spl_at_pnltm) is exactly its band history's record at t_pnltm: the
// same doubles, the CSV's shortest text reading back bit for bit.
#include <gtest/gtest.h>
#include <hdf5.h>
#include <hdf5_hl.h>
#include <sys/wait.h>
#include <unistd.h>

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

const fs::path kSource = HERON_SOURCE_DIR;
const fs::path kExample = kSource / "configs" / "h34-certification.toml";
// Three listed points, then a 17 x 13 grid (tests/data/flyover).
const fs::path kSmall = kSource / "tests" / "data" / "flyover" / "h34-flyover-small.toml";

class CertificationCli : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("heron_certification_cli_" +
                                        std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()) +
                                        "_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  // Runs heron in dir_ with `arguments`; the exit status, stdout in out_, stderr in err_.
  int Heron(const std::string& arguments) {
    const std::string command = "cd '" + dir_.string() + "' && '" + HERON_EXECUTABLE + "' " + arguments +
                                " </dev/null >stdout.txt 2>stderr.txt";
    const int status = std::system(command.c_str());
    out_ = Text("stdout.txt");
    err_ = Text("stderr.txt");
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  }
  std::string Text(const std::string& name) const {
    std::ifstream in(dir_ / name);
    std::stringstream text;
    text << in.rdbuf();
    return text.str();
  }
  std::vector<std::vector<std::string>> Rows(const std::string& name) const {
    std::ifstream in(dir_ / name);
    std::vector<std::vector<std::string>> rows;
    for (std::string line; std::getline(in, line);) {
      std::vector<std::string> fields;
      std::stringstream row(line + ",");
      for (std::string f; std::getline(row, f, ',');) fields.push_back(f);
      rows.push_back(fields);
    }
    return rows;
  }
  fs::path dir_;
  std::string out_, err_;
};

TEST_F(CertificationCli, ExampleGivesEveryMicrophoneAnUnclippedEpnlThatItsBandHistoryReproduces) {
  ASSERT_EQ(Heron("run '" + kExample.string() + "' --csv out.csv --band-history centre.csv --observer 1"), 0) << err_;
  const auto csv = Rows("out.csv");
  ASSERT_EQ(csv.size(), 4u) << "a header and the three microphones";
  ASSERT_EQ(csv[0][10], "epnl_db");
  ASSERT_EQ(csv[0][13], "epnl_clipped");
  std::vector<double> epnl;
  for (std::size_t i = 1; i < 4; ++i) {
    ASSERT_FALSE(csv[i][10].empty()) << "microphone " << i << " has an EPNL";
    const double e = std::stod(csv[i][10]);
    EXPECT_TRUE(std::isfinite(e)) << csv[i][10];
    EXPECT_EQ(csv[i][13], "0") << "microphone " << i << ": the path holds its whole 10 dB-down window";
    epnl.push_back(e);
  }
  // Centre on the track, left at +Y (flying +X), right at -Y, 1.2 m up.
  EXPECT_EQ(csv[1][2] + " " + csv[1][3], "0 1.2");
  EXPECT_EQ(csv[2][2], "150");
  EXPECT_EQ(csv[3][2], "-150");

  // The summary: each microphone's EPNL to 2 decimals, and the mean.
  for (std::size_t i = 0; i < 3; ++i) {
    const char* name[] = {"centre", "left", "right"};
    const std::regex row(std::string("heron:   ") + name[i] + " +[-0-9.]+ +[-0-9.]+ +([-0-9.]+) +([-0-9.]+) +([-0-9.]+)");
    std::smatch m;
    ASSERT_TRUE(std::regex_search(err_, m, row)) << name[i] << ": " << err_;
    EXPECT_NEAR(std::stod(m[1]), epnl[i], 0.005 + 1e-9) << name[i];
    EXPECT_NEAR(std::stod(m[1]), std::stod(m[2]) + std::stod(m[3]), 0.015) << name[i] << ": EPNL = PNLTM + D";
  }
  std::smatch level;
  ASSERT_TRUE(std::regex_search(err_, level, std::regex("certification level ([-0-9.]+) EPNdB"))) << err_;
  EXPECT_NEAR(std::stod(level[1]), (epnl[0] + epnl[1] + epnl[2]) / 3.0, 0.005 + 1e-9);
  EXPECT_EQ(err_.find("tone correction from"), std::string::npos) << "the helicopter's is not named: " << err_;

  // The centre's band records through `heron metrics epnl`.
  const std::string command = "cd '" + dir_.string() + "' && '" + HERON_EXECUTABLE +
                              "' metrics epnl centre.csv >epnl.csv 2>stderr.txt";
  ASSERT_EQ(std::system(command.c_str()), 0) << Text("stderr.txt");
  const auto metrics = Rows("epnl.csv");
  ASSERT_EQ(metrics.size(), 2u);
  ASSERT_EQ(metrics[0][1], "epnl_db");
  EXPECT_NEAR(std::stod(metrics[1][1]), epnl[0], 6e-4);
  EXPECT_NEAR(std::stod(metrics[1][0]), std::stod(csv[1][11]), 6e-4) << "pnltm";
  EXPECT_EQ(metrics[1][7], "0") << "not clipped";

  ASSERT_EQ(Heron("run '" + kExample.string() + "' --csv out.csv -q"), 0) << err_;
  EXPECT_EQ(err_.find("certification"), std::string::npos) << "-q: no summary: " << err_;
}

// With --aeroplane the summary says which tone correction it used.
TEST_F(CertificationCli, AeroplaneSummaryNamesItsToneCorrection) {
  ASSERT_EQ(Heron("run '" + kExample.string() + "' --csv out.csv --aeroplane"), 0) << err_;
  EXPECT_NE(err_.find("microphones 1.20 m up; tone correction from 80 Hz (--aeroplane)"), std::string::npos) << err_;
  EXPECT_NE(err_.find("certification level"), std::string::npos) << err_;
}

TEST_F(CertificationCli, BandSpectrumAtPnltmIsTheBandHistorysRecordAtPnltm) {
  // Observer 2: a listed point; observer 3 + 6 * 17 + 8 + 1 = 114: the grid's
  // row 6, column 8.
  ASSERT_EQ(Heron("run '" + kSmall.string() + "' -o out.h5 --harmonics 10 --band-history bands.csv --observer 2,114"),
            0)
      << err_;
  const hid_t file = H5Fopen((dir_ / "out.h5").c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  ASSERT_GE(file, 0);
  const auto read = [&](const std::string& path, std::size_t n) {
    std::vector<double> v(n);
    EXPECT_GE(H5LTread_dataset_double(file, path.c_str(), v.data()), 0) << path;
    return v;
  };
  const std::vector<double> band_hz = read("/points/band_hz", 34);
  const std::vector<double> points = read("/points/band_spl_at_pnltm", 34 * 3);
  const std::vector<double> grid = read("/ground/band_spl_at_pnltm", 34 * 13 * 17);
  const std::vector<double> t_points = read("/points/t_pnltm", 3), t_grid = read("/ground/t_pnltm", 13 * 17);
  int rank = 0;
  ASSERT_GE(H5LTget_dataset_ndims(file, "/ground/band_spl_at_pnltm", &rank), 0);
  EXPECT_EQ(rank, 3) << "(band, y, x)";
  H5Fclose(file);
  struct Observer {
    int number;
    double t;
    std::vector<double> levels;  // 34 bands
  };
  std::vector<Observer> observers(2);
  observers[0] = {2, t_points[1], {}};
  observers[1] = {114, t_grid[6 * 17 + 8], {}};
  for (int b = 0; b < 34; ++b) {
    observers[0].levels.push_back(points[static_cast<std::size_t>(b) * 3 + 1]);
    observers[1].levels.push_back(grid[static_cast<std::size_t>(b) * 13 * 17 + 6 * 17 + 8]);
  }
  const auto history = Rows("bands.csv");
  ASSERT_GT(history.size(), 2u);
  for (const Observer& o : observers) {
    ASSERT_TRUE(std::isfinite(o.t)) << "observer " << o.number << " has a PNLTM";
    const std::vector<std::string>* record = nullptr;
    for (const auto& row : history)
      if (row[0] == std::to_string(o.number) && std::stod(row[1]) == o.t) record = &row;
    ASSERT_NE(record, nullptr) << "observer " << o.number << ": a record centred at t_pnltm = " << o.t;
    int certification = 0, levels = 0;
    for (int b = 0; b < 34; ++b) {
      const double fill = 9.969209968386869e36, value = o.levels[static_cast<std::size_t>(b)];
      // The band's column in the history: L_<nominal Hz>.
      std::size_t column = 0;
      for (std::size_t c = 2; c < history[0].size(); ++c) {
        const std::string& name = history[0][c];
        if (name.size() > 2 && std::stod(name.substr(2)) == band_hz[static_cast<std::size_t>(b)]) column = c;
      }
      if (column == 0) {
        EXPECT_EQ(value, fill) << "observer " << o.number << ": band " << band_hz[static_cast<std::size_t>(b)]
                               << " Hz is not a certification band";
        continue;
      }
      ++certification;
      const std::string& field = (*record)[column];
      if (field.empty()) EXPECT_EQ(value, fill) << "no energy: the fill";
      else EXPECT_EQ(value, std::stod(field)) << "observer " << o.number << ", " << history[0][column];
      levels += field.empty() ? 0 : 1;
    }
    EXPECT_EQ(certification, 24) << "50 Hz .. 10 kHz";
    EXPECT_GE(levels, 5) << "observer " << o.number << ": the rotor's harmonics fill the low bands";
  }
}

}  // namespace
