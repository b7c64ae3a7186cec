// A string sent from rank 0 to every rank of a communicator.
#pragma once

#include <mpi.h>

#include <string>

namespace heron::mpi {

// `text` as rank 0 has it, on every rank of `comm` (collective).
void BroadcastString(MPI_Comm comm, std::string& text);

}  // namespace heron::mpi
