// A file written collectively by several processes (Hdf5Options::parallel):
// every process opens the same file and takes part in every write, with the
// same calls in the same order. The HDF5 sink asks it for the processes'
// share of the work and for the file-access and transfer properties; an
// implementation decides how the processes talk (src/mpi/parallel_file.hpp:
// MPI-IO on an MPI communicator).
#pragma once

#include <hdf5.h>

#include <string>

namespace heron {

class ParallelFile {
 public:
  virtual ~ParallelFile() = default;

  // This process's number among the writers; 0 owns the file (its temporary
  // is the file, and it alone commits it).
  virtual int rank() const = 0;

  // `text` as process 0 has it, on every process (collective).
  virtual void Broadcast(std::string& text) const = 0;

  // Sets file-access list `fapl` to open the file on every process, and
  // transfer list `dxpl` to collective transfers; negative on failure, as the
  // HDF5 calls return it.
  virtual herr_t SetFileAccess(hid_t fapl) const = 0;
  virtual herr_t SetTransfer(hid_t dxpl) const = 0;
};

}  // namespace heron
