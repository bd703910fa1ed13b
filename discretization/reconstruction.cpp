// SPDX-License-Identifier: GPL-3.0-or-later
// Node vectors from their projections on edges (the field, the current
// densities), by a weighted least-squares fit at each node.
#include <algorithm>
#include <array>
#include <cmath>

#include "discretization/discretization.hpp"

namespace tessera {

namespace {

// Raises every weight at a node by this fraction of the node's mean weight.
// The identity A_k (L_k/2) Σ t_k t_kᵀ = V_i I that makes the box-method
// weights the natural ones holds only in the interior; on a boundary node
// of a tensor mesh, say, the diagonal edges have zero coupling and the
// remaining ones may be too few, so the small uniform term keeps the
// 3 x 3 system regular without spoiling exactness for a uniform field.
constexpr double kWeightFloor = 1e-3;

using Sym3 = std::array<double, 6>;  // xx, yy, zz, xy, xz, yz

Vec3 unit_edge(const BoxMesh& mesh, int a, int b) {
  const Vec3 &pa = mesh.points[a], &pb = mesh.points[b];
  Vec3 t{pb[0] - pa[0], pb[1] - pa[1], pb[2] - pa[2]};
  const double len = std::sqrt(t[0] * t[0] + t[1] * t[1] + t[2] * t[2]);
  for (double& c : t) c /= len;
  return t;
}

void accumulate(Sym3& m, Vec3& rhs, const Vec3& t, double w, double along) {
  m[0] += w * t[0] * t[0];
  m[1] += w * t[1] * t[1];
  m[2] += w * t[2] * t[2];
  m[3] += w * t[0] * t[1];
  m[4] += w * t[0] * t[2];
  m[5] += w * t[1] * t[2];
  for (int i = 0; i < 3; ++i) rhs[i] += w * along * t[i];
}

/// Solves the symmetric 3 x 3 system by Cramer's rule; a singular one
/// (a node whose edges all lie in a plane) gives zero.
Vec3 solve(const Sym3& m, const Vec3& r) {
  const double a = m[0], b = m[1], c = m[2], d = m[3], e = m[4], f = m[5];
  const double c00 = b * c - f * f, c01 = e * f - d * c, c02 = d * f - b * e;
  const double det = a * c00 + d * c01 + e * c02;
  const double scale = std::abs(a * b * c) + 1e-300;
  if (std::abs(det) <= 1e-12 * scale) return {0, 0, 0};
  const double c11 = a * c - e * e, c12 = d * e - a * f, c22 = a * b - d * d;
  return {(c00 * r[0] + c01 * r[1] + c02 * r[2]) / det,
          (c01 * r[0] + c11 * r[1] + c12 * r[2]) / det,
          (c02 * r[0] + c12 * r[1] + c22 * r[2]) / det};
}

}  // namespace

std::vector<Vec3> reconstruct_node_vectors(const BoxMesh& mesh,
                                           const std::vector<EdgeSample>& samples) {
  const std::size_t n = static_cast<std::size_t>(mesh.n_nodes);
  std::vector<double> weight_sum(n, 0.0);
  std::vector<int> count(n, 0);
  for (const EdgeSample& s : samples)
    for (int v : {s.a, s.b}) {
      weight_sum[v] += std::max(s.weight, 0.0);
      ++count[v];
    }
  std::vector<Sym3> m(n, Sym3{});
  std::vector<Vec3> rhs(n, Vec3{0, 0, 0});
  for (const EdgeSample& s : samples) {
    const Vec3 t = unit_edge(mesh, s.a, s.b);
    // The sample is the same projection seen from either end: V·t is one
    // number, whichever way t points, once t is kept from a to b.
    for (int v : {s.a, s.b}) {
      // A negative coupling (a mesh that is not well fitted) counts as none.
      const double w = std::max(s.weight, 0.0) + kWeightFloor * weight_sum[v] / count[v];
      accumulate(m[v], rhs[v], t, w > 0 ? w : 1.0, s.along);
    }
  }
  std::vector<Vec3> out(n, Vec3{0, 0, 0});
  for (std::size_t v = 0; v < n; ++v)
    if (count[v] > 0) out[v] = solve(m[v], rhs[v]);
  return out;
}

}  // namespace tessera
