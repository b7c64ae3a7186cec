// heron: the command line. Reads a case, evaluates the footprint, writes the
// requested outputs and a one-line summary on stderr.
//
// Exit codes: 0 success; 1 I/O or other failure; 2 the input was rejected
// (heron::InputError); CLI11's own code for a bad command line.

#include <CLI/CLI.hpp>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <iostream>
#include <sstream>
#include <string>

#include <hdf5.h>
#include <unistd.h>

#include <algorithm>
#include <ctime>
#include <memory>
#include <vector>

#include "heron/acoustics.hpp"
#include "heron/config_reader.hpp"
#include "heron/export.hpp"
#include "heron/export_cli.hpp"
#include "heron/error.hpp"
#include "heron/footprint.hpp"
#include "heron/output_file.hpp"
#include "heron/rotor_case.hpp"
#include "heron/writers.hpp"

// --- MPI and sweeps (issue 6) ---
#include "heron/sweep.hpp"
#ifdef HERON_WITH_MPI
#include "heron/mpi_run.hpp"
#endif
// --- end MPI and sweeps ---

namespace {

struct RunArguments {
  std::string case_path;
  std::string hdf5_path;
  std::string csv_path;
  std::string mode = "exact";
  bool report = false;
  bool quiet = false;
  heron::RunOptions options;
  int compression = heron::kDefaultHdf5Compression;  // deflate level of -o, 0 = none
  std::string schedule = "dynamic";  // MPI builds: how observer tasks go to the ranks
};

void AddRunOptions(CLI::App& run, RunArguments& args) {
  run.add_option("CASE", args.case_path, "case file: *.toml, or a HERON 1 card deck")->required();
  run.add_option("-o,--output", args.hdf5_path, "write the results as HDF5 to OUT.h5")
      ->type_name("OUT.h5");
  run.add_option("--csv", args.csv_path, "write the results as CSV to OUT.csv")
      ->type_name("OUT.csv");
  run.add_option("--mode", args.mode, "exact (default) or heron1 (the 1969 algorithm)")
      ->check(CLI::IsMember({"exact", "heron1"}));
  run.add_flag("--as-printed", args.options.as_printed,
               "with --mode heron1: reproduce the two defects of the 1969 program");
  run.add_option("--harmonics", args.options.harmonics,
                 "exact mode: blade-passage harmonics reported (default 10)")
      ->check(CLI::Range(1, 1000))
      ->type_name("K");
  run.add_option("--threads", args.options.threads, "worker threads, 0 = all cores (default)")
      ->check(CLI::NonNegativeNumber)
      ->type_name("N");
  run.add_option("--samples", args.options.samples,
                 "exact mode: source samples per revolution, 0 = automatic (default)")
      ->check(CLI::NonNegativeNumber)
      ->type_name("N");
  run.add_flag("--report", args.report,
               "print the report (in the style of the 1969 print) on stdout");
  run.add_flag("-q,--quiet", args.quiet, "no progress bar");
  run.add_option("--compression", args.compression,
                 "deflate level of the HDF5 datasets, 0 = none (default 1; 0 writes a 10^6 grid "
                 "2.6x faster, 40 % larger)")
      ->check(CLI::Range(0, 9))
      ->type_name("LEVEL");
#ifdef HERON_WITH_MPI  // --- MPI (issue 6) ---
  run.add_option("--schedule", args.schedule,
                 "under mpirun: dynamic (default: a work queue) or static (blocks dealt round-robin)")
      ->check(CLI::IsMember({"dynamic", "static"}));
#endif  // --- end MPI ---
}

// Rules that involve more than one option; thrown as CLI11 errors so they
// are reported (and exit) like every other command-line mistake.
void CheckRunArguments(RunArguments& args) {
  heron::FromString(args.mode, args.options.mode);  // IsMember has vetted the text
  if (args.options.as_printed && args.options.mode != heron::Mode::kHeron1) {
    throw CLI::ValidationError("--as-printed",
                               "only valid with --mode heron1 (it emulates the 1969 program)");
  }
}

// Progress on stderr for long runs: observers done, rate, time left. Silent
// when stderr is not a terminal, with --quiet, and for the first two seconds.
class Progress {
 public:
  Progress(std::size_t total, bool enabled)
      : total_(total), enabled_(enabled && ::isatty(STDERR_FILENO)), start_(Clock::now()) {}
  void Update(std::size_t done) {
    if (!enabled_) return;
    const double elapsed = Seconds();
    if (elapsed < 2.0 || elapsed - last_ < 0.2) return;
    last_ = elapsed;
    shown_ = true;
    const double rate = done / elapsed;
    const double left = rate > 0 ? (total_ - done) / rate : 0.0;
    const int width = 30;
    const int filled = static_cast<int>(width * static_cast<double>(done) / total_);
    std::fprintf(stderr, "\r[%.*s%*s] %zu/%zu observers, %.0f/s, %.0f s left ", filled,
                 "##############################", width - filled, "", done, total_, rate, left);
    std::fflush(stderr);
  }
  void Done() {
    if (shown_) std::fputs("\r\033[K", stderr);
  }
  double Seconds() const { return std::chrono::duration<double>(Clock::now() - start_).count(); }

 private:
  using Clock = std::chrono::steady_clock;
  std::size_t total_;
  bool enabled_;
  Clock::time_point start_;
  double last_ = 0.0;
  bool shown_ = false;
};


std::string HistoryLine(int argc, char** argv) {
  char stamp[32];
  const std::time_t now = std::time(nullptr);
  std::strftime(stamp, sizeof stamp, "%Y-%m-%dT%H:%M:%SZ", std::gmtime(&now));
  std::string line = std::string(stamp) + " heron";
  for (int i = 1; i < argc; ++i) line += std::string(" ") + argv[i];
  return line;
}

int Run(RunArguments& args, const std::string& history) {
  const auto start = std::chrono::steady_clock::now();
  const bool default_output = args.hdf5_path.empty() && args.csv_path.empty() && !args.report;
  if (default_output) {
    args.hdf5_path = std::filesystem::path(args.case_path).stem().string() + ".h5";
  }

  const heron::RotorCase rotor_case = heron::ReadCase(args.case_path);
  const heron::RunOptions& options = args.options;
  const heron::ThreadScope threads(options.threads);
  const auto phase_one = heron::ComputePhaseOne(rotor_case, options);

  std::vector<heron::ObserverSet> sets;
  if (!rotor_case.observers.empty()) sets.push_back(heron::PointsSet(rotor_case));
  for (const heron::ObserverSet& set : rotor_case.observer_sets) sets.push_back(set);
  std::size_t total = 0;
  for (const auto& set : sets) total += set.size();

  std::unique_ptr<heron::Hdf5FootprintWriter> hdf5;
  std::unique_ptr<heron::CsvFootprintWriter> csv;
  if (!args.hdf5_path.empty()) {
    hdf5 = std::make_unique<heron::Hdf5FootprintWriter>(args.hdf5_path, rotor_case, options.mode,
                                                        options.as_printed, history, args.compression);
  }
  if (!args.csv_path.empty()) csv = std::make_unique<heron::CsvFootprintWriter>(args.csv_path);

  Progress progress(total, !args.quiet);
  heron::ConvergenceSummary convergence;
  heron::Footprint points;  // the plain list, kept for the report
  std::size_t done = 0, groups = 0;
  double evaluation_s = 0.0;
  std::vector<heron::Vec3> positions;
  for (const heron::ObserverSet& set : sets) {
    if (hdf5) hdf5->BeginSet(set);
    const std::size_t n = set.size();
    const std::size_t step = heron::BlockStep(set);
    for (std::size_t first = 0; first < n; first += step) {
      const std::size_t count = std::min(step, n - first);
      positions.resize(count);
      for (std::size_t j = 0; j < count; ++j) positions[j] = set.Position(first + j);
      const bool plain = set.name == "points" && &set == &sets.front() && !rotor_case.observers.empty();
      const heron::Footprint block = heron::EvaluateObservers(
          rotor_case, *phase_one, positions,
          [&](std::size_t j) { return heron::NameObserver(rotor_case, set, plain, first + j); });
      evaluation_s += block.wall_seconds;
      heron::MergeConvergence(convergence, block.convergence, options.mode);
      groups = block.groups.size();
      if (hdf5) hdf5->WriteBlock(first, block);
      if (csv) csv->WriteBlock(positions, done, block);
      if (plain && args.report) points = block;
      done += count;
      progress.Update(done);
    }
  }
  progress.Done();
  if (hdf5) hdf5->Finish(convergence);
  if (csv) csv->Finish();
  if (args.report) {
    if (rotor_case.observers.empty()) {
      std::cout << "heron: the report lists the plain observer list; this case has only observer sets\n";
    } else {
      points.convergence = convergence;
      heron::WriteReport(rotor_case, points, std::cout);
    }
  }

  if (default_output) {
    std::cerr << "heron: wrote " << args.hdf5_path << " (no -o, --csv or --report given)\n";
  }
  if (options.as_printed) {
    std::cerr << "heron: AS PRINTED: the two defects of the 1969 program are reproduced; "
                 "these are not the corrected HERON 1 results\n";
  }
  const double total_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  int harmonics = 0;
  if (options.mode == heron::Mode::kExact) harmonics = options.harmonics;
  std::fprintf(stderr,
               "heron: %zu observers in %zu set(s), %zu rotors, %zu groups, mode %s%s, "
               "%s harmonics, %d threads (%s kernels), evaluation %.3f s, total %.3f s, "
               "%.0f observers/s\n",
               total, sets.size(), rotor_case.rotors.size(), groups, heron::ToString(options.mode),
               options.as_printed ? " (AS PRINTED)" : "",
               harmonics > 0 ? std::to_string(harmonics).c_str() : "KMAX", threads.threads(),
               heron::ActiveSimdLevel().c_str(),
               evaluation_s, total_s, evaluation_s > 0 ? total / evaluation_s : 0.0);
  if (!convergence.criterion.empty()) {
    std::cerr << "heron: convergence: " << convergence.criterion << "\n";
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  // HDF5's exit handler would close files again after a failed close (a full
  // disk) and crash; the writers close everything themselves.
  H5dont_atexit();
  // Blocks of a streamed run reuse the previous block's pages.
  heron::RetainFreedMemory();
  // SIGINT/SIGTERM remove every temporary output file before exiting.
  heron::InstallSignalCleanup();
#ifdef HERON_WITH_MPI  // --- MPI (issue 6): initialised for the life of main() ---
  heron::mpi::Session mpi_session(argc, argv);
#endif  // --- end MPI ---
  CLI::App app{"HERON: harmonic noise of helicopter rotors at fixed observers", "heron"};
  app.set_version_flag("--version", std::string("heron ") + heron::ProgramVersion());
  app.require_subcommand(1);
  CLI::App* run = app.add_subcommand("run", "evaluate a case at every observer");
  RunArguments args;
  AddRunOptions(*run, args);
  CLI::App* export_command = app.add_subcommand("export", "");
  heron::ExportOptions export_options;
  heron::AddExportOptions(*export_command, export_options);
  // --- sweeps (issue 6) ---
  CLI::App* sweep = app.add_subcommand("sweep", "evaluate every case of a list into one HDF5 file");
  heron::SweepArguments sweep_args;
  heron::AddSweepOptions(*sweep, sweep_args);
  // --- end sweeps ---

  try {
    app.parse(argc, argv);
    if (*run) CheckRunArguments(args);
  } catch (const CLI::ParseError& e) {
#ifdef HERON_WITH_MPI  // --- MPI: every rank parsed the same arguments; rank 0 alone prints ---
    if (mpi_session.rank() != 0) {
      std::ostringstream discarded;
      return app.exit(e, discarded, discarded);
    }
#endif  // --- end MPI ---
    return app.exit(e);
  }

  // HERON_SIMD picks the kernels' instruction-set level (README,
  // "Performance"); unset, the best this CPU has. Every level gives the
  // same bits, so this changes the speed only.
  if (const char* level = std::getenv("HERON_SIMD"); level != nullptr) {
    try {
      heron::UseSimdLevel(level);
    } catch (const std::invalid_argument& e) {
#ifdef HERON_WITH_MPI
      if (mpi_session.rank() != 0) return 2;
#endif
      std::cerr << "heron: error: environment variable HERON_SIMD: " << e.what() << "\n";
      return 2;
    }
  }

  try {
    if (*export_command) {
      const heron::ExportSummary summary = heron::RunExport(export_options);
      for (const std::string& w : summary.warnings) std::cerr << "heron: warning: " << w << "\n";
      std::cerr << "heron: export: " << summary.BriefReport() << "\n";
      return 0;
    }
    // --- MPI and sweeps (issue 6) ---
    if (*sweep) return heron::RunSweep(sweep_args, HistoryLine(argc, argv));
#ifdef HERON_WITH_MPI
    if (mpi_session.size() > 1) {
      return heron::mpi::RunDistributed({args.case_path, args.hdf5_path, args.csv_path, args.report,
                                         args.options, HistoryLine(argc, argv),
                                         args.schedule == "static" ? heron::mpi::Schedule::kStatic
                                                                   : heron::mpi::Schedule::kDynamic,
                                         args.compression});
    }
#endif
    // --- end MPI and sweeps ---
    return Run(args, HistoryLine(argc, argv));
  } catch (const heron::InputError& e) {
    std::cerr << "heron: error: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "heron: error: " << e.what() << "\n";
    return 1;
  }
}
