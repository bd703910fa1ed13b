// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Wedge tips (docs/design.md, "The mesher", step 3): an edge where two faces
// of one region meet at a small dihedral angle inside it, such as a
// bird's-beak tip. Points that each face takes from its own cells do not
// mirror the other face's, and then each face's triangles near the tip hold
// the other face's points in their diametral spheres: repair splits one face,
// which encroaches the other, and the splitting cascades towards the tip.
// Instead, both faces get the same rows of points, at power-of-two distances
// from the tip edge beside every point of its chain (Ruppert's concentric
// shells, carried along the edge). Mirrored rows do not encroach each other
// at any angle, and the wedge's prisms between two rows keep their
// circumcentres inside the wedge while the rows grow by 2 and the angle is at
// most 60 degrees.
#include <optional>
#include <vector>

#include "mesher/detail/plane_frame.hpp"
#include "mesher/mesher.hpp"

namespace tessera::detail {

/// Wedges below this dihedral angle get mirrored rows: at 60 degrees a
/// prism between rows r and 2r has its circumcentre on its outer face (rows
/// grow by 1.02 / cos, 1.92 at 58). Faces meeting at a little more than 55
/// without rows encroach each other as sharper ones do: a recessed field
/// oxide's top corner at 55.05 degrees (sti_recessed seed 36) had its
/// sidewall's cell row 4.75 nm from the corner under the sparse top's obtuse
/// triangles, 4 faces outside; repair of either face cascaded.
constexpr double kSharpWedgeDegrees = 58;

/// The region of a wedge between faces a and b, which share an edge, and
/// the angle inside it (radians), if both faces bound that region, it lies
/// between them and the angle is below `below_degrees`. `into_a` and
/// `into_b` are unit vectors in each face's plane, at right angles to the
/// edge, pointing into the face.
struct WedgeAngle {
  int region = -1;
  double radians = 0;
};
std::optional<WedgeAngle> sharp_wedge(const PlcPolygon& a, const PlaneFrame& fa, const Vec3& into_a,
                                      const PlcPolygon& b, const PlaneFrame& fb, const Vec3& into_b,
                                      double below_degrees = kSharpWedgeDegrees);

/// The rows' distances from the tip edge, up to `reach`: from the first
/// power of two at or above the edge's longest subsegment (so that no row
/// point lies in a subsegment's diametral sphere), doubling until the
/// spacing is a cell, then a cell apart (growing by at least 1/cos of the
/// angle), until the faces are `cell_size` apart, where the faces' own cell
/// points no longer reach across.
std::vector<double> wedge_rows(double longest_subsegment, double radians, double cell_size,
                               double reach);

}  // namespace tessera::detail
