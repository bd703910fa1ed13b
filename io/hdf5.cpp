// SPDX-License-Identifier: GPL-3.0-or-later
// results.h5, written serially by one process:
//   /                        attributes format_version (int); tessera_version,
//                            tessera_commit, tessera_libraries (strings)
//   /mesh/points             n x 3 double, µm
//   /mesh/tetrahedra         m x 4 int, node indices
//   /mesh/tet_region         m int, index into region_names
//   /mesh/region_names       string per region; region_materials likewise
//   /mesh/contacts/<name>    int node indices
//   /mesh/regions/<name>     int node indices (of the region's tetrahedra)
//   /mesh/interfaces/<a>/<b> int node indices shared by regions a and b
//   /curves/<sweep>          rows x columns double; attribute columns (as the CSV)
//   /fields/<sweep>          attribute contacts (strings)
//   /fields/<sweep>/<index>  attributes index, bias, currents (per contact; V,
//                            A), V(<c>) and I(<c>) per contact
//   /fields/<sweep>/<index>/<field>  double per node (n x 3 for vectors),
//                            attribute units
// <index> is the point's position in the sweep's requested list, zero-padded
// (point_group_name). docs/results.md describes it all for readers.
#include <algorithm>
#include <cstdio>
#include <map>
#include <stdexcept>
#include <string>

#include "device/build_info.hpp"
#include "io/detail/atomic.hpp"
#include "io/detail/curve_columns.hpp"
#include "io/detail/hdf5_file.hpp"
#include "io/writers.hpp"

namespace tessera {
namespace {

using detail::H5Id;
using detail::H5Writer;

// 2: zero-padded point groups, vector fields, units, node sets.
constexpr int kResultsFormatVersion = 2;

static_assert(sizeof(Vec3) == 3 * sizeof(double), "Vec3 must be three packed doubles");
static_assert(sizeof(Tet) == 4 * sizeof(int), "Tet must be four packed ints");

// A '/' would silently nest groups, so names that cannot be one HDF5 link
// are refused up front.
bool is_link_name(const std::string& name) {
  return !name.empty() && name != "." && name.find('/') == std::string::npos;
}

void require_link_name(const std::string& name, const std::string& what,
                       const std::filesystem::path& path) {
  if (!is_link_name(name)) {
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

// Regions and interfaces as node lists; an interface a/b is the group a
// holding the dataset b, so that h5py reads f["mesh/interfaces/a/b"]. A
// region whose name cannot be a link is left out here rather than losing
// the whole file at the end of a run; /mesh/region_names still has it.
void write_node_sets(H5Writer& h5, hid_t mesh_group, const Mesh& mesh) {
  H5Id regions = h5.create_group(mesh_group, "regions");
  for (const NodeSet& set : region_node_sets(mesh)) {
    if (!is_link_name(set.name)) continue;
    h5.write_ints(regions.get(), set.name, set.nodes.data(), {set.nodes.size()});
  }
  H5Id interfaces = h5.create_group(mesh_group, "interfaces");
  std::map<std::string, H5Id> firsts;
  for (const NodeSet& set : interface_node_sets(mesh)) {
    const std::size_t slash = set.name.find('/');
    const std::string first = set.name.substr(0, slash), second = set.name.substr(slash + 1);
    // With a '/' in a region name the split would be wrong: left out.
    if (std::count(set.name.begin(), set.name.end(), '/') != 1 || !is_link_name(first) ||
        !is_link_name(second))
      continue;
    auto it = firsts.find(first);
    if (it == firsts.end())
      it = firsts.emplace(first, h5.create_group(interfaces.get(), first)).first;
    h5.write_ints(it->second.get(), second, set.nodes.data(), {set.nodes.size()});
  }
}

void write_mesh(H5Writer& h5, const Mesh& mesh, const std::filesystem::path& path) {
  require_size(mesh.tet_region.size(), mesh.tets.size(), "tet_region");
  H5Id group = h5.create_group(h5.root(), "mesh");
  h5.write_doubles(group.get(), "points", reinterpret_cast<const double*>(mesh.points.data()),
                   {mesh.points.size(), 3});
  // docs/results.md puts the unit on the dataset, where a reader looks;
  // the group keeps it too, as format 2 files had it only there.
  h5.attribute_string(group.get(), "units", "um");
  {
    H5Id points = h5.open_dataset(group.get(), "points");
    h5.attribute_string(points.get(), "units", "um");
  }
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
  write_node_sets(h5, group.get(), mesh);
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

void write_point_attributes(H5Writer& h5, hid_t group, const StoredSweep& sweep,
                            const BiasPoint& point) {
  h5.attribute_int(group, "index", point.index);
  h5.attribute_doubles(group, "bias", point.voltages);
  h5.attribute_doubles(group, "currents", point.currents);
  require_size(point.voltages.size(), sweep.contacts.size(), "bias");
  require_size(point.currents.size(), sweep.contacts.size(), "currents");
  for (std::size_t c = 0; c < sweep.contacts.size(); ++c) {
    h5.attribute_double(group, "V(" + sweep.contacts[c] + ")", point.voltages[c]);
    h5.attribute_double(group, "I(" + sweep.contacts[c] + ")", point.currents[c]);
  }
}

void write_point_fields(H5Writer& h5, hid_t sweep_group, const StoredSweep& sweep,
                        const BiasPoint& point, const NodeFields& fields, std::size_t n_nodes) {
  require_size(fields.values.size(), fields.names.size(), "field list");
  H5Id group = h5.create_group(sweep_group, point_group_name(point.index));
  write_point_attributes(h5, group.get(), sweep, point);
  for (std::size_t f = 0; f < fields.names.size(); ++f) {
    const std::size_t components = static_cast<std::size_t>(fields.components_of(f));
    require_size(fields.values[f].size(), n_nodes * components, "field " + fields.names[f]);
    std::vector<hsize_t> dims{n_nodes};
    if (components > 1) dims.push_back(components);
    h5.write_doubles(group.get(), fields.names[f], fields.values[f].data(), dims);
    if (!fields.unit_of(f).empty()) {
      H5Id set = h5.open_dataset(group.get(), fields.names[f]);
      h5.attribute_string(set.get(), "units", fields.unit_of(f));
    }
  }
}

void write_sweeps(H5Writer& h5, const Mesh& mesh, const std::vector<StoredSweep>& sweeps,
                  const std::filesystem::path& path, const FieldMaker& make_fields) {
  H5Id curves = h5.create_group(h5.root(), "curves");
  H5Id fields = h5.create_group(h5.root(), "fields");
  for (const auto& sweep : sweeps) {
    require_link_name(sweep.name, "sweep", path);
    write_curve(h5, curves.get(), sweep);
    H5Id sweep_group = h5.create_group(fields.get(), sweep.name);
    h5.attribute_strings(sweep_group.get(), "contacts", sweep.contacts);
    for (const auto& stored : sweep.points) {
      // Made here, one point at a time, when only the state was kept.
      const bool make = stored.fields.names.empty() && !stored.state.empty() && make_fields;
      const NodeFields made = make ? make_fields(stored.state) : NodeFields{};
      const NodeFields& fields = make ? made : stored.fields;
      // Points saved without fields (an empty field list) keep only their row.
      if (!fields.names.empty())
        write_point_fields(h5, sweep_group.get(), sweep, stored.point, fields, mesh.points.size());
    }
  }
}

}  // namespace

std::string point_group_name(int index) {
  char name[16];
  std::snprintf(name, sizeof name, "%05d", index);
  return name;
}

void write_results_h5(const std::filesystem::path& path, const Mesh& mesh,
                      const std::vector<StoredSweep>& sweeps, const FieldMaker& make_fields) {
  detail::TemporaryFile temporary(path);
  {
    H5Writer h5(temporary.path(), path.string());
    h5.attribute_int(h5.root(), "format_version", kResultsFormatVersion);
    const BuildInfo& build = build_info();
    h5.attribute_string(h5.root(), "tessera_version", build.version);
    h5.attribute_string(h5.root(), "tessera_commit", build.commit);
    h5.attribute_string(h5.root(), "tessera_libraries", solver_libraries());
    write_mesh(h5, mesh, path);
    write_sweeps(h5, mesh, sweeps, path, make_fields);
    h5.close();
  }
  temporary.commit();
}

}  // namespace tessera
