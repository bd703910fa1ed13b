// SPDX-License-Identifier: GPL-3.0-or-later
// The only user of CGAL's 2D arrangements: segments carry the index of their
// polygon, and overlapping segments of different polygons merge their
// indices (consolidated curve data), which is what face_membership needs.
#include "mesher/detail/planar_graph.hpp"

#include <CGAL/Arr_consolidated_curve_data_traits_2.h>
#include <CGAL/Arr_segment_traits_2.h>
#include <CGAL/Arrangement_2.h>
#include <CGAL/Exact_predicates_exact_constructions_kernel.h>

#include <deque>
#include <unordered_map>

namespace tessera::detail {

namespace {

using Kernel = CGAL::Exact_predicates_exact_constructions_kernel;
using Traits = CGAL::Arr_consolidated_curve_data_traits_2<CGAL::Arr_segment_traits_2<Kernel>, int>;
using Arrangement = CGAL::Arrangement_2<Traits>;

std::vector<Traits::Curve_2> polygon_segments(
    const std::vector<std::vector<std::array<double, 2>>>& polygons) {
  std::vector<Traits::Curve_2> curves;
  for (size_t p = 0; p < polygons.size(); ++p) {
    const auto& ring = polygons[p];
    for (size_t i = 0; i < ring.size(); ++i) {
      const auto& a = ring[i];
      const auto& b = ring[(i + 1) % ring.size()];
      curves.emplace_back(Kernel::Segment_2({a[0], a[1]}, {b[0], b[1]}), static_cast<int>(p));
    }
  }
  return curves;
}

/// Dense indices for the arrangement's vertices, half-edges and faces.
struct Numbering {
  std::unordered_map<const void*, int> vertex, halfedge, face;
};

Numbering number_cells(const Arrangement& arr, PlanarGraph& graph) {
  Numbering n;
  for (auto v = arr.vertices_begin(); v != arr.vertices_end(); ++v) {
    n.vertex[&*v] = static_cast<int>(graph.vertices.size());
    const auto& p = v->point();
    // Rounded from the exact value, once per vertex.
    graph.vertices.push_back(
        {CGAL::to_double(CGAL::exact(p.x())), CGAL::to_double(CGAL::exact(p.y()))});
  }
  int next_halfedge = 0;
  for (auto e = arr.edges_begin(); e != arr.edges_end(); ++e) {
    n.halfedge[&*e] = next_halfedge++;
    n.halfedge[&*e->twin()] = next_halfedge++;
  }
  n.face[&*arr.unbounded_face()] = 0;
  for (auto f = arr.faces_begin(); f != arr.faces_end(); ++f)
    if (!f->is_unbounded()) n.face.emplace(&*f, static_cast<int>(n.face.size()));
  graph.n_faces = static_cast<int>(n.face.size());
  return n;
}

}  // namespace

PlanarGraph arrange_polygons(const std::vector<std::vector<std::array<double, 2>>>& polygons) {
  Arrangement arr;
  const auto curves = polygon_segments(polygons);
  CGAL::insert(arr, curves.begin(), curves.end());
  PlanarGraph graph;
  const Numbering n = number_cells(arr, graph);
  graph.halfedges.resize(2 * arr.number_of_edges());
  graph.edge_polygons.resize(arr.number_of_edges());
  for (auto h = arr.halfedges_begin(); h != arr.halfedges_end(); ++h) {
    const int k = n.halfedge.at(&*h);
    PlanarGraph::Halfedge& out = graph.halfedges[k];
    out.source = n.vertex.at(&*h->source());
    out.target = n.vertex.at(&*h->target());
    out.next = n.halfedge.at(&*h->next());
    out.face = n.face.at(&*h->face());
    if (k % 2 == 0)
      for (int polygon : h->curve().data()) graph.edge_polygons[k / 2].push_back(polygon);
  }
  return graph;
}

std::vector<std::vector<char>> face_membership(const PlanarGraph& graph, size_t n_polygons) {
  std::vector<std::vector<int>> face_halfedges(graph.n_faces);
  for (size_t h = 0; h < graph.halfedges.size(); ++h)
    face_halfedges[graph.halfedges[h].face].push_back(static_cast<int>(h));
  std::vector<std::vector<char>> inside(graph.n_faces);
  inside[0].assign(n_polygons, 0);
  // Breadth-first over faces: the dual graph of an arrangement is connected.
  std::deque<int> queue{0};
  while (!queue.empty()) {
    const int f = queue.front();
    queue.pop_front();
    for (int h : face_halfedges[f]) {
      const int g = graph.halfedges[PlanarGraph::twin(h)].face;
      if (!inside[g].empty()) continue;
      inside[g] = inside[f];
      for (int p : graph.edge_polygons[h / 2]) inside[g][p] ^= 1;
      queue.push_back(g);
    }
  }
  return inside;
}

}  // namespace tessera::detail
