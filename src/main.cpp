// heron: the command line. Reads a case, evaluates the footprint, writes the
// requested outputs and a one-line summary on stderr.
//
// Exit codes: 0 success; 1 I/O or other failure; 2 the input was rejected
// (heron::InputError); CLI11's own code for a bad command line.

#include <CLI/CLI.hpp>
#include <chrono>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <iostream>
#include <string>

#include "heron/config_reader.hpp"
#include "heron/error.hpp"
#include "heron/footprint.hpp"
#include "heron/rotor_case.hpp"
#include "heron/writers.hpp"

namespace {

struct RunArguments {
  std::string case_path;
  std::string hdf5_path;
  std::string csv_path;
  std::string mode = "exact";
  bool report = false;
  heron::RunOptions options;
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

int Run(RunArguments& args) {
  const auto start = std::chrono::steady_clock::now();
  const bool default_output = args.hdf5_path.empty() && args.csv_path.empty() && !args.report;
  if (default_output) {
    args.hdf5_path = std::filesystem::path(args.case_path).stem().string() + ".h5";
  }

  const heron::RotorCase rotor_case = heron::ReadCase(args.case_path);
  if (args.options.mode == heron::Mode::kHeron1) heron::ValidateForHeron1(rotor_case);
  const heron::Footprint footprint = heron::EvaluateFootprint(rotor_case, args.options);

  if (!args.hdf5_path.empty()) heron::WriteHdf5(rotor_case, footprint, args.hdf5_path);
  if (!args.csv_path.empty()) heron::WriteCsv(rotor_case, footprint, args.csv_path);
  if (args.report) heron::WriteReport(rotor_case, footprint, std::cout);

  if (default_output) {
    std::cerr << "heron: wrote " << args.hdf5_path << " (no -o, --csv or --report given)\n";
  }
  if (footprint.as_printed) {
    std::cerr << "heron: AS PRINTED: the two defects of the 1969 program are reproduced; "
                 "these are not the corrected HERON 1 results\n";
  }
  const double total_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::fprintf(stderr,
               "heron: %zu observers, %zu rotors, %zu groups, mode %s%s, %d threads, "
               "evaluation %.3f s, total %.3f s\n",
               rotor_case.observers.size(), rotor_case.rotors.size(), footprint.groups.size(),
               heron::ToString(footprint.mode), footprint.as_printed ? " (AS PRINTED)" : "",
               footprint.threads, footprint.wall_seconds, total_s);
  if (!footprint.convergence.criterion.empty()) {
    std::cerr << "heron: convergence: " << footprint.convergence.criterion << "\n";
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"HERON: harmonic noise of helicopter rotors at fixed observers", "heron"};
  app.set_version_flag("--version", std::string("heron ") + heron::ProgramVersion());
  app.require_subcommand(1);
  CLI::App* run = app.add_subcommand("run", "evaluate a case at every observer");
  RunArguments args;
  AddRunOptions(*run, args);

  try {
    app.parse(argc, argv);
    CheckRunArguments(args);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  }

  try {
    return Run(args);
  } catch (const heron::InputError& e) {
    std::cerr << "heron: error: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "heron: error: " << e.what() << "\n";
    return 1;
  }
}
