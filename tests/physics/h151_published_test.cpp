// The published sample of HERON 1 (USAAVLABS TR 68-61, case H.1.51, first two
// field points), read from tests/data/h151.published.json, against heron1
// mode on tests/data/h151.deck.
//
// Tolerances and why (docs/EQUATIONS.md, "The published sample and the 1969
// discretisation" and "Doppler"):
// - retarded hub: 1e-4 ft. It is closed-form (list items 8-14 with
//   c^2 - V^2), printed to 7 decimals; 1e-4 ft allows for the print's
//   single-precision arithmetic.
// - frequencies: 1e-6 relative, with --as-printed (the program's own M0,
//   M0_1969 = -M0 + 2 V^2 / c^2), printed to 9 significant digits. The print's
//   k = 1 value at observer 1, 15.1036167, is a misprint of 15.1038167 (its
//   own k = 2..4 values are exact multiples of 15.1038167): we must give
//   15.1038167 and the print must differ from it by exactly that digit.
// - levels, with --as-printed (the equation list's flap-inboard geometry and
//   M0_1969 emulated): 0.35 dB for k = 1, 2 (docs/EQUATIONS.md: emulating the two
//   defects brings k = 1, 2 within about 0.3 dB) and 1.5 dB for k = 3, 4
//   (a residual of up to about 1.1 dB is unexplained). Levels are compared as
//   the print defines them, 20 log10(P [lb/ft^2]) + 124.58 (our SI level
//   re 20 uPa is 0.008 dB lower for the same amplitude).
// - plain heron1 mode gives the physical frequencies
//   f = B Omega / 2 pi / (1 - M0): 13.979 Hz and 14.054 Hz (docs/EQUATIONS.md,
//   given to 3 decimals: 5e-4 Hz), computed here from the deck by an
//   independent solution of the retarded hub.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <cctype>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <memory>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "heron/input/deck_reader.hpp"
#include "heron/run/run.hpp"
#include "heron/base/units.hpp"
#include "test_cases.hpp"

namespace heron::physics_test {
namespace {

// The print as JSON (nlohmann-json); .at() so that a missing key or index is
// an exception naming it, not undefined behaviour.
using Json = nlohmann::json;

Json ReadPublished() {
  std::ifstream in(DataPath("h151.published.json"));
  if (!in) throw std::runtime_error("cannot open " + DataPath("h151.published.json"));
  return Json::parse(in);
}

// ---- The sample. ----

constexpr double kPrintOffsetDb = 124.58;  // the report's constant, lb/ft^2 peak -> dB rms
constexpr double kCorrectedFirstFrequency = 15.1038167;  // docs/EQUATIONS.md, "Doppler"

// A level as the print defines it: 20 log10(P [lb/ft^2]) + 124.58.
double PrintLevel(double amplitude_pa) {
  return 20.0 * std::log10(amplitude_pa / kPascalPerPsf) + kPrintOffsetDb;
}

struct Fixture : ::testing::Test {
  void SetUp() override {
    published = ReadPublished();
    rc = ReadDeck(DataPath("h151.deck"));
    ASSERT_EQ(rc.observers.size(), published.at("observers").size())
        << "the deck and the print must list the same observers";
    RunOptions options;
    options.mode = Mode::kHeron1;
    options.as_printed = true;
    as_printed = EvaluateFootprint(rc, options);
    options.as_printed = false;
    heron1 = EvaluateFootprint(rc, options);
    RunOptions exact_options;
    exact_options.harmonics = 4;
    exact = EvaluateFootprint(rc, exact_options);
  }
  const Json& Obs(std::size_t j) const { return published.at("observers").at(j); }
  const Json& Harmonic(std::size_t j, int k) const {
    const Json& h = Obs(j).at("harmonics").at(static_cast<std::size_t>(k - 1));
    EXPECT_EQ(h.at("k").get<double>(), k);
    return h;
  }

  Json published;
  Case rc;
  Footprint as_printed, heron1, exact;
};

TEST_F(Fixture, ObserversMatchTheDeck) {
  for (std::size_t j = 0; j < rc.observers.size(); ++j) {
    const char* keys[] = {"x0", "y0", "z0"};
    for (int i = 0; i < 3; ++i)
      EXPECT_NEAR(rc.observers[j].position[i] / kMetrePerFoot, Obs(j).at(keys[i]).get<double>(), 1e-9)
          << "observer " << j + 1 << " " << keys[i] << ": deck and print must be the same point";
  }
}

TEST_F(Fixture, RetardedHubMatchesPrint) {
  for (std::size_t j = 0; j < rc.observers.size(); ++j) {
    for (int i = 0; i < 3; ++i) {
      const double ours = as_printed.rotors[0].retarded_hub[j * 3 + i] / kMetrePerFoot;
      const double print = Obs(j).at("retarded_hub").at(static_cast<std::size_t>(i)).get<double>();
      EXPECT_NEAR(ours, print, 1e-4)
          << "observer " << j + 1 << ", retarded hub component " << "XYZ"[i]
          << ": list items 8-14 (with c^2 - V^2) must reproduce the printed position in ft";
    }
  }
}

TEST_F(Fixture, AsPrintedFrequenciesMatchPrint) {
  const RotorSpectra& s = as_printed.rotors[0];
  for (std::size_t j = 0; j < rc.observers.size(); ++j) {
    for (int k = 1; k <= 4; ++k) {
      const double ours = s.frequency_hz[j * s.num_harmonics + (k - 1)];
      const double print = Harmonic(j, k).at("f_hz").get<double>();
      if (j == 0 && k == 1) continue;  // the misprint, below
      EXPECT_NEAR(ours / print - 1.0, 0.0, 1e-6)
          << "observer " << j + 1 << ", k = " << k << ": the program's M0 (-M0 + 2 V^2/c^2) "
             "must reproduce the printed frequency " << print << " Hz";
    }
  }
}

TEST_F(Fixture, PrintedFirstFrequencyAtObserverOneIsAMisprint) {
  const RotorSpectra& s = as_printed.rotors[0];
  const double ours = s.frequency_hz[0];
  const double print = Harmonic(0, 1).at("f_hz").get<double>();
  const double print_k2 = Harmonic(0, 2).at("f_hz").get<double>();
  EXPECT_NEAR(ours / kCorrectedFirstFrequency - 1.0, 0.0, 1e-6)
      << "observer 1, k = 1: we must give " << kCorrectedFirstFrequency << " Hz; found " << ours;
  EXPECT_NEAR(print_k2 / 2.0 / kCorrectedFirstFrequency - 1.0, 0.0, 1e-8)
      << "the print's own k = 2 value is twice 15.1038167, which shows the k = 1 value is "
         "the misprint";
  // 15.1038167 printed as 15.1036167: one digit, 8 -> 6, in the fourth decimal.
  EXPECT_NEAR(ours - print, 2e-4, 1e-6 * ours)
      << "the printed " << print << " Hz must differ from ours (" << ours
      << " Hz) by exactly the misprinted digit, 2e-4 Hz";
}

TEST_F(Fixture, AsPrintedLevelsMatchPrint) {
  const RotorSpectra& s = as_printed.rotors[0];
  for (std::size_t j = 0; j < rc.observers.size(); ++j) {
    for (int k = 1; k <= 4; ++k) {
      const Json& h = Harmonic(j, k);
      const double print = h.at("spl_db").get<double>();
      const std::size_t i = j * s.num_harmonics + (k - 1);
      const double ours = PrintLevel(s.Amplitude(static_cast<int>(j), k));
      const double tolerance = k <= 2 ? 0.35 : 1.5;
      char line[200];
      std::snprintf(line, sizeof line,
                    "observer %zu k = %d: as printed %.3f dB, print %.3f dB (%+.3f); |C| %.4e "
                    "(print %.4e), |S| %.4e (print %.4e) lb/ft^2",
                    j + 1, k, ours, print, ours - print, std::abs(s.p_cos_pa[i]) / kPascalPerPsf,
                    h.at("cpj").get<double>(), std::abs(s.p_sin_pa[i]) / kPascalPerPsf, h.at("spj").get<double>());
      std::cout << line << "\n";
      RecordProperty("as_printed_minus_print_obs" + std::to_string(j + 1) + "_k" + std::to_string(k),
                     std::to_string(ours - print));
      EXPECT_NEAR(ours, print, tolerance)
          << "observer " << j + 1 << ", k = " << k
          << ": emulating the two 1969 defects must reproduce the printed level to " << tolerance
          << " dB (EQUATIONS.md: ~0.3 dB at k = 1, 2; up to ~1.1 dB unexplained at k = 3, 4)";
    }
  }
}

// The print's levels follow from its own |CPJ|, |SPJ| by the definition we
// compare with, 20 log10(sqrt(CPJ^2 + SPJ^2)) + 124.58, to its 9 digits
// (1e-5 dB), except at observer 2, k = 1, where the printed level 87.3002754
// is 2.6e-4 dB below the 87.3005353 its CPJ, SPJ give: an inconsistency of
// the print (or of its transcription into the JSON file), too small to
// matter for the level comparisons above, pinned here so that a corrected
// data file is noticed.
TEST_F(Fixture, PrintedLevelsFollowFromPrintedAmplitudes) {
  for (std::size_t j = 0; j < rc.observers.size(); ++j) {
    for (int k = 1; k <= 4; ++k) {
      const Json& h = Harmonic(j, k);
      const double from_amplitudes =
          20.0 * std::log10(std::hypot(h.at("cpj").get<double>(), h.at("spj").get<double>())) + kPrintOffsetDb;
      const double printed = h.at("spl_db").get<double>();
      if (j == 1 && k == 1) {
        EXPECT_GT(std::abs(from_amplitudes - printed), 1e-5)
            << "observer 2, k = 1 of the print was inconsistent (2.6e-4 dB); it is consistent "
               "now: the data file changed, update this test and the README";
        continue;
      }
      EXPECT_NEAR(from_amplitudes, printed, 1e-5)
          << "observer " << j + 1 << ", k = " << k
          << ": the printed level must be 20 log10(sqrt(CPJ^2 + SPJ^2)) + 124.58, the "
             "definition our comparison uses";
    }
  }
}

// The physical Doppler shift, from an independent retarded-hub solution:
// |X0 - (X_H - V tau0)| = c tau0.
double PhysicalFrequency(const Case& rc, std::size_t j, int k) {
  const Rotor& rotor = rc.rotors[0];
  const Vec3& X0 = rc.observers[j].position;
  const Vec3& XH = rotor.hub_position;
  const Vec3& V = rotor.hub_velocity;
  const double c = rc.c0;
  double d[3], dd = 0, dv = 0, vv = 0;
  for (int i = 0; i < 3; ++i) {
    d[i] = X0[i] - XH[i];
    dd += d[i] * d[i];
    dv += d[i] * V[i];
    vv += V[i] * V[i];
  }
  // |d + V tau|^2 = c^2 tau^2  ->  (c^2 - V^2) tau^2 - 2 d.V tau - |d|^2 = 0.
  const double tau0 = (dv + std::sqrt(dv * dv + (c * c - vv) * dd)) / (c * c - vv);
  double toward[3], dist = 0, vt = 0;
  for (int i = 0; i < 3; ++i) {
    toward[i] = d[i] + V[i] * tau0;
    dist += toward[i] * toward[i];
    vt += V[i] * toward[i];
  }
  const double M0 = vt / (c * std::sqrt(dist));
  return k * rotor.BladePassageFrequencyHz() / (1.0 - M0);
}

TEST_F(Fixture, PlainHeron1GivesPhysicalFrequencies) {
  const RotorSpectra& s = heron1.rotors[0];
  const double expected_hz[2] = {13.979, 14.054};  // docs/EQUATIONS.md, to 3 decimals
  EXPECT_NEAR(rc.rotors[0].BladePassageFrequencyHz(), 4.0 * 217.0 / 60.0, 1e-12)
      << "blade-passage frequency B rpm / 60";
  for (std::size_t j = 0; j < 2; ++j) {
    const double formula = PhysicalFrequency(rc, j, 1);
    EXPECT_NEAR(formula, expected_hz[j], 5e-4)
        << "observer " << j + 1 << ": f = 4 * 217 / 60 / (1 - M0)";
    for (int k = 1; k <= 4; ++k) {
      const double ours = s.frequency_hz[j * s.num_harmonics + (k - 1)];
      EXPECT_NEAR(ours / PhysicalFrequency(rc, j, k) - 1.0, 0.0, 1e-9)
          << "observer " << j + 1 << ", k = " << k
          << ": plain heron1 mode must report the physical Doppler frequency k B Omega / 2 pi / "
             "(1 - M0), M0 toward the observer from the retarded hub, not the 1969 one";
    }
    EXPECT_NEAR(s.frequency_hz[j * s.num_harmonics], exact.rotors[0].frequency_hz[j * 4], 1e-12)
        << "heron1 and exact modes report the same physical frequency";
  }
}

TEST_F(Fixture, CorrectGeometryDoesNotReproduceThePrint) {
  for (std::size_t j = 0; j < rc.observers.size(); ++j) {
    for (int k = 1; k <= 4; ++k) {
      const double print = Harmonic(j, k).at("spl_db").get<double>();
      const double h = PrintLevel(heron1.rotors[0].Amplitude(static_cast<int>(j), k));
      const double e = PrintLevel(exact.rotors[0].Amplitude(static_cast<int>(j), k));
      char line[160];
      std::snprintf(line, sizeof line,
                    "observer %zu k = %d: print %.3f dB; heron1 %.3f (%+.3f); exact %.3f (%+.3f)",
                    j + 1, k, print, h, h - print, e, e - print);
      std::cout << line << "\n";
      RecordProperty("heron1_minus_print_obs" + std::to_string(j + 1) + "_k" + std::to_string(k),
                     std::to_string(h - print));
      RecordProperty("exact_minus_print_obs" + std::to_string(j + 1) + "_k" + std::to_string(k),
                     std::to_string(e - print));
    }
  }
  const double print = Harmonic(0, 1).at("spl_db").get<double>();
  const double h = PrintLevel(heron1.rotors[0].Amplitude(0, 1));
  EXPECT_GT(std::abs(h - print), 0.5)
      << "observer 1, k = 1: with the correct flap-inboard geometry heron1 mode must not "
         "reproduce the print (EQUATIONS.md: the print carries the 1969 geometry defect)";
}

}  // namespace
}  // namespace heron::physics_test
