#include "heron/base/thread_scope.hpp"

#include <tbb/global_control.h>
#include <tbb/info.h>

namespace heron {

ThreadScope::ThreadScope(int threads) {
  if (threads > 0) {
    limit_ = std::make_shared<tbb::global_control>(tbb::global_control::max_allowed_parallelism,
                                                   threads);
  }
  threads_ = threads > 0 ? threads : tbb::info::default_concurrency();
}

}  // namespace heron
