// SPDX-License-Identifier: GPL-3.0-or-later
#include "mesher/detail/forbidden_region.hpp"

#include <algorithm>
#include <cmath>

#include "mesher/detail/vec.hpp"

namespace tessera::detail {

using namespace vec;

long long ForbiddenRegion::key(long long i, long long j, long long k) {
  return (i * 73856093LL) ^ (j * 19349663LL) ^ (k * 83492791LL);
}

ForbiddenRegion::ForbiddenRegion(const std::vector<Vec3>& points,
                                 const std::vector<Tri>& triangles) {
  double smallest = 0;
  for (const Tri& t : triangles) {
    const Vec3 c = circumcenter(points[t[0]], points[t[1]], points[t[2]]);
    const double r2 = norm2(points[t[0]] - c);
    spheres_.push_back({c, r2});
    const double d = 2 * std::sqrt(r2);
    if (d > 0 && (smallest == 0 || d < smallest)) smallest = d;
  }
  if (spheres_.empty()) return;
  origin_ = points.front();
  for (size_t s = 0; s < spheres_.size(); ++s) {
    const Sphere& sp = spheres_[s];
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

bool ForbiddenRegion::contains(const Vec3& p) const {
  for (const Level& L : levels_) {
    long long b[3];
    for (int a = 0; a < 3; ++a)
      b[a] = static_cast<long long>(std::floor((p[a] - origin_[a]) / L.bucket));
    const auto it = L.buckets.find(key(b[0], b[1], b[2]));
    if (it == L.buckets.end()) continue;
    for (int s : it->second)
      if (norm2(p - spheres_[s].center) < spheres_[s].radius2 * (1 - 1e-9)) return true;
  }
  return false;
}

}  // namespace tessera::detail
