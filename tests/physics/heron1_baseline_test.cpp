// The C++ re-implementation of the 1969 algorithm (bench/heron1_1969_baseline,
// kernel_bench's reference: fixed-point retarded time, every quantity
// Fourier-synthesised at every iteration; the listing itself is
// bench/heron1-1969/, checked by heron1_1969_listing_test.py) computes the same
// quantity as heron1 mode, which is optimised. Both follow the same
// iteration (same admitted harmonics, same stopping rule), so they may differ
// only by rounding.
//
// Tolerance: each C_k and S_k within 1e-9 of that harmonic's amplitude
// hypot(C_k, S_k); frequencies to 1e-12 relative. The retarded-time
// iteration stops at a 1e-5 s change, so a different stopping step would
// show at about 1e-4 relative; rounding differences are about 1e-14.
//
// The baseline lives in bench/ (it is not part of the library); its one
// source file is compiled into this test so that it is checked in every
// build, whether or not the benchmarks are built.
#include <gtest/gtest.h>

#include <cmath>

#include "../../bench/heron1_1969_baseline.cpp"
#include "heron/input/deck_reader.hpp"
#include "heron/run/run.hpp"
#include "test_cases.hpp"

namespace heron::physics_test {
namespace {

void ExpectSame(const Case& rc, const std::string& name) {
  RunOptions options;
  options.mode = Mode::kHeron1;
  const Footprint fp = EvaluateFootprint(rc, options);
  const RotorSpectra& h = fp.rotors[0];
  const bench::BaselineSpectra b = bench::Heron1BaselineRun(rc);
  ASSERT_EQ(b.num_harmonics, h.num_harmonics);
  const int K = h.num_harmonics;
  double worst = 0.0;
  for (std::size_t j = 0; j < rc.observers.size(); ++j) {
    for (int k = 0; k < K; ++k) {
      const std::size_t i = j * K + k;
      const double amplitude = std::hypot(h.p_cos_pa[i], h.p_sin_pa[i]);
      const double dc = std::abs(b.p_cos_pa[i] - h.p_cos_pa[i]) / amplitude;
      const double ds = std::abs(b.p_sin_pa[i] - h.p_sin_pa[i]) / amplitude;
      worst = std::max({worst, dc, ds});
      EXPECT_LT(std::max(dc, ds), 1e-9)
          << name << ", observer " << j + 1 << ", k = " << k + 1 << ": baseline C = "
          << b.p_cos_pa[i] << ", S = " << b.p_sin_pa[i] << "; heron1 mode C = " << h.p_cos_pa[i]
          << ", S = " << h.p_sin_pa[i]
          << ". The two follow the same fixed-point iteration and may differ only by rounding";
      EXPECT_NEAR(b.frequency_hz[i], h.frequency_hz[i], 1e-12 * h.frequency_hz[i])
          << name << ", observer " << j + 1 << ", k = " << k + 1 << ": physical Doppler frequency";
    }
  }
  ::testing::Test::RecordProperty("worst_relative_" + name, std::to_string(worst));
  std::cout << name << ": baseline vs heron1 mode, largest difference " << worst
            << " of the harmonic's amplitude\n";
}

TEST(Heron1Baseline, SameHarmonicsAsHeron1ModeOnTheSampleDeck) {
  ExpectSame(ReadDeck(DataPath("h151.deck")), "h151");
}

TEST(Heron1Baseline, SameHarmonicsAsHeron1ModeOnAGroundLine) {
  Case rc = ReadDeck(DataPath("h151.deck"));
  rc.observers.clear();
  for (int j = 0; j < 25; ++j) {
    Observer o;
    o.position = {-300.0 + 25.0 * j, 40.0 - 10.0 * j, 0.0};  // m
    o.origin = "ground line observer " + std::to_string(j + 1);
    rc.observers.push_back(o);
  }
  ExpectSame(rc, "ground line");
}

TEST(Heron1Baseline, SameHarmonicsAsHeron1ModeWithPitchAndRollRates) {
  Case rc = MakeCase({ForwardFlightRotor(false, true)}, {{-150.0, 120.0, -20.0}, {200.0, 80.0, 10.0}});
  ExpectSame(rc, "forward flight with rates");
}

}  // namespace
}  // namespace heron::physics_test
