// `heron sweep LIST -o OUT.h5`: many cases (flight conditions) in one HDF5
// file, each case a top-level group named after its case file's stem and
// holding that case's set groups (docs/OUTPUT-FORMAT.md, "Sweeps").
//
// LIST is a text file naming case files, one per line (blank lines and lines
// starting with # are skipped), or a TOML file (*.toml) with
// `cases = ["a.toml", "b.deck", ...]`; paths are relative to LIST. OUT.h5
// may be none of the case files (heron::SameFile: the file itself, whatever
// its spelling): such a sweep is refused (exit 2) before any case is read.
//
// In one process the cases run one after another (oneTBB inside each), each
// through RunCase. On several processes (SweepRequest::processes: the MPI
// ranks when built with HERON_MPI and started under mpirun), the cases are
// dealt out round-robin (case i to process i mod P), each process writing its
// cases to temporary files beside OUT.h5 (a directory every process can
// reach); process 0 then copies them into OUT.h5 in list order. Results are
// value for value those of `heron run` on each case. The temporary files live
// in a scratch directory OUT.h5.sweep.<pid> (heron::ScratchDirectory) that
// every exit path removes, and so does the signal handler on
// SIGINT/SIGTERM/SIGHUP (on every process), so an interrupted sweep leaves
// nothing beside OUT.h5.
#pragma once

#include <string>

#include "heron/run/options.hpp"
#include "heron/output/sinks.hpp"

namespace heron {

class Processes;  // heron/sweep/processes.hpp

struct SweepRequest {
  std::string list_path;
  std::string hdf5_path;  // empty: <LIST stem>.h5
  bool quiet = false;
  RunOptions options;
  int compression = kDefaultHdf5Compression;  // deflate level of the HDF5 output, 0 = none
  std::string history;                        // the command line, for the file's history attribute
  const Processes* processes = nullptr;       // the processes sharing the cases; null: this one alone
  // Flyover cases: K chosen for SEL_A as `heron run` chooses it without
  // --harmonics (FlyoverOptions::settle_sel_a); false: options.harmonics.
  bool settle_flyover_harmonics = false;
};

// Runs the sweep on `request.processes` (every one of them calls it alike);
// prints errors once and returns the exit status: 0, 1 (I/O or other
// failure) or 2 (a list, case or option was rejected).
int RunSweep(const SweepRequest& request);

}  // namespace heron
