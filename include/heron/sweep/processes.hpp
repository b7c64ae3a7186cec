// The processes a sweep runs on (SweepRequest::processes): how many there
// are, which one this is, and the few collective steps they take together.
// Every process must make the same collective calls in the same order. The
// default is this process alone (OneProcess); src/mpi/processes.hpp gives the
// ranks of an MPI communicator.
#pragma once

#include <string>

#include "heron/base/error.hpp"

namespace heron {

class Processes {
 public:
  virtual ~Processes() = default;

  // This process's number, 0 .. size() - 1; process 0 reports and owns
  // shared files.
  virtual int rank() const = 0;
  virtual int size() const = 0;

  // The failure of the lowest-numbered failing process, on every process
  // (collective; code 0: no process failed).
  virtual Failure Agree(const Failure& mine) const = 0;

  // `text` as process 0 has it, on every process (collective).
  virtual void Broadcast(std::string& text) const = 0;

  // The sum of every process's `value`, on every process (collective).
  virtual unsigned long long Sum(unsigned long long value) const = 0;

  // Returns once every process has called it (collective).
  virtual void Barrier() const = 0;
};

// This process alone: process 0 of 1, whose collective steps leave
// everything as it is.
class OneProcess final : public Processes {
 public:
  int rank() const override { return 0; }
  int size() const override { return 1; }
  Failure Agree(const Failure& mine) const override { return mine; }
  void Broadcast(std::string& /*text*/) const override {}
  unsigned long long Sum(unsigned long long value) const override { return value; }
  void Barrier() const override {}
};

}  // namespace heron
