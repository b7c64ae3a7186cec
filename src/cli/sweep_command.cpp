#include "cli/sweep_command.hpp"

#include <filesystem>

#include "cli/output_checks.hpp"
#include "cli/run_command.hpp"

namespace heron::cli {

void AddSweepOptions(CLI::App& sweep, SweepArguments& args) {
  SweepRequest& r = args.request;
  sweep.add_option("LIST", r.list_path,
                   "case files, one per line, or a TOML file with cases = [...]; relative to LIST")
      ->required()
      ->type_name("");
  sweep.add_option("-o,--output", r.hdf5_path, "the HDF5 file (default: <LIST stem>.h5)")
      ->type_name("OUT.h5");
  AddEvaluationOptions(sweep, args.mode, r.options, r.compression);
  AddQuietOption(sweep, r.quiet);
}

int RunSweepCommand(SweepArguments& args, const std::string& history) {
  FromString(args.mode, args.request.options.mode);  // IsMember has vetted the text
  args.request.history = history;
  // The list file against -o (or its default, as RunSweep names it); the
  // cases the list names are read inside RunSweep.
  const std::string output = args.request.hdf5_path.empty()
                                 ? std::filesystem::path(args.request.list_path).stem().string() + ".h5"
                                 : args.request.hdf5_path;
  CheckOutputPaths({{"the sweep list", args.request.list_path}},
                   {{args.request.hdf5_path.empty() ? "the default output" : "-o", output}});
  return RunSweep(args.request);
}

}  // namespace heron::cli
