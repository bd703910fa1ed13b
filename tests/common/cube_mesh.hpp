// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// The smallest real mesh for the writers' tests: a box split into six
// positively oriented tetrahedra around its diagonal 0-7.
#include <algorithm>

#include "mesher/mesher.hpp"

namespace tessera::test {

/// Six times the signed volume of tetrahedron abcd (positive when d is on
/// the side of abc its right-hand normal points to).
inline double orientation(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d) {
  const Vec3 u{b[0] - a[0], b[1] - a[1], b[2] - a[2]};
  const Vec3 v{c[0] - a[0], c[1] - a[1], c[2] - a[2]};
  const Vec3 w{d[0] - a[0], d[1] - a[1], d[2] - a[2]};
  return u[0] * (v[1] * w[2] - v[2] * w[1]) - u[1] * (v[0] * w[2] - v[2] * w[0]) +
         u[2] * (v[0] * w[1] - v[1] * w[0]);
}

/// The box [0, size] split into six tetrahedra around its diagonal 0-7
/// (node i sits at (i&1, i>>1&1, i>>2&1) times size), each oriented
/// positively. Points and tetrahedra only: regions and contacts are the
/// caller's.
inline Mesh six_tet_cube(const Vec3& size = {1, 1, 1}) {
  Mesh mesh;
  for (int i = 0; i < 8; ++i) {
    mesh.points.push_back({size[0] * (i & 1), size[1] * ((i >> 1) & 1), size[2] * ((i >> 2) & 1)});
  }
  const int axis_bit[3] = {1, 2, 4};
  int order[3] = {0, 1, 2};
  do {
    const int a = axis_bit[order[0]], b = a + axis_bit[order[1]];
    Tet t{0, a, b, 7};
    const auto& p = mesh.points;
    if (orientation(p[t[0]], p[t[1]], p[t[2]], p[t[3]]) < 0) std::swap(t[1], t[2]);
    mesh.tets.push_back(t);
  } while (std::next_permutation(order, order + 3));
  return mesh;
}

}  // namespace tessera::test
