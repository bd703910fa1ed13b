// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Step 5 of the boundary-first mesher: the forbidden region, the union of
// the diametral spheres of the boundary triangles (centre: the triangle's
// circumcentre; radius: its circumradius). A point outside all of them
// cannot stop a boundary triangle from being a Delaunay face.
#include <unordered_map>
#include <vector>

#include "mesher/mesher.hpp"

namespace tessera::detail {

class ForbiddenRegion {
 public:
  ForbiddenRegion(const std::vector<Vec3>& points, const std::vector<Tri>& triangles);
  /// Whether p lies strictly inside some diametral sphere (relative
  /// tolerance: a point on a sphere, as cospherical grid points are, is
  /// allowed).
  bool contains(const Vec3& p) const;

 private:
  struct Sphere {
    Vec3 center;
    double radius2;
  };
  /// Spheres are filed by size: level L has buckets 2^L times the finest,
  /// and a sphere goes to the finest level whose buckets are at least its
  /// diameter, so it meets at most 8 buckets there.
  struct Level {
    double bucket = 1;
    std::unordered_map<long long, std::vector<int>> buckets;
  };
  static long long key(long long i, long long j, long long k);
  std::vector<Sphere> spheres_;
  std::vector<Level> levels_;
  Vec3 origin_{};
};

}  // namespace tessera::detail
