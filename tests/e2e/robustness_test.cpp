// The program's robustness: what heron leaves behind when the disk
// is full, the directory cannot be written or the run is interrupted; that
// the same input gives the same bytes at any thread count; and that no NaN or
// Inf reaches an output file. Each test runs heron in its own empty directory
// and generates its (large) cases there from configs/h34-level-flight.toml.
//
// heron is found beside this test's directory (build/heron for
// build/tests/robustness_test) unless HERON_EXECUTABLE names it.
//
// Needs, and skips with the reason when the sandbox does not allow it:
// mount -t tmpfs (root): the full-disk and read-only-file-system tests.

#include <gtest/gtest.h>
#include <hdf5.h>
#include <signal.h>
#include <sys/mount.h>
#include <sys/syscall.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

namespace {

namespace fs = std::filesystem;
using namespace std::chrono_literals;

const fs::path kSource = HERON_SOURCE_DIR;

fs::path HeronExecutable() {
  if (const char* env = std::getenv("HERON_EXECUTABLE")) return env;
#ifdef HERON_EXECUTABLE
  return HERON_EXECUTABLE;
#else
  return fs::read_symlink("/proc/self/exe").parent_path().parent_path() / "heron";
#endif
}

std::string ReadFile(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

// configs/h34-level-flight.toml with `n` observers on a ground grid 200 ft
// below the hub (imperial units, as in the file).
std::string H34WithObservers(int n) {
  const std::string text = ReadFile(kSource / "configs" / "h34-level-flight.toml");
  std::string observers = "observers = [";
  const int side = static_cast<int>(std::ceil(std::sqrt(static_cast<double>(n))));
  for (int j = 0; j < n; ++j) {
    if (j > 0) observers += ", ";
    const int ix = j % side, iy = j / side;
    observers += "[" + std::to_string(-600 + 1200.0 * ix / side) + ", " +
                 std::to_string(-600 + 1200.0 * iy / side) + ", 0.0]";
  }
  observers += "]";
  return std::regex_replace(text, std::regex("observers = \\[\\[[^\\n]*\\]\\]"), observers);
}

struct Result {
  int exit_code = -1;  // -1: killed by a signal
  int signal = 0;
  std::string err;
};

class Robustness : public ::testing::Test {
 protected:
  void SetUp() override {
    std::string name = ::testing::UnitTest::GetInstance()->current_test_info()->name();
    std::replace_if(
        name.begin(), name.end(), [](char c) { return !std::isalnum(static_cast<unsigned char>(c)); },
        '_');
    base_ = fs::temp_directory_path() / ("heron_robust_" + name + "_" + std::to_string(::getpid()));
    fs::remove_all(base_);
    fs::create_directories(work());
  }
  void TearDown() override {
    for (auto it = mounts_.rbegin(); it != mounts_.rend(); ++it) ::umount2(it->c_str(), MNT_DETACH);
    fs::remove_all(base_);
  }

  fs::path work() const { return base_ / "work"; }

  // A case file outside work(), so that work() holds only what heron writes.
  fs::path WriteCase(const std::string& name, const std::string& text) const {
    const fs::path path = base_ / name;
    std::ofstream(path, std::ios::binary) << text;
    return path;
  }

  // Starts heron in work() with stdout to /dev/null and stderr captured;
  // `hold` non-empty sets HERON_TEST_HOLD (src/base/test_hold.hpp) for it.
  pid_t Start(const std::vector<std::string>& args, const std::string& hold = "") const {
    std::vector<std::string> argv = {HeronExecutable().string()};
    argv.insert(argv.end(), args.begin(), args.end());
    const std::string err = (base_ / "stderr").string();
    const std::string dir = work().string();
    // An earlier run's stderr must not be read as this one's (WaitUntilHolding).
    fs::remove(err);
    const pid_t pid = ::fork();
    if (pid == 0) {
      if (::chdir(dir.c_str()) != 0) ::_exit(126);
      if (!hold.empty()) ::setenv("HERON_TEST_HOLD", hold.c_str(), 1);
      std::freopen("/dev/null", "r", stdin);
      std::freopen("/dev/null", "w", stdout);
      std::freopen(err.c_str(), "w", stderr);
      std::vector<char*> c_argv;
      for (auto& a : argv) c_argv.push_back(a.data());
      c_argv.push_back(nullptr);
      ::execv(c_argv[0], c_argv.data());
      ::_exit(127);
    }
    return pid;
  }

  Result Wait(pid_t pid) const {
    int status = 0;
    while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
    }
    Result r;
    if (WIFEXITED(status)) r.exit_code = WEXITSTATUS(status);
    if (WIFSIGNALED(status)) r.signal = WTERMSIG(status);
    r.err = ReadFile(base_ / "stderr");
    return r;
  }

  Result Heron(const std::vector<std::string>& args) const { return Wait(Start(args)); }

  // True once child `pid` has ended (it is not reaped: Wait() still works).
  static bool Ended(pid_t pid) {
    siginfo_t info{};
    return ::waitid(P_PID, static_cast<id_t>(pid), &info, WEXITED | WNOHANG | WNOWAIT) == 0 &&
           info.si_pid == pid;
  }

  // Signals heron's main thread, where the holds wait (RunCase and the
  // outputs' commit run there). A signal sent to the process may land on a
  // thread-pool worker asleep in a raw futex; under ThreadSanitizer the
  // runtime defers the handler until that thread next enters it, which a
  // sleeping worker never does, and the run hangs.
  static void Signal(pid_t pid, int sig) { ::syscall(SYS_tgkill, pid, pid, sig); }

  // Waits until heron started with a hold says it is holding (it waits
  // there for a signal, so nothing races it); false when it ended first.
  bool WaitUntilHolding(pid_t pid) const {
    for (;;) {
      if (ReadFile(base_ / "stderr").find("heron: holding at ") != std::string::npos) return true;
      if (Ended(pid)) return false;
      std::this_thread::sleep_for(1ms);
    }
  }

  // Every file under `dir`, recursively, relative to it.
  static std::vector<std::string> Files(const fs::path& dir) {
    std::vector<std::string> names;
    for (const auto& e : fs::recursive_directory_iterator(dir))
      if (!e.is_directory()) names.push_back(fs::relative(e.path(), dir).string());
    std::sort(names.begin(), names.end());
    return names;
  }
  static bool HasTemporary(const fs::path& dir) {
    for (const auto& name : Files(dir))
      if (name.find(".tmp.") != std::string::npos) return true;
    return false;
  }

  // Mounts a tmpfs of `options` on work()/name; false when not permitted.
  bool MountTmpfs(const std::string& name, const std::string& options, unsigned long flags = 0) {
    const fs::path dir = work() / name;
    fs::create_directories(dir);
    if (::mount("tmpfs", dir.c_str(), "tmpfs", flags, options.c_str()) != 0) {
      mount_error_ = std::strerror(errno);
      fs::remove(dir);
      return false;
    }
    mounts_.push_back(dir.string());
    return true;
  }

  fs::path base_;
  std::vector<std::string> mounts_;
  std::string mount_error_;
};

const std::string kH151 = (kSource / "configs" / "h151.deck").string();

// ---------------------------------------------------------------------------
// Unwritable targets and a full disk: a clear error naming the path, exit 1,
// nothing left behind, an existing target untouched.

TEST_F(Robustness, TargetUnderARegularFileIsAClearErrorAndLeavesNothing) {
  // Root may write anywhere, but not below a file: ENOTDIR.
  std::ofstream(work() / "somefile") << "not a directory\n";
  for (const std::string option : {"--csv", "-o"}) {
    const std::string target = option == "--csv" ? "somefile/out.csv" : "somefile/out.h5";
    const Result r = Heron({"run", kH151, option, target});
    EXPECT_EQ(r.exit_code, 1) << option << ": " << r.err;
    EXPECT_NE(r.err.find("cannot write " + target), std::string::npos) << r.err;
    if (option == "--csv") {
      EXPECT_NE(r.err.find("Not a directory"), std::string::npos) << r.err;
    }
    EXPECT_EQ(Files(work()), std::vector<std::string>{"somefile"}) << option;
    EXPECT_EQ(ReadFile(work() / "somefile"), "not a directory\n");
  }
}

TEST_F(Robustness, TargetInAMissingDirectoryIsAClearErrorAndLeavesNothing) {
  for (const std::string target : {"no-such-dir/out.csv", "no-such-dir/out.h5"}) {
    const bool csv = target.ends_with(".csv");
    const Result r = Heron({"run", kH151, csv ? "--csv" : "-o", target});
    EXPECT_EQ(r.exit_code, 1) << r.err;
    EXPECT_NE(r.err.find("cannot write " + target), std::string::npos) << r.err;
    if (csv) {
      EXPECT_NE(r.err.find("No such file or directory"), std::string::npos) << r.err;
    }
    EXPECT_EQ(Files(work()), std::vector<std::string>{});
  }
}

TEST_F(Robustness, UnwritableTargetsAreFoundBeforeTheEvaluation) {
  // With HERON_TEST_HOLD=evaluation a run that got as far as its first block
  // says so and waits: an unwritable target must end the run before that.
  fs::create_directories(work() / "adir");
  const std::string flyover = (kSource / "tests" / "data" / "flyover" / "h34-flyover-small.toml").string();
  const struct {
    std::vector<std::string> args;
    std::string message;
  } cases[] = {
      {{"run", kH151, "-o", "adir"}, "cannot write adir: Is a directory"},
      {{"run", kH151, "--csv", "adir/"}, "cannot write adir/: Is a directory"},
      {{"run", kH151, "-o", "out.h5", "--csv", "no-such-dir/out.csv"},
       "cannot write no-such-dir/out.csv: cannot create no-such-dir/out.csv.tmp."},
      {{"run", flyover, "--csv", "adir"}, "cannot write adir: Is a directory"},
      {{"run", flyover, "--history", "adir", "--observer", "1"}, "cannot write adir: Is a directory"},
      {{"run", flyover, "--wav", "no-such-dir/s.wav", "--observer", "1"},
       "cannot write no-such-dir/s.wav: cannot create"},
      {{"sweep", (kSource / "tests" / "mpi" / "sweep" / "sweep.txt").string(), "-o", "adir"},
       "cannot write adir: Is a directory"},
  };
  for (const auto& c : cases) {
    const pid_t pid = Start(c.args, "evaluation");
    const bool held = WaitUntilHolding(pid);
    if (held) Signal(pid, SIGTERM);
    const Result r = Wait(pid);
    EXPECT_FALSE(held) << c.message << ": found only after the evaluation started";
    EXPECT_EQ(r.exit_code, 1) << r.err;
    EXPECT_NE(r.err.find(c.message), std::string::npos) << r.err;
    EXPECT_EQ(Files(work()), std::vector<std::string>{}) << c.message;
  }
}

TEST_F(Robustness, ReadOnlyFileSystemIsAClearErrorAndKeepsTheOldFile) {
  // A read-only mount refuses even root (EROFS). The old target is put in
  // while the mount is writable, then the mount is made read-only.
  if (!MountTmpfs("ro", "size=64k")) GTEST_SKIP() << "cannot mount a tmpfs here: " << mount_error_;
  std::ofstream(work() / "ro" / "out.csv") << "old\n";
  const std::string dir = (work() / "ro").string();
  if (::mount("tmpfs", dir.c_str(), "tmpfs", MS_REMOUNT | MS_RDONLY, "size=64k") != 0)
    GTEST_SKIP() << "cannot remount the tmpfs read-only: " << std::strerror(errno);
  for (const std::string target : {"ro/out.csv", "ro/out.h5"}) {
    const bool csv = target.ends_with(".csv");
    const Result r = Heron({"run", kH151, csv ? "--csv" : "-o", target});
    EXPECT_EQ(r.exit_code, 1) << r.err;
    EXPECT_NE(r.err.find("cannot write " + target), std::string::npos) << r.err;
    if (csv) {
      EXPECT_NE(r.err.find("Read-only file system"), std::string::npos) << r.err;
    }
  }
  EXPECT_EQ(Files(work() / "ro"), std::vector<std::string>{"out.csv"});
  EXPECT_EQ(ReadFile(work() / "ro" / "out.csv"), "old\n");
}

TEST_F(Robustness, FullDiskIsAClearErrorAndKeepsTheOldFile) {
  // 64 KiB hold the old files and the start of the new ones, not the
  // 3000 observers x 10 harmonics (about 4 MB of CSV, 1.3 MB of HDF5).
  if (!MountTmpfs("full", "size=64k")) GTEST_SKIP() << "cannot mount a tmpfs here: " << mount_error_;
  const fs::path big = WriteCase("big.toml", H34WithObservers(3000));
  std::ofstream(work() / "full" / "out.csv") << "old\n";
  std::ofstream(work() / "full" / "out.h5") << "old\n";
  for (const std::string target : {"full/out.csv", "full/out.h5"}) {
    const bool csv = target.ends_with(".csv");
    const Result r = Heron({"run", big.string(), csv ? "--csv" : "-o", target});
    EXPECT_EQ(r.exit_code, 1) << r.err;
    EXPECT_NE(r.err.find("cannot write " + target), std::string::npos) << r.err;
    if (csv) {
      EXPECT_NE(r.err.find("No space left on device"), std::string::npos) << r.err;
    }
    EXPECT_EQ(Files(work() / "full"), (std::vector<std::string>{"out.csv", "out.h5"})) << target;
  }
  EXPECT_EQ(ReadFile(work() / "full" / "out.csv"), "old\n");
  EXPECT_EQ(ReadFile(work() / "full" / "out.h5"), "old\n");
}

TEST_F(Robustness, SuccessfulRunReplacesTheOldFileAndLeavesNoTemporary) {
  std::ofstream(work() / "out.csv") << "old\n";
  const Result r = Heron({"run", kH151, "--csv", "out.csv", "-o", "out.h5"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(Files(work()), (std::vector<std::string>{"out.csv", "out.h5"}));
  EXPECT_EQ(ReadFile(work() / "out.csv").rfind("rotor,observer,", 0), 0u);
}

// ---------------------------------------------------------------------------
// Interrupted runs: SIGTERM/SIGINT removes the temporary files and exits
// 128 + signal (main() calls heron::InstallSignalCleanup()).

constexpr const char* kNeedsCleanup =
    "heron died of the signal itself: main() must call heron::InstallSignalCleanup() "
    "(include/heron/base/output_file.hpp) so that temporary files are removed";

TEST_F(Robustness, SigtermDuringTheEvaluationExitsNonZeroAndLeavesNothing) {
  // The run holds before its first block (HERON_TEST_HOLD=evaluation) with
  // both outputs' temporary files open, so the signal always lands in the
  // evaluation, however fast the machine.
  const pid_t pid = Start({"run", kH151, "--csv", "out.csv", "-o", "out.h5"}, "evaluation");
  ASSERT_TRUE(WaitUntilHolding(pid)) << "heron ended before its evaluation: " << Wait(pid).err;
  EXPECT_TRUE(HasTemporary(work())) << "the outputs' temporary files exist during the evaluation";
  Signal(pid, SIGTERM);
  const Result r = Wait(pid);
  EXPECT_EQ(r.signal, 0) << kNeedsCleanup;
  if (r.signal == 0) {
    EXPECT_EQ(r.exit_code, 128 + SIGTERM) << r.err;
  }
  EXPECT_NE(r.err.find("interrupted by signal 15; removed 2 temporary output file(s)"), std::string::npos)
      << r.err;
  EXPECT_EQ(Files(work()), std::vector<std::string>{});
}

TEST_F(Robustness, AnUnknownTestHoldIsRefusedBeforeAnyWork) {
  for (const std::string hold : {"evaluatoin", "evaluation:0", "commit:x", "commit:2junk"}) {
    const Result r = Wait(Start({"run", kH151, "--csv", "out.csv"}, hold));
    EXPECT_EQ(r.exit_code, 2) << hold << ": " << r.err;
    EXPECT_NE(r.err.find("HERON_TEST_HOLD: expected evaluation[:N] or commit[:N]"), std::string::npos) << r.err;
    EXPECT_EQ(Files(work()), std::vector<std::string>{}) << hold;
  }
}

// The signal lands while an output file is being committed: written in
// full, not yet renamed onto its target (HERON_TEST_HOLD=commit holds
// there). Parameter: the output option.
class RobustnessWhileWriting : public Robustness,
                               public ::testing::WithParamInterface<const char*> {};

TEST_P(RobustnessWhileWriting, SignalRemovesTheTemporaryFile) {
  const std::string option = GetParam();
  const std::string target = option == "--csv" ? "out.csv" : "out.h5";
  for (const int sig : {SIGTERM, SIGINT}) {
    const pid_t pid = Start({"run", kH151, option, target}, "commit");
    ASSERT_TRUE(WaitUntilHolding(pid)) << "heron ended before committing " << target << ": " << Wait(pid).err;
    EXPECT_TRUE(HasTemporary(work())) << testing::PrintToString(Files(work()));
    Signal(pid, sig);
    const Result r = Wait(pid);
    EXPECT_EQ(r.signal, 0) << kNeedsCleanup;
    if (r.signal == 0) {
      EXPECT_EQ(r.exit_code, 128 + sig) << r.err;
    }
    EXPECT_NE(r.err.find("removed 1 temporary output file(s)"), std::string::npos) << r.err;
    EXPECT_EQ(Files(work()), std::vector<std::string>{}) << "signal " << sig;
  }
}

INSTANTIATE_TEST_SUITE_P(Outputs, RobustnessWhileWriting, ::testing::Values("--csv", "-o"),
                         [](const auto& info) {
                           return std::string(info.param) == "--csv" ? "Csv" : "Hdf5";
                         });

// ---------------------------------------------------------------------------
// Determinism: byte-identical CSV, and HDF5 datasets with identical bytes,
// across runs and thread counts.

// The raw bytes of every integer or floating-point dataset of an HDF5 file,
// by path (attributes and strings, e.g. the version, are not compared).
std::vector<std::pair<std::string, std::string>> NumericDatasets(const fs::path& path) {
  std::vector<std::pair<std::string, std::string>> out;
  const hid_t file = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  if (file < 0) return out;
  H5Ovisit2(
      file, H5_INDEX_NAME, H5_ITER_INC,
      [](hid_t root, const char* name, const H5O_info_t* info, void* data) -> herr_t {
        if (info->type != H5O_TYPE_DATASET) return 0;
        const hid_t set = H5Dopen2(root, name, H5P_DEFAULT);
        const hid_t type = H5Dget_type(set);
        const H5T_class_t type_class = H5Tget_class(type);
        if (type_class == H5T_INTEGER || type_class == H5T_FLOAT) {
          const hid_t space = H5Dget_space(set);
          const hssize_t n = H5Sget_simple_extent_npoints(space);
          std::string bytes(static_cast<std::size_t>(n) * H5Tget_size(type), '\0');
          if (n > 0) H5Dread(set, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, bytes.data());
          static_cast<std::vector<std::pair<std::string, std::string>>*>(data)->emplace_back(
              name, std::move(bytes));
          H5Sclose(space);
        }
        H5Tclose(type);
        H5Dclose(set);
        return 0;
      },
      &out, H5O_INFO_BASIC);
  H5Fclose(file);
  return out;
}

TEST_F(Robustness, SameInputGivesIdenticalBytesAcrossRunsAndThreadCounts) {
  const fs::path grid = WriteCase("grid.toml", H34WithObservers(400));
  std::string first_csv;
  std::vector<std::pair<std::string, std::string>> first_h5;
  for (const std::string threads : {"1", "2", "2", "0"}) {
    const Result r = Heron({"run", grid.string(), "--threads", threads, "--csv", "out.csv", "-o",
                            "out.h5"});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const std::string csv = ReadFile(work() / "out.csv");
    const auto h5 = NumericDatasets(work() / "out.h5");
    ASSERT_GT(csv.size(), 400u * 10 * 50);
    ASSERT_FALSE(h5.empty());
    if (first_csv.empty()) {
      first_csv = csv;
      first_h5 = h5;
      continue;
    }
    EXPECT_TRUE(csv == first_csv) << "--threads " << threads << ": the CSV bytes differ";
    ASSERT_EQ(h5.size(), first_h5.size());
    for (std::size_t i = 0; i < h5.size(); ++i) {
      EXPECT_EQ(h5[i].first, first_h5[i].first);
      EXPECT_TRUE(h5[i].second == first_h5[i].second)
          << "--threads " << threads << ": dataset " << h5[i].first << " differs";
    }
  }
}

// ---------------------------------------------------------------------------
// Numerical guard rails, as a user meets them.

// Fields of the CSV that are not finite numbers ("row:column: text").
std::vector<std::string> NonFiniteCsvFields(const fs::path& path) {
  std::vector<std::string> bad;
  std::ifstream in(path);
  std::string line;
  std::getline(in, line);  // header
  for (int row = 2; std::getline(in, line); ++row) {
    std::stringstream fields(line);
    std::string field;
    for (int column = 1; std::getline(fields, field, ','); ++column) {
      if (column == 1) continue;  // rotor label, e.g. "1+2"
      if (column >= 8 && field.empty()) continue;  // C, S, SPL of a harmonic with no level
      char* end = nullptr;
      const double value = std::strtod(field.c_str(), &end);
      if (end == field.c_str() || *end != '\0' || !std::isfinite(value))
        bad.push_back(std::to_string(row) + ":" + std::to_string(column) + ": " + field);
    }
  }
  return bad;
}

std::vector<std::string> NonFiniteHdf5Values(const fs::path& path) {
  std::vector<std::string> bad;
  const hid_t file = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  if (file < 0) return {"cannot open " + path.string()};
  H5Ovisit2(
      file, H5_INDEX_NAME, H5_ITER_INC,
      [](hid_t root, const char* name, const H5O_info_t* info, void* data) -> herr_t {
        if (info->type != H5O_TYPE_DATASET) return 0;
        const hid_t set = H5Dopen2(root, name, H5P_DEFAULT);
        const hid_t type = H5Dget_type(set);
        if (H5Tget_class(type) == H5T_FLOAT) {
          const hid_t space = H5Dget_space(set);
          std::vector<double> values(static_cast<std::size_t>(H5Sget_simple_extent_npoints(space)));
          if (!values.empty())
            H5Dread(set, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, values.data());
          for (std::size_t i = 0; i < values.size(); ++i)
            if (!std::isfinite(values[i]))
              static_cast<std::vector<std::string>*>(data)->push_back(
                  std::string(name) + "[" + std::to_string(i) + "] = " + std::to_string(values[i]));
          H5Sclose(space);
        }
        H5Tclose(type);
        H5Dclose(set);
        return 0;
      },
      &bad, H5O_INFO_BASIC);
  H5Fclose(file);
  return bad;
}

TEST_F(Robustness, ShippedConfigsGiveOnlyFiniteNumbers) {
  struct Run {
    fs::path input;
    std::vector<std::string> extra;
  };
  std::vector<Run> runs;
  // The shipped configs beside each other in the work folder (the cases an
  // operations file or a leg names are relative to it). Every grid is
  // thinned to 5 x 5 receivers over its own extent (its centre, edges and
  // corners kept): sloped legs and a day of operations evaluate every
  // receiver at every reception time (minutes for the shipped 10-100 m
  // grids, ten times that under the sanitizers), and what this test pins,
  // finite numbers in every output of every shipped case, does not depend
  // on the spacing.
  for (const auto& e : fs::directory_iterator(kSource / "configs")) {
    const std::string ext = e.path().extension().string();
    if (ext != ".toml" && ext != ".deck") continue;
    const std::string text = std::regex_replace(
        ReadFile(e.path()), std::regex("\\nspacing = [0-9.]+[^\\n]*"), "\ncount = [5, 5]");
    std::ofstream(work() / e.path().filename()) << text;
  }
  for (const auto& e : fs::directory_iterator(kSource / "configs")) {
    const std::string ext = e.path().extension().string();
    if (ext == ".toml" || ext == ".deck") runs.push_back({work() / e.path().filename(), {}});
    if (ext == ".deck") {
      runs.push_back({work() / e.path().filename(), {"--mode", "heron1"}});
      runs.push_back({work() / e.path().filename(), {"--mode", "heron1", "--as-printed"}});
    }
  }
  ASSERT_GE(runs.size(), 2u);
  for (const Run& run : runs) {
    std::vector<std::string> args = {"run", run.input.string(), "--csv", "out.csv", "-o", "out.h5"};
    args.insert(args.end(), run.extra.begin(), run.extra.end());
    const Result r = Heron(args);
    const std::string what = run.input.filename().string() + " " + testing::PrintToString(run.extra);
    ASSERT_EQ(r.exit_code, 0) << what << ": " << r.err;
    EXPECT_EQ(NonFiniteCsvFields(work() / "out.csv"), std::vector<std::string>{}) << what;
    EXPECT_EQ(NonFiniteHdf5Values(work() / "out.h5"), std::vector<std::string>{}) << what;
  }
}

TEST_F(Robustness, ZeroLoadCaseWritesNoInfinity) {
  // A rotor without load is silent: every harmonic is exactly zero and its
  // level 20 log10(0) = -inf. heron may refuse the case, or write finite
  // numbers or the no-level marker (an empty CSV field, the HDF5
  // _FillValue), but never -inf (and never half a file).
  const std::string text = std::regex_replace(
      ReadFile(kSource / "configs" / "h34-level-flight.toml"),
      std::regex("normal_force = \\{ cos = \\[[^\\]]*\\], sin = \\[[^\\]]*\\] \\}"),
      "normal_force = { cos = [0.0] }");
  const fs::path silent = WriteCase("silent.toml", text);
  for (const std::string option : {"--csv", "-o"}) {
    const std::string target = option == "--csv" ? "out.csv" : "out.h5";
    const Result r = Heron({"run", silent.string(), option, target});
    if (r.exit_code != 0) {
      EXPECT_NE(r.err.find("heron: error: "), std::string::npos) << r.err;
      EXPECT_EQ(Files(work()), std::vector<std::string>{}) << option;
    } else if (option == "--csv") {
      EXPECT_EQ(NonFiniteCsvFields(work() / target), std::vector<std::string>{});
    } else {
      EXPECT_EQ(NonFiniteHdf5Values(work() / target), std::vector<std::string>{});
    }
    fs::remove(work() / target);
  }
}

TEST_F(Robustness, NonFiniteInputsAreRejectedNamingTheValue) {
  // Every way a TOML case can spell a non-finite number, at several keys
  // (the deck's F10.0 has no spelling for NaN; 1.0E400 overflows: see
  // tests/data/bad/). Each must exit 2, name the key and write nothing.
  const std::string h34 = ReadFile(kSource / "configs" / "h34-level-flight.toml");
  struct Expected {
    std::string from, to, key;
  };
  const std::vector<Expected> cases = {
      {"rpm = 217.0", "rpm = nan", "rotor[0].rpm"},
      {"radius = 28.0", "radius = inf", "rotor[0].radius"},
      {"speed_of_sound = 1117.0", "speed_of_sound = -inf", "atmosphere.speed_of_sound"},
      {"[-250.0, 250.0, 0.0]", "[-250.0, nan, 0.0]", "observers[0][1]"},
      {"hub_velocity = [67.5, 0.0, 0.0]", "hub_velocity = [+inf, 0.0, 0.0]", "hub_velocity[0]"},
      {"shaft_pitch_rad = -0.0157", "shaft_pitch_rad = -nan", "rotor[0].shaft_pitch_rad"},
      {"r_over_R = 0.25", "r_over_R = nan", "station[0].r_over_R"},
      {"cos = [-7.0]", "cos = [inf]", "rotor[0].lag.cos[0]"},
      {"rpm = 217.0", "rpm = 1e400", "'1e400'"},  // toml++ refuses it: a parse error
  };
  for (const Expected& c : cases) {
    const auto at = h34.find(c.from);
    ASSERT_NE(at, std::string::npos) << c.from;
    std::string text = h34;
    text.replace(at, c.from.size(), c.to);
    const fs::path input = WriteCase("nonfinite.toml", text);
    const Result r = Heron({"run", input.string(), "--csv", "out.csv", "-o", "out.h5"});
    EXPECT_EQ(r.exit_code, 2) << c.to << ": " << r.err;
    EXPECT_NE(r.err.find(c.key), std::string::npos) << c.to << ": " << r.err;
    EXPECT_EQ(Files(work()), std::vector<std::string>{}) << c.to;
  }
}

}  // namespace
