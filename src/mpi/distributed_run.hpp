// Distributed `heron run`: MPI over observer blocks, oneTBB inside each rank,
// one HDF5 file written collectively with parallel HDF5. Built only with
// -DHERON_MPI=ON (which defines HERON_WITH_MPI). It is RunCase (heron/run.hpp)
// with a distributed BlockScheduler and sinks that agree across ranks.
//
// Phase I is computed on every rank: every rank reads and validates the same
// case file and runs the same deterministic code on the same inputs, so the
// tables are bitwise identical without any communication (broadcasting them
// would cost more than recomputing: Phase I is milliseconds).
//
// Each observer set is cut into the serial run's blocks (whole grid rows, at
// most 32,768 observers: the "epochs" below), and each epoch into tasks of
// whole rows. Two schedules hand the tasks to the ranks (`--schedule`):
//   dynamic (default): a work queue. Rank 0 exposes one 64-bit counter in an
//     MPI-3 window (MPI_Win_allocate, passive target, MPI_Win_lock_all); a
//     rank that is free takes the next task with MPI_Fetch_and_op (+1), so
//     ranks that draw cheap observers take more of them. About 16 tasks per
//     rank per epoch.
//   static: the epoch's rows in kBlocksPerRank (4) blocks per rank, block b
//     to rank b mod P (the distribution before the work queue).
// Each rank keeps its results of the epoch; at the epoch's end the ranks
// agree on an error flag (MPI_Allreduce), exchange the results
// (MPI_Alltoallv) so that rank r holds the epoch's rows [R r / P,
// R (r + 1) / P), and write them collectively, one WriteBlock per rank and
// epoch (an empty one for a rank with no rows). Parallel HDF5 writes
// deflate-compressed (filtered) datasets only collectively, so independent
// writes are not an option, and writing each small task by itself would
// rewrite the same compressed chunks once per task. Values do not depend on
// which rank computed a task: the file is the same for either schedule and
// any number of ranks.
//
// --csv and --report: at each epoch's end the ranks' slabs are gathered to
// rank 0 (MPI_Gatherv), which assembles the serial run's block and writes its
// CSV rows, so the CSV is byte for byte the serial one; memory stays bounded
// by one epoch. The report (the plain observer list) is printed by rank 0.
//
// A flyover case ([flight]) goes through RunFlyover (heron/flyover/flyover.hpp) as
// in one process, with the same scheduler handing every leg's hub-relative
// points out as tasks; at each epoch's end every rank receives the whole
// block (MPI_Allgatherv), so every rank runs the same exposure stage on the
// same values, and rank 0 writes the HDF5 file and the CSV (a set arrives as
// one block of exposures). The files are the one-process files.
//
// An operations file (heron/operations/operations.hpp) goes through
// RunOperations on every rank, each of its flights through RunFlyover as a
// flyover case goes (the same scheduler, every rank holding every value), so
// every rank sums the same day; rank 0 writes the HDF5 file and the CSV.
//
// A failure on any rank (bad input, an observer outside the model, an
// unwritable CSV) is agreed on before the next collective call and stops
// every rank with one message (printed by rank 0: the failure of the
// earliest task, as a serial run would report it) and the same exit status;
// no output file is left.
#pragma once

#include <string>

#include "heron/base/error.hpp"
#include "heron/run/options.hpp"
#include "heron/run/run.hpp"
#include "heron/output/sinks.hpp"

namespace heron::mpi {

// How observer tasks are handed to the ranks (see above).
enum class Schedule { kDynamic, kStatic };
const char* ToString(Schedule schedule);

struct RunRequest {
  std::string case_path;
  std::string hdf5_path;
  std::string csv_path;
  bool report = false;
  RunOptions options;
  std::string history;
  Schedule schedule = Schedule::kDynamic;
  int compression = kDefaultHdf5Compression;  // deflate level of the HDF5 output, 0 = none
  // A flyover case: K chosen for SEL_A (FlyoverOptions::settle_sel_a), as
  // one process chooses it without --harmonics.
  bool settle_flyover_harmonics = false;
  // An operations file: each operation's SEL_A and LASmax too (--per-operation).
  bool per_operation = false;
};

struct RunResult {
  Failure failure;             // agreed by every rank
  bool root = false;           // this is rank 0, which prints
  Summary summary;             // the run's, with the convergence over every rank
  std::string summary_line;    // rank 0: the summary with the ranks' shares and timings
  std::string certification_report;  // rank 0, a flyover with certification microphones: their EPNL
  // A case with [flight] (RunFlyover): exit status 3 when its convergence
  // criterion failed, as in one process and as for a snapshot.
  bool flyover = false;
};

// `heron run` on every rank of MPI_COMM_WORLD (collective). The result is
// the same on every rank; only rank 0 prints.
RunResult RunDistributed(const RunRequest& request);

}  // namespace heron::mpi
