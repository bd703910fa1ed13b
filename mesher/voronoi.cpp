// SPDX-License-Identifier: GPL-3.0-or-later
// The Voronoi geometry of one tetrahedron: circumcenters, and the signed
// pieces of dual faces and cells it contributes to its edges and vertices.
//
// Boundary-first meshes hold Delaunay slivers: four nodes on one plane up
// to rounding (6|volume| down to 1e-16 of the longest edge's cube), whose
// determinant in floating point is mostly rounding error, or exactly zero.
// Their circumcentre is computed exactly then, and which side of a face
// the fourth node lies on is taken from the exact orientation, so their
// pieces stay finite and right; an exactly flat tetrahedron contributes
// nothing.
#include <CGAL/Exact_predicates_exact_constructions_kernel.h>

#include <cmath>
#include <limits>

#include "mesher/detail/vec.hpp"
#include "mesher/mesher.hpp"

namespace tessera {

using namespace vec;

double signed_volume(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d) {
  return dot(b - a, cross(c - a, d - a)) / 6.0;
}

namespace {

/// The circumcentre in exact arithmetic, rounded once; NaN for four
/// coplanar points, which have none.
Vec3 exact_circumcenter(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d) {
  using K = CGAL::Exact_predicates_exact_constructions_kernel;
  const auto point = [](const Vec3& p) { return K::Point_3(p[0], p[1], p[2]); };
  if (CGAL::orientation(point(a), point(b), point(c), point(d)) == CGAL::COPLANAR) {
    constexpr double nan = std::numeric_limits<double>::quiet_NaN();
    return {nan, nan, nan};
  }
  const K::Point_3 centre = CGAL::circumcenter(point(a), point(b), point(c), point(d));
  return {CGAL::to_double(centre.x()), CGAL::to_double(centre.y()), CGAL::to_double(centre.z())};
}

Vec3 abs(const Vec3& a) {
  return {std::abs(a[0]), std::abs(a[1]), std::abs(a[2])};
}

}  // namespace

Vec3 circumcenter(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d) {
  const Vec3 ba = b - a, ca = c - a, da = d - a;
  const double det = dot(ba, cross(ca, da));
  // The determinant's rounding error is below 8 eps times its permanent
  // (Shewchuk's bound for orient3d); the centre's relative error is about
  // that over |det|. Past 1e-6 of the permanent (a centre off by more than
  // ~1e-9 of the edges) it is computed exactly instead.
  const Vec3 abs_ca = abs(ca), abs_da = abs(da);
  const double permanent = dot(abs(ba), Vec3{abs_ca[1] * abs_da[2] + abs_ca[2] * abs_da[1],
                                             abs_ca[2] * abs_da[0] + abs_ca[0] * abs_da[2],
                                             abs_ca[0] * abs_da[1] + abs_ca[1] * abs_da[0]});
  if (!(std::abs(det) > 1e-6 * permanent)) return exact_circumcenter(a, b, c, d);
  const Vec3 num =
      norm2(ba) * cross(ca, da) + norm2(ca) * cross(da, ba) + norm2(da) * cross(ba, ca);
  return a + (1.0 / (2.0 * det)) * num;
}

Vec3 circumcenter(const Vec3& a, const Vec3& b, const Vec3& c) {
  const Vec3 ba = b - a, ca = c - a;
  const Vec3 n = cross(ba, ca);
  const Vec3 num = norm2(ca) * cross(n, ba) + norm2(ba) * cross(ca, n);
  return a + (1.0 / (2.0 * norm2(n))) * num;
}

namespace {

/// Signed area of the right triangle (edge midpoint, face circumcenter,
/// tet circumcenter) that the face (i, j, k) contributes to the dual face
/// of edge ij; the tetrahedron's fourth vertex l lies on the side of the
/// face that cross(j - i, k - i) points to when `l_side` is +1, on the
/// other when -1. Positive when the face circumcenter lies toward k and
/// the tet circumcenter toward l.
double dual_face_part(const Vec3& i, const Vec3& j, const Vec3& k, int l_side,
                      const Vec3& tet_center) {
  const Vec3 e = normalized(j - i);
  const Vec3 to_k = k - i;
  const Vec3 w = normalized(to_k - dot(to_k, e) * e);  // in the face, toward k
  Vec3 n = normalized(cross(j - i, k - i));
  if (l_side < 0) n = -1.0 * n;  // toward the tet's interior
  const Vec3 face_center = circumcenter(i, j, k);
  const double along_face = dot(face_center - midpoint(i, j), w);
  const double off_face = dot(tet_center - face_center, n);
  return 0.5 * along_face * off_face;
}

}  // namespace

VoronoiPieces voronoi_pieces(const std::array<Vec3, 4>& v) {
  VoronoiPieces out;
  // The sign of det[v1-v0, v2-v0, v3-v0], exactly: a sliver's determinant
  // in floating point may have either sign.
  const int orientation = exact_orientation(v[0], v[1], v[2], v[3]);
  for (int e = 0; e < 6; ++e) out.edge_length[e] = norm(v[kTetEdges[e][1]] - v[kTetEdges[e][0]]);
  if (orientation == 0) return out;  // flat: no volume, no dual face
  const Vec3 center = circumcenter(v[0], v[1], v[2], v[3]);
  for (int e = 0; e < 6; ++e) {
    const int i = kTetEdges[e][0], j = kTetEdges[e][1];
    int others[2], m = 0;
    for (int q = 0; q < 4; ++q)
      if (q != i && q != j) others[m++] = q;
    const int k = others[0], l = others[1];
    // det[j-i, k-i, l-i] is the tetrahedron's determinant times the sign
    // of the permutation (i, j, k, l) of (0, 1, 2, 3): odd for edges 02, 13.
    const int side_l = (e == 1 || e == 4) ? -orientation : orientation;
    const double part_k = dual_face_part(v[i], v[j], v[k], side_l, center);
    const double part_l = dual_face_part(v[i], v[j], v[l], -side_l, center);
    out.edge_area[e] = part_k + part_l;
    out.edge_area_scale[e] = std::abs(part_k) + std::abs(part_l);
    // The cell of each end vertex gains the pyramid over this dual face
    // piece, of height half the edge.
    const double pyramid = out.edge_area[e] * out.edge_length[e] / 6.0;
    out.vertex_volume[i] += pyramid;
    out.vertex_volume[j] += pyramid;
  }
  return out;
}

}  // namespace tessera
