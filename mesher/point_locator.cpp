// SPDX-License-Identifier: GPL-3.0-or-later
#include "mesher/detail/point_locator.hpp"

#include <algorithm>
#include <cmath>

#include "mesher/detail/vec.hpp"

namespace tessera::detail {

std::array<double, 4> barycentric(const Mesh& mesh, const Tet& t, const Vec3& p) {
  const Vec3 &a = mesh.points[t[0]], &b = mesh.points[t[1]], &c = mesh.points[t[2]],
             &d = mesh.points[t[3]];
  const double v = signed_volume(a, b, c, d);
  return {signed_volume(p, b, c, d) / v, signed_volume(a, p, c, d) / v,
          signed_volume(a, b, p, d) / v, signed_volume(a, b, c, p) / v};
}

PointLocator::PointLocator(const Mesh& mesh) : mesh_(mesh) {
  Vec3 lo{1e300, 1e300, 1e300}, hi{-1e300, -1e300, -1e300};
  for (const Vec3& p : mesh.points)
    for (int a = 0; a < 3; ++a) {
      lo[a] = std::min(lo[a], p[a]);
      hi[a] = std::max(hi[a], p[a]);
    }
  // About one tetrahedron per bin, bins shaped like the bounding box.
  Vec3 extent = vec::operator-(hi, lo);
  double vol = 1;
  for (double e : extent) vol *= std::max(e, 1e-12);
  const double side = std::cbrt(vol / std::max<size_t>(1, mesh.tets.size()));
  for (int a = 0; a < 3; ++a) {
    n_[a] = std::clamp(static_cast<int>(extent[a] / side), 1, 1024);
    lo_[a] = lo[a];
    size_[a] = std::max(extent[a], 1e-12) / n_[a];
  }
  const size_t n_bins = static_cast<size_t>(n_[0]) * n_[1] * n_[2];
  std::vector<std::array<int, 6>> ranges(mesh.tets.size());
  std::vector<int> count(n_bins + 1, 0);
  for (size_t t = 0; t < mesh.tets.size(); ++t) {
    auto& r = ranges[t];
    for (int a = 0; a < 3; ++a) {
      double mn = 1e300, mx = -1e300;
      for (int v : mesh.tets[t]) {
        mn = std::min(mn, mesh.points[v][a]);
        mx = std::max(mx, mesh.points[v][a]);
      }
      r[2 * a] = bin_of(a, mn);
      r[2 * a + 1] = bin_of(a, mx);
    }
    for (int k = r[4]; k <= r[5]; ++k)
      for (int j = r[2]; j <= r[3]; ++j)
        for (int i = r[0]; i <= r[1]; ++i) ++count[i + n_[0] * (j + n_[1] * k) + 1];
  }
  for (size_t b = 0; b < n_bins; ++b) count[b + 1] += count[b];
  start_ = count;
  items_.resize(count.back());
  for (size_t t = 0; t < mesh.tets.size(); ++t) {
    const auto& r = ranges[t];
    for (int k = r[4]; k <= r[5]; ++k)
      for (int j = r[2]; j <= r[3]; ++j)
        for (int i = r[0]; i <= r[1]; ++i) items_[count[i + n_[0] * (j + n_[1] * k)]++] = t;
  }
}

int PointLocator::bin_of(int axis, double x) const {
  return std::clamp(static_cast<int>(std::floor((x - lo_[axis]) / size_[axis])), 0, n_[axis] - 1);
}

bool PointLocator::in_region(const Vec3& p, int region, double tol) const {
  // Points just past a bin edge may belong to a tetrahedron of the next bin:
  // look in every bin within the tolerance.
  std::array<int, 6> r{};
  for (int a = 0; a < 3; ++a) {
    const double slack = tol * size_[a] * n_[a];
    if (p[a] < lo_[a] - slack || p[a] > lo_[a] + size_[a] * n_[a] + slack) return false;
    r[2 * a] = bin_of(a, p[a] - slack);
    r[2 * a + 1] = bin_of(a, p[a] + slack);
  }
  for (int k = r[4]; k <= r[5]; ++k)
    for (int j = r[2]; j <= r[3]; ++j)
      for (int i = r[0]; i <= r[1]; ++i) {
        const int b = i + n_[0] * (j + n_[1] * k);
        for (int s = start_[b]; s < start_[b + 1]; ++s) {
          const int t = items_[s];
          if (mesh_.tet_region[t] != region) continue;
          const auto l = barycentric(mesh_, mesh_.tets[t], p);
          if (l[0] >= -tol && l[1] >= -tol && l[2] >= -tol && l[3] >= -tol) return true;
        }
      }
  return false;
}

}  // namespace tessera::detail
