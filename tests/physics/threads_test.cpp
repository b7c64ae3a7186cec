// Results do not depend on the thread count: every observer is computed by
// one task from read-only Phase I data into its own slots, with no reduction
// across observers, so 1, 2 and 4 threads must give bitwise-identical
// harmonics and frequencies. Tolerance: none (exact equality of doubles).
#include <gtest/gtest.h>

#include <algorithm>
#include <cstring>
#include <vector>

#include <tbb/task_arena.h>

#include "heron/input/deck_reader.hpp"
#include "heron/run/run.hpp"
#include "base/parallel_for.hpp"
#include "test_cases.hpp"

namespace heron::physics_test {
namespace {

// The h151 rotor heard along a 40-point ground line under the flight path.
Case GroundLineCase() {
  Case rc = ReadDeck(DataPath("h151.deck"));
  rc.observers = GroundLine(40, -300.0, 15.0, 40.0);
  return rc;
}

void ExpectBitwiseEqual(const UnzeroedVector<double>& a, const UnzeroedVector<double>& b,
                        const char* what, int threads, Mode mode) {
  ASSERT_EQ(a.size(), b.size()) << what;
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(std::memcmp(&a[i], &b[i], sizeof(double)), 0)
        << ToString(mode) << " mode, " << what << "[" << i << "]: " << threads
        << " threads gave " << b[i] << ", 1 thread " << a[i]
        << "; each observer is computed alone, so the thread count must not change any bit";
  }
}

class ThreadCount : public ::testing::TestWithParam<Mode> {};

TEST_P(ThreadCount, ResultIndependentOfThreadCount) {
  const Case rc = GroundLineCase();
  RunOptions options;
  options.mode = GetParam();
  options.threads = 1;
  const Footprint one = EvaluateFootprint(rc, options);
  ASSERT_EQ(one.rotors.size(), 1u);
  ASSERT_EQ(one.rotors[0].p_cos_pa.size(), 40u * one.rotors[0].num_harmonics);
  for (int threads : {2, 4}) {
    options.threads = threads;
    const Footprint many = EvaluateFootprint(rc, options);
    EXPECT_EQ(many.threads, threads);
    ExpectBitwiseEqual(one.rotors[0].p_cos_pa, many.rotors[0].p_cos_pa, "C_k", threads, options.mode);
    ExpectBitwiseEqual(one.rotors[0].p_sin_pa, many.rotors[0].p_sin_pa, "S_k", threads, options.mode);
    ExpectBitwiseEqual(one.rotors[0].frequency_hz, many.rotors[0].frequency_hz, "frequency",
                       threads, options.mode);
    ExpectBitwiseEqual(one.rotors[0].retarded_hub, many.rotors[0].retarded_hub, "retarded hub",
                       threads, options.mode);
  }
}

// The same with the thickness term (the stations given volumes; its jerk
// columns are built in parallel in Phase I like the rest of the table).
TEST(ThreadCount, ThicknessTermIndependentOfThreadCount) {
  Case rc = GroundLineCase();
  GiveVolumes(rc.rotors[0], 0.42);
  RunOptions options;
  options.threads = 1;
  const Footprint one = EvaluateFootprint(rc, options);
  for (int threads : {2, 4}) {
    options.threads = threads;
    const Footprint many = EvaluateFootprint(rc, options);
    ExpectBitwiseEqual(one.rotors[0].p_cos_pa, many.rotors[0].p_cos_pa, "C_k (thickness)", threads, options.mode);
    ExpectBitwiseEqual(one.rotors[0].p_sin_pa, many.rotors[0].p_sin_pa, "S_k (thickness)", threads, options.mode);
  }
}

// ParallelInOrder, the CSV sink's formatting in parallel and writing in
// order: every piece is consumed once, in order, and finds in its slot what
// its own produce left there, though the next round of pieces is being
// produced into the other slots meanwhile (pieces of unequal cost).
TEST(ThreadCount, PiecesAreConsumedInOrderFromTheirOwnSlots) {
  constexpr std::size_t kPieces = 3000, kSlots = 6;
  std::vector<std::vector<std::size_t>> slots(kSlots);
  std::vector<std::size_t> order;
  std::size_t wrong = 0;
  tbb::task_arena arena(4);
  arena.execute([&] {
    ParallelInOrder(
        kPieces, kSlots,
        [&](std::size_t i, std::size_t slot) { slots[slot].assign(10 + (i * 7919) % 20000, i); },
        [&](std::size_t i, std::size_t slot) {
          order.push_back(i);
          const std::vector<std::size_t>& text = slots[slot];
          if (text.size() != 10 + (i * 7919) % 20000 ||
              std::count(text.begin(), text.end(), i) != static_cast<std::ptrdiff_t>(text.size()))
            ++wrong;
        });
  });
  ASSERT_EQ(order.size(), kPieces) << "every piece consumed once";
  for (std::size_t i = 0; i < kPieces; ++i) ASSERT_EQ(order[i], i) << "pieces are consumed in order";
  EXPECT_EQ(wrong, 0u) << "a piece's slot held another piece's text when it was consumed";
}

INSTANTIATE_TEST_SUITE_P(Modes, ThreadCount, ::testing::Values(Mode::kExact, Mode::kHeron1),
                         [](const ::testing::TestParamInfo<Mode>& info) {
                           return std::string(ToString(info.param));
                         });

}  // namespace
}  // namespace heron::physics_test
