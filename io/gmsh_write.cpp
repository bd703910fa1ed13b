// SPDX-License-Identifier: GPL-3.0-or-later
// write_msh: a Mesh as Gmsh ASCII 2.2 or 4.1. Regions are 3D physical
// groups (tags 1..R), contacts 2D ones (tags R+1..): the region-boundary
// triangles whose nodes all belong to the contact. Tetrahedra keep their
// order as element tags 1..T.
#include <algorithm>
#include <charconv>

#include "io/detail/mesh_import.hpp"
#include "io/detail/mesh_text.hpp"
#include "io/mesh_files.hpp"
#include "io/writers.hpp"

namespace tessera {

using io_detail::append_number;

namespace {

struct Group {
  int dim, tag;
  std::string name;
  std::vector<Tri> faces;  ///< contacts only
};

/// Shortest text that reads back as the same double.
void append_ints(std::string& out, std::initializer_list<long long> values) {
  bool first = true;
  for (long long v : values) {
    if (!first) out += ' ';
    out += std::to_string(v);
    first = false;
  }
}

/// Gmsh quotes names and has no escape: a quote inside becomes an apostrophe.
std::string quoted_name(std::string name) {
  std::replace(name.begin(), name.end(), '"', '\'');
  return "\"" + name + "\"";
}

std::vector<Group> groups_of(const Mesh& mesh) {
  std::vector<Group> groups;
  int tag = 0;
  for (const MeshRegion& r : mesh.regions) groups.push_back({3, ++tag, r.name, {}});
  const std::vector<Tri> boundary = io_detail::region_boundary_faces(mesh);
  for (const MeshContact& c : mesh.contacts) {
    ++tag;
    std::vector<Tri> faces = io_detail::contact_faces(boundary, c, mesh.points.size());
    if (!faces.empty()) groups.push_back({2, tag, c.name, std::move(faces)});
  }
  return groups;
}

std::string header(const char* version, const std::vector<Group>& groups) {
  std::string out = std::string("$MeshFormat\n") + version + " 0 8\n$EndMeshFormat\n";
  out += "$PhysicalNames\n" + std::to_string(groups.size()) + "\n";
  for (const Group& g : groups)
    out += std::to_string(g.dim) + " " + std::to_string(g.tag) + " " + quoted_name(g.name) + "\n";
  return out + "$EndPhysicalNames\n";
}

void append_point(std::string& out, const Vec3& p) {
  for (int a = 0; a < 3; ++a) {
    if (a > 0) out += ' ';
    append_number(out, p[a]);
  }
}

std::string msh2(const Mesh& mesh, const std::vector<Group>& groups) {
  std::string out = header("2.2", groups);
  out += "$Nodes\n" + std::to_string(mesh.points.size()) + "\n";
  for (std::size_t v = 0; v < mesh.points.size(); ++v) {
    out += std::to_string(v + 1) + " ";
    append_point(out, mesh.points[v]);
    out += '\n';
  }
  std::size_t n_elements = mesh.tets.size();
  for (const Group& g : groups) n_elements += g.faces.size();
  out += "$EndNodes\n$Elements\n" + std::to_string(n_elements) + "\n";
  long long id = 0;
  // The two tags are the physical group and the elementary entity, here alike.
  for (std::size_t t = 0; t < mesh.tets.size(); ++t) {
    const int tag = mesh.tet_region[t] + 1;
    const Tet& k = mesh.tets[t];
    append_ints(out, {++id, 4, 2, tag, tag, k[0] + 1, k[1] + 1, k[2] + 1, k[3] + 1});
    out += '\n';
  }
  for (const Group& g : groups)
    for (const Tri& f : g.faces) {
      append_ints(out, {++id, 2, 2, g.tag, g.tag, f[0] + 1, f[1] + 1, f[2] + 1});
      out += '\n';
    }
  return out + "$EndElements\n";
}

/// An entity line: tag, bounding box of the nodes, one physical tag, no boundary.
void append_entity(std::string& out, const Mesh& mesh, const Group& g,
                   const std::vector<int>& nodes) {
  Vec3 lo{0, 0, 0}, hi{0, 0, 0};
  for (std::size_t k = 0; k < nodes.size(); ++k)
    for (int a = 0; a < 3; ++a) {
      const double x = mesh.points[nodes[k]][a];
      lo[a] = k == 0 ? x : std::min(lo[a], x);
      hi[a] = k == 0 ? x : std::max(hi[a], x);
    }
  out += std::to_string(g.tag) + " ";
  append_point(out, lo);
  out += ' ';
  append_point(out, hi);
  out += " 1 " + std::to_string(g.tag) + " 0\n";
}

std::vector<int> nodes_of(const Mesh& mesh, const Group& g) {
  std::vector<int> nodes;
  if (g.dim == 2)
    for (const Tri& f : g.faces) nodes.insert(nodes.end(), f.begin(), f.end());
  else
    for (std::size_t t = 0; t < mesh.tets.size(); ++t)
      if (mesh.tet_region[t] + 1 == g.tag)
        nodes.insert(nodes.end(), mesh.tets[t].begin(), mesh.tets[t].end());
  return nodes;
}

std::string msh4_entities(const Mesh& mesh, const std::vector<Group>& groups) {
  std::size_t n_surfaces = 0;
  for (const Group& g : groups) n_surfaces += g.dim == 2;
  std::string out = "$Entities\n0 0 " + std::to_string(n_surfaces) + " " +
                    std::to_string(groups.size() - n_surfaces) + "\n";
  for (int dim : {2, 3})
    for (const Group& g : groups)
      if (g.dim == dim) append_entity(out, mesh, g, nodes_of(mesh, g));
  return out + "$EndEntities\n";
}

/// Every node in one block, on the first volume.
std::string msh4_nodes(const Mesh& mesh) {
  const std::string n = std::to_string(mesh.points.size());
  std::string out = "$Nodes\n1 " + n + " 1 " + n + "\n3 1 0 " + n + "\n";
  for (std::size_t v = 0; v < mesh.points.size(); ++v) out += std::to_string(v + 1) + "\n";
  for (const Vec3& p : mesh.points) {
    append_point(out, p);
    out += '\n';
  }
  return out + "$EndNodes\n";
}

std::string msh4_elements(const Mesh& mesh, const std::vector<Group>& groups) {
  std::size_t n_elements = mesh.tets.size();
  for (const Group& g : groups) n_elements += g.faces.size();
  std::string out = "$Elements\n" + std::to_string(groups.size()) + " " +
                    std::to_string(n_elements) + " 1 " + std::to_string(n_elements) + "\n";
  for (const Group& g : groups) {
    if (g.dim != 3) continue;
    const auto n = std::count(mesh.tet_region.begin(), mesh.tet_region.end(), g.tag - 1);
    append_ints(out, {3, g.tag, 4, n});
    out += '\n';
    for (std::size_t t = 0; t < mesh.tets.size(); ++t) {
      if (mesh.tet_region[t] + 1 != g.tag) continue;
      const Tet& k = mesh.tets[t];
      append_ints(out, {static_cast<long long>(t) + 1, k[0] + 1, k[1] + 1, k[2] + 1, k[3] + 1});
      out += '\n';
    }
  }
  long long id = static_cast<long long>(mesh.tets.size());
  for (const Group& g : groups) {
    if (g.dim != 2) continue;
    append_ints(out, {2, g.tag, 2, static_cast<long long>(g.faces.size())});
    out += '\n';
    for (const Tri& f : g.faces) {
      append_ints(out, {++id, f[0] + 1, f[1] + 1, f[2] + 1});
      out += '\n';
    }
  }
  return out + "$EndElements\n";
}

std::string msh4(const Mesh& mesh, const std::vector<Group>& groups) {
  if (mesh.regions.empty()) throw IoError("write_msh: the mesh has no regions");
  return header("4.1", groups) + msh4_entities(mesh, groups) + msh4_nodes(mesh) +
         msh4_elements(mesh, groups);
}

}  // namespace

void write_msh(const std::filesystem::path& path, const Mesh& mesh, MshVersion version) {
  const std::vector<Group> groups = groups_of(mesh);
  write_file_atomically(path,
                        version == MshVersion::v2_2 ? msh2(mesh, groups) : msh4(mesh, groups));
}

}  // namespace tessera
