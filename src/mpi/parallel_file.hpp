// The HDF5 sink's parallel file (src/output/hdf5/parallel_file.hpp) on the
// ranks of an MPI communicator: collective MPI-IO.
#pragma once

#include <mpi.h>

#include <string>

#include "output/hdf5/parallel_file.hpp"

namespace heron::mpi {

class MpiParallelFile final : public ParallelFile {
 public:
  explicit MpiParallelFile(MPI_Comm comm) : comm_(comm) {}

  int rank() const override;
  void Broadcast(std::string& text) const override;
  herr_t SetFileAccess(hid_t fapl) const override;
  herr_t SetTransfer(hid_t dxpl) const override;

 private:
  MPI_Comm comm_;
};

}  // namespace heron::mpi
