// Failures agreed by every rank, so that all stop at the same collective
// step with one message (printed by rank 0).
#pragma once

#include <mpi.h>

#include "heron/base/error.hpp"

namespace heron::mpi {

// The failure of the lowest-numbered failing rank, agreed by every rank
// (collective; code 0: no rank failed).
Failure Agree(MPI_Comm comm, const Failure& mine);

// The failure of the earliest task (the one a serial run meets first; `order`
// is this rank's failed task), agreed by every rank.
Failure AgreeEarliest(MPI_Comm comm, const Failure& mine, long long order);

// Throws an agreed failure again as what it was: InputError (code 2) or
// std::runtime_error, on every rank alike. Does nothing for code 0.
void Rethrow(const Failure& failure);

}  // namespace heron::mpi
