// SPDX-License-Identifier: GPL-3.0-or-later
// Faces are merged by dropping the edges between faces of equal (below,
// above) pairs and walking the boundary that remains, which is what
// removing those edges from the arrangement would leave: per merged face
// one counterclockwise outer cycle and clockwise cycles around its holes.
#include "mesher/detail/plc_caps.hpp"

#include <array>
#include <map>
#include <numeric>
#include <stdexcept>

namespace tessera::detail {

namespace {

using Key = std::array<int, 2>;

struct Faces {
  std::vector<Key> key;
  std::vector<int> parent;  ///< union-find over faces with equal keys

  bool active(int f) const { return key[f][0] != key[f][1]; }
  int root(int f) {
    while (parent[f] != f) f = parent[f] = parent[parent[f]];
    return f;
  }
};

Faces face_keys(const PlanarGraph& graph, const SlabLabels& labels, int level) {
  Faces faces;
  faces.key.resize(graph.n_faces);
  for (int f = 0; f < graph.n_faces; ++f)
    faces.key[f] = {labels.at(level - 1, f), labels.at(level, f)};
  faces.parent.resize(graph.n_faces);
  std::iota(faces.parent.begin(), faces.parent.end(), 0);
  for (int e = 0; e < graph.n_edges(); ++e) {
    const int f = graph.halfedges[2 * e].face, g = graph.halfedges[2 * e + 1].face;
    if (faces.key[f] == faces.key[g]) faces.parent[faces.root(f)] = faces.root(g);
  }
  return faces;
}

bool on_cap_boundary(const PlanarGraph& graph, const Faces& faces, int h) {
  const int f = graph.halfedges[h].face;
  return faces.active(f) && faces.key[graph.halfedges[PlanarGraph::twin(h)].face] != faces.key[f];
}

/// The boundary half-edge after h: turn around h's target through the merged
/// faces until an edge leads out of them.
int next_on_boundary(const PlanarGraph& graph, const Faces& faces, int h) {
  int g = graph.halfedges[h].next;
  while (!on_cap_boundary(graph, faces, g)) g = graph.halfedges[PlanarGraph::twin(g)].next;
  return g;
}

double twice_area(const PlanarGraph& graph, const std::vector<int>& ring) {
  double sum = 0;
  for (size_t i = 0; i < ring.size(); ++i) {
    const auto& a = graph.vertices[ring[i]];
    const auto& b = graph.vertices[ring[(i + 1) % ring.size()]];
    sum += a[0] * b[1] - a[1] * b[0];
  }
  return sum;
}

}  // namespace

std::vector<CapRings> caps_at_level(const PlanarGraph& graph, const SlabLabels& labels, int level) {
  Faces faces = face_keys(graph, labels, level);
  std::map<int, CapRings> by_root;
  std::vector<char> seen(graph.halfedges.size(), 0);
  for (int start = 0; start < static_cast<int>(graph.halfedges.size()); ++start) {
    if (seen[start] || !on_cap_boundary(graph, faces, start)) continue;
    std::vector<int> ring;
    for (int h = start; !seen[h]; h = next_on_boundary(graph, faces, h)) {
      seen[h] = 1;
      ring.push_back(graph.halfedges[h].source);
    }
    const int face = graph.halfedges[start].face;
    CapRings& cap = by_root[faces.root(face)];
    cap.below = faces.key[face][0];
    cap.above = faces.key[face][1];
    if (twice_area(graph, ring) < 0) {
      cap.holes.push_back(std::move(ring));
    } else if (cap.outer.empty()) {
      cap.outer = std::move(ring);
    } else {
      throw std::logic_error("caps_at_level: a merged face with two outer boundaries");
    }
  }
  std::vector<CapRings> caps;
  for (auto& [root, cap] : by_root) caps.push_back(std::move(cap));
  return caps;
}

}  // namespace tessera::detail
