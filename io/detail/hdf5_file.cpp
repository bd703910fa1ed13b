// SPDX-License-Identifier: GPL-3.0-or-later
#include "io/detail/hdf5_file.hpp"

#include <utility>

#include "io/errors.hpp"

namespace tessera::detail {
namespace {

// HDF5's error stack, innermost entry first: that is the one that says what
// actually went wrong ("unable to open file ... No such file or directory").
herr_t first_description(unsigned n, const H5E_error2_t* error, void* out) {
  auto* text = static_cast<std::string*>(out);
  if (n == 0 && error->desc != nullptr) *text = error->desc;
  return 0;
}

std::string hdf5_error_text() {
  std::string text;
  H5Ewalk2(H5E_DEFAULT, H5E_WALK_UPWARD, first_description, &text);
  H5Eclear2(H5E_DEFAULT);
  return text.empty() ? "HDF5 error" : text;
}

std::vector<const char*> c_strings(const std::vector<std::string>& items) {
  std::vector<const char*> pointers;
  pointers.reserve(items.size());
  for (const auto& s : items) pointers.push_back(s.c_str());
  return pointers;
}

hsize_t element_count(const std::vector<hsize_t>& dims) {
  hsize_t count = 1;
  for (hsize_t d : dims) count *= d;
  return count;
}

}  // namespace

H5Id& H5Id::operator=(H5Id&& other) noexcept {
  if (this != &other) {
    reset();
    id_ = std::exchange(other.id_, -1);
    closer_ = other.closer_;
  }
  return *this;
}

herr_t H5Id::close() {
  if (id_ < 0) return 0;
  const herr_t status = closer_(id_);
  id_ = -1;
  return status;
}

void H5Id::reset() {
  if (id_ >= 0) closer_(id_);  // errors on this path are already being reported
  id_ = -1;
}

H5Writer::H5Writer(const std::filesystem::path& path, std::string name) : name_(std::move(name)) {
  // HDF5 prints its error stack to stderr by default; the message goes into
  // the IoError instead, so printing is off while this file is open.
  H5Eget_auto2(H5E_DEFAULT, &saved_handler_, &saved_handler_data_);
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  const hid_t id = H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
  if (id < 0) {
    H5Eset_auto2(H5E_DEFAULT, saved_handler_, saved_handler_data_);
    fail("create the file");
  }
  file_ = H5Id(id, H5Fclose);
}

H5Writer::~H5Writer() {
  file_ = H5Id();
  H5Eset_auto2(H5E_DEFAULT, saved_handler_, saved_handler_data_);
}

void H5Writer::fail(const std::string& what) const {
  throw IoError("cannot write " + name_ + ": HDF5 could not " + what + ": " + hdf5_error_text());
}

hid_t H5Writer::check(hid_t id, const std::string& what) const {
  if (id < 0) fail(what);
  return id;
}

void H5Writer::check_status(herr_t status, const std::string& what) const {
  if (status < 0) fail(what);
}

H5Id H5Writer::create_group(hid_t parent, const std::string& name) {
  return H5Id(check(H5Gcreate2(parent, name.c_str(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT),
                    "create group " + name),
              H5Gclose);
}

H5Id H5Writer::open_dataset(hid_t parent, const std::string& name) {
  return H5Id(check(H5Dopen2(parent, name.c_str(), H5P_DEFAULT), "open dataset " + name), H5Dclose);
}

H5Id H5Writer::string_type() const {
  // Variable-length UTF-8: names of any length, read as str by h5py.
  H5Id type(check(H5Tcopy(H5T_C_S1), "copy the string type"), H5Tclose);
  check_status(H5Tset_size(type.get(), H5T_VARIABLE), "make a variable-length string type");
  check_status(H5Tset_cset(type.get(), H5T_CSET_UTF8), "set the UTF-8 character set");
  return type;
}

H5Id H5Writer::simple_space(const std::vector<hsize_t>& dims) const {
  return H5Id(check(H5Screate_simple(static_cast<int>(dims.size()), dims.data(), nullptr),
                    "create a dataspace"),
              H5Sclose);
}

void H5Writer::write_dataset(hid_t parent, const std::string& name, hid_t file_type,
                             hid_t memory_type, const void* data,
                             const std::vector<hsize_t>& dims) {
  H5Id space = simple_space(dims);
  H5Id set(check(H5Dcreate2(parent, name.c_str(), file_type, space.get(), H5P_DEFAULT, H5P_DEFAULT,
                            H5P_DEFAULT),
                 "create dataset " + name),
           H5Dclose);
  // An empty dataset still records its shape (e.g. 0 x 5 for a curve with
  // no converged point); there is nothing to transfer.
  if (element_count(dims) > 0) {
    check_status(H5Dwrite(set.get(), memory_type, H5S_ALL, H5S_ALL, H5P_DEFAULT, data),
                 "write dataset " + name);
  }
  check_status(set.close(), "close dataset " + name);
}

void H5Writer::write_attribute(hid_t object, const std::string& name, hid_t file_type,
                               hid_t memory_type, const void* data,
                               const std::vector<hsize_t>& dims) {
  H5Id space = dims.empty() ? H5Id(check(H5Screate(H5S_SCALAR), "create a dataspace"), H5Sclose)
                            : simple_space(dims);
  H5Id attribute(
      check(H5Acreate2(object, name.c_str(), file_type, space.get(), H5P_DEFAULT, H5P_DEFAULT),
            "create attribute " + name),
      H5Aclose);
  if (dims.empty() || element_count(dims) > 0) {
    check_status(H5Awrite(attribute.get(), memory_type, data), "write attribute " + name);
  }
  check_status(attribute.close(), "close attribute " + name);
}

void H5Writer::write_doubles(hid_t parent, const std::string& name, const double* data,
                             const std::vector<hsize_t>& dims) {
  write_dataset(parent, name, H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, data, dims);
}

void H5Writer::write_ints(hid_t parent, const std::string& name, const int* data,
                          const std::vector<hsize_t>& dims) {
  write_dataset(parent, name, H5T_STD_I32LE, H5T_NATIVE_INT, data, dims);
}

void H5Writer::write_strings(hid_t parent, const std::string& name,
                             const std::vector<std::string>& items) {
  const H5Id type = string_type();
  const auto pointers = c_strings(items);
  write_dataset(parent, name, type.get(), type.get(), pointers.data(), {items.size()});
}

void H5Writer::attribute_doubles(hid_t object, const std::string& name,
                                 const std::vector<double>& values) {
  write_attribute(object, name, H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, values.data(), {values.size()});
}

void H5Writer::attribute_int(hid_t object, const std::string& name, int value) {
  write_attribute(object, name, H5T_STD_I32LE, H5T_NATIVE_INT, &value, {});
}

void H5Writer::attribute_double(hid_t object, const std::string& name, double value) {
  write_attribute(object, name, H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, &value, {});
}

void H5Writer::attribute_strings(hid_t object, const std::string& name,
                                 const std::vector<std::string>& items) {
  const H5Id type = string_type();
  const auto pointers = c_strings(items);
  write_attribute(object, name, type.get(), type.get(), pointers.data(), {items.size()});
}

void H5Writer::attribute_string(hid_t object, const std::string& name, const std::string& value) {
  const H5Id type = string_type();
  const char* pointer = value.c_str();
  write_attribute(object, name, type.get(), type.get(), &pointer, {});
}

void H5Writer::close() {
  check_status(file_.close(), "close the file");
}

}  // namespace tessera::detail
