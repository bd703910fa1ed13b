// SPDX-License-Identifier: GPL-3.0-or-later
// An estimate of a mesh's node count from the options alone, cheap enough
// to run before meshing, so that a mistyped size (1e-9 µm) is refused with
// a number instead of meshing for minutes until memory runs out. Counted in
// double: the point is to notice 1e12, not to be exact.
#include <unistd.h>

#include <algorithm>
#include <cmath>

#include "mesher/detail/labelled_grid.hpp"
#include "mesher/mesher.hpp"

namespace tessera {

namespace {

/// Up to this many lines per axis the tensor count is exact.
constexpr double kExactLineLimit = 1e6;

double extent(const Box& box, int axis) {
  return std::max(box.hi[axis] - box.lo[axis], 0.0);
}

/// Intervals a grading adds: from h, growing by `ratio`, until `max`.
double graded_intervals(double h, double ratio, double max) {
  if (h <= 0 || max <= h) return 0;
  if (ratio <= 1) return max / h;  // no growth: uniform at h up to max's reach
  return 2 * std::ceil(std::log(max / h) / std::log(ratio));
}

/// Grid lines along one axis of `length` µm for tensor-style options.
double axis_line_count(double length, const AxisOptions& axis) {
  // A zone replaces the axis' spacing over its interval.
  double zoned = 0, n = 1;
  for (const AxisZone& z : axis.zones) {
    const double span = std::max(z.to - z.from, 0.0);
    zoned += span;
    n += span / std::max(z.max_spacing, 1e-300);
  }
  n += std::max(length - zoned, 0.0) / std::max(axis.max_spacing, 1e-300);
  for (const AxisGrading& g : axis.grading)
    n += graded_intervals(g.h, g.ratio, std::max(axis.max_spacing, g.h));
  return n + static_cast<double>(axis.lines.size());
}

/// Cells of a box filled at `size` per axis (at least one).
double cells_in(const Box& box, const Vec3& size) {
  double n = 1;
  for (int a = 0; a < 3; ++a) n *= std::max(1.0, extent(box, a) / std::max(size[a], 1e-300));
  return n;
}

/// The boundary points prisms bring whatever the cell sizes: every vertex
/// of a polygon is a vertical edge of the prism, split at the cell size
/// along the axis, so a polygon of 1e5 vertices is at least 2e5 nodes.
double prism_boundary_nodes(const DeviceSpec& device, const CellOptions& cells) {
  double n = 0;
  for (const Region& r : device.regions) {
    if (!r.prism) continue;
    const Prism& p = *r.prism;
    const double splits = std::max(1.0, (p.to - p.from) / std::max(cells.max_size[p.axis], 1e-300));
    n += static_cast<double>(p.polygon.size()) * (1 + std::ceil(splits));
  }
  return n;
}

double boundary_first_nodes(const DeviceSpec& device, const CellOptions& cells) {
  const Box all = device.bounds();
  double n = cells_in(all, cells.max_size);
  for (const Region& r : device.regions) {
    const auto it = cells.region_max_size.find(r.name);
    if (it != cells.region_max_size.end()) n += cells_in(r.box, it->second);
  }
  for (const RefinementBox& b : cells.refine) n += cells_in(b.box, b.max_size);
  double grid = 1;
  for (int a = 0; a < 3; ++a)
    grid *= cells.grid[a] ? axis_line_count(extent(all, a), *cells.grid[a]) : 1;
  n += grid > 1 ? grid : 0;
  // Each layer adds about one interface's worth of nodes; an interface is
  // bounded by the device's largest face at the coarsest cell size.
  double face = 0;
  for (int a = 0; a < 3; ++a) {
    const int b = (a + 1) % 3, c = (a + 2) % 3;
    face = std::max(face, std::max(1.0, extent(all, b) / cells.max_size[b]) *
                              std::max(1.0, extent(all, c) / cells.max_size[c]));
  }
  for (const LayerOptions& l : cells.layers) n += face * static_cast<double>(l.distances.size());
  return n + prism_boundary_nodes(device, cells);
}

}  // namespace

double estimate_nodes(const DeviceSpec& device, const MesherOptions& options) {
  if (options.type == MeshType::file) return 0;
  if (options.type == MeshType::boundary_first) return boundary_first_nodes(device, options.cells);
  // A tensor grid's lines are cheap to list exactly unless the estimate
  // says there would be absurdly many.
  const Box all = device.bounds();
  double n = 1;
  for (int a = 0; a < 3; ++a) {
    const double estimate = axis_line_count(extent(all, a), options.axes[a]);
    n *= estimate > kExactLineLimit
             ? estimate
             : static_cast<double>(axis_lines(all.lo[a], all.hi[a],
                                              detail::region_bounds(device, a), options.axes[a])
                                       .size());
  }
  return n;
}

double default_max_nodes() {
  const long pages = ::sysconf(_SC_PHYS_PAGES), page = ::sysconf(_SC_PAGE_SIZE);
  const double bytes = pages > 0 && page > 0 ? static_cast<double>(pages) * page : 8e9;
  return std::max(1e5, std::floor(bytes / 4096));
}

}  // namespace tessera
