// SPDX-License-Identifier: GPL-3.0-or-later
#include "mesher/detail/delaunay_3.hpp"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Regular_triangulation_3.h>
#include <CGAL/Triangulation_vertex_base_with_info_3.h>
#include <cstdio>
#include <string>

namespace tessera::detail {

namespace {

using K = CGAL::Exact_predicates_inexact_constructions_kernel;

using RVb =
    CGAL::Triangulation_vertex_base_with_info_3<int, K,
                                                CGAL::Regular_triangulation_vertex_base_3<K>>;
using RTds = CGAL::Triangulation_data_structure_3<RVb, CGAL::Regular_triangulation_cell_base_3<K>>;
using Regular = CGAL::Regular_triangulation_3<K, RTds>;

/// Every finite cell, as point indices; CGAL's cells are positively
/// oriented: orientation(p0, p1, p2, p3) > 0.
std::vector<Tet> finite_cells(const Regular& t, const std::vector<Vec3>& points) {
  if (t.number_of_vertices() != points.size()) {
    std::vector<char> kept(points.size(), 0);
    for (auto v = t.finite_vertices_begin(); v != t.finite_vertices_end(); ++v) kept[v->info()] = 1;
    std::string lost;
    for (size_t i = 0, shown = 0; i < points.size() && shown < 3; ++i)
      if (!kept[i]) {
        char buf[96];
        std::snprintf(buf, sizeof buf, " (%.17g, %.17g, %.17g)", points[i][0], points[i][1],
                      points[i][2]);
        lost += buf;
        ++shown;
      }
    throw MeshError("the point set has duplicate or hidden points (" +
                    std::to_string(points.size()) + " given, " +
                    std::to_string(t.number_of_vertices()) + " kept; lost:" + lost + ")");
  }
  std::vector<Tet> tets;
  tets.reserve(t.number_of_finite_cells());
  for (auto c = t.finite_cells_begin(); c != t.finite_cells_end(); ++c)
    tets.push_back(
        {c->vertex(0)->info(), c->vertex(1)->info(), c->vertex(2)->info(), c->vertex(3)->info()});
  return tets;
}

}  // namespace

std::vector<Tet> delaunay_tetrahedra(const std::vector<Vec3>& points,
                                     const std::vector<double>& weights) {
  // The range insert sorts the points along a space-filling curve first.
  std::vector<std::pair<K::Weighted_point_3, int>> input;
  input.reserve(points.size());
  for (size_t i = 0; i < points.size(); ++i)
    input.push_back(
        {K::Weighted_point_3(K::Point_3(points[i][0], points[i][1], points[i][2]), weights[i]),
         static_cast<int>(i)});
  const Regular rt(input.begin(), input.end());
  return finite_cells(rt, points);
}

}  // namespace tessera::detail
