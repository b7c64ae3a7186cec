// Distributed `heron run` (issue 6): MPI over observer blocks, TBB inside each
// rank, one HDF5 file written collectively with parallel HDF5. Built only with
// -DHERON_MPI=ON (which defines HERON_WITH_MPI); the serial build never
// includes this header.
//
// Phase I is computed on every rank: every rank reads and validates the same
// case file and runs the same deterministic code on the same inputs, so the
// tables are bitwise identical without any communication (broadcasting them
// would cost more than recomputing: Phase I is milliseconds). Observer blocks
// of each set (whole grid rows, at most 32,768 observers as in the serial
// run, but small enough for at least 4 blocks per rank so that ranks finish
// together; values do not depend on the blocking) are dealt out round-robin: in round r rank i evaluates block
// r * P + i; then every rank writes its block (or an empty selection) in one
// collective write per dataset. After every round the ranks agree on an error
// flag (MPI_Allreduce) before any collective HDF5 call, so a failure on one
// rank stops all of them with one message (printed by rank 0) and the same
// exit status; no output file is left.
#pragma once

#include <string>

#include <mpi.h>

#include "heron/error.hpp"

#include "heron/footprint.hpp"

namespace heron::mpi {

// MPI_Init_thread (FUNNELED: only the main thread calls MPI; TBB workers
// never do) for the life of main(), MPI_Finalize after.
class Session {
 public:
  Session(int& argc, char**& argv);
  ~Session();
  Session(const Session&) = delete;
  Session& operator=(const Session&) = delete;
  int rank() const { return rank_; }
  int size() const { return size_; }

 private:
  int rank_ = 0;
  int size_ = 1;
};

struct RunRequest {
  std::string case_path;
  std::string hdf5_path;
  std::string csv_path;
  bool report = false;
  RunOptions options;
  std::string history;
};

// `heron run` on every rank of MPI_COMM_WORLD (collective). Prints errors and
// the summary once (rank 0); returns the exit status, the same on every rank:
// 0, 1 (I/O or other failure) or 2 (input rejected).
int RunDistributed(const RunRequest& request);

// The failure of the lowest-numbered failing rank, agreed by every rank
// (collective; code 0: no rank failed).
Failure Agree(MPI_Comm comm, const Failure& mine);

// The communicator Hdf5FootprintWriter opens its files on (MPI-IO, collective
// metadata and transfers); MPI_COMM_NULL (the default): an ordinary serial
// file. Set it only around writers that every rank of `comm` drives with the
// same calls.
void SetWriterCommunicator(MPI_Comm comm);
MPI_Comm WriterCommunicator();

}  // namespace heron::mpi
