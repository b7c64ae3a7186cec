// The HERON 1 card deck reader: the FORMAT rules of configs/DECK-FORMAT.md,
// the sample case h151.deck, the conversion to SI and every rejection class.

#include "heron/input/deck_reader.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "heron/base/error.hpp"
#include "heron/input/legacy_units.hpp"
#include "heron/base/units.hpp"

namespace heron {
namespace {

const std::string kH151Path = std::string(HERON_SOURCE_DIR) + "/tests/data/h151.deck";

std::string ReadText(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  EXPECT_TRUE(in) << "cannot open " << path;
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

// h151.deck as lines (1-based access), to derive one-defect decks from.
class Deck {
 public:
  Deck() {
    std::istringstream in(ReadText(kH151Path));
    for (std::string line; std::getline(in, line);) lines_.push_back(line);
  }
  std::string& Line(int line) { return lines_.at(line - 1); }
  // Replaces F10.0 field `field` of card `line` by `text`, right-justified.
  Deck& SetField(int line, int field, const std::string& text) {
    std::string& card = Line(line);
    card.resize(std::max<std::size_t>(card.size(), field * 10), ' ');
    std::string padded = std::string(10 - std::min<std::size_t>(10, text.size()), ' ') + text;
    card.replace((field - 1) * 10, 10, padded);
    return *this;
  }
  Deck& Set(int line, const std::string& text) {
    Line(line) = text;
    return *this;
  }
  Deck& Truncate(int num_lines) {
    lines_.resize(num_lines);
    return *this;
  }
  Deck& Append(const std::string& text) {
    lines_.push_back(text);
    return *this;
  }
  std::string Text() const {
    std::string text;
    for (const auto& line : lines_) text += line + "\n";
    return text;
  }

 private:
  std::vector<std::string> lines_;
};

// Line numbers of h151.deck used below.
constexpr int kCard1 = 4, kCard2 = 5, kCard3 = 6, kCard4 = 7, kCard5 = 8, kCard6 = 9;
constexpr int kFirstObserver = 85, kLastLine = 86;

Case Read(const std::string& text) { return ToCase(ParseDeck(text, "h151.deck")); }

// The message of the InputError that reading `text` throws ("" if none).
std::string ErrorOf(const std::string& text) {
  try {
    Read(text);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

#define EXPECT_REJECTED(text, substring)                                      \
  do {                                                                        \
    const std::string message = ErrorOf(text);                                \
    EXPECT_FALSE(message.empty()) << "accepted, expected: " << (substring);   \
    EXPECT_NE(message.find(substring), std::string::npos)                     \
        << "message:  " << message << "\nexpected: " << (substring);          \
  } while (false)

TEST(DeckReader, FieldsMayTouch) {
  // Two F10.0 fields with no blank between them, as punched cards allow.
  const Case c = Read(Deck().Set(kFirstObserver, "281.71782916.9547303").Text());
  EXPECT_EQ(c.observers[0].position[0], 281.717829 * kMetrePerFoot);
  EXPECT_EQ(c.observers[0].position[1], 16.9547303 * kMetrePerFoot);
  EXPECT_EQ(c.observers[0].position[2], 0.0);
}

TEST(DeckReader, BlankFieldReadsAsZero) {
  // Blank e_f field, blank rates card, and a short observer card (padded).
  Deck deck;
  deck.SetField(kCard2, 4, "").Set(kCard6, "").Set(kFirstObserver, "     -250.");
  const DeckCards cards = ParseDeck(deck.Text(), "h151.deck");
  EXPECT_EQ(cards.rotors[0].flap_hinge_ft, 0.0);
  EXPECT_EQ(cards.rotors[0].lag_hinge_ft, 1.0);
  EXPECT_EQ(cards.rotors[0].theta_dot_rad_s, 0.0);
  EXPECT_EQ(cards.observers[0].x_ft, -250.0);
  EXPECT_EQ(cards.observers[0].y_ft, 0.0);
  EXPECT_EQ(cards.observers[0].z_ft, 0.0);
}

TEST(DeckReader, WholeNumberWithoutPointAndSigns) {
  const DeckCards cards =
      ParseDeck(Deck().Set(kFirstObserver, "      -250      +250        -0").Text(), "x.deck");
  EXPECT_EQ(cards.observers[0].x_ft, -250.0);
  EXPECT_EQ(cards.observers[0].y_ft, 250.0);
  EXPECT_EQ(cards.observers[0].z_ft, 0.0);
}

TEST(DeckReader, ExponentsAccepted) {
  Deck deck;
  deck.Set(kCard5, "     1.5E2   1.5E+02    1.5e-3    -2.D-2     1.5d1      .5E1      5E-1        0.");
  const DeckCards cards = ParseDeck(deck.Text(), "h151.deck");
  const DeckRotorCards& r = cards.rotors[0];
  EXPECT_EQ(r.hub_ft[0], 150.0);
  EXPECT_EQ(r.hub_ft[1], 150.0);
  EXPECT_EQ(r.hub_ft[2], 1.5e-3);
  EXPECT_EQ(r.theta0_rad, -2e-2);  // Fortran double precision exponent
  EXPECT_EQ(r.phi0_rad, 15.0);
  EXPECT_EQ(r.hub_velocity_ft_s[0], 5.0);
  EXPECT_EQ(r.hub_velocity_ft_s[1], 0.5);
}

TEST(DeckReader, ExponentWithoutDigitsIsRejected) {
  EXPECT_REJECTED(Deck().SetField(kCard5, 3, "5.E").Text(),
                  "h151.deck:8:21-30: card 5 field 3 (hub position Z_H): expected a number");
}

TEST(DeckReader, H151ReadsTheSampleCase) {
  const Case c = ReadDeck(kH151Path);
  EXPECT_EQ(c.source_format, "heron1-deck");
  EXPECT_EQ(c.source_name, kH151Path);
  EXPECT_EQ(c.title.substr(0, 10), "CASE H.1.5");
  EXPECT_EQ(std::count(c.title.begin(), c.title.end(), '\n'), 2) << "three title cards";
  EXPECT_EQ(c.c0, 1117.0 * kMetrePerFoot);
  EXPECT_EQ(c.rho0, 0.002378 * kKgPerM3PerSlugPerFt3);
  ASSERT_EQ(c.rotors.size(), 1u);
  const Rotor& r = c.rotors[0];
  EXPECT_EQ(r.origin, kH151Path + ":5");
  EXPECT_EQ(r.omega, 217.0 * (2.0 * kPi / 60.0));
  EXPECT_EQ(r.radius, 28.0 * 0.3048);
  EXPECT_EQ(r.num_blades, 4);
  EXPECT_EQ(r.flap_hinge, 0.3048);
  EXPECT_EQ(r.lag_hinge, 0.3048);
  EXPECT_EQ(r.psi0, 0.0);
  EXPECT_EQ(r.form, InputForm::kHarmonics);
  EXPECT_EQ(r.heron1.M, 36);
  EXPECT_EQ(r.heron1.KSF, 10);
  EXPECT_EQ(r.heron1.KSX, 0);
  EXPECT_EQ(r.heron1.K1, 10);
  EXPECT_EQ(r.heron1.K2, 0);
  EXPECT_EQ(r.heron1.origin, kH151Path + ":6:1-4");
  EXPECT_EQ(r.hub_position[2], 200.0 * kMetrePerFoot);
  EXPECT_EQ(r.hub_velocity[0], 67.5 * kMetrePerFoot);
  EXPECT_EQ(r.theta0, -0.0157);
  EXPECT_EQ(r.phi0, -0.0157);
  ASSERT_EQ(r.stations.size(), 7u);
  EXPECT_EQ(r.stations[0].r_over_R, 0.25);
  EXPECT_EQ(r.stations[6].r_over_R, 0.95);
  ASSERT_EQ(r.beta.cos.size(), 11u);
  ASSERT_EQ(r.beta.sin.size(), 11u);
  EXPECT_EQ(r.beta.cos[0], 3.307 * kPi / 180.0);
  EXPECT_EQ(r.beta.sin[0], 0.0);
  EXPECT_EQ(r.beta.sin[1], -0.672 * kPi / 180.0);
  EXPECT_EQ(r.beta.sin[10], 0.002 * kPi / 180.0);
  EXPECT_EQ(r.zeta.cos, std::vector<double>{-7.0 * kPi / 180.0});
  EXPECT_EQ(r.zeta.sin, std::vector<double>{0.0});
  EXPECT_EQ(r.stations[0].F_N.cos[0], 147.1 * 4.4482216152605);
  EXPECT_EQ(r.stations[0].F_N.sin[1], 81.15 * 4.4482216152605);
  EXPECT_EQ(r.stations[6].F_N.sin[10], -9.61 * 4.4482216152605);
  EXPECT_EQ(r.stations[0].F_T.cos.size(), 11u);
  EXPECT_EQ(r.stations[0].eta_N.cos, std::vector<double>{0.0});
  ASSERT_EQ(c.observers.size(), 2u);
  EXPECT_EQ(c.observers[1].position[0], -200.0 * kMetrePerFoot);
  EXPECT_EQ(c.observers[1].position[1], 250.0 * kMetrePerFoot);
  EXPECT_EQ(c.observers[1].origin, kH151Path + ":86");
  EXPECT_DOUBLE_EQ(r.BladePassageFrequencyHz(), 4 * 217.0 / 60.0);
}

// The largest number of significant digits that fits an F10.0 field.
std::string Fit10(double value) {
  for (int digits = 9; digits >= 1; --digits) {
    char buffer[32];
    std::snprintf(buffer, sizeof buffer, "%.*G", digits, value);
    std::string text = buffer;
    if (text.find_first_of(".E") == std::string::npos) text += ".";
    if (text.size() <= 10) return std::string(10 - text.size(), ' ') + text;
  }
  ADD_FAILURE() << "cannot print " << value << " in 10 columns";
  return "";
}

// M samples of a harmonic series (deck units) as cards, eight fields a card.
std::string SampleCards(const std::vector<double>& cos, const std::vector<double>& sin, int M,
                        double& max_abs) {
  AzimuthSeries series;
  series.cos = cos;
  series.sin.assign(cos.size(), 0.0);
  std::copy(sin.begin(), sin.end(), series.sin.begin() + 1);
  std::string cards;
  for (int m = 0; m < M; ++m) {
    const double value = series(2.0 * kPi * m / M);
    max_abs = std::max(max_abs, std::abs(value));
    cards += Fit10(value);
    if (m % 8 == 7 || m == M - 1) cards += "\n";
  }
  return cards;
}

void ExpectSameSeries(const AzimuthSeries& harmonics, const AzimuthSeries& sampled, double tol,
                      const std::string& what) {
  ASSERT_GE(sampled.cos.size(), harmonics.cos.size()) << what;
  for (std::size_t k = 0; k < sampled.cos.size(); ++k) {
    const bool given = k < harmonics.cos.size();
    EXPECT_NEAR(sampled.cos[k], given ? harmonics.cos[k] : 0.0, tol) << what << " cos " << k;
    EXPECT_NEAR(sampled.sin[k], given ? harmonics.sin[k] : 0.0, tol) << what << " sin " << k;
  }
}

TEST(DeckReader, IND1AndIND2GiveSameSeries) {
  // h151's harmonics sampled at M = 36 azimuth stations and printed into an
  // IND = 1 deck must give back the harmonics (M = 36 resolves k <= 18 > 10).
  const DeckCards h151 = ParseDeck(ReadText(kH151Path), "h151.deck");
  const DeckRotorCards& in = h151.rotors[0];
  const int M = 36;
  Deck deck;
  std::string text;
  for (int line = 1; line <= kCard6; ++line)
    text += (line == kCard3 ? std::string("  36   7   1  10   0  10   0") : deck.Line(line)) + "\n";
  // Each sample prints with ~6 or more significant digits in 10 columns; the
  // tolerance is a bound of the print's rounding, relative to the largest sample.
  std::vector<double> max_abs;
  const auto add = [&](const std::vector<double>& cos, const std::vector<double>& sin) {
    max_abs.push_back(0.0);
    text += SampleCards(cos, sin, M, max_abs.back());
  };
  add(in.flap_deg_cos, in.flap_deg_sin);
  add(in.lag_deg_cos, in.lag_deg_sin);
  for (const auto& s : in.stations) {
    add(s.etaN_ft_cos, s.etaN_ft_sin);
    add(s.etaT_ft_cos, s.etaT_ft_sin);
  }
  for (const auto& s : in.stations) {
    add(s.FN_lb_cos, s.FN_lb_sin);
    add(s.FT_lb_cos, s.FT_lb_sin);
  }
  text += deck.Line(kFirstObserver) + "\n" + deck.Line(kLastLine) + "\n";

  const Case sampled = ToCase(ParseDeck(text, "ind1.deck"));
  const Case harmonic = ReadDeck(kH151Path);
  const Rotor& a = harmonic.rotors[0];
  const Rotor& b = sampled.rotors[0];
  EXPECT_EQ(b.form, InputForm::kTimeHistory);
  EXPECT_EQ(b.heron1.M, M);
  const auto tol = [&](std::size_t i, double factor) { return 1e-6 * (1.0 + max_abs[i]) * factor; };
  ExpectSameSeries(a.beta, b.beta, tol(0, kRadPerDeg), "beta");
  ExpectSameSeries(a.zeta, b.zeta, tol(1, kRadPerDeg), "zeta");
  const std::size_t N = a.stations.size();
  for (std::size_t n = 0; n < N; ++n) {
    const std::string at = " station " + std::to_string(n);
    ExpectSameSeries(a.stations[n].eta_N, b.stations[n].eta_N, tol(2 + 2 * n, kMetrePerFoot), "eta_N" + at);
    ExpectSameSeries(a.stations[n].eta_T, b.stations[n].eta_T, tol(3 + 2 * n, kMetrePerFoot), "eta_T" + at);
    ExpectSameSeries(a.stations[n].F_N, b.stations[n].F_N, tol(2 + 2 * N + 2 * n, kNewtonPerPoundForce), "F_N" + at);
    ExpectSameSeries(a.stations[n].F_T, b.stations[n].F_T, tol(3 + 2 * N + 2 * n, kNewtonPerPoundForce), "F_T" + at);
  }
}

TEST(DeckReader, TwoRotorsAreReadInOrder) {
  // H = 2: a second rotor block (cards 2 to 10) at 300 rpm before the observers.
  Deck deck;
  std::string text;
  for (int line = 1; line < kFirstObserver; ++line)
    text += (line == kCard1 ? std::string("   2   2       1117.  0.002378") : deck.Line(line)) + "\n";
  for (int line = kCard2; line < kFirstObserver; ++line)
    text += (line == kCard2 ? std::string("      300.       28.        4.        1.        1.        0.")
                            : deck.Line(line)) + "\n";
  text += deck.Line(kFirstObserver) + "\n" + deck.Line(kLastLine) + "\n";
  const Case c = ToCase(ParseDeck(text, "two.deck"));
  ASSERT_EQ(c.rotors.size(), 2u);
  EXPECT_EQ(c.rotors[0].omega, RadPerSecFromRpm(217.0));
  EXPECT_EQ(c.rotors[1].omega, RadPerSecFromRpm(300.0));
  EXPECT_EQ(c.rotors[1].origin, "two.deck:85");
  EXPECT_EQ(c.rotors[1].stations.size(), 7u);
  EXPECT_EQ(c.observers[0].origin, "two.deck:165");
}

TEST(DeckReader, CrlfLinesAndTrailingBlankLinesAreAccepted) {
  std::string text;
  std::istringstream in(Deck().Text());
  for (std::string line; std::getline(in, line);) text += line + "\r\n";
  text += "\r\n   \n";
  const Case c = Read(text);
  EXPECT_EQ(c.observers.size(), 2u);
  EXPECT_EQ(c.observers[1].position[0], -200.0 * kMetrePerFoot);
}

// ---- rejections: each names file:line:columns, the card and field, the rule and the text.

TEST(DeckReader, RejectsNonNumericField) {
  EXPECT_REJECTED(Deck().SetField(kCard2, 2, "28 FT").Text(),
                  "h151.deck:5:11-20: card 2 field 2 (rotor radius R): expected a number "
                  "(F10.0, e.g. 12., -0.5, 1.5E+02), found \"28 FT\"");
}

TEST(DeckReader, RejectsNanAndInfText) {
  for (const char* text : {"NaN", "nan", "Inf", "-Infinity"})
    EXPECT_REJECTED(Deck().SetField(kFirstObserver, 2, text).Text(),
                    "h151.deck:85:11-20: card 11 field 2 (observer Y0): expected a number "
                    "(F10.0, e.g. 12., -0.5, 1.5E+02), found \"" + std::string(text) + "\"");
}

TEST(DeckReader, RejectsOverflowingNumber) {
  EXPECT_REJECTED(Deck().SetField(kFirstObserver, 1, "1.0E999").Text(),
                  "h151.deck:85:1-10: card 11 field 1 (observer X0): expected a number within "
                  "double range, found \"1.0E999\"");
}

TEST(DeckReader, RejectsNonIntegerI4Field) {
  EXPECT_REJECTED(Deck().Set(kCard3, "  36 7.0   2  10   0  10   0").Text(),
                  "h151.deck:6:5-8: card 3 field 2 (radial stations N): expected an integer "
                  "(I4, no decimal point), found \"7.0\"");
}

TEST(DeckReader, RejectsMissingLastObserverCard) {
  EXPECT_REJECTED(Deck().Truncate(kLastLine - 1).Text(),
                  "h151.deck:86: card 11 (observer 2 of 2: X0 Y0 Z0): expected a card, found "
                  "end of file");
}

TEST(DeckReader, RejectsMissingContinuationCardOfAList) {
  // Line 10 holds flap cosines a_0..a_7; the card of a_8..a_10 is missing.
  EXPECT_REJECTED(Deck().Truncate(10).Text(),
                  "h151.deck:11: card 7a (flap beta cosines k = 0..10, values 9-11 of 11): "
                  "expected a card, found end of file");
}

TEST(DeckReader, RejectsMissingTitleCard) {
  EXPECT_REJECTED("ONLY ONE TITLE\n",
                  "h151.deck:2: title card ii (free text): expected a card, found end of file");
}

TEST(DeckReader, RejectsCardAfterLastObserver) {
  EXPECT_REJECTED(Deck().Append("     -150.      250.        0.").Text(),
                  "h151.deck:87: card after the last observer: expected end of file (J = 2 "
                  "observer cards), found \"-150.      250.        0.\"");
}

TEST(DeckReader, RejectsObserverCountAboveTheCards) {
  EXPECT_REJECTED(Deck().Set(kCard1, "   1   3       1117.  0.002378").Text(),
                  "h151.deck:87: card 11 (observer 3 of 3: X0 Y0 Z0): expected a card, found "
                  "end of file");
}

TEST(DeckReader, RejectsObserverCountBelowTheCards) {
  EXPECT_REJECTED(Deck().Set(kCard1, "   1   1       1117.  0.002378").Text(),
                  "h151.deck:86: card after the last observer: expected end of file (J = 1");
}

TEST(DeckReader, RejectsValueBeyondListCount) {
  EXPECT_REJECTED(Deck().SetField(kCard4, 8, "0.97").Text(),
                  "h151.deck:7:71-80: card 4 field 8: expected a blank field after the 7 "
                  "value(s) of radial stations r/R, found \"0.97\"");
}

TEST(DeckReader, RejectsTextInColumnsNoFieldUses) {
  EXPECT_REJECTED(Deck().SetField(kCard2, 7, "1.").Text(),
                  "h151.deck:5:61-80: card 2: expected blank columns (card 2 has six fields), "
                  "found \"1.\"");
  EXPECT_REJECTED(Deck().Set(kCard1, "   1   2 1     1117.  0.002378").Text(),
                  "h151.deck:4:9-10: card 1: expected blank columns");
}

TEST(DeckReader, RejectsLineLongerThan80Columns) {
  EXPECT_REJECTED(Deck().Set(kCard6, std::string(80, ' ') + "1.").Text(),
                  "h151.deck:9:81-82: card 6: expected at most 80 columns, found \"1.\"");
}

TEST(DeckReader, RejectsIndOtherThanOneOrTwo) {
  EXPECT_REJECTED(Deck().Set(kCard3, "  36   7   3  10   0  10   0").Text(),
                  "h151.deck:6:9-12: card 3 field 3 (input format indicator IND): expected 1 "
                  "(time histories) or 2 (harmonics), found \"3\"");
}

TEST(DeckReader, RejectsCountsBelowTheirMinimum) {
  EXPECT_REJECTED(Deck().Set(kCard1, "   0   2       1117.  0.002378").Text(),
                  "h151.deck:4:1-4: card 1 field 1 (number of rotors H): expected H >= 1, found \"0\"");
  EXPECT_REJECTED(Deck().Set(kCard1, "   1           1117.  0.002378").Text(),
                  "h151.deck:4:5-8: card 1 field 2 (number of observers J): expected J >= 1, found \"\"");
  EXPECT_REJECTED(Deck().Set(kCard3, "   0   7   2  10   0  10   0").Text(),
                  "h151.deck:6:1-4: card 3 field 1 (azimuth stations M): expected M >= 1, found \"0\"");
  EXPECT_REJECTED(Deck().Set(kCard3, "  36   0   2  10   0  10   0").Text(),
                  "h151.deck:6:5-8: card 3 field 2 (radial stations N): expected N >= 1, found \"0\"");
  EXPECT_REJECTED(Deck().Set(kCard3, "  36   7   2  10  -1  10   0").Text(),
                  "h151.deck:6:17-20: card 3 field 5 (displacement harmonics KSX): expected >= 0, found \"-1\"");
}

TEST(DeckReader, RejectsNonPhysicalValues) {
  EXPECT_REJECTED(Deck().Set(kCard1, "   1   2          0.  0.002378").Text(),
                  "h151.deck:4:11-20: card 1 field 3 (speed of sound c): expected c > 0 ft/s, found \"0.\"");
  EXPECT_REJECTED(Deck().Set(kCard1, "   1   2       1117.   -0.0024").Text(),
                  "h151.deck:4:21-30: card 1 field 4 (air density rho): expected rho >= 0 slug/ft^3, found \"-0.0024\"");
  EXPECT_REJECTED(Deck().SetField(kCard2, 1, "-217.").Text(),
                  "h151.deck:5:1-10: card 2 field 1 (rotor speed rpm): expected rpm > 0, found \"-217.\"");
  EXPECT_REJECTED(Deck().SetField(kCard2, 2, "0.").Text(),
                  "h151.deck:5:11-20: card 2 field 2 (rotor radius R): expected R > 0 ft, found \"0.\"");
  EXPECT_REJECTED(Deck().SetField(kCard2, 3, "4.5").Text(),
                  "h151.deck:5:21-30: card 2 field 3 (blade count B): expected a positive whole number, found \"4.5\"");
  EXPECT_REJECTED(Deck().SetField(kCard2, 3, "0.").Text(),
                  "h151.deck:5:21-30: card 2 field 3 (blade count B): expected a positive whole number, found \"0.\"");
  EXPECT_REJECTED(Deck().SetField(kCard4, 3, "1.2").Text(),
                  "h151.deck:7:21-30: card 4 field 3 (radial station r/R(3)): expected 0 < r/R <= 1, found \"1.2\"");
  EXPECT_REJECTED(Deck().SetField(kCard4, 1, "0.").Text(),
                  "h151.deck:7:1-10: card 4 field 1 (radial station r/R(1)): expected 0 < r/R <= 1, found \"0.\"");
}

TEST(DeckReader, ValueErrorsAreReportedTogether) {
  const std::string message =
      ErrorOf(Deck().SetField(kCard2, 2, "0.").SetField(kCard2, 3, "4.5").Text());
  EXPECT_NE(message.find("card 2 field 2 (rotor radius R)"), std::string::npos) << message;
  EXPECT_NE(message.find("\nh151.deck:5:21-30: card 2 field 3 (blade count B)"), std::string::npos)
      << message;
}

TEST(DeckReader, ValidateRejectsHingeOffsetBeyondRadius) {
  EXPECT_REJECTED(Deck().SetField(kCard2, 4, "28.").Text(),
                  "h151.deck:5: flap hinge offset e_f: expected 0 <= e_f < R = 8.5344 m, found 8.5344 m");
}

TEST(DeckReader, Heron1NeedsMAMultipleOfB) {
  const Case c = Read(Deck().Set(kCard3, "  30   7   2  10   0  10   0").Text());
  try {
    ValidateForHeron1(c);
    ADD_FAILURE() << "M = 30, B = 4 accepted for --mode heron1";
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(),
                 "h151.deck:6:1-4: card 3 field 1 (azimuth stations M): expected M >= 2 with M/B "
                 "a whole number for --mode heron1, found M = 30 with B = 4");
  }
  EXPECT_NO_THROW(ValidateForHeron1(Read(Deck().Text())));
}

TEST(DeckReader, Heron1NeedsTwoAzimuthStations) {
  const Case c =
      Read(Deck().Set(kCard3, "   1   7   2  10   0  10   0").SetField(kCard2, 3, "1.").Text());
  EXPECT_THROW(ValidateForHeron1(c), InputError);
}

TEST(DeckReader, ReadDeckNamesAnUnreadableFile) {
  try {
    ReadDeck("/nonexistent/h151.deck");
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "/nonexistent/h151.deck: cannot open: No such file or directory");
  }
}

}  // namespace
}  // namespace heron
