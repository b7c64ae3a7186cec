#include "cli/sweep_command.hpp"

namespace heron::cli {

void AddSweepOptions(CLI::App& sweep, SweepArguments& args) {
  SweepRequest& r = args.request;
  sweep.add_option("LIST", r.list_path,
                   "case files, one per line, or a TOML file with cases = [...]; relative to LIST")
      ->required();
  sweep.add_option("-o,--output", r.hdf5_path, "the HDF5 file (default: <LIST stem>.h5)")
      ->type_name("OUT.h5");
  sweep.add_option("--mode", args.mode, "exact (default) or heron1 (the 1969 algorithm)")
      ->check(CLI::IsMember({"exact", "heron1"}));
  sweep.add_flag("--as-printed", r.options.as_printed,
                 "with --mode heron1: reproduce the two defects of the 1969 program");
  sweep.add_option("--harmonics", r.options.harmonics, "exact mode: harmonics reported (default 10)")
      ->check(CLI::Range(1, 1000))
      ->type_name("K");
  sweep.add_option("--threads", r.options.threads, "worker threads per process, 0 = all cores")
      ->check(CLI::NonNegativeNumber)
      ->type_name("N");
  sweep.add_option("--samples", r.options.samples, "exact mode: source samples per revolution, 0 = automatic")
      ->check(CLI::NonNegativeNumber)
      ->type_name("N");
  sweep.add_option("--compression", r.compression,
                   "deflate level of the HDF5 datasets, 0 = none (default 1: smaller and slower)")
      ->check(CLI::Range(0, 9))
      ->type_name("LEVEL");
  sweep.add_flag("-q,--quiet", r.quiet, "only errors and the final summary");
}

int RunSweepCommand(SweepArguments& args, const std::string& history) {
  FromString(args.mode, args.request.options.mode);  // IsMember has vetted the text
  args.request.history = history;
  return RunSweep(args.request);
}

}  // namespace heron::cli
