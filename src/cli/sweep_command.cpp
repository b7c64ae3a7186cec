#include "cli/sweep_command.hpp"

#include <filesystem>
#include <iostream>

#include "cli/output_checks.hpp"
#include "cli/run_command.hpp"
#include "heron/base/error.hpp"
#include "heron/base/output_file.hpp"

#ifdef HERON_WITH_MPI
#include "mpi/session.hpp"
#endif

#ifdef HERON_WITH_MPI  // the cases shared by the ranks of MPI_COMM_WORLD
#include "mpi/processes.hpp"
#endif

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
  // Flyover cases choose K for SEL_A unless --harmonics is given, as in `heron run`.
  r.settle_flyover_harmonics = true;
  sweep.get_option("--harmonics")->each([&r](const std::string&) { r.settle_flyover_harmonics = false; });
  AddQuietOption(sweep, r.quiet);
}

int RunSweepCommand(SweepArguments& args, const std::string& history) {
  FromString(args.mode, args.request.options.mode);  // IsMember has vetted the text
  args.request.history = history;
  // The list file against -o (or its default, as RunSweep names it), and
  // -o writable, before any case runs; the cases the list names are read
  // inside RunSweep.
  const std::string output = args.request.hdf5_path.empty()
                                 ? std::filesystem::path(args.request.list_path).stem().string() + ".h5"
                                 : args.request.hdf5_path;
  const Failure refused = CaptureFailure([&] {
    CheckOutputPaths({{"the sweep list", args.request.list_path}},
                     {{args.request.hdf5_path.empty() ? "the default output" : "-o", output}});
    CheckWritable(output);
  });
  if (refused.code != 0) {
    int rank = 0;
#ifdef HERON_WITH_MPI
    rank = mpi::WorldRank();  // every rank refuses alike; one says so
#endif
    if (rank == 0) std::cerr << "heron: error: " << refused.message << "\n";
    return refused.code;
  }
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
