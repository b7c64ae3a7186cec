// heron._heron: the library's entry points for Python (the package heron,
// python/heron/, wraps them). A run writes its HDF5 file (of a case, a
// flyover or an operations file) and a flyover's history CSVs through the
// same sinks as `heron run -o` with --history/--band-history (the package
// opens them with xarray and pandas and removes them), so the Datasets are
// those of the files by construction; the metrics take and return NumPy
// arrays.
//
// Errors: heron::InputError (a rejected case or option: the command line's
// exit status 2) becomes ValueError with the same message; every other
// std::exception RuntimeError (pybind11's default).

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <stdexcept>
#include <functional>
#include <limits>
#include <optional>
#include <span>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include <hdf5.h>
#include <toml++/toml.h>

#include "base/test_hold.hpp"
#include "heron/acoustics/acoustics.hpp"
#include "heron/acoustics/evaluate.hpp"
#include "heron/base/error.hpp"
#include "heron/base/version.hpp"
#include "heron/acoustics/propagation.hpp"
#include "heron/base/units.hpp"
#include "heron/case/observers.hpp"
#include "heron/flyover/flyover.hpp"
#include "heron/flyover/history.hpp"
#include "heron/input/config_reader.hpp"
#include "heron/levels/epnl.hpp"
#include "heron/levels/exposure.hpp"
#include "heron/levels/noy.hpp"
#include "heron/levels/tone_correction.hpp"
#include "heron/levels/levels.hpp"
#include "heron/loads/case_loads.hpp"
#include "heron/loads/trim_json.hpp"
#include "heron/operations/operations.hpp"
#include "heron/output/sinks.hpp"
#include "heron/run/run.hpp"

namespace py = pybind11;

namespace heron::python {
namespace {

// The name a case given as a dict has in messages (the TOML text it is
// written as is heron.case_to_toml(case): line:column refer to that text).
constexpr const char* kDictCaseName = "<case dict>";

// ---- a dict mirroring the TOML -> toml++ table --------------------------

std::string TypeName(const py::handle& value) { return py::str(py::type::of(value).attr("__name__")); }

[[noreturn]] void ThrowValueType(const std::string& key_path, const py::handle& value) {
  ThrowInputError(kDictCaseName, key_path, "a TOML value (bool, int, float, str, list, dict)",
                  TypeName(value) + " " + std::string(py::repr(value)));
}

toml::array ToTomlArray(const py::handle& sequence, const std::string& key_path);
toml::table ToTomlTable(const py::handle& mapping, const std::string& key_path);

// One value, handed to `insert` as its toml++ node; NumPy's scalar types
// are their Python values, a NumPy array its list.
template <typename Insert>
void InsertValue(const py::handle& value, const std::string& key_path, Insert&& insert) {
  const py::module_ numpy = py::module_::import("numpy");
  if (py::isinstance<py::bool_>(value) || py::isinstance(value, numpy.attr("bool_"))) {
    insert(toml::value<bool>(value.cast<bool>()));
  } else if (py::isinstance<py::int_>(value) || py::isinstance(value, numpy.attr("integer"))) {
    insert(toml::value<std::int64_t>(py::int_(py::reinterpret_borrow<py::object>(value)).cast<std::int64_t>()));
  } else if (py::isinstance<py::float_>(value) || py::isinstance(value, numpy.attr("floating"))) {
    insert(toml::value<double>(value.cast<double>()));
  } else if (py::isinstance<py::str>(value)) {
    insert(toml::value<std::string>(value.cast<std::string>()));
  } else if (py::isinstance<py::dict>(value)) {
    insert(ToTomlTable(value, key_path));
  } else if (py::isinstance<py::list>(value) || py::isinstance<py::tuple>(value)) {
    insert(ToTomlArray(value, key_path));
  } else if (py::isinstance<py::array>(value)) {
    insert(ToTomlArray(value.attr("tolist")(), key_path));
  } else {
    ThrowValueType(key_path, value);
  }
}

toml::array ToTomlArray(const py::handle& sequence, const std::string& key_path) {
  toml::array array;
  std::size_t i = 0;
  for (const py::handle item : sequence) {
    InsertValue(item, key_path + "[" + std::to_string(i++) + "]",
                [&](auto&& node) { array.push_back(std::forward<decltype(node)>(node)); });
  }
  return array;
}

toml::table ToTomlTable(const py::handle& mapping, const std::string& key_path) {
  toml::table table;
  for (const auto& [key, value] : py::reinterpret_borrow<py::dict>(mapping)) {
    if (!py::isinstance<py::str>(key)) {
      ThrowInputError(kDictCaseName, key_path.empty() ? "the case" : key_path, "str keys",
                      "the key " + std::string(py::repr(key)));
    }
    const std::string name = key.cast<std::string>();
    const std::string path = key_path.empty() ? name : key_path + "." + name;
    InsertValue(value, path, [&](auto&& node) { table.insert(name, std::forward<decltype(node)>(node)); });
  }
  return table;
}

std::string CaseToToml(const py::dict& case_dict) {
  std::ostringstream text;
  text << toml::toml_formatter(ToTomlTable(case_dict, ""));
  text << "\n";
  return text.str();
}

// A case argument: a path (str or os.PathLike), or a dict turned into its
// TOML text (with the GIL held), named as the messages name it.
struct CaseInput {
  std::string name;  // the path as given (os.fspath), or kDictCaseName
  std::string text;  // a dict's TOML text ("" for a path)
  bool is_dict = false;
};

CaseInput ReadCaseInput(const py::object& case_obj) {
  if (py::isinstance<py::dict>(case_obj)) return {kDictCaseName, CaseToToml(case_obj), true};
  const py::object path = py::module_::import("os").attr("fspath")(case_obj);  // TypeError otherwise
  return {path.cast<std::string>(), "", false};
}

// An operations file, or a dict with [[operation]] tables.
bool IsOperations(const CaseInput& input) {
  return input.is_dict ? IsOperationsText(input.text) : IsOperationsFile(input.name);
}

// The case read and its loads found ([rotor.blade] rotors trimmed) as every
// driver reads a case.
Case LoadCaseInput(const CaseInput& input) {
  return input.is_dict ? WithLoads(ParseConfig(input.text, input.name)) : LoadCase(input.name);
}

// ---- the trim: what `heron trim --json` prints ---------------------------

struct TrimResult {
  std::string json;  // TrimJson's text
  std::vector<std::string> warnings;
};

// As `heron trim CASE --json` (src/cli/trim_command.cpp): the case read, a
// [rotor.blade] rotor required, every leg trimmed, the JSON written by the
// same function. The GIL is released while the case is read and trimmed
// (a dict is turned into its TOML text first, with the GIL held).
TrimResult TrimCase(const py::object& case_obj) {
  const CaseInput input = ReadCaseInput(case_obj);
  py::gil_scoped_release released;
  const Case read = input.is_dict ? ParseConfig(input.text, input.name) : ReadCase(input.name);
  RequireBladeRotor(read, input.name);
  const Case trimmed = WithLoads(read);
  return TrimResult{TrimJson(trimmed), trimmed.warnings};
}

// ---- options: the command line's, with its messages ---------------------

// A whole number (int or a NumPy integer, not a bool), as CLI11 converts one.
long long WholeNumber(const py::handle& value, const char* option) {
  if (!py::isinstance<py::bool_>(value)) {
    PyObject* index = PyNumber_Index(value.ptr());
    if (index != nullptr) {
      const long long n = PyLong_AsLongLong(index);
      Py_DECREF(index);
      if (!(n == -1 && PyErr_Occurred())) return n;
    }
    PyErr_Clear();
  }
  throw InputError(std::string(option) + ": Value " + std::string(py::str(value)) + " could not be converted");
}

bool Flag(const py::handle& value, const char* option) {
  if (!py::isinstance<py::bool_>(value) && !py::isinstance(value, py::module_::import("numpy").attr("bool_")))
    throw InputError(std::string(option) + ": expected True or False, found " + std::string(py::repr(value)));
  return value.cast<bool>();
}

std::string Text(const py::handle& value, const char* option) {
  if (!py::isinstance<py::str>(value))
    throw InputError(std::string(option) + ": expected a str, found " + std::string(py::repr(value)));
  return value.cast<std::string>();
}

struct Request {
  RunOptions options;
  bool harmonics_given = false;
  bool per_operation = false;  // --per-operation
  HistoryOutputs history;      // --history, --band-history, --observer (no --wav: a command-line output)
};

// --observer's numbers: None (none), or a sequence of whole numbers >= 0
// (CheckHistoryOutputs refuses 0 and those above the run's count, as the
// command line does).
std::vector<std::size_t> ObserverNumbers(const py::handle& value) {
  std::vector<std::size_t> numbers;
  if (value.is_none()) return numbers;
  if (!py::isinstance<py::sequence>(value) || py::isinstance<py::str>(value))
    throw InputError("--observer: expected a list of observer numbers, found " + std::string(py::repr(value)));
  for (const py::handle item : value) {
    const long long n = WholeNumber(item, "--observer");
    if (n < 0) throw InputError("--observer: Value " + std::to_string(n) + " could not be converted");
    numbers.push_back(static_cast<std::size_t>(n));
  }
  return numbers;
}

// The keys are heron.run's keyword arguments (python/heron/__init__.py),
// each the option of `heron run` of the same name (src/cli/run_command.cpp:
// the ranges CLI11 checks there, then RunOptions::Validate).
Request ReadOptions(const py::dict& options) {
  Request r;
  for (const auto& [key, value] : options) {
    const std::string name = key.cast<std::string>();
    if (name == "mode") {
      const std::string mode = Text(value, "--mode");
      if (!FromString(mode, r.options.mode)) throw InputError("--mode: " + mode + " not in {exact,heron1}");
    } else if (name == "as_printed") {
      r.options.as_printed = Flag(value, "--as-printed");
    } else if (name == "harmonics") {
      if (value.is_none()) continue;
      const long long k = WholeNumber(value, "--harmonics");
      if (k < 1 || k > 1000) throw InputError("--harmonics: Value " + std::to_string(k) + " not in range 1 to 1000");
      r.options.harmonics = static_cast<int>(k);
      r.harmonics_given = true;
    } else if (name == "threads" || name == "samples") {
      const std::string option = "--" + name;
      const long long n = WholeNumber(value, option.c_str());
      if (n < INT32_MIN || n > INT32_MAX)
        throw InputError(option + ": Value " + std::to_string(n) + " could not be converted");
      (name == "threads" ? r.options.threads : r.options.samples) = static_cast<int>(n);
    } else if (name == "free_field") {
      r.options.free_field = Flag(value, "--free-field");
    } else if (name == "aeroplane") {
      r.options.aircraft = Flag(value, "--aeroplane") ? Aircraft::kAeroplane : Aircraft::kHelicopter;
    } else if (name == "terms") {
      const std::string terms = Text(value, "--terms");
      if (!FromString(terms, r.options.terms, r.options.broadband)) throw InputError("--terms: " + TermsExpected(terms));
    } else if (name == "per_operation") {
      r.per_operation = Flag(value, "--per-operation");
    } else if (name == "history") {
      r.history.history = Flag(value, "--history");
    } else if (name == "band_history") {
      r.history.band_history = Flag(value, "--band-history");
    } else if (name == "observers") {
      r.history.observers = ObserverNumbers(value);
    } else {
      throw InputError("unknown option " + name);
    }
  }
  r.options.Validate();
  return r;
}

// ---- the run ------------------------------------------------------------

// After every block (on the calling thread, the GIL released around it):
// the caller's progress function, then Python's signal handlers, so that
// Ctrl-C raises KeyboardInterrupt here and the run unwinds (the sinks'
// temporary files removed by their destructors).
std::function<void(std::size_t, std::size_t)> ProgressHook(const py::object& progress) {
  return [progress](std::size_t done, std::size_t total) {
    py::gil_scoped_acquire gil;
    if (!progress.is_none()) progress(done, total);
    if (PyErr_CheckSignals() != 0) throw py::error_already_set();
  };
}

struct RunResult {
  std::vector<std::string> sets;    // the file's observer-set groups, in order
  std::vector<std::string> groups;  // its other groups ("/trim/leg_1", ...), by name
  std::string kind;                 // "snapshot", "flyover" or "operations"
  std::string summary;              // the command line's summary line
  std::string convergence;          // the criterion's failures ("" when converged)
  std::vector<std::string> warnings;
};

// The environment `heron` checks at start-up (src/cli/main.cpp), with its
// messages: HERON_SIMD (the kernels' level), HERON_GRAIN, HERON_TEST_HOLD.
void ApplyEnvironment() {
  try {
    if (const char* level = std::getenv("HERON_SIMD"); level != nullptr) UseSimdLevel(level);
  } catch (const std::invalid_argument& e) {
    throw InputError(std::string("environment variable HERON_SIMD: ") + e.what());
  }
  try {
    ValidateGrainSize();
  } catch (const std::invalid_argument& e) {
    throw InputError(std::string("environment variable HERON_GRAIN: ") + e.what());
  }
  try {
    ValidateTestHold();
  } catch (const std::invalid_argument& e) {
    throw InputError(e.what());
  }
}

// Every group of the file at `path` that is not an observer set, as an
// absolute path ("/trim", "/trim/leg_1", ...), in name order depth first.
std::vector<std::string> OtherGroups(const std::string& path, const std::vector<std::string>& sets) {
  const hid_t file = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  if (file < 0) throw std::runtime_error("cannot read " + path + " back");
  struct Found {
    const std::vector<std::string>& sets;
    std::vector<std::string> groups;
  } found{sets, {}};
  const herr_t visited = H5Ovisit(
      file, H5_INDEX_NAME, H5_ITER_INC,
      [](hid_t, const char* name, const H5O_info_t* info, void* data) -> herr_t {
        auto& f = *static_cast<Found*>(data);
        const std::string group = name;
        if (info->type != H5O_TYPE_GROUP || group == ".") return 0;
        const std::string top = group.substr(0, group.find('/'));
        if (std::find(f.sets.begin(), f.sets.end(), top) == f.sets.end()) f.groups.push_back("/" + group);
        return 0;
      },
      &found);
  H5Fclose(file);
  if (visited < 0) throw std::runtime_error("cannot list the groups of " + path);
  return found.groups;
}

// The outputs of one run, in the caller's directory (which must exist):
// run.h5 (`heron run CASE -o`, deflate `compression`), and with the
// histories asked for history.csv (--history) and band-history.csv
// (--band-history).
struct RunFiles {
  std::string hdf5, history, band_history;
  explicit RunFiles(const std::string& directory)
      : hdf5(directory + "/run.h5"), history(directory + "/history.csv"),
        band_history(directory + "/band-history.csv") {}
};

// As `heron run OPS.toml -o` (src/cli/operations_command.cpp).
RunResult RunOperationsToFile(const CaseInput& input, const RunFiles& files, const Request& request,
                              const RunControl& control, const std::string& history, int compression) {
  CheckOperationsOutputs(input.name, false, request.history);
  CheckAircraftOption(request.options, input.name, nullptr);
  const OperationsStudy study = input.is_dict ? ParseOperations(input.text, input.name) : ReadOperations(input.name);
  RunResult result;
  result.kind = "operations";
  result.warnings = study.warnings;
  for (const ObserverSet& set : RunSets(study.study)) result.sets.push_back(set.name);
  OperationsOptions operations;
  operations.per_operation = request.per_operation;
  operations.flyover.settle_sel_a = !request.harmonics_given;  // as `heron run` without --harmonics
  OperationsSummary summary;
  {
    py::gil_scoped_release released;
    OperationsHdf5Sink hdf5(files.hdf5, study, request.options, OperationsColumns(study, request.per_operation),
                            history, compression);
    OperationsSink* sinks[] = {&hdf5};
    RunOperations(study, request.options, sinks, &summary, control, operations);
  }
  result.warnings.insert(result.warnings.end(), summary.warnings.begin(), summary.warnings.end());
  result.summary = summary.BriefReport();
  if (!Converged(request.options.mode, summary.convergence)) result.convergence = summary.convergence.criterion;
  return result;
}

// As `heron run CASE -o` with --history/--band-history (src/cli/flyover_command.cpp).
RunResult RunFlyoverToFile(const Case& rotor_case, const RunFiles& files, const Request& request,
                           const RunControl& control, const std::string& history, int compression,
                           const std::vector<std::size_t>& observers) {
  RunResult result;
  result.kind = "flyover";
  CheckFlyoverOutputs(rotor_case, false);
  FlyoverOptions flyover;
  flyover.settle_sel_a = !request.harmonics_given;  // as `heron run` without --harmonics
  flyover.history.observers = observers;
  FlyoverSummary summary;
  {
    py::gil_scoped_release released;
    FlyoverHdf5Sink hdf5(files.hdf5, rotor_case, request.options, history, compression);
    std::optional<FlyoverHistoryCsvSink> history_csv;
    std::optional<FlyoverBandHistoryCsvSink> band_history;
    if (request.history.history) flyover.history.sinks.push_back(&history_csv.emplace(files.history));
    if (request.history.band_history) flyover.history.sinks.push_back(&band_history.emplace(files.band_history));
    ExposureSink* sinks[] = {&hdf5};
    RunFlyover(rotor_case, request.options, sinks, &summary, control, flyover);
  }
  result.warnings = summary.warnings;
  result.summary = summary.BriefReport();
  if (!Converged(request.options.mode, summary.evaluation.convergence))
    result.convergence = summary.evaluation.convergence.criterion;
  return result;
}

// Runs `case_obj` into the files of `directory` as `heron run CASE -o`
// would (an operations file as `heron run OPS.toml -o`, a flyover's
// histories as --history/--band-history write them).
RunResult RunToFiles(const py::object& case_obj, const std::string& directory, const py::dict& options_dict,
                     const py::object& progress, const std::string& history, int compression) {
  ApplyEnvironment();
  const Request request = ReadOptions(options_dict);
  const CaseInput input = ReadCaseInput(case_obj);
  const RunFiles files(directory);
  RunControl control;
  control.progress = ProgressHook(progress);
  RunResult result;
  if (IsOperations(input)) {
    result = RunOperationsToFile(input, files, request, control, history, compression);
  } else {
    if (request.per_operation) ThrowPerOperationOfACase(input.name);
    const Case rotor_case = LoadCaseInput(input);
    const std::vector<std::size_t> observers = CheckHistoryOutputs(input.name, rotor_case, request.history);
    CheckAircraftOption(request.options, input.name, &rotor_case);
    if (rotor_case.flight) {
      result = RunFlyoverToFile(rotor_case, files, request, control, history, compression, observers);
    } else {
      result.kind = "snapshot";
      Summary summary;
      {
        py::gil_scoped_release released;
        Hdf5Sink hdf5(files.hdf5, rotor_case, request.options, history, Hdf5Options{compression, nullptr});
        Sink* sinks[] = {&hdf5};
        RunCase(rotor_case, request.options, sinks, &summary, control);
      }
      result.summary = summary.BriefReport();
      if (!Converged(request.options.mode, summary.convergence)) result.convergence = summary.convergence.criterion;
    }
    result.warnings.insert(result.warnings.begin(), rotor_case.warnings.begin(), rotor_case.warnings.end());
    for (const ObserverSet& set : RunSets(rotor_case)) result.sets.push_back(set.name);
  }
  result.groups = OtherGroups(files.hdf5, result.sets);
  return result;
}

// ---- metrics: NumPy in, NumPy out ---------------------------------------

using Doubles = py::array_t<double, py::array::c_style | py::array::forcecast>;

// f(x) elementwise over an array of any shape, the result in a new array of
// that shape (the input is read in place when it is a C-contiguous double
// array: forcecast copies only another dtype or layout).
template <typename F>
py::array_t<double> Elementwise(const Doubles& x, F&& f) {
  py::array_t<double> out(std::vector<py::ssize_t>(x.shape(), x.shape() + x.ndim()));
  const double* in = x.data();
  double* o = out.mutable_data();
  const py::ssize_t n = x.size();
  {
    py::gil_scoped_release released;
    for (py::ssize_t i = 0; i < n; ++i) o[i] = f(in[i]);
  }
  return out;
}

void RequireRange(bool ok, const char* function, const char* argument, const std::string& expected,
                  double found) {
  if (!ok) ThrowInputError(function, argument, expected, FormatNumber(found));
}

// The ranges of the case's [atmosphere] (src/input/config_reader.cpp).
Air AirOf(double temperature_c, double humidity, double pressure_kpa) {
  const char* f = "iso9613_absorption";
  RequireRange(temperature_c >= -60.0 && temperature_c <= 60.0, f, "temperature_c",
               "a temperature from -60 to 60 deg C", temperature_c);
  RequireRange(humidity >= 0.0 && humidity <= 100.0, f, "humidity", "a relative humidity from 0 to 100 %",
               humidity);
  RequireRange(pressure_kpa > 0.0 && std::isfinite(pressure_kpa), f, "pressure_kpa",
               "a pressure above 0 kPa", pressure_kpa);
  Air air;
  air.temperature_k = temperature_c + kZeroCelsiusK;
  air.relative_humidity_pct = humidity;
  air.pressure_kpa = pressure_kpa;
  return air;
}

// SEL of a history of mean squares held over steps of dt (levels/exposure):
// 10 lg(sum ms_n dt_n / (p0^2 1 s)).
double Sel(const Doubles& mean_square, const Doubles& dt) {
  const py::ssize_t n = mean_square.size();
  if (mean_square.ndim() != 1) {
    throw InputError("sel: mean_square_pa2: expected a 1-D array, found " + std::to_string(mean_square.ndim()) +
                     " dimensions");
  }
  if (dt.size() != 1 && dt.size() != n) {
    throw InputError("sel: dt_s: expected one step or " + std::to_string(n) + " (one per mean square), found " +
                     std::to_string(dt.size()));
  }
  std::vector<ExposureSample> history(static_cast<std::size_t>(n));
  double t = 0.0;
  for (py::ssize_t i = 0; i < n; ++i) {
    const double ms = mean_square.data()[i];
    const double step = dt.data()[dt.size() == 1 ? 0 : i];
    RequireRange(std::isfinite(ms) && ms >= 0.0, "sel", "mean_square_pa2", "finite mean squares >= 0 Pa^2", ms);
    RequireRange(std::isfinite(step) && step > 0.0, "sel", "dt_s", "steps > 0 s", step);
    t += step;
    history[static_cast<std::size_t>(i)] = ExposureSample{t, step, ms, ms, 0.0, 0.0};
  }
  std::vector<double> scratch;
  return ComputeExposure(history, scratch).sel_z_db;
}

// The certification metrics (levels/tone_correction, levels/epnl).
Aircraft AircraftOf(const std::string& name) {
  if (name == "helicopter") return Aircraft::kHelicopter;
  if (name == "aeroplane") return Aircraft::kAeroplane;
  throw InputError("pnlt: aircraft: expected \"helicopter\" (tone search from 50 Hz) or \"aeroplane\" (from "
                   "80 Hz), found \"" + name + "\"");
}

// PNL, C_max and PNLT of every spectrum of `bands` (..., 24): dB re 20 uPa
// in the certification bands 50 Hz to 10 kHz, -inf for a band with no level.
py::tuple Pnlt(const Doubles& bands, const std::string& aircraft) {
  const Aircraft kind = AircraftOf(aircraft);
  if (bands.ndim() < 1 || bands.shape(bands.ndim() - 1) != kCertificationBands) {
    throw InputError("pnlt: bands: expected an array whose last dimension is the " +
                     std::to_string(kCertificationBands) + " one-third-octave bands 50 Hz to 10 kHz, found " +
                     (bands.ndim() < 1 ? std::string("a scalar")
                                       : "a last dimension of " + std::to_string(bands.shape(bands.ndim() - 1))));
  }
  const std::vector<py::ssize_t> shape(bands.shape(), bands.shape() + bands.ndim() - 1);
  py::array_t<double> pnl(shape), c(shape), pnlt(shape);
  const py::ssize_t n = bands.size() / kCertificationBands;
  for (py::ssize_t i = 0; i < n; ++i) {
    const std::span<const double, kCertificationBands> spectrum(bands.data() + i * kCertificationBands,
                                                               kCertificationBands);
    for (double level : spectrum) {
      if (std::isnan(level) || level == std::numeric_limits<double>::infinity())
        throw InputError("pnlt: bands: expected levels in dB (-inf for no level), found " + FormatNumber(level));
    }
    const PnltRecord r = PnltOfSpectrum(spectrum, kind);
    pnl.mutable_data()[i] = r.pnl_db;
    c.mutable_data()[i] = r.tone_correction_db;
    pnlt.mutable_data()[i] = r.pnlt_db;
  }
  return py::make_tuple(pnl, c, pnlt);
}

py::dict EpnlOf(const Doubles& pnlt, const Doubles& dt, const std::optional<Doubles>& c_max) {
  const py::ssize_t n = pnlt.size();
  if (pnlt.ndim() != 1) throw InputError("epnl: pnlt_db: expected a 1-D array of records");
  if (dt.size() != 1 && dt.size() != n) {
    throw InputError("epnl: dt_s: expected one duration or " + std::to_string(n) + " (one per record), found " +
                     std::to_string(dt.size()));
  }
  if (c_max && c_max->size() != n) {
    throw InputError("epnl: c_max_db: expected " + std::to_string(n) + " tone corrections (one per record), found " +
                     std::to_string(c_max->size()));
  }
  std::vector<double> durations(static_cast<std::size_t>(n));
  for (py::ssize_t i = 0; i < n; ++i) {
    durations[static_cast<std::size_t>(i)] = dt.data()[dt.size() == 1 ? 0 : i];
    RequireRange(std::isfinite(durations[static_cast<std::size_t>(i)]) && durations[static_cast<std::size_t>(i)] > 0,
                 "epnl", "dt_s", "durations > 0 s", durations[static_cast<std::size_t>(i)]);
  }
  const std::span<const double> levels(pnlt.data(), static_cast<std::size_t>(n));
  const std::span<const double> corrections =
      c_max ? std::span<const double>(c_max->data(), static_cast<std::size_t>(n)) : std::span<const double>();
  Epnl e;
  try {
    e = EffectivePerceivedNoiseLevel(levels, durations, corrections);
  } catch (const std::invalid_argument& error) {
    throw InputError(std::string("epnl: ") + error.what());
  }
  py::dict out;
  out["epnl_db"] = e.epnl_db;
  out["pnltm_db"] = e.pnltm_db;
  out["duration_correction_db"] = e.duration_correction_db;
  out["tone_correction_db"] = e.tone_correction_db;
  out["band_sharing_db"] = e.band_sharing_db;
  out["max_record"] = e.max_record;
  out["first_record"] = e.first_record;
  out["last_record"] = e.last_record;
  out["clipped"] = e.clipped;
  return out;
}

}  // namespace
}  // namespace heron::python

PYBIND11_MODULE(_heron, m) {
  using namespace heron::python;
  m.doc() = "HERON's library (the package heron wraps it)";
  m.attr("__version__") = heron::ProgramVersion();
  // Python's signal handlers return: a test hold (HERON_TEST_HOLD) ends at a
  // signal, and the run's next check raises KeyboardInterrupt for SIGINT.
  heron::EndHoldsOnSignal();
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const heron::InputError& e) {
      PyErr_SetString(PyExc_ValueError, e.what());
    }
  });
  py::class_<RunResult>(m, "RunResult")
      .def_readonly("sets", &RunResult::sets)
      .def_readonly("groups", &RunResult::groups)
      .def_readonly("kind", &RunResult::kind)
      .def_readonly("summary", &RunResult::summary)
      .def_readonly("convergence", &RunResult::convergence)
      .def_readonly("warnings", &RunResult::warnings);
  m.def("run_to_files", &RunToFiles, py::arg("case"), py::arg("directory"), py::arg("options"), py::arg("progress"),
        py::arg("history"), py::arg("compression"));
  m.def("case_to_toml", &CaseToToml, py::arg("case"));
  py::class_<TrimResult>(m, "TrimResult")
      .def_readonly("json", &TrimResult::json)
      .def_readonly("warnings", &TrimResult::warnings);
  m.def("trim", &TrimCase, py::arg("case"));
  m.def(
      "a_weighting",
      [](const Doubles& f) { return Elementwise(f, [](double x) { return heron::AWeightingDb(x); }); },
      py::arg("f"));
  m.def(
      "iso9613_absorption",
      [](const Doubles& f, double temperature_c, double humidity, double pressure_kpa) {
        const heron::Air air = AirOf(temperature_c, humidity, pressure_kpa);
        return Elementwise(f, [&air](double x) { return heron::AbsorptionDbPerM(x, air); });
      },
      py::arg("f"), py::arg("temperature_c"), py::arg("humidity"), py::arg("pressure_kpa"));
  m.def("sel", &Sel, py::arg("mean_square_pa2"), py::arg("dt_s"));
  m.def("pnlt", &Pnlt, py::arg("bands"), py::arg("aircraft"));
  m.def("epnl", &EpnlOf, py::arg("pnlt_db"), py::arg("dt_s"), py::arg("c_max_db"));
}
