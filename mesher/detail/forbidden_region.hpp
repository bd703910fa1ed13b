// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Step 5 of the boundary-first mesher: the forbidden region, the union of
// the diametral spheres of the boundary triangles (centre: the triangle's
// circumcentre; radius: its circumradius). A point outside all of them
// cannot stop a boundary triangle from being a Delaunay face. It also holds
// the diametral sphere of every triangle edge opposite an obtuse angle:
// the triangles' spheres cover an edge's sphere only on the sides where the
// opposite angles are acute, and a point in the uncovered part would make
// a face on that edge whose circumcentre lies across the boundary.
#include <unordered_map>
#include <vector>

#include "mesher/mesher.hpp"

namespace tessera::detail {

/// A further sphere (centre, squared radius) that points keep out of, such
/// as a layer prism's (layers.hpp).
struct KeepOut {
  Vec3 center{};
  double radius2 = 0;
};

class ForbiddenRegion {
 public:
  ForbiddenRegion(const std::vector<Vec3>& points, const std::vector<Tri>& triangles,
                  const std::vector<KeepOut>& keep_out = {});
  /// Whether p lies strictly inside some diametral sphere (relative
  /// tolerance). A point on a sphere, as cospherical grid points are, is
  /// allowed: the tetrahedralization weights boundary points so that such
  /// ties go the boundary's way (delaunay_3.hpp).
  bool contains(const Vec3& p) const;
  /// The triangles (by index) whose own diametral spheres hold p strictly.
  std::vector<int> triangles_containing(const Vec3& p) const;
  /// The triangles whose own spheres, or those of their edges opposite an
  /// obtuse angle, hold p strictly.
  std::vector<int> triangles_encroached(const Vec3& p) const;

 private:
  struct Sphere {
    Vec3 center;
    double radius2;
    int triangle;  ///< the triangle it comes from; -1 for a further sphere
    bool own;      ///< the triangle's diametral sphere, not an edge's
  };
  /// Spheres are filed by size: level L has buckets 2^L times the finest,
  /// and a sphere goes to the finest level whose buckets are at least its
  /// diameter, so it meets at most 8 buckets there.
  struct Level {
    double bucket = 1;
    std::unordered_map<long long, std::vector<int>> buckets;
  };
  static constexpr double kTolerance = 1e-9;
  static long long key(long long i, long long j, long long k);
  /// The triangles whose own spheres (and, if asked, their edges') hold p.
  std::vector<int> triangles_holding(const Vec3& p, bool edge_spheres) const;
  bool inside(const Vec3& p, int sphere) const;
  /// Calls visit(sphere) for the spheres filed where p lies until it
  /// returns true; returns whether one did.
  template <class Visit>
  bool visit_candidates(const Vec3& p, Visit visit) const;
  std::vector<Sphere> spheres_;
  std::vector<Level> levels_;
  Vec3 origin_{};
};

}  // namespace tessera::detail
