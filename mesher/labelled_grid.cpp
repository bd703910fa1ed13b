// SPDX-License-Identifier: GPL-3.0-or-later
#include "mesher/detail/labelled_grid.hpp"

#include <algorithm>

namespace tessera::detail {

int LabelledGrid::label(int i, int j, int k) const {
  if (i < 0 || j < 0 || k < 0 || i >= n_cells(0) || j >= n_cells(1) || k >= n_cells(2)) return -1;
  return labels[cell_index(i, j, k)];
}

LabelledGrid label_grid(const DeviceSpec& device, std::array<std::vector<double>, 3> lines) {
  LabelledGrid grid{std::move(lines), {}};
  grid.labels.assign(static_cast<size_t>(grid.n_cells(0)) * grid.n_cells(1) * grid.n_cells(2), -1);
  for (int k = 0; k < grid.n_cells(2); ++k)
    for (int j = 0; j < grid.n_cells(1); ++j)
      for (int i = 0; i < grid.n_cells(0); ++i) {
        const Vec3 c{0.5 * (grid.lines[0][i] + grid.lines[0][i + 1]),
                     0.5 * (grid.lines[1][j] + grid.lines[1][j + 1]),
                     0.5 * (grid.lines[2][k] + grid.lines[2][k + 1])};
        grid.labels[grid.cell_index(i, j, k)] = device.region_at(c);
      }
  return grid;
}

std::vector<double> region_bounds(const DeviceSpec& device, int axis) {
  std::vector<double> b;
  for (const Region& r : device.regions) {
    b.push_back(r.box.lo[axis]);
    b.push_back(r.box.hi[axis]);
  }
  std::sort(b.begin(), b.end());
  b.erase(std::unique(b.begin(), b.end()), b.end());
  return b;
}

namespace {

/// Label pair across the face at plane p of `axis`, at in-plane cell (u, v).
std::array<int, 2> face_labels(const LabelledGrid& g, int axis, int p, int u, int v) {
  std::array<int, 3> below{}, above{};
  const int a1 = (axis + 1) % 3, a2 = (axis + 2) % 3;
  below[axis] = p - 1;
  above[axis] = p;
  below[a1] = above[a1] = u;
  below[a2] = above[a2] = v;
  return {g.label(below[0], below[1], below[2]), g.label(above[0], above[1], above[2])};
}

Vec3 point_on_plane(const LabelledGrid& g, int axis, double x, int u, int v) {
  Vec3 p{};
  const int a1 = (axis + 1) % 3, a2 = (axis + 2) % 3;
  p[axis] = x;
  p[a1] = g.lines[a1][u];
  p[a2] = g.lines[a2][v];
  return p;
}

/// Greedy rectangle cover of the faces of one plane that share a label pair.
void merge_plane(const LabelledGrid& g, int axis, int p, Plc& plc) {
  const int a1 = (axis + 1) % 3, a2 = (axis + 2) % 3;
  const int nu = g.n_cells(a1), nv = g.n_cells(a2);
  std::vector<std::array<int, 2>> pair(static_cast<size_t>(nu) * nv);
  std::vector<char> used(pair.size(), 0);
  for (int v = 0; v < nv; ++v)
    for (int u = 0; u < nu; ++u) pair[u + nu * v] = face_labels(g, axis, p, u, v);
  const double x = g.lines[axis][p];
  for (int v = 0; v < nv; ++v)
    for (int u = 0; u < nu; ++u) {
      const auto key = pair[u + nu * v];
      if (used[u + nu * v] || key[0] == key[1]) continue;
      int u1 = u;
      while (u1 + 1 < nu && !used[u1 + 1 + nu * v] && pair[u1 + 1 + nu * v] == key) ++u1;
      int v1 = v;
      auto row_matches = [&](int row) {
        for (int w = u; w <= u1; ++w)
          if (used[w + nu * row] || pair[w + nu * row] != key) return false;
        return true;
      };
      while (v1 + 1 < nv && row_matches(v1 + 1)) ++v1;
      for (int row = v; row <= v1; ++row)
        for (int w = u; w <= u1; ++w) used[w + nu * row] = 1;
      PlcPolygon poly;
      poly.regions = key;
      poly.vertices = {point_on_plane(g, axis, x, u, v), point_on_plane(g, axis, x, u1 + 1, v),
                       point_on_plane(g, axis, x, u1 + 1, v1 + 1),
                       point_on_plane(g, axis, x, u, v1 + 1)};
      plc.polygons.push_back(std::move(poly));
    }
}

}  // namespace

Plc extract_plc(const LabelledGrid& grid) {
  Plc plc;
  for (int axis = 0; axis < 3; ++axis)
    for (int p = 0; p <= grid.n_cells(axis); ++p) merge_plane(grid, axis, p, plc);
  return plc;
}

}  // namespace tessera::detail
