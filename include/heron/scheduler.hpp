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

#include "heron/phase_one.hpp"
#include "heron/results.hpp"
#include "heron/case.hpp"

namespace heron {

// Limits oneTBB to `threads` workers (0: all cores) while it lives.
class ThreadScope {
 public:
  explicit ThreadScope(int threads);
  int threads() const { return threads_; }

 private:
  std::shared_ptr<void> limit_;
  int threads_ = 1;
};

// For messages about observer j of a block: its name ("observer 12",
// "ground point 1234 at (...)") and where it was defined.
using ObserverNamer = std::function<std::pair<std::string, std::string>(std::size_t)>;

// Phase II over one block of observers (positions in m, fixed axes): the
// Footprint's per-observer arrays index the block. Each observer is computed
// by one task into its own slots, so results do not depend on the thread
// count. Throws InputError when an observer is outside the model (too near a
// source, source Mach number toward it >= 0.95, emission time not found),
// naming it with `name_of`.
Footprint EvaluateObservers(const Case& rotor_case, const PhaseOne& phase_one,
                            std::span<const Vec3> positions, const ObserverNamer& name_of);

// Phase I and Phase II at the case's plain observer list, in one block.
Footprint EvaluateFootprint(const Case& rotor_case, const RunOptions& options);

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
  EvaluatedBlock Evaluate(const Case& rotor_case, const PhaseOne& phase_one, const ObserverSet& set,
                          bool plain, std::size_t first, std::size_t count) override;
};

}  // namespace heron
