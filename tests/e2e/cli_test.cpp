// The heron program as a user runs it: exit codes, messages and the files it
// leaves. Each test runs in its own empty directory.

#include <gtest/gtest.h>
#include <hdf5.h>
#include <hdf5_hl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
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
const fs::path kBadInputs = kSource / "tests" / "data" / "bad";

std::string Quote(const fs::path& path) {
  std::string quoted = "'";
  for (char c : path.string()) quoted += (c == '\'') ? std::string("'\\''") : std::string(1, c);
  return quoted + "'";
}

std::string ReadFile(const fs::path& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

std::size_t CountLines(const fs::path& path) {
  const std::string text = ReadFile(path);
  return static_cast<std::size_t>(std::count(text.begin(), text.end(), '\n'));
}

struct Result {
  int exit_code = -1;
  std::string out, err;
};

class Cli : public ::testing::Test {
 protected:
  void SetUp() override {
    std::string name = ::testing::UnitTest::GetInstance()->current_test_info()->name();
    std::replace_if(
        name.begin(), name.end(), [](char c) { return !std::isalnum(c); }, '_');
    base_ = fs::temp_directory_path() / ("heron_cli_" + name + "_" + std::to_string(::getpid()));
    fs::remove_all(base_);
    fs::create_directories(work());
  }
  void TearDown() override { fs::remove_all(base_); }

  // The directory heron runs in; its captured output lives beside it, so
  // that work() holds exactly what heron wrote.
  fs::path work() const { return base_ / "work"; }

  Result Heron(const std::string& arguments) const {
    const std::string command = "cd " + Quote(work()) + " && " + Quote(HERON_EXECUTABLE) + " " +
                                arguments + " </dev/null >" + Quote(base_ / "stdout") + " 2>" +
                                Quote(base_ / "stderr");
    const int status = std::system(command.c_str());
    Result result;
    result.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    result.out = ReadFile(base_ / "stdout");
    result.err = ReadFile(base_ / "stderr");
    return result;
  }

  std::vector<std::string> WorkFiles() const {
    std::vector<std::string> names;
    for (const auto& e : fs::directory_iterator(work()))
      names.push_back(e.path().filename().string());
    std::sort(names.begin(), names.end());
    return names;
  }

  fs::path base_;
};

const std::string kH151 = Quote(kSource / "configs" / "h151.deck");

TEST_F(Cli, VersionPrintsTheProjectVersion) {
  const Result r = Heron("--version");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("heron "), std::string::npos) << r.out;
}

TEST_F(Cli, Heron1AsPrintedWritesOneRowPerObserverAndHarmonic) {
  const Result r = Heron("run " + kH151 + " --mode heron1 --as-printed --csv out.csv");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(CountLines(work() / "out.csv"), 1u + 1 * 2 * 4);  // 1 rotor, 2 observers, 4 harmonics
  EXPECT_NE(r.err.find("AS PRINTED"), std::string::npos) << r.err;
  EXPECT_EQ(WorkFiles(), std::vector<std::string>{"out.csv"});
}

TEST_F(Cli, ExactModeReportsTenHarmonicsByDefault) {
  const Result r = Heron("run " + kH151 + " --csv out.csv");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(CountLines(work() / "out.csv"), 1u + 2 * 10);
  EXPECT_NE(r.err.find("convergence"), std::string::npos) << r.err;
}

TEST_F(Cli, WithoutOutputOptionsWritesCaseStemH5Here) {
  const Result r = Heron("run " + kH151);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(WorkFiles(), std::vector<std::string>{"h151.h5"});
  EXPECT_NE(r.err.find("h151.h5"), std::string::npos) << r.err;
}

TEST_F(Cli, Hdf5OutputHasTheCaseAndTheSpectra) {
  const Result r = Heron("run " + kH151 + " -o out.h5 --report");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("SPL (dB)"), std::string::npos) << "report on stdout";
  const hid_t file = H5Fopen((work() / "out.h5").c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  ASSERT_GE(file, 0);
  hsize_t dims[2] = {0, 0};
  ASSERT_GE(H5LTget_dataset_info(file, "/points/spl_rotor1", dims, nullptr, nullptr), 0);
  EXPECT_EQ(dims[0], 10u) << "harmonics";
  EXPECT_EQ(dims[1], 2u) << "observers";
  char mode[16] = {};
  H5LTget_attribute_string(file, "/", "mode", mode);
  EXPECT_STREQ(mode, "exact");
  hsize_t n = 0;
  H5T_class_t type_class;
  size_t size = 0;
  ASSERT_GE(H5LTget_attribute_info(file, "/", "case_text", &n, &type_class, &size), 0);
  std::string text(size, '\0');
  H5LTget_attribute_string(file, "/", "case_text", text.data());
  EXPECT_EQ(text.c_str(), ReadFile(kSource / "configs" / "h151.deck"));
  H5Fclose(file);
}

TEST_F(Cli, AsPrintedNeedsHeron1Mode) {
  const Result r = Heron("run " + kH151 + " --as-printed --csv out.csv");
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.err.find("--as-printed"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("heron1"), std::string::npos) << r.err;
  EXPECT_EQ(WorkFiles(), std::vector<std::string>{});
}

TEST_F(Cli, UnknownOptionIsRejected) {
  const Result r = Heron("run " + kH151 + " --no-such-option");
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.err.find("--no-such-option"), std::string::npos) << r.err;
  EXPECT_EQ(WorkFiles(), std::vector<std::string>{});
}

TEST_F(Cli, HarmonicsOutOfRangeIsRejected) {
  EXPECT_NE(Heron("run " + kH151 + " --harmonics 0").exit_code, 0);
  EXPECT_NE(Heron("run " + kH151 + " --harmonics 1001").exit_code, 0);
  EXPECT_NE(Heron("run " + kH151 + " --threads -1").exit_code, 0);
  EXPECT_EQ(WorkFiles(), std::vector<std::string>{});
}

TEST_F(Cli, MissingCaseFileIsAnInputError) {
  const Result r = Heron("run no-such-case.deck -o out.h5");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("heron: error: "), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("no-such-case.deck"), std::string::npos) << r.err;
  EXPECT_EQ(WorkFiles(), std::vector<std::string>{});
}

// Every tests/data/bad/*.deck|*.toml, with its sibling *.expected holding
// the text (one or more lines) stderr must contain. Files named heron1-*
// are rejected only by the 1969 mode's checks.
std::vector<std::string> BadInputs() {
  std::vector<std::string> names;
  if (!fs::is_directory(kBadInputs)) return names;
  for (const auto& e : fs::directory_iterator(kBadInputs)) {
    const std::string ext = e.path().extension().string();
    if (ext == ".deck" || ext == ".toml") names.push_back(e.path().filename().string());
  }
  std::sort(names.begin(), names.end());
  return names;
}

TEST(BadInputsDirectory, HasCases) { EXPECT_FALSE(BadInputs().empty()) << kBadInputs; }

class BadInput : public Cli, public ::testing::WithParamInterface<std::string> {};

TEST_P(BadInput, ExitsTwoWithTheExpectedMessageAndWritesNothing) {
  const fs::path input = kBadInputs / GetParam();
  const fs::path expected_file = fs::path(input).replace_extension(".expected");
  ASSERT_TRUE(fs::exists(expected_file)) << "missing " << expected_file;
  const bool heron1 = GetParam().rfind("heron1-", 0) == 0;

  const Result r =
      Heron("run " + Quote(input) + (heron1 ? " --mode heron1" : "") + " -o out.h5 --csv out.csv");
  EXPECT_EQ(r.exit_code, 2) << r.err;
  std::istringstream expected(ReadFile(expected_file));
  for (std::string line; std::getline(expected, line);) {
    while (!line.empty() && std::isspace(static_cast<unsigned char>(line.back()))) line.pop_back();
    if (line.empty()) continue;
    EXPECT_NE(r.err.find(line), std::string::npos) << "expected: " << line << "\nstderr: " << r.err;
  }
  EXPECT_EQ(WorkFiles(), std::vector<std::string>{});
}

std::string TestName(const ::testing::TestParamInfo<std::string>& info) {
  std::string name = info.param;
  std::replace_if(
      name.begin(), name.end(), [](char c) { return !std::isalnum(c); }, '_');
  return name;
}

INSTANTIATE_TEST_SUITE_P(DataBad, BadInput, ::testing::ValuesIn(BadInputs()), TestName);
// With no files in tests/data/bad/ the suite is empty; HasCases reports that.
GTEST_ALLOW_UNINSTANTIATED_PARAMETERIZED_TEST(BadInput);

}  // namespace

namespace heron_simd_cli {

// HERON_SIMD picks the kernels' instruction-set level; every level must
// write the same file, and a wrong value is refused before anything runs.
TEST_F(Cli, SimdLevelFromTheEnvironmentChangesNoResult) {
  const Result best = Heron("run " + kH151 + " --csv best.csv");
  ASSERT_EQ(best.exit_code, 0) << best.err;
  const std::string level_run = "cd " + Quote(work()) + " && HERON_SIMD=sse2 " + Quote(HERON_EXECUTABLE) +
                                " run " + kH151 + " --csv sse2.csv 2>" + Quote(base_ / "simd.err");
  ASSERT_EQ(std::system(level_run.c_str()), 0) << ReadFile(base_ / "simd.err");
  EXPECT_NE(ReadFile(base_ / "simd.err").find("(sse2 kernels)"), std::string::npos)
      << "the summary line must name the level used: " << ReadFile(base_ / "simd.err");
  EXPECT_EQ(ReadFile(work() / "sse2.csv"), ReadFile(work() / "best.csv"))
      << "the sse2 level and the best level must write the same bytes";
}

TEST_F(Cli, UnknownSimdLevelIsRefusedNamingTheVariable) {
  const std::string command = "cd " + Quote(work()) + " && HERON_SIMD=avx9000 " + Quote(HERON_EXECUTABLE) +
                              " run " + kH151 + " --csv out.csv 2>" + Quote(base_ / "simd.err");
  const int status = std::system(command.c_str());
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 2);
  const std::string err = ReadFile(base_ / "simd.err");
  EXPECT_NE(err.find("HERON_SIMD"), std::string::npos) << err;
  EXPECT_NE(err.find("avx9000"), std::string::npos) << err;
  EXPECT_NE(err.find("sse2"), std::string::npos) << "the message must list the levels: " << err;
  EXPECT_TRUE(WorkFiles().empty()) << "nothing may be written";
}

// HERON_GRAIN (observers per Phase II task) is a positive whole number or
// refused before anything runs; a valid one changes no result.
TEST_F(Cli, UnparsableGrainIsRefusedNamingTheVariableAndTheValue) {
  for (const std::string value : {"abc", "0", "-4", "8x", "2.5", ""}) {
    const std::string command = "cd " + Quote(work()) + " && HERON_GRAIN=" + Quote(value) + " " +
                                Quote(HERON_EXECUTABLE) + " run " + kH151 + " --csv out.csv 2>" +
                                Quote(base_ / "grain.err");
    const int status = std::system(command.c_str());
    ASSERT_TRUE(WIFEXITED(status)) << value;
    EXPECT_EQ(WEXITSTATUS(status), 2) << value;
    EXPECT_EQ(ReadFile(base_ / "grain.err"),
              "heron: error: environment variable HERON_GRAIN: expected a positive whole number, found \"" + value +
                  "\"\n")
        << value;
    EXPECT_TRUE(WorkFiles().empty()) << "nothing may be written: " << value;
  }
}

TEST_F(Cli, ValidGrainChangesNoResult) {
  const Result plain = Heron("run " + kH151 + " --csv plain.csv");
  ASSERT_EQ(plain.exit_code, 0) << plain.err;
  const std::string command = "cd " + Quote(work()) + " && HERON_GRAIN=3 " + Quote(HERON_EXECUTABLE) + " run " +
                              kH151 + " --csv grain.csv 2>" + Quote(base_ / "grain.err");
  ASSERT_EQ(std::system(command.c_str()), 0) << ReadFile(base_ / "grain.err");
  EXPECT_EQ(ReadFile(work() / "grain.csv"), ReadFile(work() / "plain.csv"));
}

}  // namespace heron_simd_cli

namespace heron_compression_cli {

// --compression sets the deflate level of the HDF5 datasets (0 = none); the
// values written do not depend on it.
TEST_F(Cli, CompressionLevelChangesTheFiltersNotTheValues) {
  ASSERT_EQ(Heron("run " + kH151 + " -o deflated.h5").exit_code, 0);
  const Result plain = Heron("run " + kH151 + " -o plain.h5 --compression 0");
  ASSERT_EQ(plain.exit_code, 0) << plain.err;
  auto filters = [&](const char* file) {
    const std::string out = (base_ / "filters.txt").string();
    const std::string command = "h5dump -p -H " + Quote(work() / file) + " > " + Quote(out);
    EXPECT_EQ(std::system(command.c_str()), 0) << command;
    return ReadFile(out);
  };
  EXPECT_NE(filters("deflated.h5").find("DEFLATE { LEVEL 1 }"), std::string::npos)
      << "the default must be deflate level 1";
  EXPECT_EQ(filters("plain.h5").find("DEFLATE"), std::string::npos)
      << "--compression 0 must write no deflate filter";
  const std::string diff = "h5diff " + Quote(work() / "deflated.h5") + " " + Quote(work() / "plain.h5") +
                           " /points > " + Quote(base_ / "diff.txt");
  EXPECT_EQ(std::system(diff.c_str()), 0) << "the datasets must hold the same values: " << ReadFile(base_ / "diff.txt");
  const Result bad = Heron("run " + kH151 + " -o bad.h5 --compression 12");
  EXPECT_NE(bad.exit_code, 0);
  EXPECT_NE(bad.err.find("--compression"), std::string::npos) << bad.err;
}

}  // namespace heron_compression_cli

namespace heron_user_errors_cli {

using namespace std::string_literals;

const std::string kLevelFlight = Quote(kSource / "configs" / "h34-level-flight.toml");

// A double dataset of an HDF5 file, and its _FillValue attribute.
std::vector<double> ReadDoubles(const fs::path& file, const std::string& name, double* fill = nullptr) {
  const hid_t f = H5Fopen(file.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  EXPECT_GE(f, 0) << file;
  if (f < 0) return {};
  const hid_t d = H5Dopen2(f, name.c_str(), H5P_DEFAULT);
  EXPECT_GE(d, 0) << name;
  std::vector<double> values;
  if (d >= 0) {
    const hid_t space = H5Dget_space(d);
    values.resize(static_cast<std::size_t>(H5Sget_simple_extent_npoints(space)));
    EXPECT_GE(H5Dread(d, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, values.data()), 0) << name;
    if (fill != nullptr) {
      EXPECT_GT(H5Aexists(d, "_FillValue"), 0) << name << " must carry _FillValue so readers mask it";
      const hid_t a = H5Aopen(d, "_FillValue", H5P_DEFAULT);
      if (a >= 0) {
        H5Aread(a, H5T_NATIVE_DOUBLE, fill);
        H5Aclose(a);
      }
    }
    H5Sclose(space);
    H5Dclose(d);
  }
  H5Fclose(f);
  return values;
}

std::vector<std::vector<std::string>> CsvRows(const fs::path& file) {
  std::vector<std::vector<std::string>> rows;
  std::istringstream in(ReadFile(file));
  std::string line;
  std::getline(in, line);  // header
  while (std::getline(in, line)) {
    std::vector<std::string> cells;
    std::size_t a = 0;
    for (std::size_t b; (b = line.find(',', a)) != std::string::npos; a = b + 1) cells.push_back(line.substr(a, b - a));
    cells.push_back(line.substr(a));
    rows.push_back(cells);
  }
  return rows;
}

// Hover with axisymmetric loads, a 5 x 5 grid with its centre (observer 13)
// on the axis: every harmonic there is zero by symmetry, and the rounding
// the quadrature returns (1e-16 Pa, -228 dB before the floor) must be no
// level in every output, and must not fail the convergence criterion.
TEST_F(Cli, HoverAxisHarmonicsAreNoLevelInEveryOutput) {
  const Result r = Heron("run " + Quote(kSource / "tests" / "data" / "hover-axis.toml") + " -o h.h5 --csv h.csv");
  ASSERT_EQ(r.exit_code, 0) << "the axis point's rounding must not fail the criterion: " << r.err;
  EXPECT_EQ(r.err.find("NOT CONVERGED"), std::string::npos) << r.err;
  double fill = 0.0;
  const std::vector<double> spl = ReadDoubles(work() / "h.h5", "/ground/spl_rotor1", &fill);
  const std::vector<double> pc = ReadDoubles(work() / "h.h5", "/ground/p_cos_rotor1");
  const std::vector<double> oaspl = ReadDoubles(work() / "h.h5", "/ground/oaspl");
  ASSERT_EQ(spl.size(), 10u * 25u);
  ASSERT_EQ(oaspl.size(), 25u);
  for (std::size_t k = 0; k < 10; ++k) {
    for (std::size_t j = 0; j < 25; ++j) {
      const double value = spl[k * 25 + j];
      if (j == 12) {
        EXPECT_EQ(value, fill) << "harmonic " << k + 1 << " on the axis: expected the _FillValue, found " << value;
        EXPECT_EQ(pc[k * 25 + j], fill) << "p_cos on the axis: no level, the _FillValue";
      } else if (k == 0) {
        // Off the axis a hovering rotor radiates (its high harmonics, like
        // J_kB(k B M sin theta), may fall below the floor near the axis).
        EXPECT_GT(value, 60.0) << "harmonic 1 at observer " << j + 1 << " must be a level";
      } else if (value != fill) {
        // The floor is -111 dB re 20 uPa at the farthest point (153 m),
        // rounding -228 dB: nothing in between may be written.
        EXPECT_GT(value, -112.0) << "harmonic " << k + 1 << " at observer " << j + 1
                                 << ": no rounding-level value may be written as a level";
      }
    }
  }
  EXPECT_EQ(oaspl[12], fill) << "OASPL on the axis sums no harmonic: no level";
  EXPECT_NE(oaspl[0], fill);
  // CSV: the axis point's C, S and SPL are empty fields; no other is.
  std::size_t empty = 0;
  for (const auto& row : CsvRows(work() / "h.csv")) {
    ASSERT_EQ(row.size(), 10u);
    const bool axis = row[1] == "13";
    if (axis) {
      EXPECT_EQ(row[7] + row[8] + row[9], "") << "observer 13 harmonic " << row[5];
      EXPECT_NE(row[6], "") << "the frequency is always written";
      ++empty;
    } else if (!row[9].empty()) {
      EXPECT_GT(std::stod(row[9]), -112.0) << "observer " << row[1] << " harmonic " << row[5];
    }
  }
  EXPECT_EQ(empty, 10u);
}

TEST_F(Cli, RunThatDoesNotConvergeExitsThreeNamingTheObservers) {
  // 16 samples per revolution cannot resolve harmonics up to K B = 40.
  const Result r = Heron("run " + kLevelFlight + " --samples 16 --csv out.csv");
  EXPECT_EQ(r.exit_code, 3) << r.err;
  EXPECT_NE(r.err.find("NOT CONVERGED at 2 observers"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("observer 1 ("), std::string::npos) << "the worst observer is named: " << r.err;
  EXPECT_NE(r.err.find("exit status 3"), std::string::npos) << r.err;
  EXPECT_EQ(WorkFiles(), std::vector<std::string>{"out.csv"}) << "the outputs are still written";
}

TEST_F(Cli, AnOutputThatIsAnInputOrAnotherOutputIsRefusedAndNothingIsWritten) {
  fs::copy_file(kSource / "configs" / "h151.deck", work() / "case.deck");
  fs::create_directories(work() / "sub");
  fs::create_symlink("../case.deck", work() / "sub" / "link.deck");
  const std::string original = ReadFile(work() / "case.deck");
  const struct {
    std::string arguments, message;
  } cases[] = {
      {"run case.deck --csv case.deck", "--csv case.deck: expected an output path other than the inputs, found "
                                        "the case file case.deck (the same file)"},
      {"run case.deck -o case.deck", "-o case.deck: expected an output path other than the inputs"},
      {"run case.deck -o ./sub/../case.deck", "-o ./sub/../case.deck: expected an output path other than the inputs"},
      {"run case.deck --csv sub/link.deck", "--csv sub/link.deck: expected an output path other than the inputs"},
      {"run sub/link.deck --csv case.deck", "found the case file sub/link.deck (the same file)"},
      {"run case.deck -o x --csv x", "--csv x: expected a path of its own for each output, found the path of -o x"},
      {"run case.deck -o x --csv ./sub/../x", "--csv ./sub/../x: expected a path of its own for each output"},
  };
  for (const auto& c : cases) {
    const Result r = Heron(c.arguments);
    EXPECT_EQ(r.exit_code, 2) << c.arguments << ": " << r.err;
    EXPECT_NE(r.err.find(c.message), std::string::npos) << c.arguments << ": " << r.err;
    EXPECT_EQ(WorkFiles(), (std::vector<std::string>{"case.deck", "sub"})) << c.arguments;
    EXPECT_EQ(ReadFile(work() / "case.deck"), original) << c.arguments;
  }
}

TEST_F(Cli, SweepRefusesAnOutputThatIsItsList) {
  std::ofstream(work() / "list.txt") << (kSource / "configs" / "h151.deck").string() << "\n";
  const std::string original = ReadFile(work() / "list.txt");
  const Result r = Heron("sweep list.txt -o ./list.txt");
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("-o ./list.txt: expected an output path other than the inputs, found the sweep list "
                       "list.txt"),
            std::string::npos)
      << r.err;
  EXPECT_EQ(WorkFiles(), std::vector<std::string>{"list.txt"});
  EXPECT_EQ(ReadFile(work() / "list.txt"), original);
}

TEST_F(Cli, SweepRefusesAnOutputThatIsOneOfItsCasesBeforeComputingAny) {
  // A good case first: nothing of it may be computed or written either.
  fs::copy_file(kSource / "configs" / "h34-level-flight.toml", work() / "first.toml");
  fs::copy_file(kSource / "configs" / "h34-footprint.toml", work() / "case.toml");
  fs::create_directories(work() / "sub");
  fs::create_symlink("../case.toml", work() / "sub" / "link.toml");
  std::ofstream(work() / "list.txt") << "first.toml\ncase.toml\n";
  const std::string original = ReadFile(work() / "case.toml");
  const std::vector<std::string> before = {"case.toml", "first.toml", "list.txt", "sub"};
  for (const std::string& output : std::vector<std::string>{"./sub/../case.toml", "sub/link.toml", Quote(work() / "case.toml")}) {
    const Result r = Heron("sweep list.txt -o " + output);
    EXPECT_EQ(r.exit_code, 2) << output << ": " << r.err;
    EXPECT_NE(r.err.find(": expected an output path other than the inputs, found case case "), std::string::npos)
        << output << ": " << r.err;
    EXPECT_NE(r.err.find("-o "), std::string::npos) << "the option is named: " << r.err;
    EXPECT_NE(r.err.find("of the sweep list list.txt (the same file)"), std::string::npos) << r.err;
    EXPECT_EQ(r.err.find("first"), std::string::npos) << "no case is run: " << r.err;
    std::vector<std::string> files = WorkFiles();
    std::sort(files.begin(), files.end());
    EXPECT_EQ(files, before) << output;
    EXPECT_EQ(ReadFile(work() / "case.toml"), original) << output;
  }
  // The default output, <LIST stem>.h5, is a case too.
  std::ofstream(work() / "cases.txt") << "first.toml\ncases.h5\n";
  std::ofstream(work() / "cases.h5") << "not results\n";
  const Result r = Heron("sweep cases.txt");
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("the default output cases.h5: expected an output path other than the inputs, found case "
                       "cases"),
            std::string::npos)
      << r.err;
  EXPECT_EQ(ReadFile(work() / "cases.h5"), "not results\n");
}

TEST_F(Cli, ReportHoldsEveryObserverOfAListLongerThanOneBlock) {
  // 20,000 listed observers arrive at the sinks in more than one block.
  std::string observers = "observers = [";
  for (int j = 0; j < 20000; ++j) {
    observers += (j > 0 ? ", [" : "[") + std::to_string(-600 + 6 * (j % 200)) + ".0, " +
                 std::to_string(-600 + 6 * (j / 200)) + ".0, 0.0]";
  }
  observers += "]";
  std::string text = ReadFile(kSource / "configs" / "h34-level-flight.toml");
  const std::size_t at = text.find("\nobservers = [[") + 1;
  ASSERT_NE(at, 0u);
  text.replace(at, text.find('\n', at) - at, observers);
  std::ofstream(base_ / "many.toml") << text;
  const Result r = Heron("run " + Quote(base_ / "many.toml") + " -o out.h5 --csv out.csv --report -q");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  std::size_t listed = 0;
  for (std::size_t p = r.out.find("\n  OBSERVER "); p != std::string::npos; p = r.out.find("\n  OBSERVER ", p + 1))
    ++listed;
  EXPECT_EQ(listed, 20000u) << "one table per observer of the one rotor";
  EXPECT_NE(r.out.find("OBSERVER 20000   X, Y, Z = "), std::string::npos);
  EXPECT_EQ(WorkFiles(), (std::vector<std::string>{"out.csv", "out.h5"}));
}

TEST_F(Cli, AnUnknownSubcommandIsNamedWithTheValidOnes) {
  const Result r = Heron("frobnicate");
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("heron: error: unknown subcommand \"frobnicate\": expected run, sweep, trim, export or metrics"),
            std::string::npos)
      << r.err;
  const Result none = Heron("");
  EXPECT_EQ(none.exit_code, 2) << none.err;
  EXPECT_NE(none.err.find("expected a subcommand (run, sweep, trim, export or metrics), found none"), std::string::npos) << none.err;
}

TEST_F(Cli, HelpSaysWhatTheOptionsDo) {
  const std::string top = Heron("--help").out;
  EXPECT_EQ(top.find("at fixed observers"), std::string::npos) << top;
  EXPECT_NE(top.find("observers moving with the hub"), std::string::npos) << top;
  EXPECT_NE(top.find("fixed on the ground"), std::string::npos) << top;
  const std::string run = Heron("run --help").out;
  EXPECT_NE(run.find("--free-field"), std::string::npos);
  EXPECT_NE(run.find("no absorption, no ground reflection"), std::string::npos) << run;
  EXPECT_NE(run.find("TERMS:{default, loading, thickness, \"loading,thickness\"}"), std::string::npos) << run;
  EXPECT_NE(run.find("CASE REQUIRED"), std::string::npos) << run;
  const std::string exported = Heron("export --help").out;
  EXPECT_NE(exported.find("FILE REQUIRED"), std::string::npos) << exported;
  EXPECT_EQ(exported.find("FILE.h5:FILE"), std::string::npos) << exported;
  // -q means one thing in both subcommands.
  const auto quiet = [](const std::string& help) {
    const std::size_t at = help.find("-q,--quiet");
    return at == std::string::npos ? std::string() : help.substr(at, help.find('\n', at) - at);
  };
  EXPECT_NE(quiet(run), "");
  EXPECT_EQ(quiet(run), quiet(Heron("sweep --help").out));
}

TEST_F(Cli, ExportOfAFlyoverFileDefaultsToSelAAndNonHdf5InputIsBadInput) {
  const std::string flyover = Quote(kSource / "tests" / "data" / "flyover" / "h34-flyover-small.toml");
  ASSERT_EQ(Heron("run " + flyover + " -o fly.h5").exit_code, 0);
  const Result sel = Heron("export fly.h5 --geotiff sel.tif");
  EXPECT_EQ(sel.exit_code, 0) << sel.err;
  EXPECT_NE(sel.err.find("/ground/sel_a"), std::string::npos) << sel.err;
  const Result oaspl = Heron("export fly.h5 --geotiff o.tif --level oaspl");
  EXPECT_EQ(oaspl.exit_code, 2) << oaspl.err;
  EXPECT_NE(oaspl.err.find("(/ground holds --level sel_a, sel_z, lasmax, lafmax)"), std::string::npos) << oaspl.err;
  std::ofstream(work() / "text.h5") << "not HDF5\n";
  const Result text = Heron("export text.h5 --geotiff t.tif");
  EXPECT_EQ(text.exit_code, 2) << text.err;
  EXPECT_NE(text.err.find("cannot read text.h5: not an HDF5 file"), std::string::npos) << text.err;
  EXPECT_EQ(WorkFiles(), (std::vector<std::string>{"fly.h5", "sel.tif", "text.h5"}));
}

TEST_F(Cli, EveryUsageErrorExitsTwo) {
  const std::vector<std::string> usage = {
      "", "run", "run " + kH151 + " --threads -1", "run " + kH151 + " --harmonics 0",
      "run " + kH151 + " --as-printed", "run " + kH151 + " --samples 20", "run " + kH151 + " --mode fast",
      "run " + kH151 + " --no-such-option", "run " + kH151 + " --threads many", "export", "sweep"};
  for (const std::string& arguments : usage) {
    const Result r = Heron(arguments);
    EXPECT_EQ(r.exit_code, 2) << "heron " << arguments << ": " << r.err;
    EXPECT_NE(r.err.find("heron: error: "), std::string::npos) << "heron " << arguments << ": " << r.err;
  }
  EXPECT_EQ(WorkFiles(), std::vector<std::string>{});
  const Result threads = Heron("run " + kH151 + " --threads -1");
  EXPECT_NE(threads.err.find("expected --threads >= 0 (0 = all cores), found -1"), std::string::npos) << threads.err;
  EXPECT_LT(threads.err.size(), 200u) << "one short line: " << threads.err;
  EXPECT_EQ(Heron("--help").exit_code, 0);
  EXPECT_EQ(Heron("run --help").exit_code, 0);
}

TEST_F(Cli, SummaryLineCountsInTheSingularAndNamesTheHarmonicCount) {
  const Result r = Heron("run " + kH151 + " --mode heron1 --csv out.csv");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  for (const char* text : {"2 observers in 1 set, 1 rotor, 0 groups, mode heron1, 4 harmonics", "observers/s of evaluation"})
    EXPECT_NE(r.err.find(text), std::string::npos) << "expected \"" << text << "\" in: " << r.err;
  EXPECT_EQ(r.err.find("KMAX"), std::string::npos) << r.err;
  EXPECT_EQ(Heron("run " + kH151 + " --threads 1 --csv one.csv").err.find("1 threads"), std::string::npos);
}

// The H-34 TOML case (imperial) with one value replaced.
fs::path Variant(const fs::path& dir, const std::string& name, const std::string& from, const std::string& to) {
  std::string text = ReadFile(kSource / "configs" / "h34-level-flight.toml");
  const auto at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at != std::string::npos) text.replace(at, from.size(), to);
  const fs::path path = dir / name;
  std::ofstream(path) << text;
  return path;
}

TEST_F(Cli, UnitMistakesAreWarnedAbout) {
  // An imperial case with the speed of sound in m/s: 340 ft/s makes the tip
  // supersonic; the error says so and notes the likely cause.
  const Result sound = Heron("run " + Quote(Variant(base_, "c.toml", "speed_of_sound = 1117.0", "speed_of_sound = 340.0")) +
                             " --csv out.csv");
  EXPECT_EQ(sound.exit_code, 2) << sound.err;
  EXPECT_NE(sound.err.find("advancing-tip Mach number"), std::string::npos) << sound.err;
  EXPECT_NE(sound.err.find("note: "), std::string::npos) << sound.err;
  EXPECT_NE(sound.err.find("plausible only in m/s"), std::string::npos) << sound.err;
  // rpm written as rad/s (217 rpm = 22.7 rad/s): legal, but warned about.
  const Result rpm = Heron("run " + Quote(Variant(base_, "r.toml", "rpm = 217.0", "rpm = 22.7")) + " --csv out.csv");
  EXPECT_EQ(rpm.exit_code, 0) << rpm.err;
  EXPECT_NE(rpm.err.find("heron: warning: "), std::string::npos) << rpm.err;
  EXPECT_NE(rpm.err.find("is rpm in rad/s?"), std::string::npos) << rpm.err;
  // A 120 ft (36.6 m) rotor.
  fs::path big = Variant(base_, "b.toml", "radius = 28.0", "radius = 120.0");
  std::string text = ReadFile(big);
  text.replace(text.find("rpm = 217.0"), 11, "rpm = 50.0");
  std::ofstream(big) << text;
  const Result radius = Heron("run " + Quote(big) + " --csv out.csv");
  EXPECT_EQ(radius.exit_code, 0) << radius.err;
  EXPECT_NE(radius.err.find("larger than any helicopter rotor"), std::string::npos) << radius.err;
  // The shipped case draws no warning.
  EXPECT_EQ(Heron("run " + kLevelFlight + " --csv out.csv").err.find("warning"), std::string::npos);
}

TEST_F(Cli, CenterOnHubIsAcceptedAsCentreOnHub) {
  std::string text = ReadFile(kSource / "tests" / "data" / "hover-axis.toml");
  text.replace(text.find("centre_on_hub"), 13, "center_on_hub");
  std::ofstream(base_ / "center.toml") << text;
  const Result r = Heron("run " + Quote(base_ / "center.toml") + " --csv out.csv");
  EXPECT_EQ(r.exit_code, 0) << r.err;
}

}  // namespace heron_user_errors_cli

namespace heron_gis_module_cli {

// GDAL and netCDF live in the GIS module (libheron_gis.so, src/case/gis_module.hpp),
// loaded only by what needs them. A copy of heron in a directory without the
// module still runs a case without a georeference; a georeferenced case
// fails with a message naming the module and where it was looked for.
TEST_F(Cli, WithoutTheGisModuleOnlyWhatNeedsGdalFails) {
  if (fs::exists(fs::path(HERON_GIS_INSTALL_LIBDIR) / "libheron_gis.so")) {
    GTEST_SKIP() << "an installed GIS module in " << HERON_GIS_INSTALL_LIBDIR << " would be found";
  }
  const fs::path alone = base_ / "bin" / "heron";
  fs::create_directories(alone.parent_path());
  fs::copy_file(HERON_EXECUTABLE, alone);
  const auto run = [&](const std::string& arguments) {
    const std::string command = "cd " + Quote(work()) + " && env -u LD_LIBRARY_PATH " + Quote(alone) + " " +
                                arguments + " </dev/null >/dev/null 2>" + Quote(base_ / "stderr");
    const int status = std::system(command.c_str());
    return Result{WIFEXITED(status) ? WEXITSTATUS(status) : -1, "", ReadFile(base_ / "stderr")};
  };
  const Result plain = run("run " + kH151 + " --mode heron1 --csv plain.csv");
  EXPECT_EQ(plain.exit_code, 0) << "a case without a georeference needs no GDAL: " << plain.err;
  // The shipped footprint (UTM zone 31N) on a 200 m grid.
  std::string utm = ReadFile(kSource / "configs" / "h34-footprint.toml");
  const std::size_t spacing = utm.find("spacing = 10.0");
  ASSERT_NE(spacing, std::string::npos);
  utm.replace(spacing, 14, "spacing = 200.0");
  std::ofstream(work() / "utm.toml") << utm;
  const Result north_up = run("run utm.toml -o utm.h5");
  EXPECT_EQ(north_up.exit_code, 0) << "WGS 84 / UTM is built in: a north-up UTM map needs no GDAL: "
                                   << north_up.err;
  std::string lambert = utm;
  const std::size_t code = lambert.find("epsg = 32631");
  ASSERT_NE(code, std::string::npos) << "the shipped footprint is in UTM zone 31N";
  lambert.replace(code, 12, "epsg = 2154 ");  // RGF93 / Lambert-93: only the PROJ database knows it
  std::ofstream(work() / "lambert.toml") << lambert;
  const Result mapped = run("run lambert.toml --csv mapped.csv");
  EXPECT_EQ(mapped.exit_code, 1) << "a missing module is an installation fault, not an input error";
  EXPECT_NE(mapped.err.find("GIS module libheron_gis.so"), std::string::npos) << mapped.err;
  EXPECT_NE(mapped.err.find((base_ / "bin" / "libheron_gis.so").string() + ": no such file"), std::string::npos)
      << "the message should list the program's own directory: " << mapped.err;
  EXPECT_FALSE(fs::exists(work() / "mapped.csv")) << "nothing is written when the case cannot be read";
}

}  // namespace heron_gis_module_cli

namespace metrics {

// ICAO Doc 9501 (Environmental Technical Manual) Vol I Table 3-7: the tone
// correction example's spectrum, 50 Hz .. 10 kHz (C_max 2.0 dB at 2.5 kHz
// for an aeroplane; tests/physics/certification_metrics_test.cpp checks
// every step).
const double kTable37[] = {0,  0,  70, 62, 70, 80, 82, 83, 76, 80, 80, 79,
                           78, 80, 78, 76, 79, 85, 79, 78, 71, 60, 54, 45};
const char* kBands[] = {"50",   "63",   "80",   "100",  "125",  "160",  "200",  "250",
                        "315",  "400",  "500",  "630",  "800",  "1000", "1250", "1600",
                        "2000", "2500", "3150", "4000", "5000", "6300", "8000", "10000"};

std::string BandHeader() {
  std::string h = "t_s";
  for (const char* b : kBands) h += std::string(",L_") + b;
  return h + "\n";
}
std::string BandRow(double t, double shift = 0.0) {
  std::string row = std::to_string(t);
  for (double l : kTable37) row += "," + std::to_string(l + shift);
  return row + "\n";
}
void Write(const fs::path& path, const std::string& text) { std::ofstream(path) << text; }
std::vector<std::string> Fields(const std::string& line) {
  std::vector<std::string> f;
  std::stringstream s(line);
  for (std::string x; std::getline(s, x, ',');) f.push_back(x);
  if (!line.empty() && line.back() == ',') f.push_back("");
  return f;
}
std::vector<std::string> Lines(const std::string& text) {
  std::vector<std::string> l;
  std::stringstream s(text);
  for (std::string x; std::getline(s, x);) l.push_back(x);
  return l;
}

}  // namespace metrics

TEST_F(Cli, MetricsPnltPrintsEveryRecordsToneCorrection) {
  using namespace metrics;
  Write(work() / "h.csv", BandHeader() + BandRow(0.0) + BandRow(0.5));
  const Result r = Heron("metrics pnlt h.csv --aeroplane");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::vector<std::string> lines = Lines(r.out);
  ASSERT_EQ(lines.size(), 3u) << r.out;
  EXPECT_EQ(lines[0], "t_s,pnl_db,tone_correction_db,pnlt_db");
  const std::vector<std::string> f = Fields(lines[2]);
  ASSERT_EQ(f.size(), 4u);
  EXPECT_EQ(f[0], "0.5");
  EXPECT_EQ(f[2], "2.000");  // the table's C_max
  EXPECT_NEAR(std::stod(f[3]) - std::stod(f[1]), 2.0, 1.5e-3);
}

TEST_F(Cli, MetricsEpnlOfAConstantHistoryIsItsPnltPlusTheDurationTerm) {
  using namespace metrics;
  // Three equal 0.5 s records: EPNL = PNLT + 10 lg(1.5 s / 10 s), the whole
  // history in the window (clipped).
  Write(work() / "h.csv", BandHeader() + BandRow(0.0) + BandRow(0.5) + BandRow(1.0));
  const Result p = Heron("metrics pnlt h.csv --aeroplane");
  ASSERT_EQ(p.exit_code, 0) << p.err;
  const double pnlt = std::stod(metrics::Fields(metrics::Lines(p.out)[1])[3]);
  const Result r = Heron("metrics epnl h.csv --aeroplane");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::vector<std::string> lines = Lines(r.out);
  ASSERT_EQ(lines.size(), 2u) << r.out;
  EXPECT_EQ(lines[0],
            "pnltm_db,epnl_db,duration_correction_db,first_record,last_record,tone_correction_db,band_sharing_db,"
            "clipped");
  const std::vector<std::string> f = Fields(lines[1]);
  ASSERT_EQ(f.size(), 8u) << lines[1];
  EXPECT_NEAR(std::stod(f[0]), pnlt, 1e-3);
  EXPECT_NEAR(std::stod(f[1]), pnlt + 10.0 * std::log10(0.15), 2e-3);
  EXPECT_EQ(f[3], "1");
  EXPECT_EQ(f[4], "3");
  EXPECT_EQ(f[5], "2.000");
  EXPECT_EQ(f[6], "0.000");
  EXPECT_EQ(f[7], "1");
  // From 50 Hz (helicopters), the 80 Hz band's 70 dB after two 0 dB bands
  // changes the tone correction.
  const Result heli = Heron("metrics epnl h.csv");
  ASSERT_EQ(heli.exit_code, 0) << heli.err;
  EXPECT_NE(Fields(Lines(heli.out)[1])[5], "2.000") << heli.out;
}

TEST_F(Cli, MetricsEpnlOfTimedPnltRecordsUsesTheirDurations) {
  using namespace metrics;
  // 10 lg((10^9 + 2 * 10^10 + 10^9) / 10) = 93.424 over records 2..4.
  Write(work() / "p.csv", "pnlt_db,dt_s\n70,1\n90,1\n100,2\n90,1\n70,1\n");
  const Result r = Heron("metrics epnl p.csv");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(Lines(r.out)[1], "100.000,93.424,-6.576,2,4,,,0");
}

TEST_F(Cli, MetricsEpnlOfTheEtmIntegratedExamplePrintsItsEpnlAndWindow) {
  // ETM Vol I Table 4-4 (tests/data/etm/README.md): EPNL 92.619 EPNdB over
  // records 4 to 28, PNLTM 97.40; no tone corrections in the input.
  using namespace metrics;
  const Result r = Heron("metrics epnl " + Quote(kSource / "tests" / "data" / "etm" / "table-4-4.csv"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::vector<std::string> lines = Lines(r.out);
  ASSERT_EQ(lines.size(), 2u) << r.out;
  EXPECT_EQ(lines[1], "97.400,92.619,-4.781,4,28,,,0");
}

TEST_F(Cli, MetricsRejectsBadFilesNamingTheLine) {
  using namespace metrics;
  struct Bad {
    std::string name, text, message;
  };
  std::string missing = BandHeader();
  missing.replace(missing.find(",L_63"), 5, "");
  const std::vector<Bad> cases = {
      {"missing.csv", missing + "0", "missing.csv:1: header: expected a header of either t_s and the 24 band levels"},
      {"unknown.csv", "pnlt_db,dt_s,extra\n90,0.5,1\n", "unknown.csv:1: header: expected"},
      {"step.csv", BandHeader() + BandRow(0.0) + BandRow(0.4),
       "step.csv:3: column t_s: expected records 0.5 s apart"},
      {"nan.csv", "pnlt_db,dt_s\n90,0.5\nnan,0.5\n", "nan.csv:3: column pnlt_db: expected a tone-corrected level in TPNdB, found \"nan\""},
      {"fields.csv", "pnlt_db,dt_s\n90\n", "fields.csv:2: expected 2 fields as in the header (line 1), found 1"},
      {"empty.csv", "", "empty.csv: expected a header"},
      {"records.csv", "pnlt_db,dt_s\n", "records.csv: expected at least one record"},
      {"duration.csv", "pnlt_db,dt_s\n90,0\n", "duration.csv:2: column dt_s: expected a positive record duration"},
  };
  for (const Bad& b : cases) {
    Write(work() / b.name, b.text);
    const Result r = Heron("metrics epnl " + b.name);
    EXPECT_EQ(r.exit_code, 2) << b.name << ": " << r.err;
    EXPECT_NE(r.err.find("heron: error: " + b.message), std::string::npos) << b.name << ": " << r.err;
    EXPECT_TRUE(r.out.empty()) << b.name;
  }
  const Result none = Heron("metrics epnl absent.csv");
  EXPECT_EQ(none.exit_code, 2);
  EXPECT_NE(none.err.find("absent.csv: cannot read the file"), std::string::npos) << none.err;
  Write(work() / "p.csv", "pnlt_db,dt_s\n90,0.5\n");
  const Result pnlt = Heron("metrics pnlt p.csv");
  EXPECT_EQ(pnlt.exit_code, 2);
  EXPECT_NE(pnlt.err.find("p.csv: header: expected a band history"), std::string::npos) << pnlt.err;
}

TEST_F(Cli, BandsCsvHasOneRowPerObserverAndBandSummingToOaspl) {
  const Result r = Heron("run " + kH151 + " -o out.h5 --bands bands.csv --csv out.csv");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::vector<std::string> lines = metrics::Lines(ReadFile(work() / "bands.csv"));
  ASSERT_EQ(lines.size(), 1u + 2 * 34) << "2 observers, 34 bands (10 Hz .. 20 kHz)";
  EXPECT_EQ(lines[0], "set,observer,x_m,y_m,z_m,band_hz,band_spl_db");
  EXPECT_EQ(metrics::Fields(lines[1])[5], "10");
  EXPECT_EQ(metrics::Fields(lines[34])[5], "20000");
  // The bands' energy sum is the observer's OASPL: the harmonics' energy
  // sum from the --csv rows (all within the bands for this case).
  double bands = 0.0, harmonics = 0.0;
  for (std::size_t i = 1; i <= 34; ++i) {
    const std::vector<std::string> f = metrics::Fields(lines[i]);
    ASSERT_EQ(f[1], "1");
    if (f.size() == 7 && !f[6].empty()) bands += std::pow(10.0, std::stod(f[6]) / 10.0);
  }
  const std::vector<std::string> rows = metrics::Lines(ReadFile(work() / "out.csv"));
  for (std::size_t i = 1; i < rows.size(); ++i) {
    const std::vector<std::string> f = metrics::Fields(rows[i]);
    if (f[1] == "1" && f.size() == 10 && !f[9].empty()) harmonics += std::pow(10.0, std::stod(f[9]) / 10.0);
  }
  EXPECT_NEAR(10.0 * std::log10(bands), 10.0 * std::log10(harmonics), 1e-9);
  // HDF5: band_spl on (band, observer) with the band_hz coordinate.
  const hid_t file = H5Fopen((work() / "out.h5").c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  ASSERT_GE(file, 0);
  hsize_t dims[2] = {0, 0};
  ASSERT_GE(H5LTget_dataset_info(file, "/points/band_spl", dims, nullptr, nullptr), 0);
  EXPECT_EQ(dims[0], 34u);
  EXPECT_EQ(dims[1], 2u);
  ASSERT_GE(H5LTget_dataset_info(file, "/points/band_spl_rotor1", dims, nullptr, nullptr), 0);
  double hz[34] = {};
  ASSERT_GE(H5LTread_dataset_double(file, "/points/band_hz", hz), 0);
  EXPECT_EQ(hz[7], 50.0);
  EXPECT_EQ(hz[33], 20000.0);
  H5Fclose(file);
}

TEST_F(Cli, BandsCsvIsRefusedForAFlyoverCase) {
  const Result r = Heron("run " + Quote(kSource / "configs" / "h34-flyover-grass.toml") + " --bands b.csv");
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("--bands: expected a snapshot case"), std::string::npos) << r.err;
  EXPECT_TRUE(WorkFiles().empty());
}
