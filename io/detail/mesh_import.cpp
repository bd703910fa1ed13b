// SPDX-License-Identifier: GPL-3.0-or-later
#include "io/detail/mesh_import.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numeric>

#include "io/errors.hpp"

namespace tessera::io_detail {

namespace {

// Local face f of a tetrahedron is the one opposite vertex f.
constexpr std::array<std::array<int, 3>, 4> kFaces{{{1, 2, 3}, {0, 2, 3}, {0, 1, 3}, {0, 1, 2}}};

std::string where(const RawMesh& raw, std::size_t t) {
  return raw.element_file.string() + ":" + std::to_string(raw.tet_origin[t].line) +
         ": tetrahedron " + std::to_string(raw.tet_origin[t].id);
}

/// Positive orientation, as the Mesh promises, decided exactly: a sliver
/// whose volume is lost in rounding (tessera's own boundary-first meshes
/// hold some) keeps its orientation. An exactly flat tetrahedron is kept
/// as it is, for verification to count and name (flat_tetrahedra).
void orient(RawMesh& raw) {
  for (Tet& k : raw.tets)
    if (exact_orientation(raw.points[k[0]], raw.points[k[1]], raw.points[k[2]], raw.points[k[3]]) <
        0)
      std::swap(k[1], k[2]);
}

template <std::size_t N>
std::array<int, N> sorted(std::array<int, N> a) {
  std::sort(a.begin(), a.end());
  return a;
}

void reject_repeated(const RawMesh& raw) {
  std::vector<std::size_t> order(raw.tets.size());
  std::iota(order.begin(), order.end(), 0);
  std::vector<Tet> keys(raw.tets.size());
  for (std::size_t t = 0; t < raw.tets.size(); ++t) keys[t] = sorted(raw.tets[t]);
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return keys[a] != keys[b] ? keys[a] < keys[b] : a < b;
  });
  for (std::size_t i = 1; i < order.size(); ++i)
    if (keys[order[i]] == keys[order[i - 1]])
      throw IoError(where(raw, order[i]) + " repeats the nodes of tetrahedron " +
                    std::to_string(raw.tet_origin[order[i - 1]].id) +
                    " (a tetrahedron in two physical groups?)");
}

/// Regions in the order of region_names, without the empty ones.
void collect_regions(const RawMesh& raw, Mesh& mesh) {
  std::vector<int> remap(raw.region_names.size(), -1);
  for (int r : raw.tet_region) remap[r] = 0;
  for (std::size_t r = 0; r < remap.size(); ++r)
    if (remap[r] == 0) {
      remap[r] = static_cast<int>(mesh.regions.size());
      mesh.regions.push_back({raw.region_names[r], ""});
    }
  for (int r : raw.tet_region) mesh.tet_region.push_back(remap[r]);
}

/// Keeps the nodes some tetrahedron uses; returns old index -> new (-1: dropped).
std::vector<int> compact_points(const RawMesh& raw, Mesh& mesh) {
  std::vector<int> remap(raw.points.size(), -1);
  for (const Tet& t : raw.tets)
    for (int v : t) remap[v] = 0;
  for (std::size_t v = 0; v < remap.size(); ++v)
    if (remap[v] == 0) {
      remap[v] = static_cast<int>(mesh.points.size());
      mesh.points.push_back(raw.points[v]);
    }
  for (Tet t : raw.tets) {
    for (int& v : t) v = remap[v];
    mesh.tets.push_back(t);
  }
  return remap;
}

void collect_contacts(const RawMesh& raw, const std::vector<int>& remap, Mesh& mesh) {
  for (const MeshContact& c : raw.contacts) {
    MeshContact out{c.name, {}};
    for (int v : c.nodes)
      if (remap[v] >= 0) out.nodes.push_back(remap[v]);
    std::sort(out.nodes.begin(), out.nodes.end());
    out.nodes.erase(std::unique(out.nodes.begin(), out.nodes.end()), out.nodes.end());
    if (out.nodes.empty())
      throw IoError(raw.element_file.string() + ": surface group '" + c.name +
                    "' has no node on the tetrahedra");
    mesh.contacts.push_back(std::move(out));
  }
}

}  // namespace

Mesh finish_import(RawMesh raw) {
  if (raw.tets.empty()) throw IoError(raw.element_file.string() + ": holds no tetrahedra");
  orient(raw);
  // A triangle in three tetrahedra, a crack or a fold is no reason to stop
  // reading: verify_mesh counts and names them (MeshTopology), so that
  // `tessera inspect` can report them; a deck refuses such a mesh later.
  reject_repeated(raw);
  Mesh mesh;
  collect_regions(raw, mesh);
  const std::vector<int> remap = compact_points(raw, mesh);
  collect_contacts(raw, remap, mesh);
  return mesh;
}

std::vector<Tri> region_boundary_faces(const Mesh& mesh) {
  struct Entry {
    Tri key;
    int tet, local;
  };
  std::vector<Entry> entries;
  entries.reserve(mesh.tets.size() * 4);
  for (int t = 0; t < static_cast<int>(mesh.tets.size()); ++t)
    for (int f = 0; f < 4; ++f) {
      const auto& l = kFaces[f];
      entries.push_back(
          {sorted(Tri{mesh.tets[t][l[0]], mesh.tets[t][l[1]], mesh.tets[t][l[2]]}), t, f});
    }
  std::sort(entries.begin(), entries.end(), [](const Entry& a, const Entry& b) {
    return a.key != b.key ? a.key < b.key : a.tet < b.tet;
  });
  std::vector<Tri> faces;
  for (std::size_t i = 0; i < entries.size();) {
    std::size_t j = i + 1;
    while (j < entries.size() && entries[j].key == entries[i].key) ++j;
    const bool interior =
        j - i == 2 && mesh.tet_region[entries[i].tet] == mesh.tet_region[entries[i + 1].tet];
    if (!interior) {
      // Local faces 0 and 2, taken in this order, face outward of a positive
      // tetrahedron and 1 and 3 inward; swapping two nodes turns those around.
      const Tet& k = mesh.tets[entries[i].tet];
      const auto& l = kFaces[entries[i].local];
      Tri tri{k[l[0]], k[l[1]], k[l[2]]};
      if (entries[i].local % 2 == 1) std::swap(tri[1], tri[2]);
      faces.push_back(tri);
    }
    i = j;
  }
  return faces;
}

std::vector<Tri> contact_faces(const std::vector<Tri>& faces, const MeshContact& contact,
                               std::size_t n_points) {
  std::vector<char> in(n_points, 0);
  for (int v : contact.nodes) in[v] = 1;
  std::vector<Tri> out;
  for (const Tri& f : faces)
    if (in[f[0]] && in[f[1]] && in[f[2]]) out.push_back(f);
  return out;
}

std::string number_name(const std::string& prefix, double value) {
  char text[32];
  if (value == std::floor(value) && std::abs(value) < 1e15)
    std::snprintf(text, sizeof text, "%.0f", value);
  else
    std::snprintf(text, sizeof text, "%g", value);
  return prefix + text;
}

}  // namespace tessera::io_detail
