// The exchanges of the distributed run (src/mpi/distributed_run.cpp): the
// work queue that hands observer tasks to the ranks, and the moves of
// results between ranks at the end of each epoch.
#pragma once

#include <mpi.h>

#include <cstddef>
#include <vector>

#include "heron/acoustics/results.hpp"

namespace heron::mpi {

// The work queue: one 64-bit counter in rank 0's memory, read and advanced
// atomically by any rank (MPI-3 passive-target RMA). Construction and
// destruction are collective.
class WorkQueue {
 public:
  explicit WorkQueue(MPI_Comm comm);
  ~WorkQueue();
  WorkQueue(const WorkQueue&) = delete;
  WorkQueue& operator=(const WorkQueue&) = delete;

  // The next task number (0, 1, 2, ... across the whole run).
  long long Take();

 private:
  MPI_Win window_ = MPI_WIN_NULL;
  long long* counter_ = nullptr;
};

// A task's results, kept until the end of its epoch.
struct Piece {
  std::size_t first = 0;  // in the set
  Footprint block;
};

// Every rank's pieces of an epoch, moved so that rank d holds the observers
// [bounds[d], bounds[d + 1]) as one block shaped like `shape` (collective:
// MPI_Alltoallv).
Footprint Redistribute(MPI_Comm comm, int rank, int ranks, const Footprint& shape, std::vector<Piece>& pieces,
                       const std::vector<std::size_t>& bounds);

// Rank 0 (every rank when `everyone`): the serial block [first, first +
// count) of a set from every rank's pieces of it (collective on comm). Other
// ranks return `shape` (no observers).
Footprint GatherEpoch(MPI_Comm comm, int rank, int ranks, const Footprint& shape, std::size_t first,
                      std::size_t count, std::vector<Piece>& pieces, bool everyone = false);

}  // namespace heron::mpi
