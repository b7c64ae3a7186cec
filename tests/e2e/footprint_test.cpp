// Footprints through the command line: observer sets in a TOML case, the grid
// layout of the HDF5 file, and a grid that equals the same observers given as
// a point list, value for value.

#include <gtest/gtest.h>
#include <hdf5.h>
#include <hdf5_hl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace {

namespace fs = std::filesystem;
const fs::path kSource = HERON_SOURCE_DIR;

std::string ReadFile(const fs::path& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

// configs/h34-footprint.toml with its observer sets and georeference replaced.
std::string CaseWith(const std::string& sets) {
  std::string text = ReadFile(kSource / "configs" / "h34-footprint.toml");
  const auto a = text.find("[georeference]");
  const auto b = text.find("[[rotor]]");
  return text.substr(0, a) + sets + "\n" + text.substr(b);
}

std::vector<double> Read(hid_t file, const std::string& name) {
  int rank = 0;
  H5LTget_dataset_ndims(file, name.c_str(), &rank);
  std::vector<hsize_t> dims(rank > 0 ? rank : 1, 0);
  if (H5LTget_dataset_info(file, name.c_str(), dims.data(), nullptr, nullptr) < 0) return {};
  hsize_t n = 1;
  for (hsize_t d : dims) n *= d;
  std::vector<double> values(n);
  H5LTread_dataset_double(file, name.c_str(), values.data());
  return values;
}

class Footprint : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("heron_footprint_" + std::to_string(::getpid()) + "_" +
                                        ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  int Heron(const std::string& args, std::string* err = nullptr) {
    const std::string cmd = "cd '" + dir_.string() + "' && '" + std::string(HERON_EXECUTABLE) + "' " +
                            args + " -q 2> err.txt > out.txt";
    const int status = std::system(cmd.c_str());
    if (err) *err = ReadFile(dir_ / "err.txt");
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  }
  void Write(const std::string& name, const std::string& text) { std::ofstream(dir_ / name) << text; }
  fs::path dir_;
};

TEST_F(Footprint, GridEqualsTheSameObserversAsAPointList) {
  // 5 x 4 points at exact binary values: the list gives the same doubles.
  Write("grid.toml", CaseWith("[[observer_set]]\nname = \"ground\"\ntype = \"grid\"\n"
                              "x = [-200.0, 200.0]\ny = [-150.0, 150.0]\ncount = [5, 4]\nheight = 1.5\n"));
  std::string points;
  const double xs[] = {-200, -100, 0, 100, 200}, ys[] = {-150, -50, 50, 150};
  for (double y : ys)
    for (double x : xs) points += "[" + std::to_string(x) + ", " + std::to_string(y) + ", 1.5], ";
  Write("list.toml", CaseWith("[[observer_set]]\nname = \"mics\"\ntype = \"list\"\npoints = [" + points + "]\n"));
  std::string err;
  ASSERT_EQ(Heron("run grid.toml -o grid.h5", &err), 0) << err;
  ASSERT_EQ(Heron("run list.toml -o list.h5", &err), 0) << err;
  const hid_t g = H5Fopen((dir_ / "grid.h5").c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  const hid_t l = H5Fopen((dir_ / "list.h5").c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  ASSERT_GE(g, 0);
  ASSERT_GE(l, 0);
  EXPECT_EQ(Read(g, "/ground/x"), (std::vector<double>(std::begin(xs), std::end(xs))));
  EXPECT_EQ(Read(g, "/ground/y"), (std::vector<double>(std::begin(ys), std::end(ys))));
  for (const char* v : {"p_cos_rotor1", "p_sin_rotor1", "frequency_rotor1", "spl_rotor1", "oaspl", "dba"}) {
    // (harmonic, y, x) of the grid flattens to (harmonic, observer) of the
    // row-major list: the same numbers in the same order.
    const std::vector<double> grid = Read(g, std::string("/ground/") + v);
    const std::vector<double> list = Read(l, std::string("/mics/") + v);
    ASSERT_FALSE(grid.empty()) << v;
    EXPECT_EQ(grid, list) << v << ": a grid point must give exactly what the same point in a list gives";
  }
  hsize_t dims[3] = {0, 0, 0};
  H5LTget_dataset_info(g, "/ground/spl_rotor1", dims, nullptr, nullptr);
  EXPECT_EQ(dims[0], 10u);
  EXPECT_EQ(dims[1], 4u) << "y";
  EXPECT_EQ(dims[2], 5u) << "x";
  H5Fclose(g);
  H5Fclose(l);
}

TEST_F(Footprint, OasplIsTheEnergySumOfTheHarmonicsInTheFile) {
  Write("grid.toml", CaseWith("[[observer_set]]\nname = \"ground\"\ntype = \"grid\"\n"
                              "x = [-300.0, 300.0]\ny = [-300.0, 300.0]\nspacing = 100.0\n"));
  std::string err;
  ASSERT_EQ(Heron("run grid.toml -o out.h5", &err), 0) << err;
  const hid_t f = H5Fopen((dir_ / "out.h5").c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  const std::vector<double> spl = Read(f, "/ground/spl_rotor1"), oaspl = Read(f, "/ground/oaspl");
  ASSERT_EQ(oaspl.size(), 49u);
  for (std::size_t j = 0; j < oaspl.size(); ++j) {
    double energy = 0.0;
    for (std::size_t k = 0; k < 10; ++k) energy += std::pow(10.0, spl[k * 49 + j] / 10.0);
    EXPECT_NEAR(oaspl[j], 10.0 * std::log10(energy), 1e-9) << "point " << j;
  }
  H5Fclose(f);
}

TEST_F(Footprint, HemisphereAndCsvListAreObserverDimensions) {
  Write("mics.csv", "x,y,z,units\n100,0,0,m\n328.084,0,0,ft\n");
  Write("case.toml", CaseWith("[[observer_set]]\nname = \"dome\"\ntype = \"hemisphere\"\nradius = 120.0\n"
                              "azimuths = 8\nelevations = 3\n\n[[observer_set]]\nname = \"mics\"\n"
                              "type = \"list\"\nfile = \"mics.csv\"\n"));
  std::string err;
  ASSERT_EQ(Heron("run case.toml -o out.h5 --csv out.csv", &err), 0) << err;
  const hid_t f = H5Fopen((dir_ / "out.h5").c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  EXPECT_EQ(Read(f, "/dome/oaspl").size(), 24u);
  const std::vector<double> el = Read(f, "/dome/elevation_deg");
  ASSERT_EQ(el.size(), 24u);
  EXPECT_DOUBLE_EQ(el.front(), 0.0) << "a lower hemisphere starts at the horizon";
  EXPECT_DOUBLE_EQ(el.back(), -90.0) << "and ends at the nadir";
  const std::vector<double> x = Read(f, "/mics/x");
  ASSERT_EQ(x.size(), 2u);
  EXPECT_DOUBLE_EQ(x[0], 100.0);
  EXPECT_DOUBLE_EQ(x[1], 328.084 * 0.3048) << "a row in ft is converted with the exact foot";
  H5Fclose(f);
  // CSV: header + (2 + 24 + 2) observers x 10 harmonics.
  const std::string csv = ReadFile(dir_ / "out.csv");
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 1 + 28 * 10);
}

}  // namespace
