// The flyover run's outputs: CSV (one row per observer) and HDF5 (per set the
// exposure metrics on the set's dimensions, the track in the root group;
// docs/OUTPUT-FORMAT.md, "Flyover files"). Written beside the target and
// renamed on Finish, as every output.

#include <hdf5.h>
#include <hdf5_hl.h>

#include <cmath>
#include <limits>
#include <iterator>
#include <numeric>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "output/csv/file.hpp"
#include "output/hdf5/handle.hpp"
#include "output/hdf5/variables.hpp"
#include "heron/case/georeference.hpp"
#include "heron/base/error.hpp"
#include "heron/flyover/flyover.hpp"
#include "heron/output/model_scope.hpp"
#include "heron/base/output_file.hpp"
#include "heron/base/units.hpp"
#include "heron/levels/bands.hpp"
#include "heron/levels/noy.hpp"
#include "heron/output/sinks.hpp"
#include "heron/source/phase_one.hpp"

namespace heron {
namespace {

constexpr const char* kHeader =
    "observer,x_m,y_m,z_m,sel_a_db,sel_z_db,lasmax_db,lafmax_db,t_lasmax_s,duration_10db_s,"
    "epnl_db,pnltm_db,t_pnltm_s,epnl_clipped\n";

// The metrics in output order, with their dataset names, units and meaning.
struct Metric {
  const char* name;
  const char* units;
  const char* long_name;
  double Exposure::*value;
};
constexpr Metric kMetrics[] = {
    {"sel_a", "dB", "A-weighted sound exposure level SEL_A, dB re (20 uPa)^2 s", &Exposure::sel_a_db},
    {"sel_z", "dB", "unweighted sound exposure level SEL_Z (harmonics 1..K), dB re (20 uPa)^2 s", &Exposure::sel_z_db},
    {"lasmax", "dB", "maximum A-weighted slow (1 s) time-weighted level LASmax, dB re 20 uPa", &Exposure::lasmax_db},
    {"lafmax", "dB", "maximum A-weighted fast (0.125 s) time-weighted level LAFmax, dB re 20 uPa", &Exposure::lafmax_db},
    {"t_lasmax", "s", "reception time of LASmax (hub at the first waypoint at 0 s)", &Exposure::t_lasmax_s},
    {"duration_10db", "s", "time during which L_AS is within 10 dB of LASmax", &Exposure::duration_10db_s},
};

// The certification metrics (heron/levels/epnl.hpp): missing (the fill, an
// empty CSV field) where no 0.5 s record has any perceived noisiness.
constexpr Metric kCertificationMetrics[] = {
    {"epnl", "EPNdB", "effective perceived noise level EPNL of the 0.5 s band records (helicopter tone correction)",
     &Exposure::epnl_db},
    {"pnltm", "TPNdB", "maximum tone-corrected perceived noise level PNLTM, with the band-sharing adjustment",
     &Exposure::pnltm_db},
    {"t_pnltm", "s", "reception time of PNLTM (centre of its 0.5 s record; hub at the first waypoint at 0 s)",
     &Exposure::t_pnltm_s},
};
// The breakdown (a case of two or more rotors): per source tag, the levels
// of that source alone, named <name>_<tag> as a snapshot file names its
// per-source levels (oaspl_rotor1); the fill (an empty CSV field) where the
// source has no level.
struct SourceMetric {
  const char* name;
  const char* long_name;
  double SourceExposure::*value;
};
constexpr SourceMetric kSourceMetrics[] = {
    {"sel_a", "A-weighted sound exposure level SEL_A, dB re (20 uPa)^2 s", &SourceExposure::sel_a_db},
    {"sel_z", "unweighted sound exposure level SEL_Z (harmonics 1..K), dB re (20 uPa)^2 s", &SourceExposure::sel_z_db},
    {"lasmax", "maximum A-weighted slow (1 s) time-weighted level LASmax, dB re 20 uPa", &SourceExposure::lasmax_db},
    {"lafmax", "maximum A-weighted fast (0.125 s) time-weighted level LAFmax, dB re 20 uPa",
     &SourceExposure::lafmax_db},
};

// Who a source tag names, for long_name: "rotor 2 alone" or "the coherent
// group of rotors 1, 2 alone".
std::string SourceWho(const std::string& tag) {
  const std::string group = "rotors", rotor = "rotor";
  if (tag.rfind(group, 0) == 0) {
    std::string members = tag.substr(group.size());
    for (std::size_t i = members.find('_'); i != std::string::npos; i = members.find('_', i))
      members.replace(i, 1, ", ");
    return "the coherent group of rotors " + members + " alone (the other rotors silent)";
  }
  return "rotor " + tag.substr(rotor.size()) + " alone (the other rotors silent)";
}

std::string CsvHeader(const std::vector<std::string>& sources) {
  std::string header(kHeader);
  if (sources.empty()) return header;
  header.pop_back();  // the newline
  for (const std::string& tag : sources)
    for (const SourceMetric& m : kSourceMetrics) header += std::string(",") + m.name + "_" + tag + "_db";
  return header + "\n";
}

// epnl_clipped as stored: 1 when the 10 dB-down window reaches the history's
// first or last record, 0 when not, missing without EPNL.
double ClippedValue(const Exposure& e) {
  return std::isfinite(e.epnl_db) ? (e.epnl_clipped ? 1.0 : 0.0) : std::numeric_limits<double>::quiet_NaN();
}

// A certification set's group (docs/OUTPUT-FORMAT.md): the microphones'
// names in observer order and where they were placed.
void WriteCertificationAttributes(const Hdf5Checker& c, hid_t group, const CertificationLayout& layout) {
  std::string names;
  for (const char* n : kCertificationMicrophoneNames) names += (names.empty() ? "" : ",") + std::string(n);
  c.WriteStringAttribute(group, "microphones", names);
  c.WriteDoubleAttribute(group, "reference_point_m", {layout.reference_x, layout.reference_y});
  c.WriteDoubleAttribute(group, "along_track_m", {layout.along_track});
  c.WriteDoubleAttribute(group, "track_heading_deg", {layout.heading / kRadPerDeg});
  c.WriteDoubleAttribute(group, "sideline_m", {layout.sideline});
  c.WriteDoubleAttribute(group, "microphone_height_m", {layout.height});
}

// band_spl_at_pnltm: the block's observers' spectra at PNLTM on (band, ...)
// of the 34 bands, the fill outside the 24 certification bands, in a band
// with no energy and where there is no EPNL.
void WriteBandsAtPnltm(const Hdf5Checker& c, hid_t dataset, const ExposureBlock& block,
                       const std::vector<hsize_t>& start, const std::vector<hsize_t>& count) {
  const std::size_t J = block.positions.size(), nb = kCertificationBands;
  if (J == 0) return;
  if (block.band_spl_at_pnltm_db.size() != J * nb)
    throw std::logic_error("FlyoverHdf5Sink: the block has no band spectra at PNLTM");
  std::vector<double> values(static_cast<std::size_t>(kNumBands) * J, kDataFillValue);
  for (std::size_t i = 0; i < nb; ++i) {
    const std::size_t b = static_cast<std::size_t>(CertificationBandIndex(static_cast<int>(i)));
    for (std::size_t j = 0; j < J; ++j) {
      const double level = block.band_spl_at_pnltm_db[j * nb + i];
      if (std::isfinite(level)) values[b * J + j] = level;
    }
  }
  std::vector<hsize_t> band_start{0}, band_count{static_cast<hsize_t>(kNumBands)};
  band_start.insert(band_start.end(), start.begin(), start.end());
  band_count.insert(band_count.end(), count.begin(), count.end());
  const char* name = "band_spl_at_pnltm";
  const Hdf5Handle file_space(c.Check(H5Dget_space(dataset), name), H5Sclose);
  c.Check(H5Sselect_hyperslab(file_space, H5S_SELECT_SET, band_start.data(), nullptr, band_count.data(), nullptr), name);
  const Hdf5Handle memory_space(
      c.Check(H5Screate_simple(static_cast<int>(band_count.size()), band_count.data(), nullptr), name), H5Sclose);
  c.Check(H5Dwrite(dataset, H5T_NATIVE_DOUBLE, memory_space, file_space, H5P_DEFAULT, values.data()), name);
}

}  // namespace

void CheckFlyoverOutputs(const Case& rc, bool report) {
  if (report) {
    throw InputError(rc.flight->origin + ": --report: expected a case without [flight] (the report lists "
                     "the harmonics at observers moving with the hub), found a flyover case; use -o or --csv");
  }
}

void CheckAircraftOption(const RunOptions& options, const std::string& source, const Case* rotor_case) {
  if (options.aircraft != Aircraft::kAeroplane || (rotor_case != nullptr && rotor_case->flight)) return;
  throw InputError(source + ": --aeroplane: expected a flyover case (with [flight]: EPNL, whose tone correction it "
                   "starts at 80 Hz), found " +
                   (rotor_case == nullptr ? "an operations file (its day-night metrics have no EPNL)"
                                          : "a case without [flight]"));
}

struct FlyoverCsvSink::State {
  std::vector<std::string> sources;  // the breakdown's columns (none: one rotor)
  CsvFile csv;
  State(const std::string& target, std::vector<std::string> tags)
      : sources(std::move(tags)), csv(target, CsvHeader(sources)) {}
};

FlyoverCsvSink::FlyoverCsvSink(const std::string& path, const Case& rotor_case)
    : state_(std::make_unique<State>(path, FlyoverSources(rotor_case))) {}

FlyoverCsvSink::~FlyoverCsvSink() = default;

void FlyoverCsvSink::WriteBlock(const ExposureBlock& block) {
  CsvFile& csv = state_->csv;
  const std::size_t S = state_->sources.size();
  if (block.sources.size() != S || block.source_exposures.size() != block.positions.size() * S)
    throw std::logic_error("FlyoverCsvSink: the block's sources are not the case's");
  for (std::size_t j = 0; j < block.positions.size(); ++j) {
    const Exposure& e = block.exposures[j];
    for (const Metric& m : kMetrics)
      if (!std::isfinite(e.*m.value)) csv.Fail("observer " + std::to_string(block.run_first + block.first + j + 1) + ": " +
                                               m.name + " is not finite; non-finite values are never written");
    const Vec3& x = block.positions[j];
    // The shortest text that reads back as exactly the same double
    // (FormatNumber: std::to_chars), as in the snapshot CSV.
    std::string row = std::to_string(block.run_first + block.first + j + 1);
    for (double v : {x[0], x[1], x[2], e.sel_a_db, e.sel_z_db, e.lasmax_db, e.lafmax_db, e.t_lasmax_s,
                     e.duration_10db_s})
      row += "," + FormatNumber(v);
    for (double v : {e.epnl_db, e.pnltm_db, e.t_pnltm_s, ClippedValue(e)})
      row += std::isfinite(v) ? "," + FormatNumber(v) : std::string(",");
    for (std::size_t k = 0; k < S; ++k)
      for (const SourceMetric& m : kSourceMetrics) {
        const double v = block.source_exposures[j * S + k].*m.value;
        row += std::isfinite(v) ? "," + FormatNumber(v) : std::string(",");
      }
    row += "\n";
    csv.Write(row);
  }
}

bool FlyoverCsvSink::Close(const ConvergenceSummary& /*convergence*/) {
  state_->csv.Close();
  return true;
}

void FlyoverCsvSink::Finish(const ConvergenceSummary& /*convergence*/) { state_->csv.Commit(); }

struct FlyoverHdf5Sink::State final : DirectCoordinateWriter {
  std::string target;
  AtomicOutputFile output;
  Hdf5Checker& check = check_;  // the writer's
  int& compression = compression_;
  Hdf5Handle file, group;
  GridScales grid;
  Hdf5Handle observer_scale;
  SetShape shape;
  std::vector<Hdf5Handle> metrics;  // the set's datasets, in kMetrics' order
  std::vector<std::string> sources;  // the breakdown (FlyoverSources; none: one rotor)
  std::vector<Hdf5Handle> source_metrics;  // the set's breakdown, [source * 4 + metric] (kSourceMetrics)
  Hdf5Handle band_scale, band_at_pnltm;  // the band dimension; band_spl_at_pnltm on it
  std::size_t written = 0;          // the set's observers written
  std::vector<std::string> set_names;
  const Case* rotor_case = nullptr;
  RunOptions options;
  int harmonics = 0;  // K of the outputs: options.harmonics, or the run's choice (UseHarmonics)
  bool broadband = false;  // the run has broadband self-noise: sel_a_tonal too
  std::string harmonics_criterion = "as given";
  explicit State(const std::string& path)
      : DirectCoordinateWriter("cannot write " + path, kDefaultHdf5Compression), target(path), output(path) {}

  hid_t Ok(hid_t result, const std::string& what) const { return check.Check(result, what); }

  void CloseSet() {
    metrics.clear();
    source_metrics.clear();
    for (Hdf5Handle* h : {&band_at_pnltm, &band_scale, &grid.columns, &grid.rows, &observer_scale, &group}) h->Reset();
  }
};

FlyoverHdf5Sink::FlyoverHdf5Sink(const std::string& path, const Case& rc, const RunOptions& options,
                                 const std::string& history, int compression) {
  if (compression < 0 || compression > 9) {
    throw std::invalid_argument("HDF5 compression: expected a deflate level 0..9, found " +
                                std::to_string(compression));
  }
  if (!rc.flight) throw std::logic_error("FlyoverHdf5Sink: the case has no [flight]");
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  state_ = std::make_unique<State>(path);
  State& s = *state_;
  s.compression = compression;
  s.rotor_case = &rc;
  s.options = options;
  s.harmonics = options.harmonics;
  s.broadband = ResolveTerms(rc, options).broadband;
  s.sources = FlyoverSources(rc);
  const Hdf5Handle fapl(s.Ok(H5Pcreate(H5P_FILE_ACCESS), "file properties"), H5Pclose);
  s.Ok(H5Pset_libver_bounds(fapl, H5F_LIBVER_V18, H5F_LIBVER_V18), "file properties");
  s.file = Hdf5Handle(s.Ok(H5Fcreate(s.output.temp_path().c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, fapl), "create"),
                      H5Fclose);
  const Hdf5Checker& c = s.check;
  WriteRunAttributes(c, s.file, rc, options.mode, history);
  c.WriteStringAttribute(s.file, "units", "SI: m, s; levels dB re 20 uPa, exposure levels dB re (20 uPa)^2 s");
  c.WriteStringAttribute(s.file, "run", "flyover");
  c.WriteStringAttribute(s.file, "exposure_method",
                         std::string("quasi-steady: at each reception time the mean square of the harmonics of the "
                                     "hub-relative point, each A-weighted (IEC 61672-1) at its received frequency") +
                             (s.broadband ? ", plus the broadband self-noise's bands at the fixed observer, each "
                                            "A-weighted at its centre"
                                          : "") +
                             "; emission only while on the path; exponential time weighting sampled exactly");
  // EPNL's tone correction (Annex 16 Vol I App 2 §4.3.1, step 1).
  c.WriteStringAttribute(s.file, "tone_correction",
                         options.aircraft == Aircraft::kAeroplane
                             ? "aeroplane: from the 80 Hz band (ICAO Annex 16 Vol I Appendix 2 4.3.1; --aeroplane)"
                             : "helicopter: from the 50 Hz band (ICAO Annex 16 Vol I Appendix 2 4.3.1)");
  if (const std::string propagation = DescribePropagation(rc, options.free_field); !propagation.empty())
    c.WriteStringAttribute(s.file, "propagation", propagation);
  c.WriteDoubleAttribute(s.file, "flight_speed_m_s", {rc.flight->speed});
  // harmonics and model_scope: at Close, once the run has chosen K.
  // The track: waypoints (waypoint, xyz) and the times the hub passes them.
  const std::vector<Vec3>& w = rc.flight->waypoints;
  const hsize_t n = w.size();
  std::vector<double> xyz;
  for (const Vec3& p : w) xyz.insert(xyz.end(), p.begin(), p.end());
  const std::vector<double> times = WaypointTimes(*rc.flight);
  Hdf5Handle waypoint = s.Create(s.file, "waypoint", {n}, "1", "waypoint number", true);
  std::vector<int> numbers(n);
  std::iota(numbers.begin(), numbers.end(), 1);
  s.Write(waypoint, {n}, numbers, "waypoint");
  s.Ok(H5DSset_scale(waypoint, "waypoint"), "waypoint scale");
  {
    Hdf5Handle t = s.Create(s.file, "track_time", {n}, "s", "time the hub passes the waypoint");
    s.Write(t, {n}, times, "track_time");
    s.Ok(H5DSattach_scale(t, waypoint, 0), "dimension scale of track_time");
    for (int k = 0; k < 3; ++k) {
      std::vector<double> column(n);
      for (hsize_t i = 0; i < n; ++i) column[i] = w[i][k];
      const std::string name = std::string("track_") + "xyz"[k];
      Hdf5Handle h = s.Create(s.file, name, {n}, "m", std::string("rotor 1's hub ") + "XYZ"[k] + " at the waypoint, fixed axes");
      s.Write(h, {n}, column, name);
      s.Ok(H5DSattach_scale(h, waypoint, 0), "dimension scale of " + name);
    }
  }
}

FlyoverHdf5Sink::~FlyoverHdf5Sink() = default;

void FlyoverHdf5Sink::BeginSet(const ObserverSet& set, bool /*plain*/) {
  State& s = *state_;
  s.CloseSet();
  s.shape = Shape(set);
  s.written = 0;
  s.set_names.push_back(set.name);
  s.group = Hdf5Handle(s.Ok(H5Gcreate2(s.file, set.name.c_str(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), set.name),
                       H5Gclose);
  s.check.WriteStringAttribute(s.group, "kind", ToString(set.kind));
  // The coordinates (and map coordinates) of a snapshot file's set.
  const std::optional<Georeference>& geo = s.rotor_case->georeference;
  if (s.shape.grid) {
    s.grid = WriteGridScales(s, s.group, set, geo);
    s.check.WriteDoubleAttribute(s.group, "height_m", {set.z});
  } else {
    s.observer_scale = WriteObserverScale(s, s.group, set);
  }
  if (geo) WriteMapCoordinates(s, s.group, set, *geo, s.rotor_case->georeference_origin, s.grid);
  s.band_scale = WriteBandScale(s, s.group);
  if (set.certification) WriteCertificationAttributes(s.check, s.group, *set.certification);
}

void FlyoverHdf5Sink::WriteBlock(const ExposureBlock& block) {
  State& s = *state_;
  // The run hands a set in blocks of whole rows, in order.
  if (block.first != s.written || block.first + block.positions.size() > s.shape.size() ||
      (s.shape.grid && (block.first % s.shape.columns != 0 || block.positions.size() % s.shape.columns != 0)))
    throw std::logic_error("FlyoverHdf5Sink: a set arrives in blocks of whole rows, in order");
  if (block.sources.size() != s.sources.size() ||
      block.source_exposures.size() != block.positions.size() * s.sources.size())
    throw std::logic_error("FlyoverHdf5Sink: the block's sources are not the case's");
  if (s.metrics.empty()) CreateMetrics(s);
  std::vector<hsize_t> start{block.first}, count{block.positions.size()};
  if (s.shape.grid) {
    start = {block.first / s.shape.columns, 0};
    count = {block.positions.size() / s.shape.columns, s.shape.columns};
  }
  // The block's rows of one dataset.
  const auto put = [&](hid_t set, const std::string& name, const std::vector<double>& values) {
    const Hdf5Handle file_space(s.Ok(H5Dget_space(set), name), H5Sclose);
    s.Ok(H5Sselect_hyperslab(file_space, H5S_SELECT_SET, start.data(), nullptr, count.data(), nullptr), name);
    const Hdf5Handle memory_space(s.Ok(H5Screate_simple(static_cast<int>(count.size()), count.data(), nullptr), name),
                                  H5Sclose);
    s.Ok(H5Dwrite(set, H5T_NATIVE_DOUBLE, memory_space, file_space, H5P_DEFAULT, values.data()), name);
  };
  std::vector<double> values(block.exposures.size());
  for (std::size_t k = 0; k < std::size(kMetrics); ++k) {
    const Metric& m = kMetrics[k];
    for (std::size_t j = 0; j < values.size(); ++j) {
      values[j] = block.exposures[j].*m.value;
      if (!std::isfinite(values[j]))
        throw std::runtime_error("cannot write " + s.target + ": " + block.set.name + " point " +
                                 std::to_string(block.first + j + 1) + ": " + m.name + " is not finite");
    }
    if (values.empty()) continue;
    put(s.metrics[k], m.name, values);
  }
  // The certification metrics, missing as the fill.
  const std::size_t certification = std::size(kCertificationMetrics) + 1;
  for (std::size_t k = 0; k < certification && !values.empty(); ++k) {
    const char* name = k < certification - 1 ? kCertificationMetrics[k].name : "epnl_clipped";
    for (std::size_t j = 0; j < values.size(); ++j) {
      const Exposure& e = block.exposures[j];
      const double v = k < certification - 1 ? e.*kCertificationMetrics[k].value : ClippedValue(e);
      values[j] = std::isfinite(v) ? v : kDataFillValue;
    }
    put(s.metrics[std::size(kMetrics) + k], name, values);
  }
  // The breakdown: each source's levels, missing as the fill.
  const std::size_t S = s.sources.size(), M = std::size(kSourceMetrics);
  for (std::size_t i = 0; i < S * M && !values.empty(); ++i) {
    const SourceMetric& m = kSourceMetrics[i % M];
    for (std::size_t j = 0; j < values.size(); ++j) {
      const double v = block.source_exposures[j * S + i / M].*m.value;
      values[j] = std::isfinite(v) ? v : kDataFillValue;
    }
    put(s.source_metrics[i], std::string(m.name) + "_" + s.sources[i / M], values);
  }
  WriteBandsAtPnltm(s.check, s.band_at_pnltm, block, start, count);
  if (s.broadband && !values.empty()) {
    // SEL_A of the harmonics alone (the last of the set's metrics).
    for (std::size_t j = 0; j < values.size(); ++j) values[j] = block.exposures[j].sel_a_tonal_db;
    put(s.metrics.back(), "sel_a_tonal", values);
  }
  s.written += block.positions.size();
}

void FlyoverHdf5Sink::CreateMetrics(State& s) {
  const bool geo = s.rotor_case->georeference.has_value();
  std::vector<hsize_t> dims;
  for (std::size_t d : s.shape.Dimensions()) dims.push_back(d);
  std::vector<Metric> all(std::begin(kMetrics), std::end(kMetrics));
  all.insert(all.end(), std::begin(kCertificationMetrics), std::end(kCertificationMetrics));
  for (Metric& m : all)
    if (s.options.aircraft == Aircraft::kAeroplane && std::string_view(m.name) == "epnl")
      m.long_name = "effective perceived noise level EPNL of the 0.5 s band records (aeroplane tone correction, from "
                    "80 Hz)";
  all.push_back({"epnl_clipped", "1",
                 "1 when EPNL's 10 dB-down window reaches the history's first or last 0.5 s record (EPNL may be "
                 "low), else 0",
                 nullptr});
  if (s.broadband)
    all.push_back({"sel_a_tonal", "dB",
                   "A-weighted sound exposure level SEL_A of the harmonics alone, without broadband self-noise, dB "
                   "re (20 uPa)^2 s",
                   &Exposure::sel_a_tonal_db});
  // A data variable on the set's dimensions: with _FillValue, as every
  // snapshot level (the exposure metrics are finite; the certification
  // metrics and the breakdown hold it where there is no level).
  const auto create = [&](const std::string& name, const char* units, const std::string& long_name) {
    Hdf5Handle h = CreateDataset(s.check, s.group, name, dims, units, long_name,
                                 DatasetLayout{s.compression, true, false, kDataFillValue});
    if (s.shape.grid) {
      s.Ok(H5DSattach_scale(h, s.grid.rows, 0), "dimension scale of " + name);
      s.Ok(H5DSattach_scale(h, s.grid.columns, 1), "dimension scale of " + name);
    } else {
      s.Ok(H5DSattach_scale(h, s.observer_scale, 0), "dimension scale of " + name);
    }
    WriteDataCoordinates(s.check, h, s.shape.grid, s.grid.map_axes, geo, "x y z");
    return h;
  };
  for (const Metric& m : all) s.metrics.push_back(create(m.name, m.units, m.long_name));
  if (!s.sources.empty()) {
    // The breakdown, per source as a snapshot file's per-source levels; the
    // group's `sources` names them, as a snapshot group's does.
    std::string tags;
    for (const std::string& tag : s.sources) {
      tags += (tags.empty() ? "" : ",") + tag;
      for (const SourceMetric& m : kSourceMetrics)
        s.source_metrics.push_back(create(std::string(m.name) + "_" + tag, "dB", std::string(m.long_name) + ", " + SourceWho(tag)));
    }
    s.check.WriteStringAttribute(s.group, "sources", tags);
  }
  dims.insert(dims.begin(), static_cast<hsize_t>(kNumBands));
  const char* name = "band_spl_at_pnltm";
  s.band_at_pnltm = CreateDataset(
      s.check, s.group, name, dims, "dB",
      "one-third-octave band level re 20 uPa of PNLTM's 0.5 s record (the certification bands 50 Hz .. 10 kHz)",
      DatasetLayout{s.compression, s.shape.grid, false, kDataFillValue});
  s.Ok(H5DSattach_scale(s.band_at_pnltm, s.band_scale, 0), std::string("dimension scale of ") + name);
  if (s.shape.grid) {
    s.Ok(H5DSattach_scale(s.band_at_pnltm, s.grid.rows, 1), std::string("dimension scale of ") + name);
    s.Ok(H5DSattach_scale(s.band_at_pnltm, s.grid.columns, 2), std::string("dimension scale of ") + name);
  } else {
    s.Ok(H5DSattach_scale(s.band_at_pnltm, s.observer_scale, 1), std::string("dimension scale of ") + name);
  }
  WriteDataCoordinates(s.check, s.band_at_pnltm, s.shape.grid, s.grid.map_axes, geo, "x y z", true);
}

bool FlyoverHdf5Sink::Close(const ConvergenceSummary& convergence) {
  State& s = *state_;
  if (!s.file.valid()) return true;
  std::string names;
  for (const std::string& n : s.set_names) names += (names.empty() ? "" : ",") + n;
  s.check.WriteStringAttribute(s.file, "observer_sets", names);
  s.check.WriteStringAttribute(s.file, "convergence", convergence.criterion);
  const ModelScope scope = DescribeModelScope(*s.rotor_case, s.options, s.harmonics);
  s.check.WriteStringAttribute(s.file, "observer_frame", scope.observer_frame);
  s.check.WriteStringAttribute(s.file, "noise_terms", scope.noise_terms);
  s.check.WriteStringAttribute(s.file, "harmonics", scope.harmonics);
  s.check.WriteStringAttribute(s.file, "model_scope", scope.Summary());
  s.check.WriteStringAttribute(s.file, "harmonics_sel_a_criterion", s.harmonics_criterion);
  s.CloseSet();
  s.Ok(H5Fflush(s.file, H5F_SCOPE_GLOBAL), "flush");
  s.file.Reset();
  return true;
}

void FlyoverHdf5Sink::UseHarmonics(int harmonics, const std::string& criterion) {
  state_->harmonics = harmonics;
  state_->harmonics_criterion = criterion;
}

void FlyoverHdf5Sink::Finish(const ConvergenceSummary& convergence) {
  Close(convergence);
  state_->output.Commit();
}

}  // namespace heron
