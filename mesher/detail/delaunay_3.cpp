// SPDX-License-Identifier: GPL-3.0-or-later
#include "mesher/detail/delaunay_3.hpp"

#include <CGAL/Delaunay_triangulation_3.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Triangulation_vertex_base_with_info_3.h>

namespace tessera::detail {

namespace {

using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Vb = CGAL::Triangulation_vertex_base_with_info_3<int, K>;
using Tds = CGAL::Triangulation_data_structure_3<Vb, CGAL::Delaunay_triangulation_cell_base_3<K>>;
using Delaunay = CGAL::Delaunay_triangulation_3<K, Tds>;

}  // namespace

std::vector<Tet> delaunay_tetrahedra(const std::vector<Vec3>& points) {
  std::vector<std::pair<K::Point_3, int>> input;
  input.reserve(points.size());
  for (size_t i = 0; i < points.size(); ++i)
    input.push_back({K::Point_3(points[i][0], points[i][1], points[i][2]), static_cast<int>(i)});
  // The range insert sorts the points along a space-filling curve first.
  Delaunay dt(input.begin(), input.end());
  if (dt.number_of_vertices() != points.size())
    throw MeshError("the point set has duplicate points (" + std::to_string(points.size()) +
                    " given, " + std::to_string(dt.number_of_vertices()) + " distinct)");
  std::vector<Tet> tets;
  tets.reserve(dt.number_of_finite_cells());
  for (auto c = dt.finite_cells_begin(); c != dt.finite_cells_end(); ++c) {
    // CGAL's cells are positively oriented: orientation(p0, p1, p2, p3) > 0.
    tets.push_back(
        {c->vertex(0)->info(), c->vertex(1)->info(), c->vertex(2)->info(), c->vertex(3)->info()});
  }
  return tets;
}

}  // namespace tessera::detail
