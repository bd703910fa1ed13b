// SPDX-License-Identifier: GPL-3.0-or-later
// A deck's mesh read from a file (`[mesh] type = "file"`): its regions
// matched to the deck's by name, its contacts from surface groups of the
// contacts' names or, for the others, found as for a built mesh.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>

#include "app/pipeline.hpp"
#include "io/detail/deck_suggest.hpp"
#include "io/mesh_files.hpp"

namespace tessera::app {

namespace {

std::string join_names(const std::vector<std::string>& names) {
  std::string out;
  for (const std::string& n : names) out += (out.empty() ? "'" : ", '") + n + "'";
  return out.empty() ? "none" : out;
}

std::vector<std::string> region_names(const DeviceSpec& device) {
  std::vector<std::string> names;
  for (const Region& r : device.regions) names.push_back(r.name);
  return names;
}

/// Renumbers the tetrahedra's regions to the deck's region indices, which
/// the physics relies on, and takes the materials from the deck.
void map_regions(const DeviceSpec& device, const std::string& file, Mesh& mesh) {
  std::vector<std::string> mesh_names, unknown, absent;
  std::vector<int> to_device(mesh.regions.size(), -1);
  std::vector<char> present(device.regions.size(), 0);
  for (std::size_t r = 0; r < mesh.regions.size(); ++r) {
    mesh_names.push_back(mesh.regions[r].name);
    to_device[r] = device.region_index(mesh.regions[r].name);
    if (to_device[r] < 0)
      unknown.push_back(mesh.regions[r].name);
    else
      present[to_device[r]] = 1;
  }
  for (std::size_t r = 0; r < device.regions.size(); ++r)
    if (!present[r]) absent.push_back(device.regions[r].name);
  if (!unknown.empty())
    throw MeshError(file + ": mesh region " + join_names(unknown) +
                    " is not a region of the deck (the deck has " +
                    join_names(region_names(device)) +
                    "); name the mesh's physical volumes after the deck's regions");
  if (!absent.empty())
    throw MeshError(file + ": the mesh has no region " + join_names(absent) +
                    " of the deck (the mesh has " + join_names(mesh_names) + ")");
  for (int& r : mesh.tet_region) r = to_device[r];
  mesh.regions.clear();
  for (const Region& r : device.regions) mesh.regions.push_back({r.name, r.material});
}

/// An ohmic contact must touch the semiconductor, a gate must not.
void check_contact_nodes(const DeviceSpec& device, const std::string& file, const Mesh& mesh,
                         const Contact& contact, const std::vector<int>& nodes) {
  std::vector<char> semiconductor(mesh.points.size(), 0);
  for (std::size_t t = 0; t < mesh.tets.size(); ++t)
    if (device.material_of(mesh.tet_region[t]).kind == MaterialKind::semiconductor)
      for (int v : mesh.tets[t]) semiconductor[v] = 1;
  long touching = 0;
  for (int v : nodes) touching += semiconductor[v];
  if (contact.kind == ContactKind::ohmic && touching == 0)
    throw MeshError(file + ": surface group '" + contact.name +
                    "' (an ohmic contact) has no node on a semiconductor region");
  if (contact.kind == ContactKind::gate && touching > 0)
    throw MeshError(file + ": surface group '" + contact.name +
                    "' (a gate) reaches a semiconductor node; a gate lies on an insulator");
}

/// A contact without a surface group of its name is found by its box. When
/// the file has a group that names no contact and is close to that
/// contact's name, the group is misnamed: refused with the suggestion
/// rather than silently replaced by the box. Other unused groups are
/// warned about.
void check_unused_groups(const DeviceSpec& device, const std::string& file,
                         const std::map<std::string, std::vector<int>>& groups) {
  std::vector<std::string> contacts, unused, by_box;
  for (const Contact& c : device.contacts) contacts.push_back(c.name);
  for (const auto& [name, nodes] : groups)
    if (std::find(contacts.begin(), contacts.end(), name) == contacts.end()) unused.push_back(name);
  for (const Contact& c : device.contacts)
    if (!groups.count(c.name)) by_box.push_back(c.name);
  if (unused.empty() || by_box.empty()) return;
  for (const std::string& contact : by_box)
    if (const auto group = io_detail::closest_match(contact, unused))
      throw MeshError(file + ": surface group '" + *group + "' names no contact of the deck" +
                      io_detail::did_you_mean_name(contact) +
                      " (contacts: " + join_names(contacts) + "); without a group of its name, '" +
                      contact + "' would be taken from its box instead; rename the group");
  std::fprintf(stderr,
               "warning: %s: contact %s has no surface group of its name and is taken from its "
               "box; the file's surface group %s names no contact of the deck\n",
               file.c_str(), join_names(by_box).c_str(), join_names(unused).c_str());
}

/// Contacts in the deck's order: from the file's surface groups where one
/// has the contact's name, else by the contact's box.
void map_contacts(const DeviceSpec& device, const std::string& file, Mesh& mesh) {
  std::map<std::string, std::vector<int>> groups;
  for (MeshContact& c : mesh.contacts) groups[c.name] = std::move(c.nodes);
  check_unused_groups(device, file, groups);
  DeviceSpec by_box = device;
  by_box.contacts.clear();
  for (const Contact& c : device.contacts)
    if (!groups.count(c.name)) by_box.contacts.push_back(c);
  mesh.contacts.clear();
  if (!by_box.contacts.empty()) assign_contacts(by_box, mesh);
  std::vector<MeshContact> ordered;
  for (const Contact& c : device.contacts) {
    if (const auto it = groups.find(c.name); it != groups.end()) {
      check_contact_nodes(device, file, mesh, c, it->second);
      ordered.push_back({c.name, it->second});
      continue;
    }
    for (const MeshContact& m : mesh.contacts)
      if (m.name == c.name) ordered.push_back(m);
  }
  mesh.contacts = std::move(ordered);
}

/// A mesh far from the deck's boxes is most often one in other units.
void warn_if_off_the_device(const DeviceSpec& device, const std::string& file, const Mesh& mesh) {
  const Box bounds = device.bounds();
  Box extent{mesh.points.front(), mesh.points.front()};
  for (const Vec3& p : mesh.points)
    for (int a = 0; a < 3; ++a) {
      extent.lo[a] = std::min(extent.lo[a], p[a]);
      extent.hi[a] = std::max(extent.hi[a], p[a]);
    }
  double size = 0, off = 0;
  for (int a = 0; a < 3; ++a) {
    size = std::max(size, bounds.hi[a] - bounds.lo[a]);
    off = std::max(
        {off, std::abs(extent.lo[a] - bounds.lo[a]), std::abs(extent.hi[a] - bounds.hi[a])});
  }
  if (off > 0.01 * size)
    std::fprintf(stderr,
                 "warning: %s spans [%g, %g] x [%g, %g] x [%g, %g] um, the deck's regions [%g, %g] "
                 "x [%g, %g] x [%g, %g] um; is mesh.scale right?\n",
                 file.c_str(), extent.lo[0], extent.hi[0], extent.lo[1], extent.hi[1], extent.lo[2],
                 extent.hi[2], bounds.lo[0], bounds.hi[0], bounds.lo[1], bounds.hi[1], bounds.lo[2],
                 bounds.hi[2]);
}

/// A file whose tetrahedra do not form a mesh (a crack, overlapping or flat
/// tetrahedra, an open boundary) gives meaningless currents: refused,
/// naming the first offending object, unless the deck allows it.
void check_mesh_topology(const std::string& file, const Mesh& mesh, bool allow_violations) {
  const MeshTopology t = check_topology(mesh);
  if (t.violations() == 0) return;
  char counts[512];
  std::snprintf(counts, sizeof counts,
                "%ld coincident_nodes, %ld flat_tetrahedra, %ld inverted_tetrahedra, %ld "
                "non_manifold_faces, %ld folded_faces, %ld non_manifold_boundary_edges, %ld "
                "overlapping_edges, %ld internal_boundary_faces, %ld volume_mismatch",
                t.coincident_nodes, t.flat_tetrahedra, t.inverted_tetrahedra, t.non_manifold_faces,
                t.folded_faces, t.non_manifold_boundary_edges, t.overlapping_edges,
                t.internal_boundary_faces, t.volume_mismatch);
  if (!allow_violations)
    throw MeshError(file + ": not a valid mesh: " + t.first_problems.front() + " (" + counts +
                    "; `tessera inspect " + file +
                    "` lists them; set [mesh] allow_violations = true to run on it anyway)");
  std::fprintf(stderr, "warning: %s: not a valid mesh (%s), used as mesh.allow_violations says\n",
               file.c_str(), counts);
}

}  // namespace

Mesh read_deck_mesh(const DeviceSpec& device, const MesherOptions& options) {
  device.validate();
  Mesh mesh = read_mesh_file(options.file, options.file_scale);
  check_mesh_topology(options.file, mesh, options.allow_violations);
  warn_if_off_the_device(device, options.file, mesh);
  map_regions(device, options.file, mesh);
  map_contacts(device, options.file, mesh);
  return mesh;
}

}  // namespace tessera::app
