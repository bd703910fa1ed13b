// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// A thin layer over the HDF5 C API for the few things results.h5 needs:
// groups, n-dimensional numeric datasets, string arrays and attributes. Every
// HDF5 call is checked; a failure throws IoError naming the file and the
// object, with HDF5's own description of the error.
#include <hdf5.h>

#include <filesystem>
#include <string>
#include <vector>

namespace tessera::detail {

/// Owns one HDF5 identifier and closes it with the matching H5*close.
class H5Id {
 public:
  using Closer = herr_t (*)(hid_t);
  H5Id() = default;
  H5Id(hid_t id, Closer closer) : id_(id), closer_(closer) {}
  ~H5Id() { reset(); }
  H5Id(H5Id&& other) noexcept : id_(other.id_), closer_(other.closer_) { other.id_ = -1; }
  H5Id& operator=(H5Id&& other) noexcept;
  H5Id(const H5Id&) = delete;
  H5Id& operator=(const H5Id&) = delete;

  hid_t get() const { return id_; }
  /// Closes now and returns HDF5's status (close may flush, so it can fail).
  herr_t close();

 private:
  void reset();
  hid_t id_ = -1;
  Closer closer_ = nullptr;
};

/// A new HDF5 file, created (truncated) at `path` for serial access.
/// `name` is what error messages call it (the final name of an atomic write).
class H5Writer {
 public:
  H5Writer(const std::filesystem::path& path, std::string name);
  ~H5Writer();
  H5Writer(const H5Writer&) = delete;
  H5Writer& operator=(const H5Writer&) = delete;

  hid_t root() const { return file_.get(); }
  H5Id create_group(hid_t parent, const std::string& name);
  H5Id open_dataset(hid_t parent, const std::string& name);

  /// Row-major datasets; `dims` multiply to the data's size.
  void write_doubles(hid_t parent, const std::string& name, const double* data,
                     const std::vector<hsize_t>& dims);
  void write_ints(hid_t parent, const std::string& name, const int* data,
                  const std::vector<hsize_t>& dims);
  void write_strings(hid_t parent, const std::string& name, const std::vector<std::string>& items);

  void attribute_doubles(hid_t object, const std::string& name, const std::vector<double>& values);
  void attribute_int(hid_t object, const std::string& name, int value);
  void attribute_double(hid_t object, const std::string& name, double value);
  void attribute_strings(hid_t object, const std::string& name,
                         const std::vector<std::string>& items);
  void attribute_string(hid_t object, const std::string& name, const std::string& value);

  /// Closes the file, reporting errors of the final flush.
  void close();

 private:
  hid_t check(hid_t id, const std::string& what) const;
  void check_status(herr_t status, const std::string& what) const;
  [[noreturn]] void fail(const std::string& what) const;
  H5Id string_type() const;
  H5Id simple_space(const std::vector<hsize_t>& dims) const;
  void write_dataset(hid_t parent, const std::string& name, hid_t file_type, hid_t memory_type,
                     const void* data, const std::vector<hsize_t>& dims);
  void write_attribute(hid_t object, const std::string& name, hid_t file_type, hid_t memory_type,
                       const void* data, const std::vector<hsize_t>& dims);

  std::string name_;
  H5E_auto2_t saved_handler_ = nullptr;
  void* saved_handler_data_ = nullptr;
  H5Id file_;
};

}  // namespace tessera::detail
