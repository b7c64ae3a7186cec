// One way of using the HDF5 C API for everything that writes or reads HDF5
// (results writer, sweep merger, exporter): identifiers that close
// themselves, failures reported once as exceptions that name what failed,
// and whole attributes written and read in one call.
//
//   const Hdf5Checker check("cannot write " + path, true);
//   Hdf5Handle file(check.Check(H5Fcreate(...), "create"), H5Fclose);
//   check.WriteStringAttribute(file, "Conventions", "CF-1.8");
//   // a failure throws "cannot write out.h5: attribute Conventions: <HDF5's reason>"
#pragma once

#include <hdf5.h>

#include <optional>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace heron {

// Owns one HDF5 identifier and closes it with the matching H5?close
// (H5Fclose, H5Gclose, H5Dclose, ...). An invalid identifier (negative, as a
// failed call returns it) is never closed. Converts to hid_t, so a handle
// goes straight into the C API.
class Hdf5Handle {
 public:
  using Close = herr_t (*)(hid_t);

  Hdf5Handle() = default;
  Hdf5Handle(hid_t id, Close close) : id_(id), close_(close) {}
  Hdf5Handle(Hdf5Handle&& other) noexcept
      : id_(std::exchange(other.id_, H5I_INVALID_HID)), close_(other.close_) {}
  Hdf5Handle& operator=(Hdf5Handle&& other) noexcept {
    if (this != &other) {
      Reset();
      id_ = std::exchange(other.id_, H5I_INVALID_HID);
      close_ = other.close_;
    }
    return *this;
  }
  Hdf5Handle(const Hdf5Handle&) = delete;
  Hdf5Handle& operator=(const Hdf5Handle&) = delete;
  ~Hdf5Handle() { Reset(); }

  // Closes the identifier now (objects must close before their file).
  void Reset() {
    if (id_ >= 0 && close_ != nullptr) close_(id_);
    id_ = H5I_INVALID_HID;
  }
  hid_t get() const { return id_; }
  bool valid() const { return id_ >= 0; }
  operator hid_t() const { return id_; }

 private:
  hid_t id_ = H5I_INVALID_HID;
  Close close_ = nullptr;
};

// The most specific message on HDF5's error stack ("HDF5 library error" if
// the stack holds none).
std::string Hdf5Reason();

// HDF5 prints an error stack for every failed call unless told not to; while
// one of these lives, it does not (the failures are reported as exceptions).
class QuietHdf5 {
 public:
  QuietHdf5() {
    H5Eget_auto2(H5E_DEFAULT, &func_, &data_);
    H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  }
  ~QuietHdf5() { H5Eset_auto2(H5E_DEFAULT, func_, data_); }
  QuietHdf5(const QuietHdf5&) = delete;
  QuietHdf5& operator=(const QuietHdf5&) = delete;

 private:
  H5E_auto2_t func_ = nullptr;
  void* data_ = nullptr;
};

// Checks HDF5 results for one file (or task) and throws std::runtime_error
// with "<context>: <what>" and, when `with_reason`, ": <Hdf5Reason()>"; an
// empty context or what is left out with its ": ".
class Hdf5Checker {
 public:
  explicit Hdf5Checker(std::string context = {}, bool with_reason = false)
      : context_(std::move(context)), with_reason_(with_reason) {}

  const std::string& context() const { return context_; }

  // `result` (an identifier or status) unless negative, the HDF5 failure.
  template <typename T>
  T Check(T result, const std::string& what) const {
    if (result < 0) Fail(what);
    return result;
  }
  [[noreturn]] void Fail(const std::string& what) const { throw std::runtime_error(Message(what)); }
  std::string Message(const std::string& what) const;

  // Whole attributes of `object` (a file, group or dataset), created or
  // replaced; a failure is "attribute <name>".
  void WriteStringAttribute(hid_t object, const std::string& name, const std::string& value) const;
  void WriteIntAttribute(hid_t object, const std::string& name, const std::vector<int>& values) const;
  void WriteDoubleAttribute(hid_t object, const std::string& name,
                            const std::vector<double>& values) const;

  // Attributes as read back; nullopt when absent. `where` names the object
  // in messages ("/ground", "/ground/oaspl"): "<where> attribute <name>: ...".
  // A string attribute: fixed- or variable-length, scalar or one element.
  std::optional<std::string> ReadStringAttribute(hid_t object, const std::string& where,
                                                 const std::string& name) const;
  // A numeric attribute (integer or float, any size) as doubles.
  std::optional<std::vector<double>> ReadNumericAttribute(hid_t object, const std::string& where,
                                                          const std::string& name) const;
  // A numeric attribute that must hold one number.
  std::optional<double> ReadScalarAttribute(hid_t object, const std::string& where,
                                            const std::string& name) const;

 private:
  std::string context_;
  bool with_reason_ = false;
};

}  // namespace heron
