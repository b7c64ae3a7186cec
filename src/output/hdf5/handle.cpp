#include "output/hdf5/handle.hpp"

#include <hdf5_hl.h>

#include <algorithm>

namespace heron {

std::string Hdf5Reason() {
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

std::string Hdf5Checker::Message(const std::string& what) const {
  std::string text = context_;
  const auto append = [&text](const std::string& part) {
    if (part.empty()) return;
    if (!text.empty()) text += ": ";
    text += part;
  };
  append(what);
  if (with_reason_) append(Hdf5Reason());
  return text;
}

void Hdf5Checker::WriteStringAttribute(hid_t object, const std::string& name,
                                       const std::string& value) const {
  Check(H5LTset_attribute_string(object, ".", name.c_str(), value.c_str()), "attribute " + name);
}

void Hdf5Checker::WriteIntAttribute(hid_t object, const std::string& name,
                                    const std::vector<int>& values) const {
  Check(H5LTset_attribute_int(object, ".", name.c_str(), values.data(), values.size()),
        "attribute " + name);
}

void Hdf5Checker::WriteDoubleAttribute(hid_t object, const std::string& name,
                                       const std::vector<double>& values) const {
  Check(H5LTset_attribute_double(object, ".", name.c_str(), values.data(), values.size()),
        "attribute " + name);
}

std::optional<std::string> Hdf5Checker::ReadStringAttribute(hid_t object, const std::string& where,
                                                            const std::string& name) const {
  if (H5Aexists(object, name.c_str()) <= 0) return std::nullopt;
  const std::string subject = where + " attribute " + name + ": ";
  Hdf5Handle attribute(H5Aopen(object, name.c_str(), H5P_DEFAULT), H5Aclose);
  Hdf5Handle type(H5Aget_type(attribute.get()), H5Tclose);
  if (!attribute.valid() || !type.valid() || H5Tget_class(type.get()) != H5T_STRING) {
    Fail(subject + "expected a string attribute");
  }
  Hdf5Handle space(H5Aget_space(attribute.get()), H5Sclose);
  if (H5Sget_simple_extent_npoints(space.get()) != 1) Fail(subject + "expected one string");
  std::string value;
  if (H5Tis_variable_str(type.get()) > 0) {
    Hdf5Handle memory(H5Tcopy(H5T_C_S1), H5Tclose);
    H5Tset_size(memory.get(), H5T_VARIABLE);
    H5Tset_cset(memory.get(), H5Tget_cset(type.get()));
    char* text = nullptr;
    if (H5Aread(attribute.get(), memory.get(), &text) < 0) Fail(subject + "cannot read it");
    if (text != nullptr) value = text;
    H5free_memory(text);
  } else {
    const std::size_t size = H5Tget_size(type.get());
    Hdf5Handle memory(H5Tcopy(H5T_C_S1), H5Tclose);
    H5Tset_size(memory.get(), size);
    H5Tset_strpad(memory.get(), H5T_STR_NULLPAD);
    H5Tset_cset(memory.get(), H5Tget_cset(type.get()));
    std::string buffer(size, '\0');
    if (H5Aread(attribute.get(), memory.get(), buffer.data()) < 0) Fail(subject + "cannot read it");
    value = buffer.substr(0, buffer.find('\0'));
    if (H5Tget_strpad(type.get()) == H5T_STR_SPACEPAD) {
      value.erase(value.find_last_not_of(' ') + 1);
    }
  }
  return value;
}

std::optional<std::vector<double>> Hdf5Checker::ReadNumericAttribute(
    hid_t object, const std::string& where, const std::string& name) const {
  if (H5Aexists(object, name.c_str()) <= 0) return std::nullopt;
  const std::string subject = where + " attribute " + name + ": ";
  Hdf5Handle attribute(H5Aopen(object, name.c_str(), H5P_DEFAULT), H5Aclose);
  Hdf5Handle type(H5Aget_type(attribute.get()), H5Tclose);
  const H5T_class_t type_class = H5Tget_class(type.get());
  if (type_class != H5T_INTEGER && type_class != H5T_FLOAT) {
    Fail(subject + "expected a numeric attribute");
  }
  Hdf5Handle space(H5Aget_space(attribute.get()), H5Sclose);
  const hssize_t count = H5Sget_simple_extent_npoints(space.get());
  std::vector<double> values(static_cast<std::size_t>(std::max<hssize_t>(count, 0)));
  if (count > 0 && H5Aread(attribute.get(), H5T_NATIVE_DOUBLE, values.data()) < 0) {
    Fail(subject + "cannot read it");
  }
  return values;
}

std::optional<double> Hdf5Checker::ReadScalarAttribute(hid_t object, const std::string& where,
                                                       const std::string& name) const {
  const auto values = ReadNumericAttribute(object, where, name);
  if (!values) return std::nullopt;
  if (values->size() != 1) Fail(where + " attribute " + name + ": expected one number");
  return values->front();
}

}  // namespace heron
