// How many oneTBB workers a run uses.
#pragma once

#include <memory>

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

}  // namespace heron
