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
#include <charconv>
#include <cmath>
#include <optional>
#include <string_view>

#include <toml++/toml.h>

#include "heron/deck_reader.hpp"
#include "heron/error.hpp"
#include "heron/legacy_units.hpp"

namespace heron {

namespace {

std::string Number(double value) {
  if (std::isnan(value)) return "nan";
  if (std::isinf(value)) return value > 0 ? "inf" : "-inf";
  char buffer[32];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, value);
  return std::string(buffer, result.ptr);
}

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
  CheckKeys(root, "", {"title", "units", "observers", "atmosphere", "rotor"});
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
  if (!observers) {
    errors_.Add(file_, "observers", "an array of [X0, Y0, Z0] positions", "no such key");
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

  // Key errors first: Validate's messages would only repeat them.
  errors_.ThrowIfAny();
  Validate(rotor_case);
  return rotor_case;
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
