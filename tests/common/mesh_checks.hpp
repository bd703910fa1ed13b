// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Checks shared by the mesher and deck tests: the six guarantees all zero
// (the flagged places printed when not), and two Id–Vg runs' drain
// currents compared point by point.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <string>

#include "mesher/mesher.hpp"

namespace tessera::test {

/// The volume of one region's tetrahedra.
inline double region_volume(const Mesh& mesh, int region) {
  double v = 0;
  for (size_t t = 0; t < mesh.tets.size(); ++t)
    if (mesh.tet_region[t] == region) {
      const Tet& k = mesh.tets[t];
      v +=
          signed_volume(mesh.points[k[0]], mesh.points[k[1]], mesh.points[k[2]], mesh.points[k[3]]);
    }
  return v;
}

inline void expect_all_six_zero(const Mesh& mesh, const std::string& what) {
  MeshFlags flags;
  const MeshQuality q = verify_mesh(mesh, &flags);
  if (q.violations() > 0)
    for (const ViolationSite& v : make_mesh_report(mesh, q, &flags).violation_sites)
      std::printf("  %s: %s in %s at (%.4f, %.4f, %.4f)\n", what.c_str(), v.check.c_str(),
                  v.region.c_str(), v.centroid[0], v.centroid[1], v.centroid[2]);
  EXPECT_EQ(q.missing_boundary_faces.value_or(-1), 0) << what;
  EXPECT_EQ(q.non_delaunay_faces, 0) << what;
  EXPECT_EQ(q.circumcenters_outside_region, 0) << what;
  EXPECT_EQ(q.face_circumcenters_outside_region, 0) << what;
  EXPECT_EQ(q.negative_couplings, 0) << what;
  EXPECT_EQ(q.isolated_boundary_nodes.value_or(-1), 0) << what;
}

}  // namespace tessera::test
