// SPDX-License-Identifier: GPL-3.0-or-later
// Interfaces between regions and each node's share of their area.
#include <algorithm>
#include <cmath>
#include <map>

#include "discretization/detail/interfaces.hpp"
#include "mesher/detail/topology.hpp"

namespace tessera::detail {

namespace {

double cotangent(const Vec3& apex, const Vec3& p, const Vec3& q) {
  const Vec3 u{p[0] - apex[0], p[1] - apex[1], p[2] - apex[2]};
  const Vec3 w{q[0] - apex[0], q[1] - apex[1], q[2] - apex[2]};
  const Vec3 c{u[1] * w[2] - u[2] * w[1], u[2] * w[0] - u[0] * w[2], u[0] * w[1] - u[1] * w[0]};
  return (u[0] * w[0] + u[1] * w[1] + u[2] * w[2]) /
         std::sqrt(c[0] * c[0] + c[1] * c[1] + c[2] * c[2]);
}

double length2(const Vec3& a, const Vec3& b) {
  return (a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) +
         (a[2] - b[2]) * (a[2] - b[2]);
}

}  // namespace

std::array<double, 3> voronoi_area_shares(const Vec3& a, const Vec3& b, const Vec3& c) {
  // The Voronoi part of vertex a: (|ab|^2 cot C + |ac|^2 cot B) / 8, signed.
  const double cot_a = cotangent(a, b, c), cot_b = cotangent(b, c, a), cot_c = cotangent(c, a, b);
  return {(length2(a, b) * cot_c + length2(a, c) * cot_b) / 8,
          (length2(b, c) * cot_a + length2(b, a) * cot_c) / 8,
          (length2(c, a) * cot_b + length2(c, b) * cot_a) / 8};
}

std::vector<BoxInterface> build_interfaces(const Mesh& mesh) {
  const FaceTable faces = build_face_table(mesh.tets);
  std::map<std::array<int, 2>, std::map<int, double>> shares;
  std::map<std::array<int, 2>, std::map<int, Vec3>> normals;
  for (size_t f = 0; f < faces.faces.size(); ++f) {
    const int t0 = faces.tets[f][0], t1 = faces.tets[f][1];
    if (t1 < 0 || mesh.tet_region[t0] == mesh.tet_region[t1]) continue;
    const std::array<int, 2> key{std::min(mesh.tet_region[t0], mesh.tet_region[t1]),
                                 std::max(mesh.tet_region[t0], mesh.tet_region[t1])};
    const Tri& tri = faces.faces[f];
    const auto s =
        voronoi_area_shares(mesh.points[tri[0]], mesh.points[tri[1]], mesh.points[tri[2]]);
    for (int k = 0; k < 3; ++k) shares[key][tri[k]] += s[k];
    // Area vector of the triangle, turned to point away from regions[0].
    const Vec3 &a = mesh.points[tri[0]], &b = mesh.points[tri[1]], &c = mesh.points[tri[2]];
    const Vec3 u{b[0] - a[0], b[1] - a[1], b[2] - a[2]}, w{c[0] - a[0], c[1] - a[1], c[2] - a[2]};
    Vec3 n{0.5 * (u[1] * w[2] - u[2] * w[1]), 0.5 * (u[2] * w[0] - u[0] * w[2]),
           0.5 * (u[0] * w[1] - u[1] * w[0])};
    const int t_first = mesh.tet_region[t0] == key[0] ? t0 : t1;
    const int local = faces.local[f][t_first == t0 ? 0 : 1];
    const Vec3& inside = mesh.points[mesh.tets[t_first][local]];
    const double side =
        n[0] * (inside[0] - a[0]) + n[1] * (inside[1] - a[1]) + n[2] * (inside[2] - a[2]);
    if (side > 0) n = {-n[0], -n[1], -n[2]};
    for (int k = 0; k < 3; ++k)
      for (int d = 0; d < 3; ++d) normals[key][tri[k]][d] += n[d];
  }
  std::vector<BoxInterface> out;
  for (const auto& [key, nodes] : shares) {
    BoxInterface i;
    i.regions = key;
    for (const auto& [node, area] : nodes) {
      i.nodes.push_back(node);
      i.node_area.push_back(area);
      Vec3 n = normals[key][node];
      const double len = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
      if (len > 0) n = {n[0] / len, n[1] / len, n[2] / len};
      i.node_normal.push_back(n);
    }
    out.push_back(std::move(i));
  }
  return out;
}

}  // namespace tessera::detail
