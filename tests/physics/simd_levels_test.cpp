// Results do not depend on the instruction set: Phase II's vectorised loops
// are compiled for each x86-64 level (sse2, avx2, avx512) and the best the CPU
// has is used, so every level must give the same bits. It can, because each
// lane performs the same IEEE operations in the same order at every width
// (no FMA contraction; the exact kernel reduces over 8 logical lanes at
// every level; src/acoustics/simd/kernels.hpp). Tolerance: none (exact equality).
// Levels this CPU lacks are skipped, and say so.
#include <gtest/gtest.h>

#include <cstring>
#include <stdexcept>
#include <string>
#include <vector>

#include "heron/acoustics/acoustics.hpp"
#include "heron/input/deck_reader.hpp"
#include "heron/run/run.hpp"
#include "test_cases.hpp"

namespace heron::physics_test {
namespace {

// Restores the automatic choice whatever a test did.
class SimdLevelScope {
 public:
  explicit SimdLevelScope(const std::string& level) { UseSimdLevel(level); }
  ~SimdLevelScope() { UseSimdLevel("auto"); }
};

// The h151 rotor (forward flight) heard at its two deck observers and along
// a ground line under the flight path, near and far.
Case SampleCase() {
  Case rc = ReadDeck(DataPath("h151.deck"));
  for (const Observer& o : GroundLine(30, -600.0, 40.0, 25.0)) rc.observers.push_back(o);
  return rc;
}

struct CaseRun {
  RunOptions options;
  const char* what;
};

void ExpectSameBits(const UnzeroedVector<double>& base, const UnzeroedVector<double>& other,
                    const std::string& what) {
  ASSERT_EQ(base.size(), other.size()) << what;
  for (std::size_t i = 0; i < base.size(); ++i) {
    EXPECT_EQ(std::memcmp(&base[i], &other[i], sizeof(double)), 0)
        << what << "[" << i << "]: " << other[i] << " vs " << base[i] << " at the first level ("
        << SimdLevels().front() << "); every level computes the same operations in the same "
        << "order, so no bit may differ";
  }
}

TEST(SimdLevels, EveryLevelGivesTheSameBits) {
  const std::vector<std::string> levels = SimdLevels();
  if (levels.size() < 2) {
    GTEST_SKIP() << "only one SIMD level is available here (" << levels.front()
                 << "): nothing to compare";
  }
  const Case loading_case = SampleCase();
  Case thickness_case = loading_case;
  GiveVolumes(thickness_case.rotors[0], 0.42);
  std::vector<CaseRun> runs(7);
  runs[0] = {RunOptions{}, "exact, 10 harmonics, automatic samples"};
  runs[1].options.harmonics = 40;
  runs[1].options.samples = 24;  // an odd multiple of 8: the kernel's narrow block
  runs[1].what = "exact, 40 harmonics, 24 samples";
  runs[6].options.samples = 56;  // 32 + 16 + 8: AVX-512's block of 32, then those of 16 and 8
  runs[6].what = "exact, 10 harmonics, 56 samples";
  runs[2].options.mode = Mode::kHeron1;
  runs[2].what = "heron1";
  runs[3].options.mode = Mode::kHeron1;
  runs[3].options.as_printed = true;
  runs[3].what = "heron1 --as-printed";
  // The thickness term (the case's stations given volumes below).
  runs[4].what = "exact, loading and thickness";
  runs[5].options.terms = Terms::kThickness;
  runs[5].options.samples = 24;
  runs[5].what = "exact, thickness only, 24 samples";
  for (CaseRun& run : runs) {
    run.options.threads = 1;
    const Case& rc = (&run == &runs[4] || &run == &runs[5]) ? thickness_case : loading_case;
    Footprint base;
    {
      const SimdLevelScope scope(levels.front());
      base = EvaluateFootprint(rc, run.options);
    }
    for (std::size_t l = 1; l < levels.size(); ++l) {
      const SimdLevelScope scope(levels[l]);
      const Footprint other = EvaluateFootprint(rc, run.options);
      ASSERT_EQ(base.rotors.size(), other.rotors.size());
      for (std::size_t h = 0; h < base.rotors.size(); ++h) {
        const std::string what = std::string(run.what) + ", level " + levels[l] + ", ";
        ExpectSameBits(base.rotors[h].p_cos_pa, other.rotors[h].p_cos_pa, what + "C_k");
        ExpectSameBits(base.rotors[h].p_sin_pa, other.rotors[h].p_sin_pa, what + "S_k");
      }
    }
  }
}

TEST(SimdLevels, BestSupportedLevelIsTheDefault) {
  UseSimdLevel("auto");
  EXPECT_EQ(ActiveSimdLevel(), SimdLevels().back())
      << "without a choice the kernels must use the best level this CPU supports";
}

TEST(SimdLevels, UnknownLevelIsRefusedWithTheChoices) {
  try {
    UseSimdLevel("avx1024");
    FAIL() << "an unknown level must be refused";
  } catch (const std::invalid_argument& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find("avx1024"), std::string::npos) << message;
    EXPECT_NE(message.find(SimdLevels().front()), std::string::npos)
        << "the message must list the levels: " << message;
  }
  EXPECT_EQ(ActiveSimdLevel(), SimdLevels().back()) << "a refused choice must change nothing";
}

}  // namespace
}  // namespace heron::physics_test
