// SPDX-License-Identifier: GPL-3.0-or-later
// The Voronoi geometry of one tetrahedron: circumcenters, and the signed
// pieces of dual faces and cells it contributes to its edges and vertices.
#include <cmath>

#include "mesher/detail/vec.hpp"
#include "mesher/mesher.hpp"

namespace tessera {

using namespace vec;

double signed_volume(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d) {
  return dot(b - a, cross(c - a, d - a)) / 6.0;
}

Vec3 circumcenter(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d) {
  const Vec3 ba = b - a, ca = c - a, da = d - a;
  const double denom = 2.0 * dot(ba, cross(ca, da));
  const Vec3 num =
      norm2(ba) * cross(ca, da) + norm2(ca) * cross(da, ba) + norm2(da) * cross(ba, ca);
  return a + (1.0 / denom) * num;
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
/// of edge ij; `l` is the tetrahedron's fourth vertex. Positive when the
/// face circumcenter lies toward k and the tet circumcenter toward l.
double dual_face_part(const Vec3& i, const Vec3& j, const Vec3& k, const Vec3& l,
                      const Vec3& tet_center) {
  const Vec3 e = normalized(j - i);
  const Vec3 to_k = k - i;
  const Vec3 w = normalized(to_k - dot(to_k, e) * e);  // in the face, toward k
  Vec3 n = normalized(cross(j - i, k - i));
  if (dot(n, l - i) < 0) n = -1.0 * n;  // toward the tet's interior
  const Vec3 face_center = circumcenter(i, j, k);
  const double along_face = dot(face_center - midpoint(i, j), w);
  const double off_face = dot(tet_center - face_center, n);
  return 0.5 * along_face * off_face;
}

}  // namespace

VoronoiPieces voronoi_pieces(const std::array<Vec3, 4>& v) {
  VoronoiPieces out;
  const Vec3 center = circumcenter(v[0], v[1], v[2], v[3]);
  for (int e = 0; e < 6; ++e) {
    const int i = kTetEdges[e][0], j = kTetEdges[e][1];
    int others[2], m = 0;
    for (int q = 0; q < 4; ++q)
      if (q != i && q != j) others[m++] = q;
    const int k = others[0], l = others[1];
    const double part_k = dual_face_part(v[i], v[j], v[k], v[l], center);
    const double part_l = dual_face_part(v[i], v[j], v[l], v[k], center);
    out.edge_area[e] = part_k + part_l;
    out.edge_area_scale[e] = std::abs(part_k) + std::abs(part_l);
    out.edge_length[e] = norm(v[j] - v[i]);
    // The cell of each end vertex gains the pyramid over this dual face
    // piece, of height half the edge.
    const double pyramid = out.edge_area[e] * out.edge_length[e] / 6.0;
    out.vertex_volume[i] += pyramid;
    out.vertex_volume[j] += pyramid;
  }
  return out;
}

}  // namespace tessera
