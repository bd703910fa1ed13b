// SPDX-License-Identifier: GPL-3.0-or-later
#include <algorithm>
#include <tuple>

#include "mesher/detail/topology.hpp"

namespace tessera::detail {

FaceTable build_face_table(const std::vector<Tet>& tets) {
  struct Entry {
    Tri key;
    int tet, local;
  };
  std::vector<Entry> entries;
  entries.reserve(tets.size() * 4);
  for (int t = 0; t < static_cast<int>(tets.size()); ++t)
    for (int f = 0; f < 4; ++f) {
      Tri key{tets[t][kTetFaces[f][0]], tets[t][kTetFaces[f][1]], tets[t][kTetFaces[f][2]]};
      std::sort(key.begin(), key.end());
      entries.push_back({key, t, f});
    }
  std::sort(entries.begin(), entries.end(), [](const Entry& a, const Entry& b) {
    return std::tie(a.key, a.tet) < std::tie(b.key, b.tet);
  });
  FaceTable table;
  for (size_t i = 0; i < entries.size();) {
    size_t j = i + 1;
    while (j < entries.size() && entries[j].key == entries[i].key) ++j;
    if (j - i > 2) throw MeshError("mesh: a triangle is shared by more than two tetrahedra");
    table.faces.push_back(entries[i].key);
    const bool pair = j - i == 2;
    table.tets.push_back({entries[i].tet, pair ? entries[i + 1].tet : -1});
    table.local.push_back({entries[i].local, pair ? entries[i + 1].local : -1});
    i = j;
  }
  return table;
}

EdgeTable build_edge_table(const std::vector<Tet>& tets) {
  std::vector<std::array<int, 2>> all;
  all.reserve(tets.size() * 6);
  for (const Tet& t : tets)
    for (const auto& e : kTetEdges) {
      const int a = t[e[0]], b = t[e[1]];
      all.push_back({std::min(a, b), std::max(a, b)});
    }
  std::sort(all.begin(), all.end());
  all.erase(std::unique(all.begin(), all.end()), all.end());
  EdgeTable table;
  table.tet_edges.resize(tets.size());
  for (size_t t = 0; t < tets.size(); ++t)
    for (int e = 0; e < 6; ++e) {
      const int a = tets[t][kTetEdges[e][0]], b = tets[t][kTetEdges[e][1]];
      const std::array<int, 2> key{std::min(a, b), std::max(a, b)};
      table.tet_edges[t][e] =
          static_cast<int>(std::lower_bound(all.begin(), all.end(), key) - all.begin());
    }
  table.edges = std::move(all);
  return table;
}

void drop_unused_nodes(Mesh& mesh) {
  std::vector<int> remap(mesh.points.size(), -1);
  for (const Tet& t : mesh.tets)
    for (int v : t) remap[v] = 0;
  std::vector<Vec3> kept;
  for (size_t v = 0; v < remap.size(); ++v)
    if (remap[v] == 0) {
      remap[v] = static_cast<int>(kept.size());
      kept.push_back(mesh.points[v]);
    }
  for (Tet& t : mesh.tets)
    for (int& v : t) v = remap[v];
  mesh.points = std::move(kept);
  if (!mesh.node_layer.empty()) {
    std::vector<int> layer(mesh.points.size(), 0);
    for (size_t v = 0; v < remap.size(); ++v)
      if (remap[v] >= 0) layer[remap[v]] = mesh.node_layer[v];
    mesh.node_layer = std::move(layer);
  }
}

}  // namespace tessera::detail
