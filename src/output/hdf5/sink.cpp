// HDF5 output, readable as netCDF-4 with CF-1.8 attributes; the layout is
// docs/OUTPUT-FORMAT.md. Results arrive block by block and go straight into
// chunked, deflated datasets, so memory stays bounded for any grid.

#include <hdf5.h>
#include <hdf5_hl.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>
#include <exception>
#include <string>
#include <thread>
#include <utility>
#include <vector>

#include "output/hdf5/chunks.hpp"
#include "output/hdf5/handle.hpp"
#include "output/hdf5/parallel_file.hpp"
#include "output/hdf5/variables.hpp"
#include "heron/acoustics/self_noise.hpp"
#include "heron/case/georeference.hpp"
#include "heron/levels/bands.hpp"
#include "heron/output/model_scope.hpp"
#include "heron/base/output_file.hpp"
#include "heron/source/phase_one.hpp"
#include "heron/output/sinks.hpp"
#include "heron/base/units.hpp"
#include "base/parallel_for.hpp"
#include "source/rotor_thrust.hpp"

namespace heron {
namespace {

// netCDF's default fill value for doubles: marks harmonics a source does not
// have and harmonics with no level (below the floor of heron/level_floor.hpp).
constexpr double kFill = 9.969209968386869e36;

// Observers per piece of a block's transposition for the file.
constexpr std::size_t kTransposeGrain = 1024;

// A level as stored: no level (-infinity, heron/levels.hpp) is the fill value.
double Stored(double level_db) { return std::isfinite(level_db) ? level_db : kFill; }

using Handle = Hdf5Handle;

}  // namespace

struct Hdf5Sink::State {
  std::string target;
  const Case* rotor_case = nullptr;
  ModelOptions options;
  int highest_harmonic = 0;  // over every set's sources: the model scope's K
  AtomicOutputFile output;
  Handle file;

  // The set being written.
  Handle group;
  SetShape shape;
  bool per_observer_hub = false;  // lists: the retarded hub and its Mach number per observer
  bool source_sphere = false;     // source spheres: the field scaled to the reference radius too
  double spreading = 1.0;         // source spheres: radius / reference_radius (spherical spreading)
  // A georeferenced north-up grid: its dimensions are map easting and
  // northing (x, y are auxiliary coordinates), so GIS readers place it.
  bool map_axes = false;
  int compression = kDefaultHdf5Compression;
  std::size_t nx = 0, ny = 0, n = 0;  // grid shape, or n observers
  bool created = false;
  bool closed = false;  // Close done: Finish only renames
  int kmax = 0;
  std::vector<std::string> set_names;
  struct Source {
    std::string tag;
    Handle spl, p_cos, p_sin, frequency, oaspl, dba, hub[3], mach;
    Handle spl_ref, p_ref_real, p_ref_imag;  // source spheres, at the reference radius
    Handle band_spl, outside_bands;          // one-third-octave bands, and the energy outside them
  };
  std::vector<Source> sources;
  Handle total_oaspl, total_dba, total_band_spl, total_outside_bands;
  // With broadband self-noise: the harmonics' dB(A) alone and each mechanism's bands.
  bool broadband = false;
  bool mechanism_on[kBroadbandMechanisms] = {};  // selected by some blade rotor's `mechanisms`
  Handle total_dba_tonal;
  Handle total_broadband[kBroadbandMechanisms];
  Handle x_scale, y_scale, harmonic_scale, band_scale, observer_scale;
  // A file opened by every process of `parallel` alike.
  const ParallelFile* parallel = nullptr;  // null: a serial file
  int rank = 0;
  bool block_write = false;  // in WriteBlock: every process writes its own block
  Handle dxpl;               // collective transfers

  // Serial files: blocks of doubles go through the chunk writer. With more
  // than one thread a block is compressed and written by a writer thread
  // while the next block is evaluated; every entry point of the sink waits
  // for it first, so HDF5 is never called from two threads at once.
  ChunkWriter chunk_writer;
  std::vector<DatasetBlock> pending;  // the block being assembled
  std::thread writer;
  std::exception_ptr writer_error;

  explicit State(const std::string& path) : target(path), output(path) {}
  ~State() { Wait(std::nothrow); }

  bool Serial() const { return parallel == nullptr; }

  // Waits for the writer thread; rethrows its failure.
  void Wait() {
    Wait(std::nothrow);
    if (writer_error) std::rethrow_exception(std::exchange(writer_error, nullptr));
  }
  void Wait(std::nothrow_t) {
    if (writer.joinable()) writer.join();
  }

  // Values of dataset `set` at `start` over `count` (row-major): written
  // now to a parallel file, else kept for Submit.
  void Put(hid_t set, std::vector<hsize_t> start, std::vector<hsize_t> count, UnzeroedVector<double> data,
           const std::string& name) {
    if (!Serial()) {
      Write(set, start, count, data, name);
      return;
    }
    pending.push_back(DescribeBlock(set, name, std::move(start), std::move(count), std::move(data), checker));
  }

  // Writes what Put kept: on a writer thread when `overlap` and the run has
  // more than one thread (one thread stays one thread), else here.
  void Submit(bool overlap) {
    Wait();
    std::vector<DatasetBlock> blocks = std::exchange(pending, {});
    if (blocks.empty()) return;
    const bool threads = AvailableThreads() > 1;
    if (!overlap || !threads) {
      chunk_writer.Write(blocks, checker);
      return;
    }
    writer = std::thread([this, blocks = std::move(blocks)] {
      try {
        H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);  // per thread: errors come back as exceptions
        chunk_writer.Write(blocks, checker);
      } catch (...) {
        writer_error = std::current_exception();
      }
    });
  }

  // Closes everything of the set being written (datasets before the group).
  void CloseSet() {
    sources.clear();
    for (Handle& h : total_broadband) h.Reset();
    for (Handle* h : {&total_oaspl, &total_dba, &total_band_spl, &total_outside_bands, &total_dba_tonal, &harmonic_scale,
                      &band_scale, &x_scale, &y_scale, &observer_scale, &group})
      h->Reset();
    created = false;
  }

  Hdf5Checker checker{"cannot write " + target, true};
  hid_t Check(hid_t result, const std::string& what) const { return checker.Check(result, what); }
  void StringAttribute(hid_t obj, const char* name, const std::string& value) const {
    checker.WriteStringAttribute(obj, name, value);
  }
  void IntAttribute(hid_t obj, const char* name, const std::vector<int>& values) const {
    checker.WriteIntAttribute(obj, name, values);
  }
  void DoubleAttribute(hid_t obj, const char* name, const std::vector<double>& values) const {
    checker.WriteDoubleAttribute(obj, name, values);
  }

  // A chunked (and, unless compression is 0, deflated) dataset of doubles (or int32 when `integer`) with
  // units, long_name and (for data) _FillValue.
  Handle Create(hid_t loc, const std::string& name, const std::vector<hsize_t>& dims,
                const char* units, const std::string& long_name, bool fill, bool integer = false) const {
    DatasetLayout layout{compression, shape.grid, integer, std::nullopt};
    if (fill) layout.fill = kFill;
    return CreateDataset(checker, loc, name, dims, units, long_name, layout);
  }

  // The shared coordinate writers' datasets (hdf5_variables.hpp): 1-D ones
  // written at once (by process 0 of a parallel file), 2-D ones through Put.
  struct Coordinates final : CoordinateWriter {
    explicit Coordinates(State& state) : s(state) {}
    const Hdf5Checker& checker() const override { return s.checker; }
    Handle Create(hid_t loc, const std::string& name, const std::vector<hsize_t>& dims, const char* units,
                  const std::string& long_name, bool integer) override {
      return s.Create(loc, name, dims, units, long_name, false, integer);
    }
    void Write(hid_t set, const std::vector<hsize_t>& dims, std::vector<double> values,
               const std::string& name) override {
      const std::vector<hsize_t> start(dims.size(), 0);
      if (dims.size() == 1) {
        s.Write(set, start, dims, values, name);
      } else {
        s.Put(set, start, dims, UnzeroedVector<double>(values.begin(), values.end()), name);
      }
    }
    void Write(hid_t set, const std::vector<hsize_t>& dims, std::vector<int> values,
               const std::string& name) override {
      s.Write(set, std::vector<hsize_t>(dims.size(), 0), dims, values, name);
    }
    void Flush() override { s.Submit(false); }
    State& s;
  };

  // Writes `data` (row-major over `count`) at `start` of dataset `set`.
  template <typename T, typename Allocator>
  void Write(hid_t set, const std::vector<hsize_t>& start, const std::vector<hsize_t>& count,
             const std::vector<T, Allocator>& data, const std::string& name) const {
    hsize_t total = 1;
    for (hsize_t c : count) total *= c;
    // A parallel file: every process takes part in every write. Blocks: each
    // process its own (possibly empty) block. Everything else (coordinates,
    // harmonic numbers) holds the same values on every process: process 0
    // writes them, the others an empty selection.
    if (!Serial() && (total == 0 || (!block_write && rank != 0))) {
      const Handle file_space(Check(H5Dget_space(set), name), H5Sclose);
      Check(H5Sselect_none(file_space), name);
      const hsize_t one = 1;
      const Handle memory_space(Check(H5Screate_simple(1, &one, nullptr), name), H5Sclose);
      Check(H5Sselect_none(memory_space), name);
      const hid_t type = std::is_same_v<T, int> ? H5T_NATIVE_INT : H5T_NATIVE_DOUBLE;
      const T dummy{};
      Check(H5Dwrite(set, type, memory_space, file_space, dxpl, &dummy), name);
      return;
    }
    if (total == 0) return;
    const Handle file_space(Check(H5Dget_space(set), name), H5Sclose);
    Check(H5Sselect_hyperslab(file_space, H5S_SELECT_SET, start.data(), nullptr, count.data(), nullptr), name);
    const Handle memory_space(
        Check(H5Screate_simple(static_cast<int>(count.size()), count.data(), nullptr), name), H5Sclose);
    const hid_t type = std::is_same_v<T, int> ? H5T_NATIVE_INT : H5T_NATIVE_DOUBLE;
    if (!Serial()) {  // a collective transfer
      Check(H5Dwrite(set, type, memory_space, file_space, dxpl, data.data()), name);
      return;
    }
    Check(H5Dwrite(set, type, memory_space, file_space, H5P_DEFAULT, data.data()), name);
  }

  void Attach(hid_t set, hid_t scale, unsigned dim, const std::string& name) const {
    Check(H5DSattach_scale(set, scale, dim), "dimension scale of " + name);
  }
  // Attaches the set's spatial dimensions (and harmonic first when 3-D / 2-D by harmonic).
  void AttachSpatial(hid_t set, bool by_harmonic, const std::string& name) const {
    AttachSpatial(set, by_harmonic ? static_cast<hid_t>(harmonic_scale) : -1, name);
  }
  // The same with `first` (harmonic or band; -1: none) as the first dimension.
  void AttachSpatial(hid_t set, hid_t first, const std::string& name) const {
    unsigned d = 0;
    if (first >= 0) Attach(set, first, d++, name);
    if (shape.grid) {
      Attach(set, y_scale, d++, name);
      Attach(set, x_scale, d, name);
    } else {
      Attach(set, observer_scale, d, name);
    }
  }
  std::vector<hsize_t> Spatial(bool by_harmonic) const { return Spatial(by_harmonic ? kmax : 0); }
  // The set's dimensions after a first one of `first` entries (0: none).
  std::vector<hsize_t> Spatial(int first) const {
    std::vector<hsize_t> dims;
    if (first > 0) dims.push_back(static_cast<hsize_t>(first));
    for (std::size_t d : shape.Dimensions()) dims.push_back(d);
    return dims;
  }

  // CF coordinates and grid mapping of a data variable (hdf5_variables.hpp).
  void DataAttributes(hid_t set, bool on_bands = false) const {
    WriteDataCoordinates(checker, set, shape.grid, map_axes, rotor_case->georeference.has_value(),
                         source_sphere ? "x y z theta phi" : "x y z", on_bands);
  }

  void CreateVariables(const Footprint& block) {
    std::vector<const RotorSpectra*> all;
    for (const auto& s : block.rotors) all.push_back(&s);
    for (const auto& s : block.groups) all.push_back(&s);
    kmax = 0;
    for (const RotorSpectra* s : all) kmax = std::max(kmax, s->num_harmonics);
    highest_harmonic = std::max(highest_harmonic, kmax);
    std::vector<int> harmonics(kmax);
    std::iota(harmonics.begin(), harmonics.end(), 1);
    harmonic_scale = Create(group, "harmonic", {static_cast<hsize_t>(kmax)}, "1",
                            "blade-passage harmonic number k", false, true);
    Write(harmonic_scale, {0}, {static_cast<hsize_t>(kmax)}, harmonics, "harmonic");
    Check(H5DSset_scale(harmonic_scale, "harmonic"), "harmonic scale");

    {
      Coordinates coordinates(*this);
      band_scale = WriteBandScale(coordinates, group);
    }
    std::string tags;
    for (const RotorSpectra* s : all) {
      Source src;
      src.tag = SourceTag(s->members);
      tags += (tags.empty() ? "" : ",") + src.tag;
      const std::string& t = src.tag;
      StringAttribute(group, (t + "_label").c_str(), s->label);
      std::vector<int> members;
      for (int m : s->members) members.push_back(m + 1);
      IntAttribute(group, (t + "_members").c_str(), members);
      DoubleAttribute(group, (t + "_blade_passage_frequency_hz").c_str(), {s->blade_passage_hz});
      IntAttribute(group, (t + "_num_harmonics").c_str(), {s->num_harmonics});
      const std::string who = s->members.size() == 1 ? "rotor " + s->label : "rotors " + s->label + " (coherent sum)";
      src.spl = Create(group, "spl_" + t, Spatial(true), "dB", "sound pressure level of harmonic k re 20 uPa, rms, " + who, true);
      DoubleAttribute(src.spl, "reference_pressure_pa", {kReferencePressurePa});
      src.p_cos = Create(group, "p_cos_" + t, Spatial(true), "Pa", "cosine coefficient C_k of the acoustic pressure, " + who, true);
      src.p_sin = Create(group, "p_sin_" + t, Spatial(true), "Pa", "sine coefficient S_k of the acoustic pressure, " + who, true);
      src.frequency = Create(group, "frequency_" + t, Spatial(true), "Hz", "frequency of harmonic k heard by a fixed observer (Doppler-shifted), " + who, true);
      src.oaspl = Create(group, "oaspl_" + t, Spatial(false), "dB", "overall level: energy sum of the harmonics re 20 uPa, " + who, true);
      src.dba = Create(group, "dba_" + t, Spatial(false), "dB(A)", "A-weighted level (IEC 61672-1 at each harmonic's frequency), " + who, true);
      for (Handle* h : {&src.spl, &src.p_cos, &src.p_sin, &src.frequency}) {
        AttachSpatial(*h, true, t);
        DataAttributes(*h);
      }
      for (Handle* h : {&src.oaspl, &src.dba}) {
        AttachSpatial(*h, false, t);
        DataAttributes(*h);
      }
      src.band_spl = Create(group, "band_spl_" + t, Spatial(kNumBands), "dB",
                            "one-third-octave band level re 20 uPa: the harmonics in the band of their received "
                            "frequency, " + who, true);
      AttachSpatial(src.band_spl, band_scale, t);
      DataAttributes(src.band_spl, true);
      src.outside_bands = Create(group, "outside_bands_spl_" + t, Spatial(false), "dB",
                                 "level of the harmonics outside the bands' edges (8.9 Hz .. 22.4 kHz) re 20 uPa, " + who,
                                 true);
      AttachSpatial(src.outside_bands, false, t);
      DataAttributes(src.outside_bands);
      if (source_sphere) {
        // The same harmonics at the reference radius by spherical spreading
        // (amplitude times radius / reference_radius; phase unchanged), as
        // the complex amplitude A_k = C_k - i S_k, p_k(t) = Re(A_k e^{i k w t}).
        const std::string at_ref = " at the reference radius (spherical spreading), " + who;
        src.spl_ref = Create(group, "spl_ref_" + t, Spatial(true), "dB",
                             "sound pressure level of harmonic k re 20 uPa, rms," + at_ref, true);
        DoubleAttribute(src.spl_ref, "reference_pressure_pa", {kReferencePressurePa});
        src.p_ref_real = Create(group, "p_ref_real_" + t, Spatial(true), "Pa",
                                "real part of the complex amplitude C_k - i S_k (peak)" + at_ref, true);
        src.p_ref_imag = Create(group, "p_ref_imag_" + t, Spatial(true), "Pa",
                                "imaginary part of the complex amplitude C_k - i S_k (peak)" + at_ref, true);
        for (Handle* h : {&src.spl_ref, &src.p_ref_real, &src.p_ref_imag}) {
          AttachSpatial(*h, true, t);
          DataAttributes(*h);
        }
      }
      if (per_observer_hub) {
        for (int i = 0; i < 3; ++i) {
          src.hub[i] = Create(group, std::string("retarded_hub_") + "xyz"[i] + "_" + t, Spatial(false), "m",
                              std::string("hub ") + "XYZ"[i] + " at the emission time (first member rotor)", true);
          AttachSpatial(src.hub[i], false, t);
        }
        src.mach = Create(group, "hub_mach_" + t, Spatial(false), "1", "hub Mach number M0 toward the observer", true);
        AttachSpatial(src.mach, false, t);
      }
      sources.push_back(std::move(src));
    }
    StringAttribute(group, "sources", tags);
    total_oaspl = Create(group, "oaspl", Spatial(false), "dB",
                         "overall level of all rotors re 20 uPa (independent sources by energy)", true);
    total_dba = Create(group, "dba", Spatial(false), "dB(A)",
                       "A-weighted level of all rotors (independent sources by energy)", true);
    for (Handle* h : {&total_oaspl, &total_dba}) {
      AttachSpatial(*h, false, "total");
      DataAttributes(*h);
    }
    total_band_spl = Create(group, "band_spl", Spatial(kNumBands), "dB",
                            "one-third-octave band level of all rotors re 20 uPa (independent sources by energy)", true);
    AttachSpatial(total_band_spl, band_scale, "total");
    DataAttributes(total_band_spl, true);
    total_outside_bands = Create(group, "outside_bands_spl", Spatial(false), "dB",
                                 "level of all rotors' harmonics outside the bands' edges re 20 uPa", true);
    AttachSpatial(total_outside_bands, false, "total");
    DataAttributes(total_outside_bands);
    if (broadband) {
      total_dba_tonal = Create(group, "dba_tonal", Spatial(false), "dB(A)",
                               "A-weighted level of all rotors' harmonics alone, without broadband self-noise", true);
      AttachSpatial(total_dba_tonal, false, "total");
      DataAttributes(total_dba_tonal);
      for (int m = 0; m < kBroadbandMechanisms; ++m) {
        if (!mechanism_on[m]) continue;  // no variable for a mechanism no blade selects
        const std::string name = ToString(static_cast<SelfNoiseMechanism>(m));
        total_broadband[m] = Create(group, "band_spl_" + name, Spatial(kNumBands), "dB",
                                    "one-third-octave band level re 20 uPa of the blade rotors' broadband self-noise, "
                                    "mechanism " + name + " (NASA RP-1218)", true);
        AttachSpatial(total_broadband[m], band_scale, "total");
        DataAttributes(total_broadband[m], true);
      }
    }
    created = true;
  }

  // A source sphere's angles per observer (points row-major (phi, theta)) and
  // what a reader needs to place it: radii, frame, the flight state.
  void WriteSourceSphereAxes(const ObserverSet& set) {
    State& s = *this;
    const std::size_t nt = set.theta_deg.size();
    std::vector<double> theta(s.n), phi(s.n);
    for (std::size_t j = 0; j < s.n; ++j) {
      theta[j] = set.theta_deg[j % nt];
      phi[j] = set.phi_deg[j / nt];
    }
    Handle t = s.Create(s.group, "theta", {s.n}, "degree",
                        "polar angle from the nose (flight-path x axis of rotor 1), 0 nose .. 180 tail", false);
    s.Write(t, {0}, {s.n}, theta, "theta");
    s.Attach(t, s.observer_scale, 0, "theta");
    Handle p = s.Create(s.group, "phi", {s.n}, "degree",
                        "roll angle about the flight-path x axis from straight down, positive to starboard", false);
    s.Write(p, {0}, {s.n}, phi, "phi");
    s.Attach(p, s.observer_scale, 0, "phi");
    s.IntAttribute(s.group, "shape_phi_theta", {static_cast<int>(set.phi_deg.size()), static_cast<int>(nt)});
    s.DoubleAttribute(s.group, "radius_m", {set.radius});
    s.DoubleAttribute(s.group, "reference_radius_m", {set.reference_radius});
    s.DoubleAttribute(s.group, "spreading_db", {20.0 * std::log10(set.radius / set.reference_radius)});
    s.DoubleAttribute(s.group, "centre_m", {set.centre[0], set.centre[1], set.centre[2]});
    s.DoubleAttribute(s.group, "heading_deg", {set.heading / kRadPerDeg});
    s.DoubleAttribute(s.group, "flight_path_angle_deg", {set.flight_path_angle / kRadPerDeg});
    s.DoubleAttribute(s.group, "speed_m_s", {set.speed});
    s.DoubleAttribute(s.group, "shaft_pitch_deg", {s.rotor_case->rotors[0].theta0 / kRadPerDeg});
    // The weight the sphere's loads carry in level flight (AAM's load scaling).
    s.DoubleAttribute(s.group, "mean_vertical_thrust_n", {MeanVerticalThrust(s.rotor_case->rotors[0])});
    s.StringAttribute(s.group, "frame",
                      "flight-path axes of rotor 1, moving with its hub: x forward along the heading "
                      "(horizontal), y starboard, z down; for a case flying toward +X, starboard is -Y "
                      "and down is -Z; the advancing blade is on the port side (phi < 0)");
    s.StringAttribute(s.group, "points", "row-major (phi, theta): observer = i_phi * n_theta + i_theta");
  }
};

Hdf5Sink::Hdf5Sink(const std::string& path, const Case& rotor_case, const ModelOptions& options,
                   const std::string& history, const Hdf5Options& hdf5) {
  const int compression = hdf5.compression;
  const Mode mode = options.mode;
  const bool as_printed = options.as_printed;
  if (compression < 0 || compression > 9) {
    throw std::invalid_argument("HDF5 compression: expected a deflate level 0..9, found " +
                                std::to_string(compression));
  }
  // Errors are reported once, by exception, not printed by the library.
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  state_ = std::make_unique<State>(path);
  State& s = *state_;
  s.rotor_case = &rotor_case;
  s.options = options;
  s.broadband = ResolveTerms(rotor_case, options).broadband;
  for (const Rotor& rotor : rotor_case.rotors) {
    if (!rotor.blade) continue;
    const auto on = rotor.blade->self_noise.Mechanisms();
    for (int m = 0; m < kBroadbandMechanisms; ++m) s.mechanism_on[m] = s.mechanism_on[m] || on[static_cast<std::size_t>(m)];
  }
  s.compression = compression;
  // The 1.8 format moves large attributes (the case text) to dense storage.
  const Handle fapl(s.Check(H5Pcreate(H5P_FILE_ACCESS), "file properties"), H5Pclose);
  s.Check(H5Pset_libver_bounds(fapl, H5F_LIBVER_V18, H5F_LIBVER_V18), "file properties");
  std::string create_path = s.output.temp_path();
  // A parallel file: one file, process 0's temporary, opened by every
  // process: every process made its own (empty) AtomicOutputFile above,
  // removed again when the sink goes; process 0's is the file, committed by
  // process 0 only.
  s.parallel = hdf5.parallel;
  if (s.parallel != nullptr) {
    s.rank = s.parallel->rank();
    s.parallel->Broadcast(create_path);
    s.Check(s.parallel->SetFileAccess(fapl), "MPI-IO file access");
    s.dxpl = Handle(s.Check(H5Pcreate(H5P_DATASET_XFER), "transfer properties"), H5Pclose);
    s.Check(s.parallel->SetTransfer(s.dxpl), "collective transfers");
  }
  s.file = Handle(s.Check(H5Fcreate(create_path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, fapl), "create"),
                  H5Fclose);
  WriteRunAttributes(s.checker, s.file, rotor_case, mode, history);
  s.IntAttribute(s.file, "as_printed", {as_printed ? 1 : 0});
  s.StringAttribute(s.file, "units", "SI: m, s, Pa, Hz; levels dB re 20 uPa");
  s.StringAttribute(s.file, "combination",
                    "rotors whose blade-passage frequencies agree (relative 1e-9) add coherently "
                    "(C and S summed) in a group source rotors<a>_<b>; the totals oaspl and dba "
                    "add the independent sources (groups and rotors in no group) by energy");
  // Which noise terms the harmonics hold (summed per harmonic); written for
  // a case with station volumes or a run given --terms (a case without
  // volumes holds the loading term, and its file is as it always was).
  if (const std::string terms = DescribeTerms(rotor_case, options); !terms.empty()) {
    s.StringAttribute(s.file, "terms", terms);
  }
  // Written only for a case that gives the air (a case without it is free
  // field, as in 1969, and its file is as it always was).
  if (const std::string propagation = DescribePropagation(rotor_case, options.free_field); !propagation.empty()) {
    s.StringAttribute(s.file, "propagation", propagation);
    if (!options.free_field && rotor_case.air) {
      const Air& air = *rotor_case.air;
      s.DoubleAttribute(s.file, "air_temperature_c", {air.temperature_k - kZeroCelsiusK});
      s.DoubleAttribute(s.file, "air_relative_humidity_pct", {air.relative_humidity_pct});
      s.DoubleAttribute(s.file, "air_pressure_kpa", {air.pressure_kpa});
    }
    if (!options.free_field && rotor_case.ground) {
      const Ground& g = *rotor_case.ground;
      s.StringAttribute(s.file, "ground", g.rigid() ? "rigid" : "impedance");
      s.DoubleAttribute(s.file, "ground_height_m", {g.height});
      if (!g.rigid()) s.DoubleAttribute(s.file, "ground_flow_resistivity_kpa_s_m2", {g.flow_resistivity_kpa_s_m2});
      if (!rotor_case.ground_surface.empty()) s.StringAttribute(s.file, "ground_surface", rotor_case.ground_surface);
      // Only when not the default, so that a default case's file is unchanged.
      if (!g.rigid() && g.impedance_model != ImpedanceModel::kDelanyBazley)
        s.StringAttribute(s.file, "ground_impedance_model", std::string(ImpedanceModelKey(g.impedance_model)));
    }
  }
}

Hdf5Sink::~Hdf5Sink() = default;

void Hdf5Sink::BeginSet(const ObserverSet& set, bool /*plain*/) {
  State& s = *state_;
  s.Wait();
  s.CloseSet();
  s.shape = Shape(set);
  s.per_observer_hub = set.kind == ObserverSetKind::kList;
  s.source_sphere = set.kind == ObserverSetKind::kSourceSphere;
  s.spreading = s.source_sphere ? set.radius / set.reference_radius : 1.0;
  s.nx = set.x.size();
  s.ny = set.y.size();
  s.n = set.size();
  s.set_names.push_back(set.name);
  s.group = Handle(s.Check(H5Gcreate2(s.file, set.name.c_str(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), set.name),
                   H5Gclose);
  s.StringAttribute(s.group, "kind", ToString(set.kind));
  const Case& rc = *s.rotor_case;
  // For plots: the hub's ground point and the flight direction (rotor 1).
  const Rotor& rotor = rc.rotors[0];
  s.DoubleAttribute(s.group, "hub_ground_m", {rotor.hub_position[0], rotor.hub_position[1]});
  const double vh = std::hypot(rotor.hub_velocity[0], rotor.hub_velocity[1]);
  if (vh > 0) s.DoubleAttribute(s.group, "flight_direction", {rotor.hub_velocity[0] / vh, rotor.hub_velocity[1] / vh});
  s.DoubleAttribute(s.group, "hub_z_m", {rotor.hub_position[2]});
  s.DoubleAttribute(s.group, "hub_speed_m_s", {std::hypot(vh, rotor.hub_velocity[2])});

  const std::optional<Georeference>& geo = rc.georeference;
  State::Coordinates coordinates(s);
  GridScales scales;
  if (set.kind == ObserverSetKind::kGrid) {
    scales = WriteGridScales(coordinates, s.group, set, geo);
    s.DoubleAttribute(s.group, "height_m", {set.z});
  } else {
    s.observer_scale = WriteObserverScale(coordinates, s.group, set);
    if (set.kind == ObserverSetKind::kSphere) {
      s.DoubleAttribute(s.group, "centre_m", {set.centre[0], set.centre[1], set.centre[2]});
      s.DoubleAttribute(s.group, "radius_m", {set.radius});
      std::vector<double> az(s.n), el(s.n);
      for (std::size_t j = 0; j < s.n; ++j) {
        az[j] = set.azimuth[j % set.azimuth.size()] / kRadPerDeg;
        el[j] = set.elevation[j / set.azimuth.size()] / kRadPerDeg;
      }
      Handle a = s.Create(s.group, "azimuth_deg", {s.n}, "degree", "azimuth from +X toward +Y", false);
      s.Write(a, {0}, {s.n}, az, "azimuth_deg");
      s.Attach(a, s.observer_scale, 0, "azimuth_deg");
      Handle e = s.Create(s.group, "elevation_deg", {s.n}, "degree", "elevation above the horizontal", false);
      s.Write(e, {0}, {s.n}, el, "elevation_deg");
      s.Attach(e, s.observer_scale, 0, "elevation_deg");
    }
    if (set.kind == ObserverSetKind::kSourceSphere) s.WriteSourceSphereAxes(set);
  }
  s.map_axes = scales.map_axes && set.kind == ObserverSetKind::kGrid;
  if (geo) WriteMapCoordinates(coordinates, s.group, set, *geo, rc.georeference_origin, scales);
  s.x_scale = std::move(scales.columns);
  s.y_scale = std::move(scales.rows);
}

void Hdf5Sink::WriteBlock(const BlockView& view) {
  State& s = *state_;
  const Footprint& block = view.spectra;
  const std::size_t first = view.first;
  s.Wait();
  if (!s.created) s.CreateVariables(block);
  // From here each process of a parallel file writes its own block.
  s.block_write = true;
  struct Reset {
    bool& flag;
    ~Reset() { flag = false; }
  } reset{s.block_write};
  // The spectra's shapes were checked by ComputeLevels.
  const std::size_t count = block.num_observers();
  // An empty block of a parallel file still takes part in the collective writes.
  if (count == 0 && s.Serial()) return;
  std::vector<hsize_t> start2, count2, start3, count3;
  if (s.shape.grid) {
    if (first % s.nx != 0 || count % s.nx != 0)
      throw std::logic_error("Hdf5Sink: grid blocks must hold whole rows");
    start2 = {first / s.nx, 0};
    count2 = {count / s.nx, s.nx};
  } else {
    start2 = {first};
    count2 = {count};
  }
  start3 = start2;
  count3 = count2;
  start3.insert(start3.begin(), 0);
  count3.insert(count3.begin(), static_cast<hsize_t>(s.kmax));
  std::vector<hsize_t> count_bands = count3;
  count_bands[0] = static_cast<hsize_t>(kNumBands);
  // Observer-major bands to band-major, no level as the fill.
  const auto bands_of = [&](const auto& band_spl_db) {
    const std::size_t nb = static_cast<std::size_t>(kNumBands);
    UnzeroedVector<double> out(nb * count);
    ParallelFor(count, kTransposeGrain, [&](const IndexRange& range) {
      for (std::size_t j = range.begin(); j != range.end(); ++j)
        for (std::size_t b = 0; b < nb; ++b) out[b * count + j] = Stored(band_spl_db[j * nb + b]);
    });
    return out;
  };
  const auto stored = [&](const UnzeroedVector<double>& level_db) {
    UnzeroedVector<double> out(count);
    for (std::size_t j = 0; j < count; ++j) out[j] = Stored(level_db[j]);
    return out;
  };

  // Each dataset's values in its own array, handed to the writer (Put).
  const std::size_t K = static_cast<std::size_t>(s.kmax);
  std::size_t index = 0;
  auto write_source = [&](const RotorSpectra& r) {
    const SourceLevels& levels = view.levels.sources[index];
    State::Source& src = s.sources[index++];
    const std::size_t Ks = static_cast<std::size_t>(r.num_harmonics);
    // Observer-major to harmonic-major, in pieces on the workers, which
    // also write the fill of the harmonics the source lacks (k >= Ks): every
    // element is written here, so the arrays are not zeroed first.
    UnzeroedVector<double> spl(K * count), pc(K * count), ps(K * count), fr(K * count), oa(count), da(count);
    ParallelFor(count, kTransposeGrain, [&](const IndexRange& range) {
      for (std::size_t j = range.begin(); j != range.end(); ++j) {
        for (std::size_t k = 0; k < Ks; ++k) {
          const std::size_t i = j * Ks + k;
          // No level (below the floor, heron/level_floor.hpp): C, S and SPL
          // are all the fill value; the frequency stays (it is well defined).
          const bool none = !std::isfinite(levels.spl_db[i]);
          pc[k * count + j] = none ? kFill : r.p_cos_pa[i];
          ps[k * count + j] = none ? kFill : r.p_sin_pa[i];
          fr[k * count + j] = r.frequency_hz[i];
          spl[k * count + j] = Stored(levels.spl_db[i]);
        }
        for (std::size_t k = Ks; k < K; ++k) {
          pc[k * count + j] = ps[k * count + j] = fr[k * count + j] = spl[k * count + j] = kFill;
        }
        oa[j] = Stored(levels.oaspl_db[j]);
        da[j] = Stored(levels.dba_db[j]);
      }
    });
    s.Put(src.spl, start3, count3, std::move(spl), "spl_" + src.tag);
    s.Put(src.p_cos, start3, count3, std::move(pc), "p_cos_" + src.tag);
    s.Put(src.p_sin, start3, count3, std::move(ps), "p_sin_" + src.tag);
    s.Put(src.frequency, start3, count3, std::move(fr), "frequency_" + src.tag);
    s.Put(src.oaspl, start2, count2, std::move(oa), "oaspl_" + src.tag);
    s.Put(src.dba, start2, count2, std::move(da), "dba_" + src.tag);
    s.Put(src.band_spl, start3, count_bands, bands_of(levels.band_spl_db), "band_spl_" + src.tag);
    s.Put(src.outside_bands, start2, count2, stored(levels.outside_bands_spl_db), "outside_bands_spl_" + src.tag);
    if (s.source_sphere) {
      UnzeroedVector<double> rs(K * count), re(K * count), im(K * count);
      const double shift_db = 20.0 * std::log10(s.spreading);
      ParallelFor(count, kTransposeGrain, [&](const IndexRange& range) {
        for (std::size_t j = range.begin(); j != range.end(); ++j) {
          for (std::size_t k = 0; k < K; ++k) {
            const std::size_t i = j * Ks + k;
            // No level, or no such harmonic: the fill, as in p_cos, p_sin.
            if (k >= Ks || !std::isfinite(levels.spl_db[i])) {
              re[k * count + j] = im[k * count + j] = rs[k * count + j] = kFill;
              continue;
            }
            re[k * count + j] = r.p_cos_pa[i] * s.spreading;
            im[k * count + j] = -r.p_sin_pa[i] * s.spreading;
            rs[k * count + j] = Stored(levels.spl_db[i] + shift_db);
          }
        }
      });
      s.Put(src.spl_ref, start3, count3, std::move(rs), "spl_ref_" + src.tag);
      s.Put(src.p_ref_real, start3, count3, std::move(re), "p_ref_real_" + src.tag);
      s.Put(src.p_ref_imag, start3, count3, std::move(im), "p_ref_imag_" + src.tag);
    }
    if (s.per_observer_hub) {
      for (int i = 0; i < 3; ++i) {
        UnzeroedVector<double> column(count);
        for (std::size_t j = 0; j < count; ++j) column[j] = r.retarded_hub[j * 3 + i];
        s.Put(src.hub[i], start2, count2, std::move(column), "retarded_hub");
      }
      s.Put(src.mach, start2, count2, r.hub_mach, "hub_mach");
    }
  };
  for (const auto& r : block.rotors) write_source(r);
  for (const auto& g : block.groups) write_source(g);
  UnzeroedVector<double> total_oa(count), total_da(count);
  for (std::size_t j = 0; j < count; ++j) {
    total_oa[j] = Stored(view.levels.total_oaspl_db[j]);
    total_da[j] = Stored(view.levels.total_dba_db[j]);
  }
  s.Put(s.total_oaspl, start2, count2, std::move(total_oa), "oaspl");
  s.Put(s.total_dba, start2, count2, std::move(total_da), "dba");
  s.Put(s.total_band_spl, start3, count_bands, bands_of(view.levels.total_band_spl_db), "band_spl");
  s.Put(s.total_outside_bands, start2, count2, stored(view.levels.total_outside_bands_spl_db), "outside_bands_spl");
  if (s.broadband) {
    s.Put(s.total_dba_tonal, start2, count2, stored(view.levels.total_dba_tonal_db), "dba_tonal");
    const std::size_t per = count * static_cast<std::size_t>(kNumBands);
    for (int m = 0; m < kBroadbandMechanisms; ++m) {
      if (!s.mechanism_on[m]) continue;
      const std::string name = "band_spl_" + std::string(ToString(static_cast<SelfNoiseMechanism>(m)));
      s.Put(s.total_broadband[m], start3, count_bands,
            bands_of(view.levels.total_broadband_band_spl_db.data() + static_cast<std::size_t>(m) * per), name);
    }
  }
  s.Submit(true);
}

// All of the file but its rename: a failure here leaves every output
// uncommitted (RunCase closes every sink before any commits).
bool Hdf5Sink::Close(const ConvergenceSummary& convergence) {
  State& s = *state_;
  if (s.closed) return true;
  s.Wait();
  std::string names;
  for (const std::string& n : s.set_names) names += (names.empty() ? "" : ",") + n;
  s.StringAttribute(s.file, "observer_sets", names);
  s.StringAttribute(s.file, "convergence", convergence.criterion);
  const ModelScope scope = DescribeModelScope(*s.rotor_case, s.options, s.highest_harmonic);
  s.StringAttribute(s.file, "observer_frame", scope.observer_frame);
  s.StringAttribute(s.file, "noise_terms", scope.noise_terms);
  s.StringAttribute(s.file, "harmonics", scope.harmonics);
  s.StringAttribute(s.file, "model_scope", scope.Summary());
  s.CloseSet();
  s.Check(H5Fflush(s.file, H5F_SCOPE_GLOBAL), "flush");
  s.file.Reset();
  if (!s.Serial()) s.dxpl.Reset();  // closed on every process
  s.closed = true;
  return true;
}

void Hdf5Sink::Finish(const ConvergenceSummary& convergence) {
  State& s = *state_;
  Close(convergence);
  if (!s.Serial() && s.rank != 0) return;  // process 0 owns the file
  s.output.Commit();
}

}  // namespace heron
