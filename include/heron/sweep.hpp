// `heron sweep LIST -o OUT.h5` (issue 6): many cases (flight conditions) in
// one HDF5 file, each case a top-level group named after its case file's
// stem and holding that case's set groups (docs/OUTPUT-FORMAT.md, "Sweeps").
//
// LIST is a text file naming case files, one per line (blank lines and lines
// starting with # are skipped), or a TOML file (*.toml) with
// `cases = ["a.toml", "b.deck", ...]`; paths are relative to LIST.
//
// Serially the cases run one after another (oneTBB inside each). Built with
// HERON_MPI and started under mpirun, the cases are dealt out round-robin to
// the ranks (case i to rank i mod P), each rank writing its cases to
// temporary files beside OUT.h5 (a directory every rank can reach); rank 0
// then copies them into OUT.h5 in list order. Results are value for value
// those of `heron run` on each case. The temporary files live in a scratch
// directory OUT.h5.sweep.<pid> (heron::ScratchDirectory) that every exit
// path removes, and so does the signal handler on SIGINT/SIGTERM/SIGHUP (on
// every rank), so an interrupted sweep leaves nothing beside OUT.h5.
#pragma once

#include <CLI/CLI.hpp>
#include <string>

#include "heron/footprint.hpp"

namespace heron {

struct SweepArguments {
  std::string list_path;
  std::string hdf5_path;
  std::string mode = "exact";
  bool quiet = false;
  RunOptions options;
};

inline void AddSweepOptions(CLI::App& sweep, SweepArguments& args) {
  sweep.add_option("LIST", args.list_path,
                   "case files, one per line, or a TOML file with cases = [...]; relative to LIST")
      ->required();
  sweep.add_option("-o,--output", args.hdf5_path, "the HDF5 file (default: <LIST stem>.h5)")
      ->type_name("OUT.h5");
  sweep.add_option("--mode", args.mode, "exact (default) or heron1 (the 1969 algorithm)")
      ->check(CLI::IsMember({"exact", "heron1"}));
  sweep.add_flag("--as-printed", args.options.as_printed,
                 "with --mode heron1: reproduce the two defects of the 1969 program");
  sweep.add_option("--harmonics", args.options.harmonics, "exact mode: harmonics reported (default 10)")
      ->check(CLI::Range(1, 1000))
      ->type_name("K");
  sweep.add_option("--threads", args.options.threads, "worker threads per process, 0 = all cores")
      ->check(CLI::NonNegativeNumber)
      ->type_name("N");
  sweep.add_option("--samples", args.options.samples, "exact mode: source samples per revolution, 0 = automatic")
      ->check(CLI::NonNegativeNumber)
      ->type_name("N");
  sweep.add_flag("-q,--quiet", args.quiet, "only errors and the final summary");
}

// Runs the sweep (serially, or over MPI_COMM_WORLD when built with MPI and
// started on more than one rank); prints errors once and returns the exit
// status: 0, 1 (I/O or other failure) or 2 (a list or case was rejected).
int RunSweep(SweepArguments& args, const std::string& history);

}  // namespace heron
