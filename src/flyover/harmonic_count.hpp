// How many harmonics a flyover takes when the run does not give K
// (FlyoverOptions::settle_sel_a): K is doubled until SEL_A settles.
//
// SEL_A weighs each harmonic at its received frequency, and the A-weighting
// rises by about 45 dB from a main rotor's blade-passage frequency to its
// tenth harmonic (14.5 to 145 Hz for the H-34), so harmonics above a fixed K
// can carry A-weighted exposure that K cuts. The schedule compares SEL_A at
// K1 = K0 (RunOptions::harmonics), 2 K0, 4 K0, ... with SEL_A at K2 = 2 K1,
// the largest change over the fixed observers, and stops at the first K1
// where it is below kSelASettledDb. Both come from one evaluation at K2:
// SEL_A at K1 is that of its harmonics 1..K1, so the difference is what
// harmonics K1+1..K2 add, the truncation alone, and each comparison costs
// one evaluation instead of two. (A run at K1 alone need not give those
// harmonics bit for bit: the automatic sample count follows K, and where it
// differs the quadratures differ within the convergence criterion's 0.001 dB
// per harmonic; measured on the H-34 they agree to 1e-13 dB in SEL_A.)
// Every output is that evaluation's, harmonics 1..K2. When K2 reaches the
// cap (FlyoverOptions::settle_max_harmonics, 160 by default) unsettled, the
// outputs are the cap's and the summary carries a warning.
#pragma once

#include <span>
#include <vector>

#include "heron/flyover/flyover.hpp"

namespace heron {

// SEL_A may change by less than this when the harmonics K1+1..2 K1 are added:
// a tenth of the 0.1 dB to which exposure levels are quoted, and ten times
// the convergence criterion's 0.001 dB per harmonic, so quadrature noise
// cannot pass for truncation.
inline constexpr double kSelASettledDb = 0.01;
// Per fixed observer, in run order: SEL_A of the harmonics 1..K and of
// 1..K/2 (dB re (20 uPa)^2 s), from one evaluation at K.
struct SelAHalves {
  std::vector<double> full_db, half_db;
};

// The flyover run at options.harmonics; with `check`, fills it.
void RunFlyoverEvaluation(const Case& rotor_case, const RunOptions& options, std::span<ExposureSink* const> sinks,
                          FlyoverSummary* summary, const RunControl& control, const FlyoverOptions& flyover,
                          SelAHalves* check);

// All or nothing, as RunCase: every sink closes before any commits; the
// sinks that commit where they close (the default Close) go first.
void CloseAndCommit(std::span<ExposureSink* const> sinks, std::span<HistorySink* const> histories,
                    const ConvergenceSummary& convergence);

// RunFlyover with K chosen as above (harmonic_count.cpp).
void RunFlyoverSettlingSelA(const Case& rotor_case, const RunOptions& options, std::span<ExposureSink* const> sinks,
                            FlyoverSummary* summary, const RunControl& control, const FlyoverOptions& flyover);

}  // namespace heron
