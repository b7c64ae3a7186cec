#include "mpi/processes.hpp"

#include "mpi/agree.hpp"
#include "mpi/broadcast.hpp"

namespace heron::mpi {

int MpiProcesses::rank() const {
  int rank = 0;
  MPI_Comm_rank(comm_, &rank);
  return rank;
}

int MpiProcesses::size() const {
  int size = 1;
  MPI_Comm_size(comm_, &size);
  return size;
}

Failure MpiProcesses::Agree(const Failure& mine) const { return mpi::Agree(comm_, mine); }

void MpiProcesses::Broadcast(std::string& text) const { BroadcastString(comm_, text); }

unsigned long long MpiProcesses::Sum(unsigned long long value) const {
  MPI_Allreduce(MPI_IN_PLACE, &value, 1, MPI_UNSIGNED_LONG_LONG, MPI_SUM, comm_);
  return value;
}

void MpiProcesses::Barrier() const { MPI_Barrier(comm_); }

}  // namespace heron::mpi
