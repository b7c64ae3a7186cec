// What Hdf5Sink needs to open its file on every rank of an MPI communicator
// (Hdf5Options::parallel); every rank must then drive the sink with the same
// calls.
#pragma once

#include <mpi.h>

namespace heron {

struct ParallelFile {
  MPI_Comm comm = MPI_COMM_NULL;
};

}  // namespace heron
