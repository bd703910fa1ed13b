// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Deck coordinates are decimal and rounded to doubles, so a vertex meant to
// lie on another region's sloped edge (2.3, 0.7 on x + y = 3) or at another
// region's corner ("0.1*3" and 0.3) misses it by a few units in the last
// place. Computed exactly, such misses become edges and slabs 1e-16 µm
// long, which no mesher survives. Snapping first makes them exact.
#include "mesher/detail/extrusion.hpp"

namespace tessera::detail {

/// The snapping distance of an extrusion: 1e-10 of its largest coordinate
/// (or thickness), far above rounding and far below any real feature.
double snap_tolerance(const Extrusion& extrusion);

/// Vertices within `tol` of each other become one; a vertex within `tol` of
/// another section's edge is inserted into that edge (moving the edge by at
/// most `tol`); section bounds along the axis within `tol` become one.
void snap_sections(Extrusion& extrusion, double tol);

}  // namespace tessera::detail
