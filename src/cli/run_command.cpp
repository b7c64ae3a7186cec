#include "cli/run_command.hpp"

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdint>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <memory>
#include <vector>

#include "cli/flyover_command.hpp"
#include "cli/operations_command.hpp"
#include "heron/operations/operations.hpp"
#include "cli/output_checks.hpp"
#include "heron/loads/case_loads.hpp"
#include "heron/input/config_reader.hpp"
#include "heron/base/error.hpp"
#include "heron/flyover/flyover.hpp"
#include "heron/run/run.hpp"

#ifdef HERON_WITH_MPI
#include "mpi/distributed_run.hpp"
#include "mpi/session.hpp"
#endif

namespace heron::cli {
namespace {

// "1 min 40 s", "12 s", "2 h 5 min".
std::string Duration(double seconds, bool coarse) {
  const long s = std::lround(std::max(0.0, seconds));
  if (s < 60) return std::to_string(s) + " s";
  if (s < 3600) {
    if (coarse && s >= 120) return std::to_string((s + 30) / 60) + " min";
    return std::to_string(s / 60) + " min " + std::to_string(s % 60) + " s";
  }
  const long m = (s + (coarse ? 30 : 0)) / 60;
  return std::to_string(m / 60) + " h " + std::to_string(m % 60) + " min";
}

// 12345678 -> "12,345,678".
std::string Grouped(std::size_t n) {
  std::string digits = std::to_string(n), text;
  for (std::size_t i = 0; i < digits.size(); ++i) {
    if (i > 0 && (digits.size() - i) % 3 == 0) text += ',';
    text += digits[i];
  }
  return text;
}

}  // namespace

double ProgressIntervalSeconds() {
  const char* text = std::getenv("HERON_PROGRESS_INTERVAL_S");
  if (text == nullptr || *text == '\0') return kProgressIntervalS;
  char* end = nullptr;
  const double value = std::strtod(text, &end);
  if (end == text || *end != '\0' || !(value >= 0.0) || !std::isfinite(value)) return kProgressIntervalS;
  return value;
}

Progress::Progress(bool enabled)
    : enabled_(enabled), terminal_(::isatty(STDERR_FILENO) != 0), interval_s_(ProgressIntervalSeconds()),
      start_(Clock::now()) {}

void Progress::Update(std::size_t done, std::size_t total) {
  if (!enabled_ || total == 0) return;
  const double elapsed = std::chrono::duration<double>(Clock::now() - start_).count();
  const double rate = elapsed > 0 ? done / elapsed : 0.0;
  if (terminal_) {
    if (elapsed < 2.0 || elapsed - last_ < 0.2) return;
    last_ = elapsed;
    shown_ = true;
    const double left = rate > 0 ? (total - done) / rate : 0.0;
    const int width = 30;
    const int filled = static_cast<int>(width * static_cast<double>(done) / total);
    std::fprintf(stderr, "\r[%.*s%*s] %zu/%zu observers, %.0f/s, %.0f s left ", filled,
                 "##############################", width - filled, "", done, total, rate, left);
    std::fflush(stderr);
    return;
  }
  // Not a terminal (a log, a batch job): a line every interval.
  if (lines_ > 0 && elapsed - last_ < interval_s_) return;
  if (lines_ == 0 && elapsed < interval_s_) return;
  last_ = elapsed;
  ++lines_;
  std::string line = "heron: progress: " + Grouped(done) + " of " + Grouped(total) + " observers (" +
                     std::to_string(100 * done / total) + " %), " +
                     Duration(elapsed, false) + " elapsed";
  if (done > 0 && done < total) line += ", about " + Duration((total - done) / rate, true) + " left";
  line += "\n";
  std::fputs(line.c_str(), stderr);
  std::fflush(stderr);
}

void Progress::Done() {
  if (terminal_ && shown_) std::fputs("\r\033[K", stderr);
}

void AddEvaluationOptions(CLI::App& command, std::string& mode, RunOptions& options, int& compression) {
  command.add_option("--mode", mode, "exact (default) or heron1 (the 1969 algorithm)")
      ->check(CLI::IsMember({"exact", "heron1"}));
  command.add_flag("--as-printed", options.as_printed,
                   "with --mode heron1: reproduce the two defects of the 1969 program");
  command.add_option("--harmonics", options.harmonics,
                     "exact mode: blade-passage harmonics reported (default 10; a flyover without it raises K "
                     "until SEL_A settles within 0.01 dB)")
      ->check(CLI::Range(1, 1000))
      ->type_name("K");
  // --threads and --samples are range-checked by RunOptions::Validate, whose
  // messages say what is expected (CLI11's range check prints 300 digits).
  command.add_option("--threads", options.threads, "worker threads per process, 0 = all cores (default)")
      ->type_name("N");
  command.add_option("--samples", options.samples,
                     "exact mode: source samples per revolution, 0 = automatic (default)")
      ->type_name("N");
  command.add_flag_function(
      "--aeroplane", [&options](std::int64_t) { options.aircraft = Aircraft::kAeroplane; },
      "flyover: start EPNL's tone correction at 80 Hz (aeroplanes) instead of 50 Hz (helicopters)");
  command.add_flag("--free-field", options.free_field,
                   "ignore the case's [atmosphere] temperature and humidity and its [ground]: no absorption, "
                   "no ground reflection");
  command.add_option("--compression", compression,
                     "deflate level of the HDF5 datasets, 0 = none (default 1: smaller and slower)")
      ->check(CLI::Range(0, 9))
      ->type_name("LEVEL");
}

void AddQuietOption(CLI::App& command, bool& quiet) {
  command.add_flag("-q,--quiet", quiet,
                   "quiet: on stderr only warnings, errors and the closing summary (no progress bar or "
                   "progress lines, no line per case)");
}

void AddRunOptions(CLI::App& run, RunArguments& args) {
  run.add_option("CASE", args.case_path, "case file: *.toml, or a HERON 1 card deck")->required()->type_name("");
  run.add_option("-o,--output", args.hdf5_path, "write the results as HDF5 to OUT.h5")
      ->type_name("OUT.h5");
  run.add_option("--csv", args.csv_path, "write the results as CSV to OUT.csv")
      ->type_name("OUT.csv");
  run.add_option("--bands", args.bands_path,
                 "snapshot runs: write the one-third-octave band levels (one row per observer and band) as CSV")
      ->type_name("OUT.csv");
  run.add_option("--history", args.history_path,
                 "flyover: write the levels and harmonics of the --observer(s) at every reception time as CSV")
      ->type_name("OUT.csv");
  run.add_option("--band-history", args.band_history_path,
                 "flyover: write the 0.5 s one-third-octave band records (50 Hz .. 10 kHz) EPNL uses at the "
                 "--observer(s) as CSV")
      ->type_name("OUT.csv");
  run.add_option("--wav", args.wav_path, "flyover: write the sound at one --observer as a WAV (32-bit float, 48 kHz)")
      ->type_name("OUT.wav");
  run.add_option("--observer", args.observers,
                 "flyover: the observer(s) of --history and --wav, numbered 1..J through the run as in the CSV")
      ->delimiter(',')
      ->type_name("N[,M...]");
  run.add_flag("--per-operation", args.per_operation,
               "operations file: add each operation's SEL_A and LASmax (sel_a_NAME_db, lasmax_NAME_db)");
  run.add_flag("--report", args.report,
               "print the report (in the style of the 1969 print) on stdout");
  AddQuietOption(run, args.quiet);
  AddEvaluationOptions(run, args.mode, args.options, args.compression);
  run.get_option("--harmonics")->each([&args](const std::string&) { args.harmonics_given = true; });
  run.add_option("--terms", args.terms,
                 "noise terms: loading, thickness or loading,thickness, each optionally with ,broadband "
                 "(default: every term the case has data for; thickness needs station volumes, exact mode; "
                 "broadband a rotor with [rotor.blade])")
      ->check(CLI::Validator(
                  [](std::string& text) {
                    heron::Terms terms;
                    bool broadband = false;
                    return heron::FromString(text, terms, broadband) ? std::string() : heron::TermsExpected(text);
                  },
                  "{default, loading, thickness, \"loading,thickness\"}[,broadband]"))
      ->type_name("TERMS");
#ifdef HERON_WITH_MPI
  run.add_option("--schedule", args.schedule,
                 "under mpirun: dynamic (default: a work queue) or static (blocks dealt round-robin)")
      ->check(CLI::IsMember({"dynamic", "static"}));
#endif
}

std::vector<NamedPath> RunOutputs(const RunArguments& args, bool default_output) {
  std::vector<NamedPath> outputs;
  if (!args.hdf5_path.empty()) outputs.push_back({default_output ? "the default output" : "-o", args.hdf5_path});
  if (!args.csv_path.empty()) outputs.push_back({"--csv", args.csv_path});
  if (!args.bands_path.empty()) outputs.push_back({"--bands", args.bands_path});
  if (!args.history_path.empty()) outputs.push_back({"--history", args.history_path});
  if (!args.wav_path.empty()) outputs.push_back({"--wav", args.wav_path});
  if (!args.band_history_path.empty()) outputs.push_back({"--band-history", args.band_history_path});
  return outputs;
}

std::vector<NamedPath> RunInputs(const std::string& case_path, const Case* rotor_case) {
  std::vector<NamedPath> inputs{{"the case file", case_path}};
  if (rotor_case != nullptr) {
    // The blades' airfoil tables, of the case and of its legs' cases.
    std::vector<const Case*> cases{rotor_case};
    if (rotor_case->flight)
      for (const FlightStage& stage : rotor_case->flight->stages)
        if (stage.state) cases.push_back(stage.state.get());
    for (const Case* c : cases)
      for (const Rotor& rotor : c->rotors)
        if (rotor.blade && rotor.blade->table)
          inputs.push_back({"the airfoil table of " + rotor.blade->origin + ":", rotor.blade->table->origin});
  }
  if (rotor_case != nullptr && rotor_case->flight) {
    for (const FlightStage& stage : rotor_case->flight->stages) {
      if (!stage.state) continue;
      // origin: "case.toml:23:1: flight.leg[1]"
      const std::size_t split = stage.origin.rfind(": ");
      const std::string leg = split == std::string::npos ? stage.origin
                                                         : stage.origin.substr(split + 2) + " (" +
                                                               stage.origin.substr(0, split) + ")";
      inputs.push_back({"the case file of " + leg + ":", stage.state->source_name});
    }
  }
  return inputs;
}

int ConvergenceStatus(Mode mode, const ConvergenceSummary& convergence) {
  if (Converged(mode, convergence)) return 0;
  std::cerr << "heron: error: the convergence criterion failed at the observers named above; the outputs "
               "are written (exit status 3)"
            << (mode == Mode::kExact ? ": a larger --samples, or none (automatic), may settle them" : "") << "\n";
  return kNotConvergedStatus;
}

void PrintEpilogue(const std::string& default_output, bool as_printed, const std::string& summary_line,
                   const std::string& convergence) {
  if (!default_output.empty()) {
    std::cerr << "heron: wrote " << default_output << " (no -o, --csv or --report given)\n";
  }
  if (as_printed) {
    std::cerr << "heron: AS PRINTED: the two defects of the 1969 program are reproduced; "
                 "these are not the corrected HERON 1 results\n";
  }
  std::cerr << "heron: " << summary_line << "\n";
  if (!convergence.empty()) std::cerr << "heron: convergence: " << convergence << "\n";
}

int RunRunCommand(RunArguments& args, const std::string& history) {
  const auto start = std::chrono::steady_clock::now();
  FromString(args.mode, args.options.mode);  // IsMember has vetted the text
  FromString(args.terms, args.options.terms, args.options.broadband);  // likewise
  const bool listening = !args.history_path.empty() || !args.wav_path.empty() || !args.band_history_path.empty();
  const bool default_output =
      args.hdf5_path.empty() && args.csv_path.empty() && args.bands_path.empty() && !args.report && !listening;
  if (default_output) args.hdf5_path = std::filesystem::path(args.case_path).stem().string() + ".h5";
#ifdef HERON_WITH_MPI
  // The histories of single observers are written by one process.
  if (mpi::WorldSize() > 1 && !args.bands_path.empty()) {
    if (mpi::WorldRank() == 0) {
      std::cerr << "heron: error: " << args.case_path << ": --bands: expected one process, found mpirun with "
                << mpi::WorldSize() << " ranks (the HDF5 file holds band_spl)\n";
    }
    return 2;
  }
  if (mpi::WorldSize() > 1 && (listening || !args.observers.empty())) {
    if (mpi::WorldRank() == 0) {
      std::cerr << "heron: error: " << args.case_path
                << ": --history/--wav/--observer: expected one process, found mpirun with " << mpi::WorldSize()
                << " ranks\n";
    }
    return 2;
  }
  if (mpi::WorldSize() > 1) {
    // Every rank reads the case (and its legs' case files) to check the
    // outputs against all of them before any is created; the distributed
    // run reads it again, which costs little beside the run. An operations
    // file's own cases are checked where the operations are read.
    const Failure refused = CaptureFailure([&] {
      std::vector<NamedPath> inputs;
      if (IsOperationsFile(args.case_path)) {
        CheckAircraftOption(args.options, args.case_path, nullptr);
        inputs = OperationsInputs(args.case_path);
      } else {
        const Case rotor_case = ReadCase(args.case_path);
        CheckAircraftOption(args.options, args.case_path, &rotor_case);
        inputs = RunInputs(args.case_path, &rotor_case);
      }
      CheckOutputPaths(inputs, RunOutputs(args, default_output));
      CheckOutputsWritable(RunOutputs(args, default_output));
    });
    if (refused.code != 0) {
      if (mpi::WorldRank() == 0) std::cerr << "heron: error: " << refused.message << "\n";
      return refused.code;
    }
    mpi::RunRequest request{args.case_path, args.hdf5_path, args.csv_path, args.report, args.options, history,
                            args.schedule == "static" ? mpi::Schedule::kStatic : mpi::Schedule::kDynamic,
                            args.compression};
    request.settle_flyover_harmonics = !args.harmonics_given;
    request.per_operation = args.per_operation;
    const mpi::RunResult result = mpi::RunDistributed(request);
    if (result.failure.code != 0) {
      if (result.root) std::cerr << "heron: error: " << result.failure.message << "\n";
      return result.failure.code;
    }
    if (result.root) {
      PrintEpilogue(default_output ? args.hdf5_path : "", args.options.as_printed, result.summary_line,
                    result.summary.convergence.criterion);
      if (!args.quiet) std::cerr << result.certification_report;
    }
    // Snapshot and flyover runs alike: exit 3 when the criterion failed.
    if (Converged(args.options.mode, result.summary.convergence)) return 0;
    return result.root ? ConvergenceStatus(args.options.mode, result.summary.convergence) : kNotConvergedStatus;
  }
#endif
  args.options.Validate();  // before any output file is created

  if (IsOperationsFile(args.case_path)) return RunOperationsCommand(args, history, default_output, start);
  if (args.per_operation) ThrowPerOperationOfACase(args.case_path);
  const Case rotor_case = LoadCase(args.case_path);
  for (const std::string& w : rotor_case.warnings) std::cerr << "heron: warning: " << w << "\n";
  // Before anything is computed or created: no output replaces an input or
  // another output (exit 2), and every output can be written (exit 1).
  CheckOutputPaths(RunInputs(args.case_path, &rotor_case), RunOutputs(args, default_output));
  if (rotor_case.flight && !args.bands_path.empty()) {
    throw InputError(args.case_path + ": --bands: expected a snapshot case (without [flight]), found a flyover "
                     "case (flyover band histories are not written yet)");
  }
  if (rotor_case.flight) return RunFlyoverCommand(args, rotor_case, history, default_output, start);
  CheckHistoryOutputs(args.case_path, rotor_case, args.HistoryOutputsAsked());  // none: not a flyover
  CheckAircraftOption(args.options, args.case_path, &rotor_case);
  CheckOutputsWritable(RunOutputs(args, default_output));
  std::vector<std::unique_ptr<Sink>> owned;
  if (!args.hdf5_path.empty()) {
    owned.push_back(std::make_unique<Hdf5Sink>(args.hdf5_path, rotor_case, args.options, history,
                                               Hdf5Options{args.compression, nullptr}));
  }
  if (!args.csv_path.empty()) owned.push_back(std::make_unique<CsvSink>(args.csv_path));
  if (!args.bands_path.empty()) owned.push_back(std::make_unique<BandsCsvSink>(args.bands_path));
  if (args.report) owned.push_back(std::make_unique<ReportSink>(rotor_case, std::cout));
  std::vector<Sink*> sinks;
  for (const auto& sink : owned) sinks.push_back(sink.get());

  Progress progress(!args.quiet);
  RunControl control;
  control.progress = [&](std::size_t done, std::size_t total) { progress.Update(done, total); };
  Summary summary;
  RunCase(rotor_case, args.options, sinks, &summary, control);
  progress.Done();
  summary.total_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  PrintEpilogue(default_output ? args.hdf5_path : "", args.options.as_printed, summary.BriefReport(),
                summary.convergence.criterion);
  return ConvergenceStatus(args.options.mode, summary.convergence);
}

}  // namespace heron::cli
