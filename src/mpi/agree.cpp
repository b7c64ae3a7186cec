#include "mpi/agree.hpp"

#include <limits>
#include <stdexcept>
#include <string>

namespace heron::mpi {

Failure Agree(MPI_Comm comm, const Failure& mine) {
  int rank = 0, size = 1;
  MPI_Comm_rank(comm, &rank);
  MPI_Comm_size(comm, &size);
  int candidate = mine.code != 0 ? rank : size, first = size;
  MPI_Allreduce(&candidate, &first, 1, MPI_INT, MPI_MIN, comm);
  if (first == size) return {};
  Failure agreed = rank == first ? mine : Failure{};
  MPI_Bcast(&agreed.code, 1, MPI_INT, first, comm);
  int length = static_cast<int>(agreed.message.size());
  MPI_Bcast(&length, 1, MPI_INT, first, comm);
  agreed.message.resize(static_cast<std::size_t>(length));
  MPI_Bcast(agreed.message.data(), length, MPI_CHAR, first, comm);
  return agreed;
}

Failure AgreeEarliest(MPI_Comm comm, const Failure& mine, long long order) {
  long long key = mine.code != 0 ? order : std::numeric_limits<long long>::max(), earliest = key;
  MPI_Allreduce(&key, &earliest, 1, MPI_LONG_LONG, MPI_MIN, comm);
  return Agree(comm, mine.code != 0 && key == earliest ? mine : Failure{});
}

void Rethrow(const Failure& failure) {
  if (failure.code == 0) return;
  if (failure.code == 2) throw InputError(failure.message);
  throw std::runtime_error(failure.message);
}

}  // namespace heron::mpi
