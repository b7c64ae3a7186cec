// The scheduler: Phase II over a block of observers on this process's oneTBB
// workers, and the interface through which RunCase asks for each block, so
// that a distributed scheduler (the MPI driver) can serve the same loop.
#pragma once

#include <cstddef>
#include <functional>
#include <memory>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include "heron/acoustics/evaluate.hpp"
#include "heron/base/thread_scope.hpp"
#include "heron/run/options.hpp"
#include "heron/source/phase_one.hpp"
#include "heron/acoustics/results.hpp"
#include "heron/case/case.hpp"

namespace heron {

// Phase I and Phase II at the case's plain observer list, on the run's
// threads (EvaluateFootprint of heron/acoustics/evaluate.hpp).
inline Footprint EvaluateFootprint(const Case& rotor_case, const RunOptions& options) {
  return EvaluateFootprint(rotor_case, options, options.threads);
}

// A block of results as the scheduler hands it on: observers [first, first +
// positions.size()) of the set, the part this process writes.
struct EvaluatedBlock {
  std::size_t first = 0;
  std::vector<Vec3> positions;  // m, fixed axes
  Footprint spectra;  // its convergence: of every observer this process evaluated for the block
};

// How RunCase has its blocks evaluated. LocalScheduler: here, on oneTBB.
class BlockScheduler {
 public:
  virtual ~BlockScheduler() = default;
  // Before the first block of a set (`plain`: the case's own observer list).
  virtual void BeginSet(const Case&, const PhaseOne&, const ObserverSet&, bool /*plain*/) {}
  // Observers [first, first + count) of the set.
  virtual EvaluatedBlock Evaluate(const Case& rotor_case, const PhaseOne& phase_one, const ObserverSet& set,
                                  bool plain, std::size_t first, std::size_t count) = 0;
  // After the last block: the run's convergence over every process.
  virtual void Finish(ConvergenceSummary& /*convergence*/, Mode /*mode*/) {}
};

class LocalScheduler final : public BlockScheduler {
 public:
  explicit LocalScheduler(int threads) : threads_(threads) {}
  EvaluatedBlock Evaluate(const Case& rotor_case, const PhaseOne& phase_one, const ObserverSet& set,
                          bool plain, std::size_t first, std::size_t count) override;

 private:
  int threads_;  // oneTBB workers of each block's arena (0: all cores)
};

}  // namespace heron
