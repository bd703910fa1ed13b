// SPDX-License-Identifier: GPL-3.0-or-later
#include "mesher/detail/forbidden_region.hpp"

#include <algorithm>
#include <cmath>

#include "mesher/detail/vec.hpp"

namespace tessera::detail {

using namespace vec;

long long ForbiddenRegion::key(long long i, long long j, long long k) {
  // Unsigned: the hash may wrap, which is defined for unsigned integers only.
  const auto u = [](long long v) { return static_cast<unsigned long long>(v); };
  return static_cast<long long>((u(i) * 73856093ULL) ^ (u(j) * 19349663ULL) ^ (u(k) * 83492791ULL));
}

ForbiddenRegion::ForbiddenRegion(const std::vector<Vec3>& points, const std::vector<Tri>& triangles,
                                 const std::vector<KeepOut>& keep_out) {
  for (size_t t = 0; t < triangles.size(); ++t) {
    const Tri& tri = triangles[t];
    const Vec3 c = circumcenter(points[tri[0]], points[tri[1]], points[tri[2]]);
    spheres_.push_back({c, norm2(points[tri[0]] - c), static_cast<int>(t), true});
    for (int k = 0; k < 3; ++k) {
      const Vec3 &apex = points[tri[k]], &a = points[tri[(k + 1) % 3]],
                 &b = points[tri[(k + 2) % 3]];
      if (dot(a - apex, b - apex) < 0)
        spheres_.push_back({midpoint(a, b), 0.25 * norm2(b - a), static_cast<int>(t), false});
    }
  }
  for (const KeepOut& k : keep_out) spheres_.push_back({k.center, k.radius2, -1, false});
  if (spheres_.empty()) return;
  double smallest = 0;
  for (const Sphere& sp : spheres_) {
    const double d = 2 * std::sqrt(sp.radius2);
    if (d > 0 && (smallest == 0 || d < smallest)) smallest = d;
  }
  if (!(smallest > 0)) return;  // only spheres of radius 0, which hold no point strictly
  origin_ = points.front();
  for (size_t s = 0; s < spheres_.size(); ++s) {
    const Sphere& sp = spheres_[s];
    // A triangle whose three points are collinear in floating point has no
    // circumcentre (NaN): its sphere holds no point (inside() is false for
    // it), so it is not filed, and no NaN reaches an integer conversion.
    if (!std::isfinite(sp.radius2) || !std::isfinite(norm2(sp.center))) continue;
    const double r = std::sqrt(sp.radius2);
    size_t level = 0;
    while (smallest * std::ldexp(1.0, static_cast<int>(level)) < 2 * r) ++level;
    while (levels_.size() <= level)
      levels_.push_back({smallest * std::ldexp(1.0, static_cast<int>(levels_.size())), {}});
    Level& L = levels_[level];
    long long lo[3], hi[3];
    for (int a = 0; a < 3; ++a) {
      lo[a] = static_cast<long long>(std::floor((sp.center[a] - r - origin_[a]) / L.bucket));
      hi[a] = static_cast<long long>(std::floor((sp.center[a] + r - origin_[a]) / L.bucket));
    }
    for (long long i = lo[0]; i <= hi[0]; ++i)
      for (long long j = lo[1]; j <= hi[1]; ++j)
        for (long long k = lo[2]; k <= hi[2]; ++k)
          L.buckets[key(i, j, k)].push_back(static_cast<int>(s));
  }
}

bool ForbiddenRegion::inside(const Vec3& p, int sphere) const {
  return norm2(p - spheres_[sphere].center) < spheres_[sphere].radius2 * (1 - kTolerance);
}

template <class Visit>
bool ForbiddenRegion::visit_candidates(const Vec3& p, Visit visit) const {
  for (const Level& L : levels_) {
    long long b[3];
    for (int a = 0; a < 3; ++a)
      b[a] = static_cast<long long>(std::floor((p[a] - origin_[a]) / L.bucket));
    const auto it = L.buckets.find(key(b[0], b[1], b[2]));
    if (it == L.buckets.end()) continue;
    for (int s : it->second)
      if (visit(s)) return true;
  }
  return false;
}

bool ForbiddenRegion::contains(const Vec3& p) const {
  return visit_candidates(p, [&](int s) { return inside(p, s); });
}

std::vector<int> ForbiddenRegion::triangles_holding(const Vec3& p, bool edge_spheres) const {
  std::vector<int> out;
  visit_candidates(p, [&](int s) {
    const Sphere& sp = spheres_[s];
    if (sp.triangle >= 0 && (sp.own || edge_spheres) && inside(p, s)) out.push_back(sp.triangle);
    return false;
  });
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

std::vector<int> ForbiddenRegion::triangles_containing(const Vec3& p) const {
  return triangles_holding(p, false);
}

std::vector<int> ForbiddenRegion::triangles_encroached(const Vec3& p) const {
  return triangles_holding(p, true);
}

}  // namespace tessera::detail
