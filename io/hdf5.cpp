// SPDX-License-Identifier: GPL-3.0-or-later
// results.h5, written serially by one process:
//   /                        attributes format_version (int); tessera_version,
//                            tessera_commit, tessera_libraries (strings)
//   /mesh/points             n x 3 double, µm
//   /mesh/tetrahedra         m x 4 int, node indices
//   /mesh/tet_region         m int, index into region_names
//   /mesh/region_names       string per region; region_materials likewise
//   /mesh/contacts/<name>    int node indices
//   /curves/<sweep>          rows x columns double; attribute columns (as the CSV)
//   /fields/<sweep>          attribute contacts (strings)
//   /fields/<sweep>/<index>  attributes bias, currents (per contact; V, A)
//   /fields/<sweep>/<index>/<field>  double per node
// <index> is the point's position in the sweep's requested list.
#include <stdexcept>
#include <string>

#include "device/build_info.hpp"
#include "io/detail/atomic.hpp"
#include "io/detail/curve_columns.hpp"
#include "io/detail/hdf5_file.hpp"
#include "io/io.hpp"

namespace tessera {
namespace {

using detail::H5Id;
using detail::H5Writer;

constexpr int kResultsFormatVersion = 1;

static_assert(sizeof(Vec3) == 3 * sizeof(double), "Vec3 must be three packed doubles");
static_assert(sizeof(Tet) == 4 * sizeof(int), "Tet must be four packed ints");

// A '/' would silently nest groups, so names that cannot be one HDF5 link
// are refused up front.
void require_link_name(const std::string& name, const std::string& what,
                       const std::filesystem::path& path) {
  if (name.empty() || name == "." || name.find('/') != std::string::npos) {
    throw IoError("cannot write " + path.string() + ": " + what + " name '" + name +
                  "' cannot be an HDF5 group name");
  }
}

void require_size(std::size_t size, std::size_t expected, const std::string& what) {
  if (size != expected) {
    throw std::invalid_argument("write_results_h5: " + what + " has " + std::to_string(size) +
                                " values, expected " + std::to_string(expected));
  }
}

void write_mesh(H5Writer& h5, const Mesh& mesh, const std::filesystem::path& path) {
  require_size(mesh.tet_region.size(), mesh.tets.size(), "tet_region");
  H5Id group = h5.create_group(h5.root(), "mesh");
  h5.write_doubles(group.get(), "points", reinterpret_cast<const double*>(mesh.points.data()),
                   {mesh.points.size(), 3});
  h5.attribute_string(group.get(), "units", "um");
  h5.write_ints(group.get(), "tetrahedra", reinterpret_cast<const int*>(mesh.tets.data()),
                {mesh.tets.size(), 4});
  h5.write_ints(group.get(), "tet_region", mesh.tet_region.data(), {mesh.tet_region.size()});
  std::vector<std::string> names, materials;
  for (const auto& r : mesh.regions) {
    names.push_back(r.name);
    materials.push_back(r.material);
  }
  h5.write_strings(group.get(), "region_names", names);
  h5.write_strings(group.get(), "region_materials", materials);
  H5Id contacts = h5.create_group(group.get(), "contacts");
  for (const auto& c : mesh.contacts) {
    require_link_name(c.name, "contact", path);
    h5.write_ints(contacts.get(), c.name, c.nodes.data(), {c.nodes.size()});
  }
}

void write_curve(H5Writer& h5, hid_t curves, const StoredSweep& sweep) {
  const auto columns = detail::curve_columns(sweep.contacts);
  std::vector<double> table;
  table.reserve(sweep.points.size() * columns.size());
  for (const auto& stored : sweep.points) {
    const auto row = detail::curve_row(stored.point, sweep.contacts.size());
    table.insert(table.end(), row.begin(), row.end());
  }
  h5.write_doubles(curves, sweep.name, table.data(), {sweep.points.size(), columns.size()});
  H5Id set = h5.open_dataset(curves, sweep.name);
  h5.attribute_strings(set.get(), "columns", columns);
}

void write_point_fields(H5Writer& h5, hid_t sweep_group, const StoredPoint& stored,
                        std::size_t n_nodes) {
  const NodeFields& fields = stored.fields;
  require_size(fields.values.size(), fields.names.size(), "field list");
  H5Id group = h5.create_group(sweep_group, std::to_string(stored.point.index));
  h5.attribute_doubles(group.get(), "bias", stored.point.voltages);
  h5.attribute_doubles(group.get(), "currents", stored.point.currents);
  for (std::size_t f = 0; f < fields.names.size(); ++f) {
    require_size(fields.values[f].size(), n_nodes, "field " + fields.names[f]);
    h5.write_doubles(group.get(), fields.names[f], fields.values[f].data(), {n_nodes});
  }
}

void write_sweeps(H5Writer& h5, const Mesh& mesh, const std::vector<StoredSweep>& sweeps,
                  const std::filesystem::path& path) {
  H5Id curves = h5.create_group(h5.root(), "curves");
  H5Id fields = h5.create_group(h5.root(), "fields");
  for (const auto& sweep : sweeps) {
    require_link_name(sweep.name, "sweep", path);
    write_curve(h5, curves.get(), sweep);
    H5Id sweep_group = h5.create_group(fields.get(), sweep.name);
    h5.attribute_strings(sweep_group.get(), "contacts", sweep.contacts);
    for (const auto& stored : sweep.points) {
      // Points saved without fields (output.fields = false) keep only their row.
      if (!stored.fields.names.empty()) {
        write_point_fields(h5, sweep_group.get(), stored, mesh.points.size());
      }
    }
  }
}

}  // namespace

void write_results_h5(const std::filesystem::path& path, const Mesh& mesh,
                      const std::vector<StoredSweep>& sweeps) {
  detail::TemporaryFile temporary(path);
  {
    H5Writer h5(temporary.path(), path.string());
    h5.attribute_int(h5.root(), "format_version", kResultsFormatVersion);
    const BuildInfo& build = build_info();
    h5.attribute_string(h5.root(), "tessera_version", build.version);
    h5.attribute_string(h5.root(), "tessera_commit", build.commit);
    h5.attribute_string(h5.root(), "tessera_libraries", solver_libraries());
    write_mesh(h5, mesh, path);
    write_sweeps(h5, mesh, sweeps, path);
    h5.close();
  }
  temporary.commit();
}

}  // namespace tessera
