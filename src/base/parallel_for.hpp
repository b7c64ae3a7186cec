// The project's one form of tbb::parallel_for: body(range) over ranges of
// [0, n) of at least `grain` indices, with the fork and join announced to
// ThreadSanitizer (tsan_sync.hpp). The blocked_range form copies the body
// into TBB's task; the index form would hand the workers a reference into the
// caller's stack frame, a hand-off TSan cannot see (tests/tsan.supp).
#pragma once

#include <tbb/blocked_range.h>
#include <tbb/global_control.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <cstddef>
#include <exception>
#include <thread>

#include "base/tsan_sync.hpp"

namespace heron {

using IndexRange = tbb::blocked_range<std::size_t>;

// The body TBB copies into each task. A copy is made by whichever thread
// splits a range (inside libtbb.so) and run by whichever thread takes the
// task, so each copy announces itself: released where it is made, acquired
// before its members are read. Without that edge a task split on one worker
// and run on another reads memory TSan saw written by a thread it has no
// edge to (the writer's stack is often lost, so no suppression can match).
template <class Body>
class AnnouncedBody {
 public:
  AnnouncedBody(const Body& body, const char* token) : body_(&body), token_(token) { TsanRelease(this); }
  AnnouncedBody(const AnnouncedBody& other) : body_(other.body_), token_(other.token_) { TsanRelease(this); }
  AnnouncedBody& operator=(const AnnouncedBody&) = delete;
  void operator()(const IndexRange& range) const {
    TsanAcquire(this);
    TsanAcquire(token_);
    (*body_)(range);
    TsanRelease(token_);
  }

 private:
  const Body* body_;
  const char* token_;
};

template <class Body>
void ParallelFor(std::size_t n, std::size_t grain, const Body& body) {
  const char token = 0;
  TsanRelease(&token);
  tbb::parallel_for(IndexRange(0, n, grain), AnnouncedBody<Body>(body, &token));
  TsanAcquire(&token);
}

// The threads a parallel loop started here may use: the arena's, within the
// run's limit (--threads, a tbb::global_control). One thread stays one
// thread: the writers start no thread of their own when this is 1.
inline std::size_t AvailableThreads() {
  const std::size_t arena = static_cast<std::size_t>(tbb::this_task_arena::max_concurrency());
  const std::size_t limit = tbb::global_control::active_value(tbb::global_control::max_allowed_parallelism);
  return arena < limit ? arena : limit;
}

// produce(i, slot) for i in [0, n) on the workers, and consume(i, slot) for
// each i in order on one thread: the shape of a file formatted in pieces in
// parallel and written in order. In rounds of R = slots / 2 pieces: while
// the workers produce round r, a writer thread of its own (std::thread:
// one thread stays one thread, so with a single worker it runs in line)
// consumes round r - 1, so piece i owns slot i % (2 R) from the start of
// its produce to the end of its consume, and a caller keeps one buffer per
// slot and reuses it. A failure of consume is rethrown here. (Not a
// tbb::parallel_pipeline: the hand-off of its filters to the workers
// happens inside libtbb.so, where ThreadSanitizer cannot see it.)
template <class Produce, class Consume>
void ParallelInOrder(std::size_t n, std::size_t slots, const Produce& produce, const Consume& consume) {
  const std::size_t R = slots / 2 > 0 ? slots / 2 : 1, used = 2 * R;
  const std::size_t rounds = (n + R - 1) / R;
  const bool overlap = AvailableThreads() > 1;
  auto consume_round = [&](std::size_t r) {
    for (std::size_t i = r * R; i < (r + 1) * R && i < n; ++i) consume(i, i % used);
  };
  for (std::size_t r = 0; r <= rounds; ++r) {
    const std::size_t first = r * R, count = r < rounds ? (n - first < R ? n - first : R) : 0;
    std::exception_ptr failure;
    std::thread writer;
    struct Join {  // also when produce throws: a joinable thread must not be destroyed
      std::thread& thread;
      ~Join() {
        if (thread.joinable()) thread.join();
      }
    } join{writer};
    if (r > 0 && overlap && count > 0) {
      writer = std::thread([&, r] {
        try {
          consume_round(r - 1);
        } catch (...) {
          failure = std::current_exception();
        }
      });
    } else if (r > 0) {
      consume_round(r - 1);
    }
    ParallelFor(count, 1, [&](const IndexRange& range) {
      for (std::size_t i = first + range.begin(); i != first + range.end(); ++i) produce(i, i % used);
    });
    if (writer.joinable()) writer.join();
    if (failure) std::rethrow_exception(failure);
  }
}

}  // namespace heron
