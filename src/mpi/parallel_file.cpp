#include "mpi/parallel_file.hpp"

#include "mpi/broadcast.hpp"

namespace heron::mpi {

int MpiParallelFile::rank() const {
  int rank = 0;
  MPI_Comm_rank(comm_, &rank);
  return rank;
}

void MpiParallelFile::Broadcast(std::string& text) const { BroadcastString(comm_, text); }

herr_t MpiParallelFile::SetFileAccess(hid_t fapl) const { return H5Pset_fapl_mpio(fapl, comm_, MPI_INFO_NULL); }

herr_t MpiParallelFile::SetTransfer(hid_t dxpl) const { return H5Pset_dxpl_mpio(dxpl, H5FD_MPIO_COLLECTIVE); }

}  // namespace heron::mpi
