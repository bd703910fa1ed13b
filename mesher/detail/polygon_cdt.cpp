// SPDX-License-Identifier: GPL-3.0-or-later
#include "mesher/detail/polygon_cdt.hpp"

#include <CGAL/Constrained_Delaunay_triangulation_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Triangulation_face_base_with_info_2.h>
#include <CGAL/Triangulation_vertex_base_with_info_2.h>

#include <deque>
#include <map>
#include <set>

namespace tessera::detail {

namespace {

using K = CGAL::Exact_predicates_inexact_constructions_kernel;
struct FaceInfo {
  int nesting = -1;  ///< constraints crossed from the outside; odd: inside
};
using Vb = CGAL::Triangulation_vertex_base_with_info_2<int, K>;
using Fbi = CGAL::Triangulation_face_base_with_info_2<FaceInfo, K>;
using Fb = CGAL::Constrained_triangulation_face_base_2<K, Fbi>;
using Tds = CGAL::Triangulation_data_structure_2<Vb, Fb>;
using Cdt = CGAL::Constrained_Delaunay_triangulation_2<K, Tds, CGAL::Exact_predicates_tag>;

/// Flood fill: faces reached without crossing a constraint share a nesting
/// level; crossing one adds one.
void mark_nesting(Cdt& cdt) {
  std::deque<std::pair<Cdt::Face_handle, int>> queue{{cdt.infinite_face(), 0}};
  std::deque<std::pair<Cdt::Face_handle, int>> next_level;
  while (!queue.empty()) {
    while (!queue.empty()) {
      auto [f, level] = queue.front();
      queue.pop_front();
      if (f->info().nesting != -1) continue;
      f->info().nesting = level;
      for (int i = 0; i < 3; ++i) {
        Cdt::Face_handle n = f->neighbor(i);
        if (n->info().nesting != -1) continue;
        if (cdt.is_constrained({f, i}))
          next_level.push_back({n, level + 1});
        else
          queue.push_back({n, level});
      }
    }
    std::swap(queue, next_level);
  }
}

bool sees_obtuse(const Point2& a, const Point2& b, const Point2& c) {
  const double ux = a[0] - c[0], uy = a[1] - c[1], vx = b[0] - c[0], vy = b[1] - c[1];
  const double dot = ux * vx + uy * vy;
  return dot < -1e-12 * std::sqrt((ux * ux + uy * uy) * (vx * vx + vy * vy));
}

}  // namespace

PolygonCdt triangulate_polygon(const PolygonCdtInput& input) {
  Cdt cdt;
  std::vector<Cdt::Vertex_handle> handle(input.points.size());
  for (size_t i = 0; i < input.points.size(); ++i) {
    handle[i] = cdt.insert(K::Point_2(input.points[i][0], input.points[i][1]));
    handle[i]->info() = static_cast<int>(i);
  }
  PolygonCdt out;
  // Crossing segments make vertices of their own, with no index: the
  // input is no polygon. (A point given twice lands on one vertex, which
  // keeps the last index: the earlier one takes no triangle.)
  const std::set<Cdt::Vertex_handle> given(handle.begin(), handle.end());
  std::map<std::pair<int, int>, int> segment_of;
  for (size_t s = 0; s < input.segments.size(); ++s) {
    const auto [a, b] = input.segments[s];
    cdt.insert_constraint(handle[a], handle[b]);
    segment_of[{std::min(a, b), std::max(a, b)}] = static_cast<int>(s);
  }
  for (auto v = cdt.finite_vertices_begin(); v != cdt.finite_vertices_end(); ++v)
    if (!given.count(v)) out.crossings.push_back({v->point().x(), v->point().y()});
  if (!out.crossings.empty()) return out;
  mark_nesting(cdt);
  for (auto f = cdt.finite_faces_begin(); f != cdt.finite_faces_end(); ++f) {
    if (f->info().nesting % 2 != 1) continue;
    out.triangles.push_back({f->vertex(0)->info(), f->vertex(1)->info(), f->vertex(2)->info()});
    for (int i = 0; i < 3; ++i) {
      if (!cdt.is_constrained({f, i})) continue;
      const int a = f->vertex(Cdt::cw(i))->info(), b = f->vertex(Cdt::ccw(i))->info();
      const int c = f->vertex(i)->info();
      const auto it = segment_of.find({std::min(a, b), std::max(a, b)});
      if (it == segment_of.end()) continue;
      if (sees_obtuse(input.points[a], input.points[b], input.points[c]))
        out.encroachments.push_back({it->second, c});
    }
  }
  return out;
}

}  // namespace tessera::detail
