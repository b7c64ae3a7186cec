// HDF5 output (layout in README.md): the case and run description as root
// attributes, observer positions on an `observer` dimension scale, and one
// group `rotor_<label>` per rotor or coherent group with (observer, harmonic)
// arrays. Every dataset has `units` and `long_name`, and dimension scales
// make the file readable as netCDF-4 (xarray, ncdump).

#include <hdf5.h>
#include <hdf5_hl.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <numeric>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "heron/writers.hpp"

namespace heron {
namespace {

// Owns one HDF5 identifier and closes it with the matching H5?close.
class Handle {
 public:
  Handle(hid_t id, herr_t (*close)(hid_t)) : id_(id), close_(close) {}
  Handle(Handle&& other) noexcept : id_(std::exchange(other.id_, -1)), close_(other.close_) {}
  Handle(const Handle&) = delete;
  Handle& operator=(const Handle&) = delete;
  ~Handle() {
    if (id_ >= 0) close_(id_);
  }
  operator hid_t() const { return id_; }

 private:
  hid_t id_;
  herr_t (*close_)(hid_t);
};

// The most specific message on HDF5's error stack (e.g. "unable to open
// file: ... error message = 'Permission denied'").
std::string HdfReason() {
  std::string reason;
  H5Ewalk2(
      H5E_DEFAULT, H5E_WALK_UPWARD,
      [](unsigned n, const H5E_error2_t* e, void* data) -> herr_t {
        if (n == 0 && e->desc != nullptr) *static_cast<std::string*>(data) = e->desc;
        return 0;
      },
      &reason);
  return reason.empty() ? "HDF5 library error" : reason;
}

class Hdf5File {
 public:
  explicit Hdf5File(std::string target) : target_(std::move(target)) {}

  // Throws, naming the target file, what was being written and why.
  hid_t Check(hid_t result, const std::string& what) const {
    if (result < 0) {
      throw std::runtime_error("cannot write " + target_ + ": " + what + ": " + HdfReason());
    }
    return result;
  }

  void StringAttribute(hid_t obj, const char* name, const std::string& value) const {
    Check(H5LTset_attribute_string(obj, ".", name, value.c_str()),
          std::string("attribute ") + name);
  }
  void IntAttribute(hid_t obj, const char* name, const std::vector<int>& values) const {
    Check(H5LTset_attribute_int(obj, ".", name, values.data(), values.size()),
          std::string("attribute ") + name);
  }
  void DoubleAttribute(hid_t obj, const char* name, double value) const {
    Check(H5LTset_attribute_double(obj, ".", name, &value, 1), std::string("attribute ") + name);
  }

  // A dataset of `rows` (x `cols` when cols > 0) doubles or ints, with its
  // units and long name; the caller attaches dimension scales.
  template <typename T>
  Handle Dataset(hid_t loc, const char* name, hsize_t rows, hsize_t cols,
                 const std::vector<T>& data, const char* units,
                 const std::string& long_name) const {
    const bool is_double = std::is_same_v<T, double>;
    const hsize_t dims[2] = {rows, cols};
    const Handle space(Check(H5Screate_simple(cols > 0 ? 2 : 1, dims, nullptr), name), H5Sclose);
    const hid_t file_type = is_double ? H5T_IEEE_F64LE : H5T_STD_I32LE;
    const hid_t memory_type = is_double ? H5T_NATIVE_DOUBLE : H5T_NATIVE_INT;
    Handle set(
        Check(H5Dcreate2(loc, name, file_type, space, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), name),
        H5Dclose);
    if (!data.empty()) {
      Check(H5Dwrite(set, memory_type, H5S_ALL, H5S_ALL, H5P_DEFAULT, data.data()), name);
    }
    StringAttribute(set, "units", units);
    StringAttribute(set, "long_name", long_name);
    return set;
  }

  void Attach(hid_t set, hid_t scale, unsigned dim, const char* name) const {
    Check(H5DSattach_scale(set, scale, dim), std::string("dimension scale of ") + name);
  }

  const std::string& target() const { return target_; }

 private:
  std::string target_;
};

std::vector<int> OneTo(std::size_t n) {
  std::vector<int> v(n);
  std::iota(v.begin(), v.end(), 1);
  return v;
}

void WriteSpectra(const Hdf5File& h5, hid_t file, hid_t observer_scale, std::size_t J,
                  const RotorSpectra& s) {
  const std::size_t K = static_cast<std::size_t>(s.num_harmonics);
  if (s.frequency_hz.size() != J * K || s.p_cos_pa.size() != J * K || s.p_sin_pa.size() != J * K ||
      s.retarded_hub.size() != J * 3 || s.hub_mach.size() != J) {
    throw std::runtime_error("cannot write " + h5.target() + ": rotor " + s.label +
                             ": spectra do not match the observers");
  }
  const std::string group_name = "rotor_" + s.label;
  const Handle group(
      h5.Check(H5Gcreate2(file, group_name.c_str(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT),
               group_name),
      H5Gclose);
  h5.StringAttribute(group, "label", s.label);
  std::vector<int> members;
  for (int m : s.members) members.push_back(m + 1);  // 1-based, as in the input
  h5.IntAttribute(group, "members", members);
  h5.DoubleAttribute(group, "blade_passage_frequency_hz", s.blade_passage_hz);

  const Handle harmonic = h5.Dataset(group, "harmonic", K, 0, OneTo(K), "1",
                                     "harmonic number k of the blade-passage frequency");
  h5.Check(H5DSset_scale(harmonic, "harmonic"), "harmonic scale");

  std::vector<double> spl(J * K), amplitude(J * K);
  for (std::size_t j = 0; j < J; ++j) {
    for (std::size_t k = 1; k <= K; ++k) {
      spl[j * K + k - 1] = s.SplDb(static_cast<int>(j), static_cast<int>(k));
      amplitude[j * K + k - 1] = s.Amplitude(static_cast<int>(j), static_cast<int>(k));
    }
  }
  struct Table {
    const char* name;
    const std::vector<double>& data;
    const char* units;
    const char* long_name;
  };
  const Table tables[] = {
      {"frequency", s.frequency_hz, "Hz", "frequency heard by the observer (Doppler-shifted)"},
      {"p_cos", s.p_cos_pa, "Pa", "cosine coefficient C_k of the acoustic pressure"},
      {"p_sin", s.p_sin_pa, "Pa", "sine coefficient S_k of the acoustic pressure"},
      {"spl", spl, "dB re 20 uPa", "sound pressure level of harmonic k (rms)"},
      {"amplitude", amplitude, "Pa", "peak amplitude of harmonic k, hypot(C_k, S_k)"},
  };
  for (const Table& t : tables) {
    const Handle set = h5.Dataset(group, t.name, J, K, t.data, t.units, t.long_name);
    h5.Attach(set, observer_scale, 0, t.name);
    h5.Attach(set, harmonic, 1, t.name);
  }

  const char* hub_names[3] = {"retarded_hub_x", "retarded_hub_y", "retarded_hub_z"};
  for (std::size_t i = 0; i < 3; ++i) {
    std::vector<double> column(J);
    for (std::size_t j = 0; j < J; ++j) column[j] = s.retarded_hub[j * 3 + i];
    const std::string long_name =
        std::string("hub ") + "XYZ"[i] + " (fixed axes) at the emission time, first member rotor";
    const Handle set = h5.Dataset(group, hub_names[i], J, 0, column, "m", long_name);
    h5.Attach(set, observer_scale, 0, hub_names[i]);
  }
  const Handle mach = h5.Dataset(group, "hub_mach", J, 0, s.hub_mach, "1",
                                 "hub Mach number M0 toward the observer");
  h5.Attach(mach, observer_scale, 0, "hub_mach");
}

void WriteFile(const Hdf5File& h5, const std::string& temp, const RotorCase& rotor_case,
               const Footprint& footprint) {
  // The full case text can pass the 64 KiB limit of an attribute in the
  // 1.6 file format; the 1.8 format (read by every current HDF5 and
  // netCDF-4) moves large attributes to dense storage.
  const Handle fapl(h5.Check(H5Pcreate(H5P_FILE_ACCESS), "file properties"), H5Pclose);
  h5.Check(H5Pset_libver_bounds(fapl, H5F_LIBVER_V18, H5F_LIBVER_V18), "file properties");
  const Handle file(h5.Check(H5Fcreate(temp.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, fapl), "create"),
                    H5Fclose);

  h5.StringAttribute(file, "title", rotor_case.title);
  h5.StringAttribute(file, "program", "heron");
  h5.StringAttribute(file, "version", ProgramVersion());
  h5.StringAttribute(file, "mode", ToString(footprint.mode));
  h5.IntAttribute(file, "as_printed", {footprint.as_printed ? 1 : 0});
  h5.StringAttribute(file, "case_file", rotor_case.source_name);
  h5.StringAttribute(file, "case_format", rotor_case.source_format);
  h5.StringAttribute(file, "case_text", rotor_case.source_text);
  h5.StringAttribute(file, "units", "SI: m, s, Pa, Hz; levels dB re 20 uPa");
  h5.StringAttribute(file, "convergence", footprint.convergence.criterion);

  const std::size_t J = rotor_case.observers.size();
  const Handle observer =
      h5.Dataset(file, "observer", J, 0, OneTo(J), "1", "observer number, in input order");
  h5.Check(H5DSset_scale(observer, "observer"), "observer scale");
  const char* axis_names[3] = {"x", "y", "z"};
  for (std::size_t i = 0; i < 3; ++i) {
    std::vector<double> column(J);
    for (std::size_t j = 0; j < J; ++j) column[j] = rotor_case.observers[j].position[i];
    const std::string long_name = std::string("observer ") + "XYZ"[i] + " (fixed axes, Z up)";
    const Handle set = h5.Dataset(file, axis_names[i], J, 0, column, "m", long_name);
    h5.Attach(set, observer, 0, axis_names[i]);
  }

  for (const auto& s : footprint.rotors) WriteSpectra(h5, file, observer, J, s);
  for (const auto& s : footprint.groups) WriteSpectra(h5, file, observer, J, s);
  h5.Check(H5Fflush(file, H5F_SCOPE_GLOBAL), "flush");
}

}  // namespace

void WriteHdf5(const RotorCase& rotor_case, const Footprint& footprint, const std::string& path) {
  // Errors are reported once, by exception, not printed by the library.
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  // Written beside the target, then renamed: a reader never sees half a file
  // and an existing target survives a failure.
  const std::string temp = path + ".tmp." + std::to_string(::getpid());
  const Hdf5File h5(path);
  try {
    WriteFile(h5, temp, rotor_case, footprint);
    if (std::rename(temp.c_str(), path.c_str()) != 0) {
      throw std::runtime_error("cannot write " + path + ": " + std::strerror(errno));
    }
  } catch (...) {
    std::remove(temp.c_str());
    throw;
  }
}

}  // namespace heron
