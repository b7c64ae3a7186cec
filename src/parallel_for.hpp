// The project's forms of tbb::parallel_for and tbb::parallel_pipeline.
// ParallelFor: body(range) over ranges of
// [0, n) of at least `grain` indices, with the fork and join announced to
// ThreadSanitizer (tsan_sync.hpp). The blocked_range form copies the body
// into TBB's task; the index form would hand the workers a reference into the
// caller's stack frame, a hand-off TSan cannot see (tests/tsan.supp).
#pragma once

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/parallel_pipeline.h>

#include <cstddef>

#include "tsan_sync.hpp"

namespace heron {

using IndexRange = tbb::blocked_range<std::size_t>;

template <class Body>
void ParallelFor(std::size_t n, std::size_t grain, const Body& body) {
  const char token = 0;
  TsanRelease(&token);
  tbb::parallel_for(IndexRange(0, n, grain), [&](const IndexRange& range) {
    TsanAcquire(&token);
    body(range);
    TsanRelease(&token);
  });
  TsanAcquire(&token);
}

// produce(i, slot) for i in [0, n) on the workers, then consume(i, slot) for
// each i in order, one at a time, while later ones are produced: the shape
// of a file formatted in pieces in parallel and written in order, with the
// writing of piece i overlapping the formatting of the next. At most `slots`
// pieces are in flight, and piece i owns slot i % slots from the start of
// its produce to the end of its consume: pieces leave the pipeline in order,
// so piece i + slots cannot enter before piece i has left. A caller keeps
// one buffer per slot and reuses it.
template <class Produce, class Consume>
void ParallelInOrder(std::size_t n, std::size_t slots, const Produce& produce, const Consume& consume) {
  if (n == 0) return;
  const char token = 0;
  TsanRelease(&token);
  std::size_t next = 0;
  tbb::parallel_pipeline(
      slots,
      tbb::make_filter<void, std::size_t>(tbb::filter_mode::serial_in_order,
                                          [&](tbb::flow_control& control) -> std::size_t {
                                            TsanAcquire(&token);
                                            if (next == n) control.stop();
                                            const std::size_t i = next++;
                                            TsanRelease(&token);
                                            return i;
                                          }) &
          tbb::make_filter<std::size_t, std::size_t>(tbb::filter_mode::parallel,
                                                     [&](std::size_t i) {
                                                       TsanAcquire(&token);
                                                       produce(i, i % slots);
                                                       TsanRelease(&token);
                                                       return i;
                                                     }) &
          tbb::make_filter<std::size_t, void>(tbb::filter_mode::serial_in_order, [&](std::size_t i) {
            TsanAcquire(&token);
            consume(i, i % slots);
            TsanRelease(&token);
          }));
  TsanAcquire(&token);
}

}  // namespace heron
