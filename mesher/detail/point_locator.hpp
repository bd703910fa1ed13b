// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Finds the tetrahedra whose closure contains a point, through a uniform
// grid of bins over the mesh's bounding box.
#include <vector>

#include "mesher/mesher.hpp"

namespace tessera::detail {

/// Barycentric coordinates of p in tetrahedron t (they sum to 1).
std::array<double, 4> barycentric(const Mesh& mesh, const Tet& t, const Vec3& p);

class PointLocator {
 public:
  explicit PointLocator(const Mesh& mesh);
  /// True if p lies in the closure of some tetrahedron of `region`
  /// (barycentric coordinates >= -tol).
  bool in_region(const Vec3& p, int region, double tol = 1e-9) const;

 private:
  int bin_of(int axis, double x) const;
  const Mesh& mesh_;
  Vec3 lo_{}, size_{};
  std::array<int, 3> n_{};
  std::vector<int> start_, items_;  // CSR: tets per bin
};

}  // namespace tessera::detail
