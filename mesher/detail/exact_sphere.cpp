// SPDX-License-Identifier: GPL-3.0-or-later
#include "mesher/detail/exact_sphere.hpp"

#include <CGAL/Exact_predicates_exact_constructions_kernel.h>

#include <limits>

namespace tessera::detail {

double exact_inside_margin(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d,
                           const Vec3& e) {
  using K = CGAL::Exact_predicates_exact_constructions_kernel;
  const auto point = [](const Vec3& p) { return K::Point_3(p[0], p[1], p[2]); };
  // A flat tetrahedron (a mesh read from a file may hold one) has no
  // circumsphere: any point counts as inside it.
  if (CGAL::orientation(point(a), point(b), point(c), point(d)) == CGAL::COPLANAR)
    return std::numeric_limits<double>::infinity();
  const K::Point_3 centre = CGAL::circumcenter(point(a), point(b), point(c), point(d));
  const K::FT r2 = CGAL::squared_distance(centre, point(a));
  const K::FT margin = (r2 - CGAL::squared_distance(centre, point(e))) / r2;
  return CGAL::to_double(margin);
}

}  // namespace tessera::detail
