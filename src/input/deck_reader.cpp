// The HERON 1 card deck (configs/DECK-FORMAT.md, Table II of the report).
//
// ParseDeck reads the cards strictly: every field is checked against its
// FORMAT (F10.0 or I4), every card that Table II requires must be present,
// nothing may follow the last observer card, and nothing may sit in columns
// that no field uses (a value there is almost always a misaligned card, which
// a Fortran READ would silently take as something else). Each rejection
// names file:line:columns, the Table II card and field, what was expected and
// the text found.

#include "heron/input/deck_reader.hpp"

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <cstdio>
#include <cstring>
#include <memory>
#include <string_view>

#include <sys/stat.h>

#include "heron/base/error.hpp"
#include "heron/input/legacy_units.hpp"

namespace heron {

namespace {

constexpr int kCardColumns = 80;
constexpr int kRealWidth = 10;  // F10.0
constexpr int kRealsPerCard = kCardColumns / kRealWidth;
constexpr int kIntWidth = 4;    // I4

std::string_view Trim(std::string_view s) {
  const auto first = s.find_first_not_of(' ');
  if (first == std::string_view::npos) return {};
  const auto last = s.find_last_not_of(' ');
  return s.substr(first, last - first + 1);
}

std::string TrimRight(std::string_view s) {
  const auto last = s.find_last_not_of(' ');
  return last == std::string_view::npos ? std::string() : std::string(s.substr(0, last + 1));
}

bool IsDigit(char c) { return c >= '0' && c <= '9'; }

// An F10.0 field without its blanks: [+-] digits [. digits] [(E|D) [+-] digits],
// with at least one mantissa digit. No NaN/Inf spellings, no inner blanks.
enum class RealParse { kOk, kNotANumber, kOutOfRange };
RealParse ParseFortranReal(std::string_view text, double& value) {
  std::string normalised;  // what std::from_chars reads: no '+', 'E' exponent
  std::size_t i = 0;
  if (i < text.size() && (text[i] == '+' || text[i] == '-')) {
    if (text[i] == '-') normalised += '-';
    ++i;
  }
  int mantissa_digits = 0;
  while (i < text.size() && IsDigit(text[i])) normalised += text[i++], ++mantissa_digits;
  if (i < text.size() && text[i] == '.') {
    normalised += text[i++];
    while (i < text.size() && IsDigit(text[i])) normalised += text[i++], ++mantissa_digits;
  }
  if (mantissa_digits == 0) return RealParse::kNotANumber;
  if (i < text.size() && (text[i] == 'E' || text[i] == 'e' || text[i] == 'D' || text[i] == 'd')) {
    normalised += 'E';  // Fortran's double precision 'D' exponent reads as 'E'
    ++i;
    if (i < text.size() && (text[i] == '+' || text[i] == '-')) normalised += text[i++];
    int exponent_digits = 0;
    while (i < text.size() && IsDigit(text[i])) normalised += text[i++], ++exponent_digits;
    if (exponent_digits == 0) return RealParse::kNotANumber;
  }
  if (i != text.size()) return RealParse::kNotANumber;
  const char* end = normalised.data() + normalised.size();
  const auto result = std::from_chars(normalised.data(), end, value);
  if (result.ec == std::errc::result_out_of_range) return RealParse::kOutOfRange;
  if (result.ec != std::errc() || result.ptr != end || !std::isfinite(value))
    return RealParse::kNotANumber;
  return RealParse::kOk;
}

// An I4 field without its blanks: [+-] digits.
bool ParseFortranInt(std::string_view text, int& value) {
  if (!text.empty() && text.front() == '+') text.remove_prefix(1);
  if (text.empty() || !IsDigit(text.back())) return false;
  const char* end = text.data() + text.size();
  const auto result = std::from_chars(text.data(), end, value);
  return result.ec == std::errc() && result.ptr == end;
}

// The length of the valid UTF-8 sequence at s[i] (2..4 bytes, no overlong
// form, no surrogate, at most U+10FFFF), or 0.
std::size_t Utf8Sequence(std::string_view s, std::size_t i) {
  const auto b = [&](std::size_t k) { return static_cast<unsigned char>(s[k]); };
  const unsigned char lead = b(i);
  const std::size_t n = lead >= 0xc2 && lead <= 0xdf ? 2 : lead >= 0xe0 && lead <= 0xef ? 3
                        : lead >= 0xf0 && lead <= 0xf4 ? 4 : 0;
  if (n == 0 || i + n > s.size()) return 0;
  for (std::size_t k = 1; k < n; ++k)
    if ((b(i + k) & 0xc0) != 0x80) return 0;
  const unsigned char second = b(i + 1);
  if ((lead == 0xe0 && second < 0xa0) || (lead == 0xed && second > 0x9f) || (lead == 0xf0 && second < 0x90) ||
      (lead == 0xf4 && second > 0x8f))
    return 0;
  return n;
}

// The text found, quoted for a one-line message: control bytes (a tab, a
// NUL from a binary file) and bytes >= 0x80 that are not valid UTF-8 are
// shown as \t or \xNN, so the message is always printable UTF-8.
std::string Quoted(std::string_view s) {
  std::string out = "\"";
  for (std::size_t i = 0; i < s.size(); ++i) {
    const char c = s[i];
    const auto byte = static_cast<unsigned char>(c);
    if (byte >= 0x80) {
      if (const std::size_t n = Utf8Sequence(s, i); n > 0) {
        out.append(s.substr(i, n));
        i += n - 1;
        continue;
      }
    }
    if (c == '\t') {
      out += "\\t";
    } else if (byte < 0x20 || byte >= 0x7f) {
      const char* hex = "0123456789abcdef";
      out += "\\x";
      out += hex[byte >> 4];
      out += hex[byte & 0xf];
    } else {
      out += c;
    }
  }
  return out + "\"";
}

struct Card {
  int line = 0;      // 1-based line of the file
  std::string text;  // padded with blanks to 80 columns
};

// One field as read, kept for range checks that name it.
struct Field {
  double value = 0.0;
  std::string where;    // "file:line:cols"
  std::string subject;  // "card 2 field 3 (blade count B)"
  std::string text;     // the field's text, quoted
};

class DeckParser {
 public:
  // `text` outlives the parser: the lines are views into it.
  DeckParser(std::string_view text, const std::string& file_name) : file_(file_name) {
    lines_.reserve(static_cast<std::size_t>(std::count(text.begin(), text.end(), '\n')) + 1);
    std::size_t begin = 0;
    while (begin < text.size()) {
      std::size_t end = text.find('\n', begin);
      if (end == std::string_view::npos) end = text.size();
      std::string_view line = text.substr(begin, end - begin);
      if (!line.empty() && line.back() == '\r') line.remove_suffix(1);  // CRLF files
      lines_.push_back(line);
      begin = end + 1;
    }
  }

  DeckCards Parse();

 private:
  // Fatal errors end the parse; they are thrown together with the value
  // errors found so far, so the user sees everything at once.
  [[noreturn]] void Fail(const std::string& where, const std::string& subject,
                         const std::string& expected, const std::string& found) {
    errors_.Add(where, subject, expected, found);
    errors_.ThrowIfAny();
    std::abort();  // not reached: the list holds at least this error
  }

  std::string Where(int line) const { return file_ + ":" + std::to_string(line); }
  std::string Where(int line, int first_col, int last_col) const {
    return Where(line) + ":" + std::to_string(first_col) + "-" + std::to_string(last_col);
  }

  // The next card; `label` ("card 5") and `holds` say what it must be.
  Card NextCard(const std::string& label, const std::string& holds) {
    return NextCardDescribed(label, [&] { return holds; });
  }
  // The same with `holds()` (a std::string) built only for a message: the
  // observer cards are most of a large deck.
  template <typename Holds>
  Card NextCardDescribed(const std::string& label, const Holds& holds);
  // Columns first..last (1-based) must be blank.
  void RequireBlank(const Card& card, const std::string& label, int first_col, int last_col,
                    const std::string& why);

  // The F10.0 field number `field` of the card, in columns first_col..+9.
  Field ReadRealAt(const Card& card, const std::string& label, int field, int first_col,
                   const std::string& name);
  // Field `field` of an 8F10.0 card.
  Field ReadReal(const Card& card, const std::string& label, int field, const std::string& name) {
    return ReadRealAt(card, label, field, (field - 1) * kRealWidth + 1, name);
  }
  // Its value alone: the Field's texts are built only for a message.
  double ReadRealValue(const Card& card, const std::string& label, int field, const char* name);
  // Field `field` of a 20I4 card.
  Field ReadInt(const Card& card, const std::string& label, int field, const std::string& name);

  // `count` F10.0 values, starting on a new card, eight a card. `name(i)`
  // (0-based i) names value i for messages; `holds` describes the list.
  template <typename Name>
  std::vector<Field> ReadList(const std::string& label, const std::string& holds, int count,
                              Name name);
  template <typename Name>
  std::vector<double> ReadValues(const std::string& label, const std::string& holds, int count,
                                 Name name) {
    std::vector<double> values;
    for (const Field& f : ReadList(label, holds, count, name)) values.push_back(f.value);
    return values;
  }

  // Harmonic lists of one quantity (IND = 2): cosines k = 0..K on card
  // `label`a, sines k = 1..K on card `label`b (none when K = 0).
  void ReadHarmonics(const std::string& cos_label, const std::string& sin_label,
                     const std::string& what, int K, std::vector<double>& cos_values,
                     std::vector<double>& sin_values);

  DeckRotorCards ReadRotor(int h, int H);

  std::string file_;
  std::vector<std::string_view> lines_;
  std::size_t next_ = 0;  // index into lines_ of the next card
  ErrorList errors_;      // value errors that do not stop the parse
};

template <typename Holds>
Card DeckParser::NextCardDescribed(const std::string& label, const Holds& holds) {
  const int line = static_cast<int>(next_) + 1;
  if (next_ >= lines_.size())
    Fail(Where(line), label + " (" + holds() + ")", "a card", "end of file");
  Card card{line, std::string(lines_[next_++])};
  if (static_cast<int>(card.text.size()) > kCardColumns) {
    const std::string beyond = TrimRight(std::string_view(card.text).substr(kCardColumns));
    if (!beyond.empty())
      Fail(Where(line, kCardColumns + 1, static_cast<int>(card.text.size())), label,
           "at most 80 columns", Quoted(beyond));
    card.text.resize(kCardColumns);
  }
  card.text.resize(kCardColumns, ' ');
  return card;
}

void DeckParser::RequireBlank(const Card& card, const std::string& label, int first_col,
                              int last_col, const std::string& why) {
  const auto columns = Trim(std::string_view(card.text).substr(first_col - 1, last_col - first_col + 1));
  if (!columns.empty())
    Fail(Where(card.line, first_col, last_col), label, "blank columns (" + why + ")",
         Quoted(columns));
}

Field DeckParser::ReadRealAt(const Card& card, const std::string& label, int field,
                             int first_col, const std::string& name) {
  const auto text = Trim(std::string_view(card.text).substr(first_col - 1, kRealWidth));
  Field f{0.0, Where(card.line, first_col, first_col + kRealWidth - 1),
          label + " field " + std::to_string(field) + " (" + name + ")", Quoted(text)};
  if (text.empty()) return f;  // a blank field is zero
  switch (ParseFortranReal(text, f.value)) {
    case RealParse::kOk:
      return f;
    case RealParse::kOutOfRange:
      Fail(f.where, f.subject, "a number within double range", f.text);
    case RealParse::kNotANumber:
      break;
  }
  Fail(f.where, f.subject, "a number (F10.0, e.g. 12., -0.5, 1.5E+02)", f.text);
}

double DeckParser::ReadRealValue(const Card& card, const std::string& label, int field, const char* name) {
  const int first_col = (field - 1) * kRealWidth + 1;
  const auto text = Trim(std::string_view(card.text).substr(first_col - 1, kRealWidth));
  double value = 0.0;
  if (text.empty() || ParseFortranReal(text, value) == RealParse::kOk) return value;  // blank: zero
  return ReadRealAt(card, label, field, first_col, name).value;  // throws the message
}

Field DeckParser::ReadInt(const Card& card, const std::string& label, int field,
                          const std::string& name) {
  const int first_col = (field - 1) * kIntWidth + 1;
  const auto text = Trim(std::string_view(card.text).substr(first_col - 1, kIntWidth));
  Field f{0.0, Where(card.line, first_col, first_col + kIntWidth - 1),
          label + " field " + std::to_string(field) + " (" + name + ")", Quoted(text)};
  if (text.empty()) return f;  // a blank field is zero
  int value = 0;
  if (!ParseFortranInt(text, value))
    Fail(f.where, f.subject, "an integer (I4, no decimal point)", f.text);
  f.value = value;
  return f;
}

template <typename Name>
std::vector<Field> DeckParser::ReadList(const std::string& label, const std::string& holds,
                                        int count, Name name) {
  std::vector<Field> values;
  values.reserve(count);
  while (static_cast<int>(values.size()) < count) {
    const int first = static_cast<int>(values.size());
    const int on_card = std::min(kRealsPerCard, count - first);
    const std::string range = count <= kRealsPerCard
                                  ? ""
                                  : ", values " + std::to_string(first + 1) + "-" +
                                        std::to_string(first + on_card) + " of " +
                                        std::to_string(count);
    const Card card = NextCard(label, holds + range);
    for (int f = 1; f <= on_card; ++f) values.push_back(ReadReal(card, label, f, name(first + f - 1)));
    // A value after the list's end is a wrong count or a misplaced card.
    for (int f = on_card + 1; f <= kRealsPerCard; ++f) {
      const int first_col = (f - 1) * kRealWidth + 1, last_col = f * kRealWidth;
      const auto text = Trim(std::string_view(card.text).substr(first_col - 1, kRealWidth));
      if (!text.empty())
        Fail(Where(card.line, first_col, last_col), label + " field " + std::to_string(f),
             "a blank field after the " + std::to_string(count) + " value(s) of " + holds,
             Quoted(text));
    }
  }
  return values;
}

void DeckParser::ReadHarmonics(const std::string& cos_label, const std::string& sin_label,
                               const std::string& what, int K, std::vector<double>& cos_values,
                               std::vector<double>& sin_values) {
  cos_values = ReadValues(cos_label, what + " cosines k = 0.." + std::to_string(K), K + 1,
                        [&](int i) { return what + " cosine a_" + std::to_string(i); });
  // Table II: when K = 0 there are no sine components and no sine card.
  sin_values = ReadValues(sin_label, what + " sines k = 1.." + std::to_string(K), K,
                        [&](int i) { return what + " sine b_" + std::to_string(i + 1); });
}

DeckRotorCards DeckParser::ReadRotor(int h, int H) {
  DeckRotorCards rotor;
  const std::string of_rotor = H > 1 ? " of rotor " + std::to_string(h) : "";

  const std::string card2 = "card 2";
  const Card c2 = NextCard(card2, "rotor " + std::to_string(h) + " of " + std::to_string(H) +
                                      ": rpm R B e_f e_l psi0");
  rotor.line = c2.line;
  const Field rpm = ReadReal(c2, card2, 1, "rotor speed rpm");
  const Field radius = ReadReal(c2, card2, 2, "rotor radius R");
  const Field blades = ReadReal(c2, card2, 3, "blade count B");
  rotor.rpm = rpm.value;
  rotor.radius_ft = radius.value;
  rotor.blades = blades.value;
  rotor.flap_hinge_ft = ReadReal(c2, card2, 4, "flap hinge offset e_f").value;
  rotor.lag_hinge_ft = ReadReal(c2, card2, 5, "lag hinge offset e_l").value;
  rotor.psi0_rad = ReadReal(c2, card2, 6, "reference azimuth psi0").value;
  RequireBlank(c2, card2, 61, 80, "card 2 has six fields");
  if (!(rotor.rpm > 0)) errors_.Add(rpm.where, rpm.subject, "rpm > 0", rpm.text);
  if (!(rotor.radius_ft > 0)) errors_.Add(radius.where, radius.subject, "R > 0 ft", radius.text);
  // The upper bound keeps the count an int; no rotor comes near it.
  if (!(rotor.blades >= 1 && rotor.blades <= 1000 && rotor.blades == std::floor(rotor.blades)))
    errors_.Add(blades.where, blades.subject, "a positive whole number", blades.text);

  const std::string card3 = "card 3";
  const Card c3 = NextCard(card3, "M N IND KSF KSX K1 K2" + of_rotor);
  const char* names[] = {"azimuth stations M",         "radial stations N",
                         "input format indicator IND", "force harmonics KSF",
                         "displacement harmonics KSX", "flap harmonics K1",
                         "lag harmonics K2"};
  Field counts[7];
  for (int i = 0; i < 7; ++i) counts[i] = ReadInt(c3, card3, i + 1, names[i]);
  RequireBlank(c3, card3, 29, 80, "card 3 has seven fields");
  const auto count = [&](int i) { return static_cast<int>(counts[i].value); };
  rotor.M = count(0);
  rotor.N = count(1);
  rotor.IND = count(2);
  rotor.KSF = count(3);
  rotor.KSX = count(4);
  rotor.K1 = count(5);
  rotor.K2 = count(6);
  rotor.card3_where = counts[0].where;
  // These counts say how many cards follow, so a bad one ends the parse.
  if (rotor.M < 1) Fail(counts[0].where, counts[0].subject, "M >= 1", counts[0].text);
  if (rotor.N < 1) Fail(counts[1].where, counts[1].subject, "N >= 1", counts[1].text);
  if (rotor.IND != 1 && rotor.IND != 2)
    Fail(counts[2].where, counts[2].subject, "1 (time histories) or 2 (harmonics)",
         counts[2].text);
  for (int i = 3; i < 7; ++i)
    if (count(i) < 0) Fail(counts[i].where, counts[i].subject, ">= 0", counts[i].text);

  for (const Field& x : ReadList("card 4", "radial stations r/R" + of_rotor, rotor.N, [](int i) {
         return "radial station r/R(" + std::to_string(i + 1) + ")";
       })) {
    if (!(x.value > 0 && x.value <= 1)) errors_.Add(x.where, x.subject, "0 < r/R <= 1", x.text);
    rotor.r_over_R.push_back(x.value);
  }

  const std::string card5 = "card 5";
  const Card c5 = NextCard(card5, "X_H Y_H Z_H theta0 phi0 Xdot_H Ydot_H Zdot_H" + of_rotor);
  rotor.hub_ft[0] = ReadReal(c5, card5, 1, "hub position X_H").value;
  rotor.hub_ft[1] = ReadReal(c5, card5, 2, "hub position Y_H").value;
  rotor.hub_ft[2] = ReadReal(c5, card5, 3, "hub position Z_H").value;
  rotor.theta0_rad = ReadReal(c5, card5, 4, "shaft pitch theta0").value;
  rotor.phi0_rad = ReadReal(c5, card5, 5, "shaft roll phi0").value;
  rotor.hub_velocity_ft_s[0] = ReadReal(c5, card5, 6, "hub velocity Xdot_H").value;
  rotor.hub_velocity_ft_s[1] = ReadReal(c5, card5, 7, "hub velocity Ydot_H").value;
  rotor.hub_velocity_ft_s[2] = ReadReal(c5, card5, 8, "hub velocity Zdot_H").value;

  const std::string card6 = "card 6";
  const Card c6 = NextCard(card6, "thetadot phidot" + of_rotor);
  rotor.theta_dot_rad_s = ReadReal(c6, card6, 1, "pitch rate thetadot").value;
  rotor.phi_dot_rad_s = ReadReal(c6, card6, 2, "roll rate phidot").value;
  RequireBlank(c6, card6, 21, 80, "card 6 has two fields");

  rotor.stations.resize(rotor.N);
  const auto station_of = [&](int n) {
    return "station " + std::to_string(n + 1) + " of " + std::to_string(rotor.N) + ": ";
  };
  if (rotor.IND == 1) {
    // Time histories: M values each, at m = 1..M (psi = (m-1) 2 pi / M).
    const auto samples = [&](const std::string& label, const std::string& what) {
      return ReadValues(label, what + " at m = 1.." + std::to_string(rotor.M) + of_rotor, rotor.M,
                      [&](int m) { return what + "(" + std::to_string(m + 1) + ")"; });
    };
    rotor.flap_deg_samples = samples("card 7", "flap angle beta");
    rotor.lag_deg_samples = samples("card 8", "lag angle zeta");
    for (int n = 0; n < rotor.N; ++n) {
      rotor.stations[n].etaN_ft_samples = samples("card 9", station_of(n) + "eta_N");
      rotor.stations[n].etaT_ft_samples = samples("card 10", station_of(n) + "eta_T");
    }
    for (int n = 0; n < rotor.N; ++n) {
      rotor.stations[n].FN_lb_samples = samples("card 11", station_of(n) + "F_N");
      rotor.stations[n].FT_lb_samples = samples("card 12", station_of(n) + "F_T");
    }
  } else {
    ReadHarmonics("card 7a", "card 7b", "flap beta", rotor.K1, rotor.flap_deg_cos,
                  rotor.flap_deg_sin);
    ReadHarmonics("card 8a", "card 8b", "lag zeta", rotor.K2, rotor.lag_deg_cos,
                  rotor.lag_deg_sin);
    for (int n = 0; n < rotor.N; ++n) {
      auto& s = rotor.stations[n];
      ReadHarmonics("card 9a", "card 9b", station_of(n) + "eta_N", rotor.KSX, s.etaN_ft_cos,
                    s.etaN_ft_sin);
      ReadHarmonics("card 9c", "card 9d", station_of(n) + "eta_T", rotor.KSX, s.etaT_ft_cos,
                    s.etaT_ft_sin);
    }
    for (int n = 0; n < rotor.N; ++n) {
      auto& s = rotor.stations[n];
      ReadHarmonics("card 10a", "card 10b", station_of(n) + "F_N", rotor.KSF, s.FN_lb_cos,
                    s.FN_lb_sin);
      ReadHarmonics("card 10c", "card 10d", station_of(n) + "F_T", rotor.KSF, s.FT_lb_cos,
                    s.FT_lb_sin);
    }
  }
  return rotor;
}

DeckCards DeckParser::Parse() {
  DeckCards cards;
  cards.file_name = file_;
  const char* title_labels[] = {"title card i", "title card ii", "title card iii"};
  for (int i = 0; i < 3; ++i)
    cards.title[i] = TrimRight(NextCard(title_labels[i], "free text").text);

  const std::string card1 = "card 1";
  const Card c1 = NextCard(card1, "H J c rho");
  const Field H = ReadInt(c1, card1, 1, "number of rotors H");
  const Field J = ReadInt(c1, card1, 2, "number of observers J");
  RequireBlank(c1, card1, 9, 10, "FORMAT(2I4,2X,2F10.0) skips them");
  const Field c = ReadRealAt(c1, card1, 3, 11, "speed of sound c");
  const Field rho = ReadRealAt(c1, card1, 4, 21, "air density rho");
  RequireBlank(c1, card1, 31, 80, "card 1 has four fields");
  cards.H = static_cast<int>(H.value);
  cards.J = static_cast<int>(J.value);
  cards.c_ft_s = c.value;
  cards.rho_slug_ft3 = rho.value;
  if (cards.H < 1) Fail(H.where, H.subject, "H >= 1", H.text);
  if (cards.J < 1) Fail(J.where, J.subject, "J >= 1", J.text);
  if (!(cards.c_ft_s > 0)) errors_.Add(c.where, c.subject, "c > 0 ft/s", c.text);
  if (!(cards.rho_slug_ft3 >= 0)) errors_.Add(rho.where, rho.subject, "rho >= 0 slug/ft^3", rho.text);

  for (int h = 1; h <= cards.H; ++h) cards.rotors.push_back(ReadRotor(h, cards.H));

  const std::string card11 = "card 11";
  cards.observers.reserve(static_cast<std::size_t>(cards.J));
  for (int j = 1; j <= cards.J; ++j) {
    const Card card = NextCardDescribed(card11, [&] {
      return "observer " + std::to_string(j) + " of " + std::to_string(cards.J) + ": X0 Y0 Z0";
    });
    DeckCards::ObserverCard observer;
    observer.line = card.line;
    observer.x_ft = ReadRealValue(card, card11, 1, "observer X0");
    observer.y_ft = ReadRealValue(card, card11, 2, "observer Y0");
    observer.z_ft = ReadRealValue(card, card11, 3, "observer Z0");
    RequireBlank(card, card11, 31, 80, "an observer card has three fields");
    cards.observers.push_back(observer);
  }

  // Blank lines at the end are harmless; anything else is a card too many
  // (most often J smaller than the number of observer cards).
  for (; next_ < lines_.size(); ++next_) {
    const std::string rest = TrimRight(lines_[next_]);
    if (!rest.empty())
      Fail(Where(static_cast<int>(next_) + 1), "card after the last observer",
           "end of file (J = " + std::to_string(cards.J) + " observer cards)",
           Quoted(Trim(rest)));
  }
  errors_.ThrowIfAny();
  return cards;
}

}  // namespace

DeckCards ParseDeck(const std::string& text, const std::string& file_name) {
  DeckCards cards = DeckParser(text, file_name).Parse();
  cards.text = text;
  return cards;
}

Case ToCase(const DeckCards& cards) {
  // The deck is in the report's units (Table II); every conversion to SI
  // happens in this function, by the shared factors of legacy_units.hpp.
  const InputUnits deck = InputUnits::Imperial();
  Case rotor_case;
  rotor_case.source_name = cards.file_name;
  rotor_case.source_text = cards.text;
  rotor_case.source_format = "heron1-deck";
  for (const auto& line : cards.title) {
    if (!rotor_case.title.empty() || !line.empty()) rotor_case.title += line + "\n";
  }
  while (!rotor_case.title.empty() && rotor_case.title.back() == '\n') rotor_case.title.pop_back();

  rotor_case.c0 = deck.Speed(cards.c_ft_s);  // read in ft/s, converted to m/s here
  rotor_case.rho0 = deck.Density(cards.rho_slug_ft3);  // read in slug/ft^3, converted to kg/m^3 here

  for (const DeckRotorCards& in : cards.rotors) {
    Rotor rotor;
    rotor.origin = cards.file_name + ":" + std::to_string(in.line);
    rotor.omega = RadPerSecFromRpm(in.rpm);  // read in rpm, converted to rad/s here
    rotor.radius = deck.Length(in.radius_ft);  // read in ft, converted to m here
    rotor.num_blades = static_cast<int>(in.blades);  // ParseDeck checked it is whole
    rotor.flap_hinge = deck.Length(in.flap_hinge_ft);  // read in ft, converted to m here
    rotor.lag_hinge = deck.Length(in.lag_hinge_ft);    // read in ft, converted to m here
    rotor.psi0 = in.psi0_rad;                           // read in rad
    rotor.form = in.IND == 1 ? InputForm::kTimeHistory : InputForm::kHarmonics;
    rotor.heron1 = {in.M, in.KSF, in.KSX, in.K1, in.K2, in.card3_where};
    for (int i = 0; i < 3; ++i) {
      rotor.hub_position[i] = deck.Length(in.hub_ft[i]);  // read in ft, converted to m here
      rotor.hub_velocity[i] = deck.Speed(in.hub_velocity_ft_s[i]);  // read in ft/s, converted to m/s here
    }
    rotor.theta0 = in.theta0_rad;          // read in rad
    rotor.phi0 = in.phi0_rad;              // read in rad
    rotor.theta_dot = in.theta_dot_rad_s;  // read in rad/s
    rotor.phi_dot = in.phi_dot_rad_s;      // read in rad/s

    // IND = 1: the interpolant of the M samples; IND = 2: the harmonics as read.
    const bool sampled = rotor.form == InputForm::kTimeHistory;
    const auto series = [&](const std::vector<double>& samples, const std::vector<double>& cos,
                            const std::vector<double>& sin, double factor) {
      return sampled ? SeriesFromSamples(samples, factor) : SeriesFromHarmonics(cos, sin, factor);
    };
    // Flap and lag read in deg, converted to rad here.
    rotor.beta = series(in.flap_deg_samples, in.flap_deg_cos, in.flap_deg_sin, kRadPerDeg);
    rotor.zeta = series(in.lag_deg_samples, in.lag_deg_cos, in.lag_deg_sin, kRadPerDeg);
    for (std::size_t n = 0; n < in.stations.size(); ++n) {
      const auto& s = in.stations[n];
      BladeStation station;
      station.r_over_R = in.r_over_R[n];
      // Elastic displacements read in ft, converted to m here.
      station.eta_N = series(s.etaN_ft_samples, s.etaN_ft_cos, s.etaN_ft_sin, deck.metre_per_length);
      station.eta_T = series(s.etaT_ft_samples, s.etaT_ft_cos, s.etaT_ft_sin, deck.metre_per_length);
      // Loads read in lb, converted to N here.
      station.F_N = series(s.FN_lb_samples, s.FN_lb_cos, s.FN_lb_sin, deck.newton_per_force);
      station.F_T = series(s.FT_lb_samples, s.FT_lb_cos, s.FT_lb_sin, deck.newton_per_force);
      rotor.stations.push_back(std::move(station));
    }
    rotor_case.rotors.push_back(std::move(rotor));
  }

  rotor_case.observers.reserve(cards.observers.size());
  for (const auto& in : cards.observers) {
    Observer observer;
    observer.origin = cards.file_name + ":" + std::to_string(in.line);
    // Read in ft, converted to m here.
    observer.position = {deck.Length(in.x_ft), deck.Length(in.y_ft), deck.Length(in.z_ft)};
    rotor_case.observers.push_back(std::move(observer));
  }

  rotor_case.warnings = PlausibilityWarnings(rotor_case, true);  // a deck is in ft, ft/s
  ValidateWithWarnings(rotor_case);
  return rotor_case;
}

std::string ReadInputFile(const std::string& path) {
  std::FILE* f = std::fopen(path.c_str(), "rb");
  if (f == nullptr) throw InputError(path + ": cannot open: " + std::strerror(errno));
  const std::unique_ptr<std::FILE, int (*)(std::FILE*)> closer(f, std::fclose);
  // A regular file is read in one piece into a text of its size, then to
  // its end in pieces (all of a pipe's or a device's text).
  std::string text;
  struct stat st {};
  if (fstat(fileno(f), &st) == 0 && S_ISREG(st.st_mode)) text.resize(static_cast<std::size_t>(st.st_size));
  text.resize(std::fread(text.data(), 1, text.size(), f));
  char piece[1 << 16];
  for (std::size_t got; (got = std::fread(piece, 1, sizeof piece, f)) > 0;) text.append(piece, got);
  if (std::ferror(f)) throw InputError(path + ": cannot read: " + std::strerror(errno));
  return text;
}

Case ReadDeck(const std::string& path) {
  return ToCase(ParseDeck(ReadInputFile(path), path));
}

}  // namespace heron
