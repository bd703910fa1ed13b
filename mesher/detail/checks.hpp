// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// The individual checks behind verify_mesh, over precomputed topology.
#include <algorithm>
#include <vector>

#include "mesher/detail/topology.hpp"
#include "mesher/mesher.hpp"

namespace tessera::detail {

/// Region-wise dual-face areas of every edge, summed over tetrahedra.
struct RegionCouplings {
  EdgeTable edges;
  std::vector<double> edge_length;
  std::vector<std::vector<double>> area;        ///< [region][edge], µm^2
  std::vector<std::vector<double>> area_scale;  ///< [region][edge]: Σ |parts|, µm^2
  /// Below zero by more than rounding: the tolerance is relative to the
  /// larger of the squared edge length and the magnitude of the parts.
  bool negative(size_t region, size_t edge) const {
    return area[region][edge] <
           -kTolerance * std::max(edge_length[edge] * edge_length[edge], area_scale[region][edge]);
  }
  bool positive(size_t region, size_t edge) const {
    return area[region][edge] >
           kTolerance * std::max(edge_length[edge] * edge_length[edge], area_scale[region][edge]);
  }
  static constexpr double kTolerance = 1e-9;
};

RegionCouplings region_couplings(const Mesh& mesh);

// Each count_* also appends its violations, located, to `sites` when given
// (ViolationSite; a centre's region and distance are left to
// locate_violations).
using Sites = std::vector<ViolationSite>;

long count_non_delaunay(const Mesh& mesh, const FaceTable& faces, MeshFlags* flags,
                        Sites* sites = nullptr);
long count_circumcenters_outside(const Mesh& mesh, MeshFlags* flags, Sites* sites = nullptr);
long count_face_circumcenters_outside(const Mesh& mesh, MeshFlags* flags, Sites* sites = nullptr);
/// A tetrahedron's circumcentre, or one of its faces', outside the
/// tetrahedron's region: from the tetrahedron's or face's centroid to it.
struct CentreOutside {
  int tet = -1;
  Vec3 from{};
  Vec3 centre{};
};
std::vector<CentreOutside> centres_outside(const Mesh& mesh);

long count_negative_couplings(const Mesh& mesh, const RegionCouplings& c, MeshFlags* flags,
                              Sites* sites = nullptr);
void shape_statistics(const Mesh& mesh, MeshQuality& q, MeshFlags* flags);

long count_missing_boundary_faces(const Mesh& mesh, const Plc& plc, const FaceTable& faces,
                                  const EdgeTable& edges, Sites* sites = nullptr);
long count_isolated_boundary_nodes(const Mesh& mesh, const Plc& plc, const RegionCouplings& c,
                                   Sites* sites = nullptr);

/// A region's name for a site: "outside" for -1, its index where unnamed.
std::string region_label(const Mesh& mesh, int region);

/// Absolute length tolerance for geometric predicates: 1e-9 of the extent.
double length_tolerance(const Mesh& mesh);

}  // namespace tessera::detail
