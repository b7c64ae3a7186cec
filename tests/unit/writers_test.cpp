// Writers on a small hand-made result (no engine): layout, values, units,
// and that a failed write leaves neither a temporary nor a changed target.

#include "heron/heron.hpp"  // the umbrella header compiles on its own
#include "heron/output/sinks.hpp"

#include <gtest/gtest.h>
#include <hdf5.h>
#include <hdf5_hl.h>
#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#if defined(__GLIBC__)
#include <malloc.h>
#endif

#include "heron/base/memory.hpp"
#include "heron/input/config_reader.hpp"
#include "heron/run/run.hpp"
#include "heron/case/case.hpp"

namespace heron {
namespace {

namespace fs = std::filesystem;

constexpr int kObservers = 3;
constexpr int kHarmonics = 4;

RotorSpectra MakeSpectra(const std::string& label, std::vector<int> members, double scale) {
  RotorSpectra s;
  s.label = label;
  s.members = std::move(members);
  s.blade_passage_hz = 14.5 * scale;
  s.num_harmonics = kHarmonics;
  for (int j = 0; j < kObservers; ++j) {
    for (int k = 1; k <= kHarmonics; ++k) {
      s.frequency_hz.push_back(k * s.blade_passage_hz * (1.0 + 0.01 * j));
      s.p_cos_pa.push_back(scale * (0.1 + j) / k);
      s.p_sin_pa.push_back(-scale * 0.3 / (k + j));
    }
    s.retarded_hub.insert(s.retarded_hub.end(), {-1.0 * j, 0.5, 60.96});
    s.hub_mach.push_back(0.06 + 0.001 * j);
  }
  return s;
}

// Two rotors, one coherent group, three observers, four harmonics.
struct Sample {
  Case rotor_case;
  Footprint footprint;
};

Sample MakeSample() {
  Sample sample;
  Case& c = sample.rotor_case;
  c.title = "SYNTHETIC CASE\nFOR THE WRITERS";
  c.source_name = "synthetic.deck";
  c.source_text = "   2   3       1117.  0.002378\n";
  c.source_format = "heron1-deck";
  c.c0 = 340.46;
  c.rho0 = 1.2256;
  for (int r = 0; r < 2; ++r) {
    Rotor rotor;
    rotor.origin = "synthetic.deck:" + std::to_string(5 + r);
    rotor.omega = 22.7;
    rotor.radius = 8.5;
    rotor.num_blades = 4;
    rotor.stations.resize(2);
    rotor.stations[0].r_over_R = 0.5;
    rotor.stations[1].r_over_R = 0.9;
    c.rotors.push_back(rotor);
  }
  for (int j = 0; j < kObservers; ++j) {
    c.observers.push_back(
        {{100.0 + j, -0.1 * j, 1.0 / 3.0}, "synthetic.deck:" + std::to_string(20 + j)});
  }
  Footprint& f = sample.footprint;
  f.rotors = {MakeSpectra("1", {0}, 1.0), MakeSpectra("2", {1}, 2.0)};
  f.groups = {MakeSpectra("1+2", {0, 1}, 3.0)};
  f.convergence.criterion = "synthetic: no convergence test";
  return sample;
}

class WritersTest : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = fs::temp_directory_path() /
           ("heron_writers_" + std::string(info->name()) + "_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  // Names of the files in the test directory (to see stray temporaries).
  std::vector<std::string> Files() const {
    std::vector<std::string> names;
    for (const auto& e : fs::directory_iterator(dir_))
      names.push_back(e.path().filename().string());
    std::sort(names.begin(), names.end());
    return names;
  }
  // A path no one can write, root included: its parent is a regular file.
  std::string Unwritable(const std::string& name) const {
    std::ofstream(dir_ / "plain-file") << "x";
    return (dir_ / "plain-file" / name).string();
  }

  fs::path dir_;
};

std::vector<std::string> ReadLines(const fs::path& path) {
  std::ifstream in(path);
  std::vector<std::string> lines;
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

std::vector<std::string> SplitCsv(const std::string& line) {
  std::vector<std::string> fields;
  std::stringstream ss(line);
  for (std::string field; std::getline(ss, field, ',');) fields.push_back(field);
  return fields;
}

TEST_F(WritersTest, CsvHasHeaderOneRowPerHarmonicAndExactValues) {
  const Sample s = MakeSample();
  const fs::path out = dir_ / "out.csv";
  WriteCsv(s.rotor_case, s.footprint, out.string());

  const auto lines = ReadLines(out);
  ASSERT_EQ(lines.size(), 1u + 3u * kObservers * kHarmonics);
  EXPECT_EQ(lines[0], "rotor,observer,x_m,y_m,z_m,harmonic,frequency_hz,p_cos_pa,p_sin_pa,spl_db");

  // Group 1+2, observer 3, harmonic 2: rows come rotors then groups,
  // observer-major, harmonic-minor.
  const int row = 1 + 2 * kObservers * kHarmonics + 2 * kHarmonics + 1;
  const auto fields = SplitCsv(lines[row]);
  ASSERT_EQ(fields.size(), 10u);
  const RotorSpectra& g = s.footprint.groups[0];
  const int i = 2 * kHarmonics + 1;
  EXPECT_EQ(fields[0], "1+2");
  EXPECT_EQ(fields[1], "3");
  EXPECT_EQ(std::strtod(fields[2].c_str(), nullptr), 102.0);
  EXPECT_EQ(std::strtod(fields[4].c_str(), nullptr), 1.0 / 3.0);  // full precision
  EXPECT_EQ(fields[5], "2");
  EXPECT_EQ(std::strtod(fields[6].c_str(), nullptr), g.frequency_hz[i]);
  EXPECT_EQ(std::strtod(fields[7].c_str(), nullptr), g.p_cos_pa[i]);
  EXPECT_EQ(std::strtod(fields[8].c_str(), nullptr), g.p_sin_pa[i]);
  EXPECT_EQ(std::strtod(fields[9].c_str(), nullptr), g.SplDb(2, 2));
  EXPECT_EQ(Files(), std::vector<std::string>{"out.csv"});
}

TEST_F(WritersTest, CsvIntoUnwritableDirectoryThrowsNamingThePath) {
  const Sample s = MakeSample();
  const std::string out = Unwritable("out.csv");
  try {
    WriteCsv(s.rotor_case, s.footprint, out);
    FAIL() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(out), std::string::npos) << e.what();
  }
  EXPECT_EQ(Files(), std::vector<std::string>{"plain-file"});
}

TEST_F(WritersTest, FailedCsvKeepsTheOldTargetAndNoTemporary) {
  Sample s = MakeSample();
  s.footprint.groups[0].p_sin_pa.pop_back();  // fails after the first rows are written
  const fs::path out = dir_ / "out.csv";
  std::ofstream(out) << "old\n";
  EXPECT_THROW(WriteCsv(s.rotor_case, s.footprint, out.string()), std::runtime_error);
  EXPECT_EQ(ReadLines(out), std::vector<std::string>{"old"});
  EXPECT_EQ(Files(), std::vector<std::string>{"out.csv"});
}

// HDF5 read-back helpers (C API, as a third-party reader would).
std::string StringAttribute(hid_t file, const char* object, const char* name) {
  hsize_t dims = 0;
  H5T_class_t type_class;
  size_t size = 0;
  if (H5LTget_attribute_info(file, object, name, &dims, &type_class, &size) < 0) {
    return "<missing " + std::string(object) + " " + name + ">";
  }
  std::string value(size, '\0');
  H5LTget_attribute_string(file, object, name, value.data());
  value.resize(value.find('\0') == std::string::npos ? size : value.find('\0'));
  return value;
}

std::vector<double> ReadDoubles(hid_t file, const char* name) {
  int rank = 0;
  H5LTget_dataset_ndims(file, name, &rank);
  std::vector<hsize_t> dims(rank);
  H5LTget_dataset_info(file, name, dims.data(), nullptr, nullptr);
  hsize_t n = 1;
  for (hsize_t d : dims) n *= d;
  std::vector<double> values(n);
  H5LTread_dataset_double(file, name, values.data());
  return values;
}

bool AttachedTo(hid_t file, const char* dataset, const char* scale, unsigned dim) {
  const hid_t d = H5Dopen2(file, dataset, H5P_DEFAULT);
  const hid_t s = H5Dopen2(file, scale, H5P_DEFAULT);
  const bool attached = d >= 0 && s >= 0 && H5DSis_scale(s) > 0 && H5DSis_attached(d, s, dim) > 0;
  H5Dclose(s);
  H5Dclose(d);
  return attached;
}

// Values of a (harmonic, observer) dataset in the observer-major order of RotorSpectra.
// A result array as a plain vector, to compare with what a file holds.
std::vector<double> Plain(const UnzeroedVector<double>& v) { return {v.begin(), v.end()}; }

std::vector<double> ObserverMajor(const std::vector<double>& by_harmonic, std::size_t J, std::size_t K) {
  std::vector<double> out(J * K);
  for (std::size_t k = 0; k < K; ++k)
    for (std::size_t j = 0; j < J; ++j) out[j * K + k] = by_harmonic[k * J + j];
  return out;
}

TEST_F(WritersTest, Hdf5HasTheDocumentedLayoutUnitsAndValues) {
  const Sample s = MakeSample();
  const fs::path out = dir_ / "out.h5";
  WriteHdf5(s.rotor_case, s.footprint, out.string());
  EXPECT_EQ(Files(), std::vector<std::string>{"out.h5"});

  const hid_t file = H5Fopen(out.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  ASSERT_GE(file, 0);
  EXPECT_EQ(StringAttribute(file, "/", "Conventions"), "CF-1.8");
  EXPECT_EQ(StringAttribute(file, "/", "title"), s.rotor_case.title);
  EXPECT_EQ(StringAttribute(file, "/", "program"), "heron");
  EXPECT_EQ(StringAttribute(file, "/", "version"), ProgramVersion());
  EXPECT_EQ(StringAttribute(file, "/", "source"), std::string("heron ") + ProgramVersion());
  EXPECT_EQ(StringAttribute(file, "/", "mode"), "exact");
  EXPECT_EQ(StringAttribute(file, "/", "case_file"), "synthetic.deck");
  EXPECT_EQ(StringAttribute(file, "/", "case_format"), "heron1-deck");
  EXPECT_EQ(StringAttribute(file, "/", "case_text"), s.rotor_case.source_text);
  EXPECT_EQ(StringAttribute(file, "/", "units"), "SI: m, s, Pa, Hz; levels dB re 20 uPa");
  EXPECT_EQ(StringAttribute(file, "/", "convergence"), "synthetic: no convergence test");
  EXPECT_EQ(StringAttribute(file, "/", "observer_sets"), "points");
  int as_printed = -1;
  H5LTget_attribute_int(file, "/", "as_printed", &as_printed);
  EXPECT_EQ(as_printed, 0);

  EXPECT_EQ(StringAttribute(file, "/points", "kind"), "list");
  EXPECT_EQ(StringAttribute(file, "/points", "sources"), "rotor1,rotor2,rotors1_2");
  EXPECT_EQ(ReadDoubles(file, "/points/observer"), (std::vector<double>{1, 2, 3}));
  EXPECT_EQ(ReadDoubles(file, "/points/x"), (std::vector<double>{100, 101, 102}));
  EXPECT_EQ(StringAttribute(file, "/points/x", "units"), "m");
  EXPECT_TRUE(AttachedTo(file, "/points/z", "/points/observer", 0));
  EXPECT_EQ(ReadDoubles(file, "/points/harmonic"), (std::vector<double>{1, 2, 3, 4}));

  const char* tags[] = {"rotor1", "rotor2", "rotors1_2"};
  const RotorSpectra* spectra[] = {&s.footprint.rotors[0], &s.footprint.rotors[1],
                                   &s.footprint.groups[0]};
  const std::size_t J = 3, K = 4;
  for (int g = 0; g < 3; ++g) {
    SCOPED_TRACE(tags[g]);
    const std::string t = tags[g];
    const std::string base = "/points/";
    EXPECT_EQ(StringAttribute(file, "/points", (t + "_label").c_str()), spectra[g]->label);
    double bpf = 0;
    H5LTget_attribute_double(file, "/points", (t + "_blade_passage_frequency_hz").c_str(), &bpf);
    EXPECT_EQ(bpf, spectra[g]->blade_passage_hz);
    EXPECT_EQ(ObserverMajor(ReadDoubles(file, (base + "p_cos_" + t).c_str()), J, K), Plain(spectra[g]->p_cos_pa));
    EXPECT_EQ(ObserverMajor(ReadDoubles(file, (base + "p_sin_" + t).c_str()), J, K), Plain(spectra[g]->p_sin_pa));
    EXPECT_EQ(ObserverMajor(ReadDoubles(file, (base + "frequency_" + t).c_str()), J, K),
              Plain(spectra[g]->frequency_hz));
    EXPECT_EQ(ReadDoubles(file, (base + "hub_mach_" + t).c_str()), Plain(spectra[g]->hub_mach));
    // spl is (harmonic, observer): harmonic 2 of observer 2.
    EXPECT_DOUBLE_EQ(ReadDoubles(file, (base + "spl_" + t).c_str())[1 * J + 1], spectra[g]->SplDb(1, 2));
    EXPECT_EQ(ReadDoubles(file, (base + "retarded_hub_x_" + t).c_str())[2], -2.0);
    const std::pair<std::string, const char*> units[] = {
        {"frequency_" + t, "Hz"}, {"p_cos_" + t, "Pa"},     {"p_sin_" + t, "Pa"},
        {"spl_" + t, "dB"},       {"oaspl_" + t, "dB"},     {"dba_" + t, "dB(A)"},
        {"retarded_hub_z_" + t, "m"}, {"hub_mach_" + t, "1"}};
    for (const auto& [name, unit] : units) {
      const std::string path = base + name;
      EXPECT_EQ(StringAttribute(file, path.c_str(), "units"), unit) << path;
      EXPECT_EQ(StringAttribute(file, path.c_str(), "long_name").find("<missing"),
                std::string::npos)
          << path;
    }
    EXPECT_TRUE(AttachedTo(file, (base + "spl_" + t).c_str(), "/points/harmonic", 0));
    EXPECT_TRUE(AttachedTo(file, (base + "spl_" + t).c_str(), "/points/observer", 1));
  }
  int members[2] = {0, 0};
  H5LTget_attribute_int(file, "/points", "rotors1_2_members", members);
  EXPECT_EQ(members[0], 1);
  EXPECT_EQ(members[1], 2);
  H5Fclose(file);
}

TEST_F(WritersTest, Hdf5KeepsACaseTextLargerThanCompactAttributes) {
  Sample s = MakeSample();
  s.rotor_case.source_text = std::string(200000, 'x');  // over the 64 KiB attribute header limit
  const fs::path out = dir_ / "big.h5";
  WriteHdf5(s.rotor_case, s.footprint, out.string());
  const hid_t file = H5Fopen(out.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  ASSERT_GE(file, 0);
  EXPECT_EQ(StringAttribute(file, "/", "case_text"), s.rotor_case.source_text);
  H5Fclose(file);
}

TEST_F(WritersTest, Hdf5IntoUnwritableDirectoryThrowsNamingThePath) {
  const Sample s = MakeSample();
  const std::string out = Unwritable("out.h5");
  try {
    WriteHdf5(s.rotor_case, s.footprint, out);
    FAIL() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(out), std::string::npos) << e.what();
  }
  EXPECT_EQ(Files(), std::vector<std::string>{"plain-file"});
}

TEST_F(WritersTest, FailedHdf5KeepsTheOldTargetAndNoTemporary) {
  Sample s = MakeSample();
  s.footprint.groups[0].hub_mach.pop_back();  // fails after the rotors are written
  const fs::path out = dir_ / "out.h5";
  std::ofstream(out) << "old\n";
  EXPECT_THROW(WriteHdf5(s.rotor_case, s.footprint, out.string()), std::runtime_error);
  EXPECT_EQ(ReadLines(out), std::vector<std::string>{"old"});
  EXPECT_EQ(Files(), std::vector<std::string>{"out.h5"});
}

TEST_F(WritersTest, ASinkThatFailsAtTheEndCommitsNoOtherSinksOutput) {
  // The report is given a case with one observer more than the run's, so
  // it fails when the run ends, after the HDF5 and CSV sinks have written
  // everything: neither may have replaced its target.
  const Case rotor_case = ReadCase(std::string(HERON_SOURCE_DIR) + "/configs/h151.deck");
  Case longer = rotor_case;
  longer.observers.push_back(longer.observers.back());
  RunOptions options;
  options.threads = 1;
  const fs::path h5 = dir_ / "out.h5", csv = dir_ / "out.csv";
  std::ofstream(h5) << "old h5\n";
  std::ofstream(csv) << "old csv\n";
  std::ostringstream printed;
  {
    Hdf5Sink hdf5(h5.string(), rotor_case, options, "test");
    CsvSink table(csv.string());
    ReportSink report(longer, printed);
    Sink* sinks[] = {&hdf5, &table, &report};
    Summary summary;
    EXPECT_THROW(RunCase(rotor_case, options, sinks, &summary), std::runtime_error);
  }
  EXPECT_EQ(ReadLines(h5), std::vector<std::string>{"old h5"});
  EXPECT_EQ(ReadLines(csv), std::vector<std::string>{"old csv"});
  EXPECT_EQ(printed.str(), "") << "no half report either";
  EXPECT_EQ(Files(), (std::vector<std::string>{"out.csv", "out.h5"})) << "no temporary file";

  // The same sinks on the run's own case commit all three.
  {
    Hdf5Sink hdf5(h5.string(), rotor_case, options, "test");
    CsvSink table(csv.string());
    ReportSink report(rotor_case, printed);
    Sink* sinks[] = {&hdf5, &table, &report};
    Summary summary;
    RunCase(rotor_case, options, sinks, &summary);
  }
  EXPECT_EQ(ReadLines(csv).at(0).rfind("rotor,observer,", 0), 0u);
  EXPECT_NE(printed.str().find("OBSERVER 2"), std::string::npos);
}

TEST_F(WritersTest, ReportShowsVersionCaseAndTables) {
  Sample s = MakeSample();
  std::ostringstream out;
  WriteReport(s.rotor_case, s.footprint, out);
  const std::string text = out.str();
  EXPECT_NE(text.find(std::string("HERON ") + ProgramVersion()), std::string::npos);
  EXPECT_NE(text.find("SYNTHETIC CASE"), std::string::npos);
  EXPECT_NE(text.find("27.887 ft"), std::string::npos) << "radius in the deck's units";
  EXPECT_NE(text.find("ROTOR 1+2"), std::string::npos);
  EXPECT_NE(text.find("SPL (dB)"), std::string::npos);
  EXPECT_EQ(text.find("AS PRINTED"), std::string::npos);

  s.footprint.as_printed = true;
  std::ostringstream printed;
  WriteReport(s.rotor_case, s.footprint, printed);
  EXPECT_NE(printed.str().find("AS PRINTED"), std::string::npos);
}

#if defined(__GLIBC__)
// A streamed run's blocks reuse the pages of the block before them
// (heron/base/memory.hpp): after RetainFreedMemory a block-sized array comes from
// the heap, which keeps freed pages, not from a mapping of its own that free
// would give back to the system (glibc maps anything above 128 KiB by
// default).
TEST(Memory, BlockSizedArraysComeFromTheRetainedHeap) {
  heron::RetainFreedMemory();
  const std::size_t before = mallinfo2().hblks;
  void* block = std::malloc(8 << 20);
  ASSERT_NE(block, nullptr);
  const std::size_t mapped = mallinfo2().hblks - before;
  std::free(block);
  EXPECT_EQ(mapped, 0u) << "an 8 MiB array was mapped on its own: RetainFreedMemory did not raise "
                           "glibc's mmap threshold, so every block would touch new pages";
}
#endif


}  // namespace
}  // namespace heron
