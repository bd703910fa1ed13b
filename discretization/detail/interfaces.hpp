// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
#include <array>
#include <vector>

#include "discretization/discretization.hpp"

namespace tessera::detail {

/// Signed Voronoi (circumcentric) area of each vertex of triangle abc; they sum to its area.
std::array<double, 3> voronoi_area_shares(const Vec3& a, const Vec3& b, const Vec3& c);

std::vector<BoxInterface> build_interfaces(const Mesh& mesh);

}  // namespace tessera::detail
