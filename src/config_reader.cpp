// The TOML case (configs/TOML-FORMAT.md): the deck's content with named keys
// and explicit units. Every key is read with its name, its unit and its
// range; unknown keys are errors, so that a typo cannot silently drop a
// value. Errors are collected and thrown together, each as
// "file:line:column: key.path: expected ..., found ...".
//
// Values are converted to SI by the same helpers as the deck
// (legacy_units.hpp): a TOML case in imperial units gives exactly the numbers
// of the equivalent deck.

#include "heron/config_reader.hpp"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <optional>
#include <string_view>

#include <toml++/toml.h>

#include "heron/deck_reader.hpp"
#include "heron/error.hpp"
#include "heron/georeference.hpp"
#include "heron/units.hpp"
#include "heron/legacy_units.hpp"

namespace heron {

namespace {

std::string Number(double value) { return FormatNumber(value); }

// "a string \"abc\"", "an integer 4", "a table", ... for "found".
std::string Describe(const toml::node& node) {
  if (auto s = node.as_string()) return "a string \"" + s->get() + "\"";
  if (auto i = node.as_integer()) return "an integer " + std::to_string(i->get());
  if (auto f = node.as_floating_point()) return "a float " + Number(f->get());
  if (auto b = node.as_boolean()) return std::string("a boolean ") + (b->get() ? "true" : "false");
  if (node.is_array()) return "an array";
  if (node.is_table()) return "a table";
  return "a date/time";
}

std::string Join(std::initializer_list<std::string_view> names) {
  std::string out;
  for (auto name : names) {
    if (!out.empty()) out += ", ";
    out += name;
  }
  return out;
}

// A series table ({cos, sin} or {samples}) as written, before conversion.
struct RawSeries {
  std::string path;   // "rotor[0].flap"
  std::string where;  // "file:line:col"
  bool given = false;
  bool sampled = false;
  std::vector<double> cos, sin, samples;
  int NumHarmonics() const { return static_cast<int>(cos.size()) - 1; }
};

class ConfigParser {
 public:
  explicit ConfigParser(const std::string& file_name) : file_(file_name) {}
  RotorCase Parse(const std::string& text);

 private:
  std::string Where(const toml::source_region& region) const {
    if (region.begin.line == 0) return file_;
    return file_ + ":" + std::to_string(region.begin.line) + ":" +
           std::to_string(region.begin.column);
  }
  std::string Where(const toml::node& node) const { return Where(node.source()); }
  // Where a key missing from `table` (at `path`) should be: the table's
  // header, or just the file for the top level (which has no header).
  std::string MissingWhere(const toml::table& table, const std::string& path) const {
    return path.empty() ? file_ : Where(table);
  }

  // Unknown keys of `table` (at `path`, "" for the top level) are errors.
  void CheckKeys(const toml::table& table, const std::string& path,
                 std::initializer_list<std::string_view> allowed);

  // table[key] as a finite number (integers accepted), or nullopt (an error
  // is added if required, or if present with another type).
  std::optional<double> ReadNumber(const toml::table& table, const std::string& path,
                                   std::string_view key, bool required, const std::string& unit);
  std::optional<std::int64_t> ReadInteger(const toml::table& table, const std::string& path,
                                          std::string_view key, bool required,
                                          std::int64_t minimum);
  std::optional<std::string> ReadString(const toml::table& table, const std::string& path,
                                        std::string_view key, bool required);
  // A non-empty array of finite numbers.
  std::optional<std::vector<double>> ReadNumbers(const toml::node& node, const std::string& path,
                                                 std::size_t required_size = 0);
  std::optional<Vec3> ReadVec3(const toml::table& table, const std::string& path,
                               std::string_view key, bool required, const std::string& unit);
  // An angle or angular rate `key` in degrees or `key`_rad in radians, in rad.
  double ReadAngle(const toml::table& table, const std::string& path, const std::string& key,
                   const std::string& unit_deg);
  const toml::table* ReadTable(const toml::table& table, const std::string& path,
                               std::string_view key, bool required);
  RawSeries ReadSeries(const toml::table& table, const std::string& path, std::string_view key);

  void RequireRange(bool ok, const toml::table& table, std::string_view key,
                    const std::string& path, const std::string& expected, double value) {
    if (!ok)
      errors_.Add(Where(*table.get(key)), path + "." + std::string(key), expected, Number(value));
  }

  Rotor ReadRotor(const toml::table& table, int index);
  void ReadObserverSet(const toml::table& table, int index, RotorCase& rotor_case);
  void ReadGrid(const toml::table& table, const std::string& path, const RotorCase& rotor_case,
                ObserverSet& set);
  void ReadSphere(const toml::table& table, const std::string& path, const RotorCase& rotor_case,
                  bool hemisphere, ObserverSet& set);
  void ReadPointsFile(const toml::table& table, const std::string& path, ObserverSet& set);
  // An axis [min, max] with spacing or count, in m.
  std::optional<std::vector<double>> ReadAxis(const toml::table& table, const std::string& path,
                                              std::string_view key, int axis, double offset,
                                              const std::string& unit);
  void ReadGeoreference(const toml::table& table, RotorCase& rotor_case);

  std::string file_;
  InputUnits units_;
  ErrorList errors_;
};

std::string KeyPath(const std::string& path, std::string_view key) {
  return path.empty() ? std::string(key) : path + "." + std::string(key);
}

void ConfigParser::CheckKeys(const toml::table& table, const std::string& path,
                             std::initializer_list<std::string_view> allowed) {
  for (auto&& [key, node] : table) {
    if (std::find(allowed.begin(), allowed.end(), key.str()) != allowed.end()) continue;
    std::string message = Where(key.source()) + ": " + KeyPath(path, key.str()) +
                          ": unknown key; expected one of " + Join(allowed);
    // TOML puts every key after a [table] header into that table.
    if (!path.empty() && (key.str() == "observers" || key.str() == "units" || key.str() == "title"))
      message += " (top-level keys must come before the first [table] header)";
    errors_.AddMessage(message);
  }
}

std::optional<double> ConfigParser::ReadNumber(const toml::table& table, const std::string& path,
                                               std::string_view key, bool required,
                                               const std::string& unit) {
  const toml::node* node = table.get(key);
  const std::string key_path = KeyPath(path, key);
  const std::string expected = "a number" + (unit.empty() ? "" : " (" + unit + ")");
  if (!node) {
    if (required) errors_.Add(MissingWhere(table, path), key_path, expected, "no such key");
    return std::nullopt;
  }
  double value = 0.0;
  if (auto i = node->as_integer()) {
    value = static_cast<double>(i->get());
  } else if (auto f = node->as_floating_point()) {
    value = f->get();
  } else {
    errors_.Add(Where(*node), key_path, expected, Describe(*node));
    return std::nullopt;
  }
  if (!std::isfinite(value)) {
    errors_.Add(Where(*node), key_path, "a finite number", Number(value));
    return std::nullopt;
  }
  return value;
}

std::optional<std::int64_t> ConfigParser::ReadInteger(const toml::table& table,
                                                      const std::string& path,
                                                      std::string_view key, bool required,
                                                      std::int64_t minimum) {
  const toml::node* node = table.get(key);
  const std::string key_path = KeyPath(path, key);
  const std::string expected = "an integer >= " + std::to_string(minimum);
  if (!node) {
    if (required) errors_.Add(MissingWhere(table, path), key_path, expected, "no such key");
    return std::nullopt;
  }
  const auto i = node->as_integer();
  // The bound keeps counts within int; no rotor comes near it.
  if (!i || i->get() < minimum || i->get() > 100000) {
    errors_.Add(Where(*node), key_path, expected, Describe(*node));
    return std::nullopt;
  }
  return i->get();
}

std::optional<std::string> ConfigParser::ReadString(const toml::table& table,
                                                    const std::string& path,
                                                    std::string_view key, bool required) {
  const toml::node* node = table.get(key);
  if (!node) {
    if (required) errors_.Add(MissingWhere(table, path), KeyPath(path, key), "a string", "no such key");
    return std::nullopt;
  }
  if (auto s = node->as_string()) return s->get();
  errors_.Add(Where(*node), KeyPath(path, key), "a string", Describe(*node));
  return std::nullopt;
}

std::optional<std::vector<double>> ConfigParser::ReadNumbers(const toml::node& node,
                                                             const std::string& path,
                                                             std::size_t required_size) {
  const std::string expected =
      required_size ? "an array of " + std::to_string(required_size) + " numbers"
                    : "a non-empty array of numbers";
  const toml::array* array = node.as_array();
  if (!array || array->empty() || (required_size && array->size() != required_size)) {
    errors_.Add(Where(node), path, expected,
                array ? "an array of " + std::to_string(array->size()) + " element(s)"
                      : Describe(node));
    return std::nullopt;
  }
  std::vector<double> values;
  bool ok = true;
  for (std::size_t i = 0; i < array->size(); ++i) {
    const toml::node& element = *array->get(i);
    const std::string element_path = path + "[" + std::to_string(i) + "]";
    if (auto n = element.as_integer()) {
      values.push_back(static_cast<double>(n->get()));
    } else if (auto f = element.as_floating_point()) {
      values.push_back(f->get());
      if (!std::isfinite(f->get())) {
        errors_.Add(Where(element), element_path, "a finite number", Number(f->get()));
        ok = false;
      }
    } else {
      errors_.Add(Where(element), element_path, "a number", Describe(element));
      ok = false;
    }
  }
  if (!ok) return std::nullopt;
  return values;
}

std::optional<Vec3> ConfigParser::ReadVec3(const toml::table& table, const std::string& path,
                                           std::string_view key, bool required,
                                           const std::string& unit) {
  const toml::node* node = table.get(key);
  if (!node) {
    if (required)
      errors_.Add(MissingWhere(table, path), KeyPath(path, key),
                  "an array of 3 numbers (" + unit + ")",
                  "no such key");
    return std::nullopt;
  }
  const auto values = ReadNumbers(*node, KeyPath(path, key), 3);
  if (!values) return std::nullopt;
  return Vec3{(*values)[0], (*values)[1], (*values)[2]};
}

double ConfigParser::ReadAngle(const toml::table& table, const std::string& path,
                               const std::string& key, const std::string& unit_deg) {
  const std::string key_rad = key + "_rad";
  if (table.contains(key) && table.contains(key_rad)) {
    errors_.Add(Where(*table.get(key_rad)), KeyPath(path, key_rad),
                "either " + key + " (" + unit_deg + ") or " + key_rad + ", not both",
                "both");
    return 0.0;
  }
  if (const auto rad = ReadNumber(table, path, key_rad, false, "")) return *rad;
  if (const auto deg = ReadNumber(table, path, key, false, unit_deg)) return RadFromDeg(*deg);
  return 0.0;
}

const toml::table* ConfigParser::ReadTable(const toml::table& table, const std::string& path,
                                           std::string_view key, bool required) {
  const toml::node* node = table.get(key);
  if (!node) {
    if (required) errors_.Add(MissingWhere(table, path), KeyPath(path, key), "a table", "no such key");
    return nullptr;
  }
  if (!node->is_table()) {
    errors_.Add(Where(*node), KeyPath(path, key), "a table", Describe(*node));
    return nullptr;
  }
  return node->as_table();
}

RawSeries ConfigParser::ReadSeries(const toml::table& table, const std::string& path,
                                   std::string_view key) {
  RawSeries series;
  series.path = KeyPath(path, key);
  const toml::table* t = ReadTable(table, path, key, false);
  if (!t) return series;
  series.where = Where(*t);
  CheckKeys(*t, series.path, {"cos", "sin", "samples"});
  const toml::node* cos = t->get("cos");
  const toml::node* sin = t->get("sin");
  const toml::node* samples = t->get("samples");
  if (samples) {
    if (cos || sin) {
      errors_.Add(series.where, series.path, "either cos (and sin) or samples", "both");
      return series;
    }
    if (auto values = ReadNumbers(*samples, series.path + ".samples")) {
      series.given = series.sampled = true;
      series.samples = std::move(*values);
      series.where = Where(*samples);
    }
    return series;
  }
  if (!cos) {
    errors_.Add(series.where, series.path + ".cos", "an array of cosines a_0..a_K (or samples)",
                "no such key");
    return series;
  }
  auto cos_values = ReadNumbers(*cos, series.path + ".cos");
  std::optional<std::vector<double>> sin_values = std::vector<double>{};
  if (sin) sin_values = ReadNumbers(*sin, series.path + ".sin");
  if (!cos_values || !sin_values) return series;
  if (sin_values->size() + 1 > cos_values->size()) {
    errors_.Add(Where(*sin), series.path + ".sin",
                "at most " + std::to_string(cos_values->size() - 1) +
                    " sines b_1..b_K (K + 1 = " + std::to_string(cos_values->size()) +
                    " cosines given)",
                std::to_string(sin_values->size()) + " values");
    return series;
  }
  series.given = true;
  series.cos = std::move(*cos_values);
  series.sin = std::move(*sin_values);
  return series;
}

Rotor ConfigParser::ReadRotor(const toml::table& t, int index) {
  const std::string path = "rotor[" + std::to_string(index) + "]";
  CheckKeys(t, path,
            {"name", "rpm", "radius", "blades", "flap_hinge_offset", "lag_hinge_offset",
             "azimuth_reference", "azimuth_reference_rad", "hub_position", "hub_velocity",
             "shaft_pitch", "shaft_pitch_rad", "shaft_roll", "shaft_roll_rad", "pitch_rate",
             "pitch_rate_rad", "roll_rate", "roll_rate_rad", "heron1", "flap", "lag", "station"});
  Rotor rotor;
  const auto name = ReadString(t, path, "name", false);
  rotor.origin = file_ + ":" + std::to_string(t.source().begin.line) + ": " + path +
                 (name ? " \"" + *name + "\"" : "");

  if (const auto rpm = ReadNumber(t, path, "rpm", true, "rev/min")) {
    RequireRange(*rpm > 0, t, "rpm", path, "rpm > 0", *rpm);
    rotor.omega = RadPerSecFromRpm(*rpm);  // read in rpm, converted to rad/s here
  }
  const std::string length_unit = units_.metre_per_length == 1.0 ? "m" : "ft";
  if (const auto radius = ReadNumber(t, path, "radius", true, length_unit)) {
    RequireRange(*radius > 0, t, "radius", path, "radius > 0", *radius);
    rotor.radius = units_.Length(*radius);  // converted to m here
  }
  if (const auto blades = ReadInteger(t, path, "blades", true, 1))
    rotor.num_blades = static_cast<int>(*blades);
  if (const auto e_f = ReadNumber(t, path, "flap_hinge_offset", false, length_unit)) {
    RequireRange(*e_f >= 0, t, "flap_hinge_offset", path, "flap_hinge_offset >= 0", *e_f);
    rotor.flap_hinge = units_.Length(*e_f);  // converted to m here
  }
  if (const auto e_l = ReadNumber(t, path, "lag_hinge_offset", false, length_unit)) {
    RequireRange(*e_l >= 0, t, "lag_hinge_offset", path, "lag_hinge_offset >= 0", *e_l);
    rotor.lag_hinge = units_.Length(*e_l);  // converted to m here
  }
  rotor.psi0 = ReadAngle(t, path, "azimuth_reference", "deg");  // converted to rad there
  if (const auto hub = ReadVec3(t, path, "hub_position", true, length_unit))
    for (int i = 0; i < 3; ++i) rotor.hub_position[i] = units_.Length((*hub)[i]);  // to m here
  if (const auto v = ReadVec3(t, path, "hub_velocity", false, length_unit + "/s"))
    for (int i = 0; i < 3; ++i) rotor.hub_velocity[i] = units_.Speed((*v)[i]);  // to m/s here
  rotor.theta0 = ReadAngle(t, path, "shaft_pitch", "deg");     // converted to rad there
  rotor.phi0 = ReadAngle(t, path, "shaft_roll", "deg");        // converted to rad there
  rotor.theta_dot = ReadAngle(t, path, "pitch_rate", "deg/s");  // converted to rad/s there
  rotor.phi_dot = ReadAngle(t, path, "roll_rate", "deg/s");     // converted to rad/s there

  // The blade data, as written; converted below once the form is known.
  const RawSeries flap = ReadSeries(t, path, "flap");
  const RawSeries lag = ReadSeries(t, path, "lag");
  struct RawStation {
    std::optional<double> r_over_R;
    RawSeries F_N, F_T, eta_N, eta_T;
  };
  std::vector<RawStation> stations;
  const toml::node* station_node = t.get("station");
  const toml::array* station_array = station_node ? station_node->as_array() : nullptr;
  if (!station_node) {
    errors_.Add(Where(t), path + ".station", "one or more [[rotor.station]] tables",
                "no such key");
  } else if (!station_array || station_array->empty() || !station_array->is_array_of_tables()) {
    errors_.Add(Where(*station_node), path + ".station", "an array of tables ([[rotor.station]])",
                Describe(*station_node));
  } else {
    for (std::size_t n = 0; n < station_array->size(); ++n) {
      const toml::table& s = *station_array->get(n)->as_table();
      const std::string spath = path + ".station[" + std::to_string(n) + "]";
      CheckKeys(s, spath,
                {"r_over_R", "normal_force", "tangential_force", "normal_deflection",
                 "tangential_deflection"});
      RawStation raw;
      raw.r_over_R = ReadNumber(s, spath, "r_over_R", true, "");
      if (raw.r_over_R)
        RequireRange(*raw.r_over_R > 0 && *raw.r_over_R <= 1, s, "r_over_R", spath,
                     "0 < r_over_R <= 1", *raw.r_over_R);
      raw.F_N = ReadSeries(s, spath, "normal_force");
      if (!raw.F_N.given && !s.contains("normal_force"))
        errors_.Add(Where(s), spath + ".normal_force", "a table {cos, sin} or {samples}",
                    "no such key");
      raw.F_T = ReadSeries(s, spath, "tangential_force");
      raw.eta_N = ReadSeries(s, spath, "normal_deflection");
      raw.eta_T = ReadSeries(s, spath, "tangential_deflection");
      stations.push_back(std::move(raw));
    }
  }

  // One form a rotor, like the deck's IND: all harmonics or all samples, and
  // all samples of the same length M.
  std::vector<const RawSeries*> all = {&flap, &lag};
  for (const auto& s : stations)
    for (const RawSeries* r : {&s.F_N, &s.F_T, &s.eta_N, &s.eta_T}) all.push_back(r);
  const RawSeries* first = nullptr;
  for (const RawSeries* r : all) {
    if (!r->given) continue;
    if (!first) {
      first = r;
      continue;
    }
    if (r->sampled != first->sampled) {
      errors_.Add(r->where, r->path,
                  std::string(first->sampled ? "samples" : "cos/sin") + " like " + first->path +
                      " (one form for all of a rotor's data)",
                  r->sampled ? "samples" : "cos/sin");
    } else if (r->sampled && r->samples.size() != first->samples.size()) {
      errors_.Add(r->where, r->path + ".samples",
                  std::to_string(first->samples.size()) + " values like " + first->path +
                      ".samples",
                  std::to_string(r->samples.size()) + " values");
    }
  }
  const bool sampled = first && first->sampled;
  rotor.form = sampled ? InputForm::kTimeHistory : InputForm::kHarmonics;
  const int samples_M = sampled ? static_cast<int>(first->samples.size()) : 0;

  // [rotor.heron1]: card 3's discretisation; defaults from the data given.
  const toml::table* h1 = ReadTable(t, path, "heron1", false);
  const std::string h1path = path + ".heron1";
  std::optional<std::int64_t> M, KSF, KSX, K1, K2;
  if (h1) {
    CheckKeys(*h1, h1path,
              {"azimuth_stations", "force_harmonics", "displacement_harmonics", "flap_harmonics",
               "lag_harmonics"});
    M = ReadInteger(*h1, h1path, "azimuth_stations", false, 1);
    KSF = ReadInteger(*h1, h1path, "force_harmonics", false, 0);
    KSX = ReadInteger(*h1, h1path, "displacement_harmonics", false, 0);
    K1 = ReadInteger(*h1, h1path, "flap_harmonics", false, 0);
    K2 = ReadInteger(*h1, h1path, "lag_harmonics", false, 0);
  }
  rotor.heron1.origin = file_ + ": " + h1path + ".azimuth_stations (not given)";
  if (M) {
    rotor.heron1.origin = Where(*h1->get("azimuth_stations")) + ": " + h1path + ".azimuth_stations";
    rotor.heron1.M = static_cast<int>(*M);
    if (sampled && *M != samples_M)
      errors_.Add(Where(*h1->get("azimuth_stations")), h1path + ".azimuth_stations",
                  std::to_string(samples_M) + " like the samples of " + first->path,
                  std::to_string(*M));
  } else if (sampled) {
    rotor.heron1.origin = first->where + ": " + first->path + ".samples";
    rotor.heron1.M = samples_M;
  }
  // A K given must cover the harmonics given; a K not given is the highest
  // harmonic given, (M - 1) / 2 for samples (what M samples resolve).
  const auto harmonics = [&](std::optional<std::int64_t> given, std::string_view key,
                             const std::vector<const RawSeries*>& series) {
    int highest = 0;
    for (const RawSeries* r : series) {
      if (!r->given) continue;
      if (r->sampled) {
        highest = std::max(highest, (samples_M - 1) / 2);
      } else {
        highest = std::max(highest, r->NumHarmonics());
        if (given && r->NumHarmonics() > *given)
          errors_.Add(r->where, r->path + ".cos",
                      "at most " + std::to_string(*given + 1) + " cosines (" + h1path + "." +
                          std::string(key) + " = " + std::to_string(*given) + ")",
                      std::to_string(r->cos.size()) + " values");
      }
    }
    return given ? static_cast<int>(*given) : highest;
  };
  std::vector<const RawSeries*> forces, displacements;
  for (const auto& s : stations) {
    forces.insert(forces.end(), {&s.F_N, &s.F_T});
    displacements.insert(displacements.end(), {&s.eta_N, &s.eta_T});
  }
  rotor.heron1.KSF = harmonics(KSF, "force_harmonics", forces);
  rotor.heron1.KSX = harmonics(KSX, "displacement_harmonics", displacements);
  rotor.heron1.K1 = harmonics(K1, "flap_harmonics", {&flap});
  rotor.heron1.K2 = harmonics(K2, "lag_harmonics", {&lag});

  // The same conversion helpers as the deck's ToRotorCase.
  const auto convert = [](const RawSeries& r, double factor) {
    if (!r.given) return AzimuthSeries::Constant(0.0);  // omitted: zero
    return r.sampled ? SeriesFromSamples(r.samples, factor)
                     : SeriesFromHarmonics(r.cos, r.sin, factor);
  };
  rotor.beta = convert(flap, kRadPerDeg);  // read in deg, converted to rad here
  rotor.zeta = convert(lag, kRadPerDeg);   // read in deg, converted to rad here
  for (const RawStation& s : stations) {
    BladeStation station;
    station.r_over_R = s.r_over_R.value_or(0.0);
    station.F_N = convert(s.F_N, units_.newton_per_force);      // converted to N here
    station.F_T = convert(s.F_T, units_.newton_per_force);      // converted to N here
    station.eta_N = convert(s.eta_N, units_.metre_per_length);  // converted to m here
    station.eta_T = convert(s.eta_T, units_.metre_per_length);  // converted to m here
    rotor.stations.push_back(std::move(station));
  }
  return rotor;
}

RotorCase ConfigParser::Parse(const std::string& text) {
  toml::table root;
  try {
    root = toml::parse(text, file_);
  } catch (const toml::parse_error& e) {
    throw InputError(Where(e.source()) + ": invalid TOML: " + std::string(e.description()));
  }
  RotorCase rotor_case;
  rotor_case.source_name = file_;
  rotor_case.source_text = text;
  rotor_case.source_format = "toml";
  CheckKeys(root, "", {"title", "units", "observers", "atmosphere", "rotor", "observer_set",
                       "georeference"});
  rotor_case.title = ReadString(root, "", "title", false).value_or("");

  if (const auto units = ReadString(root, "", "units", true)) {
    if (*units == "imperial") {
      units_ = InputUnits::Imperial();
    } else if (*units != "si") {
      errors_.Add(Where(*root.get("units")), "units",
                  "\"si\" (m, N, kg/m^3, m/s) or \"imperial\" (ft, lb, slug/ft^3, ft/s)",
                  "\"" + *units + "\"");
    }
  }
  const bool si = units_.metre_per_length == 1.0;

  if (const toml::table* atmosphere = ReadTable(root, "", "atmosphere", true)) {
    CheckKeys(*atmosphere, "atmosphere", {"speed_of_sound", "density"});
    if (const auto c = ReadNumber(*atmosphere, "atmosphere", "speed_of_sound", true,
                                  si ? "m/s" : "ft/s")) {
      RequireRange(*c > 0, *atmosphere, "speed_of_sound", "atmosphere", "speed_of_sound > 0", *c);
      rotor_case.c0 = units_.Speed(*c);  // converted to m/s here
    }
    // The equations do not use the density; the default is standard sea level.
    rotor_case.rho0 = 1.225;
    if (const auto rho = ReadNumber(*atmosphere, "atmosphere", "density", false,
                                    si ? "kg/m^3" : "slug/ft^3")) {
      RequireRange(*rho >= 0, *atmosphere, "density", "atmosphere", "density >= 0", *rho);
      rotor_case.rho0 = units_.Density(*rho);  // converted to kg/m^3 here
    }
  }

  const toml::node* rotors = root.get("rotor");
  if (!rotors) {
    errors_.Add(file_, "rotor", "one or more [[rotor]] tables", "no such key");
  } else if (!rotors->is_array_of_tables() || rotors->as_array()->empty()) {
    errors_.Add(Where(*rotors), "rotor", "an array of tables ([[rotor]])", Describe(*rotors));
  } else {
    const toml::array& array = *rotors->as_array();
    for (std::size_t i = 0; i < array.size(); ++i)
      rotor_case.rotors.push_back(ReadRotor(*array.get(i)->as_table(), static_cast<int>(i)));
  }

  const toml::node* observers = root.get("observers");
  const toml::node* sets = root.get("observer_set");
  if (!observers && !sets) {
    errors_.Add(file_, "observers",
                "an array of [X0, Y0, Z0] positions or one or more [[observer_set]] tables",
                "neither");
  } else if (!observers) {
    // Only observer sets.
  } else if (const toml::array* array = observers->as_array(); !array || array->empty()) {
    errors_.Add(Where(*observers), "observers", "a non-empty array of [X0, Y0, Z0] positions",
                Describe(*observers));
  } else {
    for (std::size_t j = 0; j < array->size(); ++j) {
      const toml::node& element = *array->get(j);
      const std::string path = "observers[" + std::to_string(j) + "]";
      if (const auto xyz = ReadNumbers(element, path, 3)) {
        Observer observer;
        observer.origin = Where(element) + ": " + path;
        for (int i = 0; i < 3; ++i) observer.position[i] = units_.Length((*xyz)[i]);  // to m here
        rotor_case.observers.push_back(std::move(observer));
      }
    }
  }
  if (sets) {
    if (!sets->is_array_of_tables() || sets->as_array()->empty()) {
      errors_.Add(Where(*sets), "observer_set", "an array of tables ([[observer_set]])",
                  Describe(*sets));
    } else if (!rotor_case.rotors.empty()) {
      const toml::array& array = *sets->as_array();
      for (std::size_t i = 0; i < array.size(); ++i)
        ReadObserverSet(*array.get(i)->as_table(), static_cast<int>(i), rotor_case);
    }
  }
  if (const toml::table* geo = ReadTable(root, "", "georeference", false)) {
    ReadGeoreference(*geo, rotor_case);
  }

  // Key errors first: Validate's messages would only repeat them.
  errors_.ThrowIfAny();
  Validate(rotor_case);
  return rotor_case;
}


std::optional<std::vector<double>> ConfigParser::ReadAxis(const toml::table& table,
                                                          const std::string& path,
                                                          std::string_view key, int axis,
                                                          double offset,
                                                          const std::string& unit) {
  const toml::node* node = table.get(key);
  const std::string key_path = KeyPath(path, key);
  if (!node) {
    errors_.Add(MissingWhere(table, path), key_path, "[min, max] (" + unit + ")", "no such key");
    return std::nullopt;
  }
  const auto extent = ReadNumbers(*node, key_path, 2);
  if (!extent) return std::nullopt;
  const double lo = (*extent)[0], hi = (*extent)[1];
  if (!(hi > lo)) {
    errors_.Add(Where(*node), key_path, "an extent [min, max] with max > min",
                "[" + Number(lo) + ", " + Number(hi) + "]");
    return std::nullopt;
  }
  // spacing = d or [dx, dy]; or count = [nx, ny].
  const toml::node* spacing = table.get("spacing");
  const toml::node* count = table.get("count");
  if ((spacing != nullptr) == (count != nullptr)) {
    errors_.Add(spacing ? Where(*spacing) : MissingWhere(table, path), KeyPath(path, "spacing"),
                "either spacing (" + unit + ") or count = [nx, ny], not both",
                spacing ? "both" : "neither");
    return std::nullopt;
  }
  std::size_t n = 0;
  double step = 0.0;
  if (spacing) {
    std::optional<double> d;
    const std::string spath = KeyPath(path, "spacing");
    if (spacing->is_array()) {
      if (const auto both = ReadNumbers(*spacing, spath, 2)) d = (*both)[axis];
    } else if (spacing->is_number()) {
      d = ReadNumber(table, path, "spacing", true, unit);
    } else {
      errors_.Add(Where(*spacing), spath, "a number or [dx, dy] (" + unit + ")", Describe(*spacing));
    }
    if (!d) return std::nullopt;
    if (!(*d > 0.0)) {
      errors_.Add(Where(*spacing), spath, "a spacing > 0", Number(*d));
      return std::nullopt;
    }
    // Points min, min + d, ... up to max (within rounding).
    const double intervals = std::floor((hi - lo) / *d * (1.0 + 1e-12));
    if (intervals + 1.0 > static_cast<double>(kMaxObserversPerSet)) {
      errors_.Add(Where(*spacing), spath,
                  "at most " + std::to_string(kMaxObserversPerSet) + " points per set",
                  Number(intervals + 1.0) + " along one axis");
      return std::nullopt;
    }
    n = static_cast<std::size_t>(intervals) + 1;
    step = *d;
  } else {
    const std::string cpath = KeyPath(path, "count");
    const auto both = ReadNumbers(*count, cpath, 2);
    if (!both) return std::nullopt;
    const double c = (*both)[axis];
    if (!(c >= 2.0) || c != std::floor(c) || c > static_cast<double>(kMaxObserversPerSet)) {
      errors_.Add(Where(*count), cpath + "[" + std::to_string(axis) + "]",
                  "a whole number of points >= 2", Number(c));
      return std::nullopt;
    }
    n = static_cast<std::size_t>(c);
    step = (hi - lo) / static_cast<double>(n - 1);
  }
  std::vector<double> values(n);
  for (std::size_t i = 0; i < n; ++i)
    values[i] = units_.Length(lo + static_cast<double>(i) * step) + offset;  // converted to m here
  return values;
}

void ConfigParser::ReadGrid(const toml::table& table, const std::string& path,
                            const RotorCase& rotor_case, ObserverSet& set) {
  CheckKeys(table, path, {"name", "type", "x", "y", "spacing", "count", "height",
                          "centre_on_hub", "max_points"});
  const std::string unit = units_.metre_per_length == 1.0 ? "m" : "ft";
  double cx = 0.0, cy = 0.0;
  if (const toml::node* centre = table.get("centre_on_hub")) {
    if (!centre->is_boolean()) {
      errors_.Add(Where(*centre), KeyPath(path, "centre_on_hub"), "true or false", Describe(*centre));
    } else if (centre->as_boolean()->get()) {
      // The hub's ground point: rotor 1's hub at t = 0.
      cx = rotor_case.rotors[0].hub_position[0];
      cy = rotor_case.rotors[0].hub_position[1];
    }
  }
  const auto x = ReadAxis(table, path, "x", 0, cx, unit);
  const auto y = ReadAxis(table, path, "y", 1, cy, unit);
  const double height = ReadNumber(table, path, "height", false, unit).value_or(0.0);
  const double limit = ReadNumber(table, path, "max_points", false, "")
                           .value_or(static_cast<double>(kMaxObserversPerSet));
  if (!x || !y) return;
  const double points = static_cast<double>(x->size()) * static_cast<double>(y->size());
  if (points > std::min(limit, static_cast<double>(kMaxObserversPerSet))) {
    errors_.Add(Where(table), KeyPath(path, "max_points"),
                "a grid of at most " + Number(std::min(limit, static_cast<double>(kMaxObserversPerSet))) +
                    " points",
                std::to_string(x->size()) + " x " + std::to_string(y->size()) + " = " + Number(points));
    return;
  }
  set.kind = ObserverSetKind::kGrid;
  set.x = *x;
  set.y = *y;
  set.z = units_.Length(height);  // converted to m here
}

void ConfigParser::ReadSphere(const toml::table& table, const std::string& path,
                              const RotorCase& rotor_case, bool hemisphere, ObserverSet& set) {
  CheckKeys(table, path, {"name", "type", "radius", "azimuths", "elevations", "centre"});
  const std::string unit = units_.metre_per_length == 1.0 ? "m" : "ft";
  const auto radius = ReadNumber(table, path, "radius", true, unit);
  const auto azimuths = ReadInteger(table, path, "azimuths", true, 1);
  const auto elevations = ReadInteger(table, path, "elevations", true, 1);
  const auto centre = ReadVec3(table, path, "centre", false, unit);
  if (radius && !(*radius > 0.0)) {
    errors_.Add(Where(*table.get("radius")), KeyPath(path, "radius"), "a radius > 0", Number(*radius));
    return;
  }
  if (!radius || !azimuths || !elevations) return;
  set.kind = ObserverSetKind::kSphere;
  set.radius = units_.Length(*radius);  // converted to m here
  if (centre) {
    for (int i = 0; i < 3; ++i) set.centre[i] = units_.Length((*centre)[i]);  // to m here
  } else {
    set.centre = rotor_case.rotors[0].hub_position;  // the hub of rotor 1 at t = 0
  }
  for (std::int64_t i = 0; i < *azimuths; ++i)
    set.azimuth.push_back(2.0 * kPi * static_cast<double>(i) / static_cast<double>(*azimuths));
  // Hemisphere: the lower half, from the horizon (0) to the nadir (-90 deg),
  // the shape hemisphere-based footprint tools take; sphere: -90 to +90 deg.
  const double lo = -kHalfPi, hi = hemisphere ? 0.0 : kHalfPi;
  for (std::int64_t i = 0; i < *elevations; ++i) {
    set.elevation.push_back(*elevations == 1 ? (hemisphere ? 0.0 : 0.0)
                                             : hi - (hi - lo) * static_cast<double>(i) /
                                                        static_cast<double>(*elevations - 1));
  }
}

void ConfigParser::ReadPointsFile(const toml::table& table, const std::string& path,
                                  ObserverSet& set) {
  const toml::node* node = table.get("file");
  const std::string key_path = KeyPath(path, "file");
  const auto name = ReadString(table, path, "file", true);
  if (!name) return;
  // Relative to the case file's directory.
  std::string file = *name;
  if (!file.empty() && file[0] != '/') {
    const auto slash = file_.find_last_of('/');
    if (slash != std::string::npos) file = file_.substr(0, slash + 1) + file;
  }
  std::string text;
  try {
    text = ReadInputFile(file);
  } catch (const InputError& e) {
    errors_.Add(Where(*node), key_path, "a readable CSV file of x, y, z", e.what());
    return;
  }
  // Header: x, y, z and optionally units (per row: m or ft); other columns ignored.
  std::vector<std::string> lines;
  std::size_t start = 0;
  while (start <= text.size()) {
    std::size_t end = text.find('\n', start);
    if (end == std::string::npos) end = text.size();
    std::string line = text.substr(start, end - start);
    if (!line.empty() && line.back() == '\r') line.pop_back();
    lines.push_back(line);
    start = end + 1;
  }
  auto split = [](const std::string& line) {
    std::vector<std::string> cells;
    std::size_t a = 0;
    while (true) {
      const std::size_t b = line.find(',', a);
      std::string cell = line.substr(a, b == std::string::npos ? std::string::npos : b - a);
      const auto first = cell.find_first_not_of(" \t"), last = cell.find_last_not_of(" \t");
      cells.push_back(first == std::string::npos ? "" : cell.substr(first, last - first + 1));
      if (b == std::string::npos) break;
      a = b + 1;
    }
    return cells;
  };
  const std::vector<std::string> header = lines.empty() ? std::vector<std::string>{} : split(lines[0]);
  int col[4] = {-1, -1, -1, -1};
  const char* names[4] = {"x", "y", "z", "units"};
  for (int c = 0; c < static_cast<int>(header.size()); ++c)
    for (int k = 0; k < 4; ++k)
      if (header[c] == names[k]) col[k] = c;
  for (int k = 0; k < 3; ++k) {
    if (col[k] < 0) {
      errors_.Add(file + ":1", "header of " + key_path,
                  "columns x, y, z (and optionally units)",
                  "no column \"" + std::string(names[k]) + "\"");
      return;
    }
  }
  for (std::size_t l = 1; l < lines.size(); ++l) {
    if (lines[l].find_first_not_of(" \t") == std::string::npos) continue;
    const std::vector<std::string> cells = split(lines[l]);
    const std::string where = file + ":" + std::to_string(l + 1);
    double factor = units_.metre_per_length;
    if (col[3] >= 0) {
      const std::string u = col[3] < static_cast<int>(cells.size()) ? cells[col[3]] : "";
      if (u == "m") factor = 1.0;
      else if (u == "ft") factor = kMetrePerFoot;
      else {
        errors_.Add(where, "units", "\"m\" or \"ft\"", "\"" + u + "\"");
        continue;
      }
    }
    Vec3 p{};
    bool ok = true;
    for (int k = 0; k < 3 && ok; ++k) {
      const std::string cell = col[k] < static_cast<int>(cells.size()) ? cells[col[k]] : "";
      double v = 0.0;
      const auto r = std::from_chars(cell.data(), cell.data() + cell.size(), v);
      if (cell.empty() || r.ec != std::errc() || r.ptr != cell.data() + cell.size() || !std::isfinite(v)) {
        errors_.Add(where + ":" + std::to_string(col[k] + 1), names[k], "a finite number",
                    "\"" + cell + "\"");
        ok = false;
      }
      p[k] = v * factor;  // converted to m here
    }
    if (ok) set.points.push_back(p);
    if (set.points.size() > kMaxObserversPerSet) {
      errors_.Add(where, key_path, "at most " + std::to_string(kMaxObserversPerSet) + " points",
                  "more");
      return;
    }
  }
  if (set.points.empty()) errors_.Add(file, key_path, "at least one point", "none");
}

void ConfigParser::ReadObserverSet(const toml::table& table, int index, RotorCase& rotor_case) {
  const std::string path = "observer_set[" + std::to_string(index) + "]";
  ObserverSet set;
  set.origin = Where(table) + ": " + path;
  const auto name = ReadString(table, path, "name", true);
  const auto type = ReadString(table, path, "type", true);
  if (name) {
    // The name becomes an HDF5 group: keep it a plain identifier.
    const bool plain = !name->empty() && std::all_of(name->begin(), name->end(), [](char c) {
      return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-';
    });
    bool taken = *name == "points" && !rotor_case.observers.empty();
    for (const ObserverSet& other : rotor_case.observer_sets) taken = taken || other.name == *name;
    if (!plain || taken) {
      errors_.Add(Where(*table.get("name")), KeyPath(path, "name"),
                  "a unique name of letters, digits, _ and -" +
                      std::string(taken ? " (\"points\" is the observers list)" : ""),
                  "\"" + *name + "\"");
    }
    set.name = *name;
  }
  if (!type) return;
  if (*type == "grid") {
    ReadGrid(table, path, rotor_case, set);
  } else if (*type == "sphere" || *type == "hemisphere") {
    ReadSphere(table, path, rotor_case, *type == "hemisphere", set);
  } else if (*type == "list") {
    CheckKeys(table, path, {"name", "type", "points", "file"});
    set.kind = ObserverSetKind::kList;
    const toml::node* points = table.get("points");
    if ((points != nullptr) == table.contains("file")) {
      errors_.Add(Where(table), KeyPath(path, "points"),
                  "either points = [[x, y, z], ...] or file = \"points.csv\"",
                  points ? "both" : "neither");
    } else if (points) {
      const toml::array* array = points->as_array();
      if (!array || array->empty()) {
        errors_.Add(Where(*points), KeyPath(path, "points"), "a non-empty array of [x, y, z]",
                    Describe(*points));
      } else {
        for (std::size_t j = 0; j < array->size(); ++j) {
          const auto xyz = ReadNumbers(*array->get(j), KeyPath(path, "points") + "[" + std::to_string(j) + "]", 3);
          if (xyz) {
            set.points.push_back({units_.Length((*xyz)[0]), units_.Length((*xyz)[1]),
                                  units_.Length((*xyz)[2])});  // converted to m here
          }
        }
      }
    } else {
      ReadPointsFile(table, path, set);
    }
  } else {
    errors_.Add(Where(*table.get("type")), KeyPath(path, "type"),
                "\"grid\", \"sphere\", \"hemisphere\" or \"list\"", "\"" + *type + "\"");
    return;
  }
  if (set.size() > 0) rotor_case.observer_sets.push_back(std::move(set));
}

void ConfigParser::ReadGeoreference(const toml::table& table, RotorCase& rotor_case) {
  CheckKeys(table, "georeference", {"epsg", "origin", "x_axis_bearing", "x_axis_bearing_rad"});
  const auto epsg = ReadInteger(table, "georeference", "epsg", true, 1);
  const toml::node* origin = table.get("origin");
  std::optional<std::vector<double>> en;
  if (!origin) {
    errors_.Add(Where(table), "georeference.origin",
                "[easting, northing] (m) of the fixed-axes origin", "no such key");
  } else {
    en = ReadNumbers(*origin, "georeference.origin", 2);
  }
  // Default: +X points east.
  const double bearing = table.contains("x_axis_bearing") || table.contains("x_axis_bearing_rad")
                             ? ReadAngle(table, "georeference", "x_axis_bearing", "deg")
                             : kHalfPi;
  if (!epsg || !en) return;
  Georeference georeference;
  georeference.epsg = static_cast<int>(*epsg);
  georeference.easting = (*en)[0];  // map coordinates are in the CRS's metres
  georeference.northing = (*en)[1];
  georeference.x_axis_bearing_deg = bearing / kRadPerDeg;
  rotor_case.georeference = georeference;
  rotor_case.georeference_origin = Where(table);
  // An unknown or unsuitable EPSG code is an input error here, not at output.
  try {
    (void)CrsWkt(georeference.epsg, Where(*table.get("epsg")));
  } catch (const InputError& e) {
    errors_.AddMessage(e.what());
  }
}

bool EndsWith(const std::string& s, std::string_view suffix) {
  return s.size() >= suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

}  // namespace

RotorCase ParseConfig(const std::string& text, const std::string& file_name) {
  return ConfigParser(file_name).Parse(text);
}

RotorCase ReadConfig(const std::string& path) { return ParseConfig(ReadInputFile(path), path); }

RotorCase ReadCase(const std::string& path) {
  return EndsWith(path, ".toml") ? ReadConfig(path) : ReadDeck(path);
}

}  // namespace heron
