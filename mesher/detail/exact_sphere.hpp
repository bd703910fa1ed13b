// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// The circumsphere test in exact arithmetic, for the few faces that the
// floating-point test flags: a nearly flat tetrahedron (a sliver in a thin wedge)
// has a circumcentre that rounding moves far, and the floating-point test
// then calls a Delaunay face non-Delaunay.
#include "mesher/mesher.hpp"

namespace tessera::detail {

/// (r^2 - |e - c|^2) / r^2 for the circumsphere (centre c, radius r) of
/// tetrahedron abcd, computed exactly and rounded once: positive when e
/// lies inside the sphere; +infinity for a flat tetrahedron.
double exact_inside_margin(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d,
                           const Vec3& e);

}  // namespace tessera::detail
