// A sweep's processes (heron/sweep/processes.hpp) as the ranks of an MPI
// communicator.
#pragma once

#include <mpi.h>

#include <string>

#include "heron/sweep/processes.hpp"

namespace heron::mpi {

class MpiProcesses final : public Processes {
 public:
  explicit MpiProcesses(MPI_Comm comm = MPI_COMM_WORLD) : comm_(comm) {}

  int rank() const override;
  int size() const override;
  Failure Agree(const Failure& mine) const override;  // mpi::Agree (mpi/agree.hpp)
  void Broadcast(std::string& text) const override;
  unsigned long long Sum(unsigned long long value) const override;
  void Barrier() const override;

 private:
  MPI_Comm comm_;
};

}  // namespace heron::mpi
