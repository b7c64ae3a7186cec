#include "cli/sweep_command.hpp"

#include "cli/run_command.hpp"

#ifdef HERON_WITH_MPI  // the cases shared by the ranks of MPI_COMM_WORLD
#include "mpi/processes.hpp"
#endif

namespace heron::cli {

void AddSweepOptions(CLI::App& sweep, SweepArguments& args) {
  SweepRequest& r = args.request;
  sweep.add_option("LIST", r.list_path,
                   "case files, one per line, or a TOML file with cases = [...]; relative to LIST")
      ->required();
  sweep.add_option("-o,--output", r.hdf5_path, "the HDF5 file (default: <LIST stem>.h5)")
      ->type_name("OUT.h5");
  AddEvaluationOptions(sweep, args.mode, r.options, r.compression);
  sweep.add_flag("-q,--quiet", r.quiet, "only errors and the final summary");
}

int RunSweepCommand(SweepArguments& args, const std::string& history) {
  FromString(args.mode, args.request.options.mode);  // IsMember has vetted the text
  args.request.history = history;
#ifdef HERON_WITH_MPI
  const mpi::MpiProcesses world;
  SweepRequest request = args.request;
  request.processes = &world;
  return RunSweep(request);
#else
  return RunSweep(args.request);
#endif
}

}  // namespace heron::cli
