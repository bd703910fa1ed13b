// SPDX-License-Identifier: GPL-3.0-or-later
// The tensor-product mesher: grid boxes split into six tetrahedra around
// their main diagonal (Kuhn's subdivision). The six tetrahedra of a box
// share its circumsphere, so the mesh is Delaunay, and every circumcenter
// is a box center, inside the box's region: such meshes are well fitted
// by construction and serve as the reference mesh of the tests.
#include <algorithm>
#include <array>
#include <numeric>
#include <string>

#include "mesher/detail/labelled_grid.hpp"
#include "mesher/detail/topology.hpp"
#include "mesher/mesher.hpp"

namespace tessera {

namespace {

using detail::LabelledGrid;

/// The six Kuhn tetrahedra of a unit box, as corner bit masks (bit a set:
/// upper side along axis a); each walks from corner 0 to corner 7 along one
/// permutation of the axes, so neighbouring boxes agree on shared faces.
std::array<std::array<int, 4>, 6> kuhn_corners() {
  std::array<std::array<int, 4>, 6> out{};
  std::array<int, 3> perm{0, 1, 2};
  int t = 0;
  do {
    const int c1 = 1 << perm[0];
    const int c2 = c1 | (1 << perm[1]);
    out[t++] = {0, c1, c2, 7};
  } while (std::next_permutation(perm.begin(), perm.end()));
  return out;
}

struct GridNodes {
  std::array<int, 3> n;  // lines per axis
  int index(int i, int j, int k) const { return i + n[0] * (j + n[1] * k); }
};

void add_box_tets(const LabelledGrid& grid, const GridNodes& nodes, int i, int j, int k, int region,
                  std::vector<Tet>& tets, std::vector<int>& tet_region) {
  static const auto corners = kuhn_corners();
  for (const auto& c : corners) {
    Tet t;
    for (int q = 0; q < 4; ++q)
      t[q] = nodes.index(i + (c[q] & 1), j + ((c[q] >> 1) & 1), k + ((c[q] >> 2) & 1));
    tets.push_back(t);
    tet_region.push_back(region);
  }
}

void orient_positively(Mesh& mesh) {
  for (Tet& t : mesh.tets)
    if (signed_volume(mesh.points[t[0]], mesh.points[t[1]], mesh.points[t[2]], mesh.points[t[3]]) <
        0)
      std::swap(t[1], t[2]);
}

/// Grid boxes can only follow box-shaped regions.
void check_boxes_only(const DeviceSpec& device) {
  for (const Region& r : device.regions)
    if (r.prism)
      throw MeshError("region '" + r.name +
                      "' is a prism; mesh.type = \"tensor\" meshes boxes only; use mesh.type = "
                      "\"boundary_first\"");
}

}  // namespace

Mesh build_tensor_mesh(const DeviceSpec& device, const MesherOptions& options) {
  device.validate();
  check_boxes_only(device);
  const Box bounds = device.bounds();
  std::array<std::vector<double>, 3> structure_lines, mesh_lines;
  for (int a = 0; a < 3; ++a) {
    structure_lines[a] = detail::region_bounds(device, a);
    mesh_lines[a] = axis_lines(bounds.lo[a], bounds.hi[a], structure_lines[a], options.axes[a]);
  }
  Mesh mesh;
  mesh.plc = detail::extract_plc(detail::label_grid(device, structure_lines));
  const LabelledGrid grid = detail::label_grid(device, mesh_lines);
  const GridNodes nodes{{static_cast<int>(mesh_lines[0].size()),
                         static_cast<int>(mesh_lines[1].size()),
                         static_cast<int>(mesh_lines[2].size())}};
  mesh.points.resize(static_cast<size_t>(nodes.n[0]) * nodes.n[1] * nodes.n[2]);
  for (int k = 0; k < nodes.n[2]; ++k)
    for (int j = 0; j < nodes.n[1]; ++j)
      for (int i = 0; i < nodes.n[0]; ++i)
        mesh.points[nodes.index(i, j, k)] = {mesh_lines[0][i], mesh_lines[1][j], mesh_lines[2][k]};
  for (int k = 0; k < grid.n_cells(2); ++k)
    for (int j = 0; j < grid.n_cells(1); ++j)
      for (int i = 0; i < grid.n_cells(0); ++i) {
        const int region = grid.label(i, j, k);
        if (region >= 0) add_box_tets(grid, nodes, i, j, k, region, mesh.tets, mesh.tet_region);
      }
  for (const Region& r : device.regions) {
    mesh.regions.push_back({r.name, r.material});
    if (std::find(mesh.tet_region.begin(), mesh.tet_region.end(),
                  static_cast<int>(mesh.regions.size()) - 1) == mesh.tet_region.end())
      throw MeshError("region '" + r.name +
                      "' is entirely covered by regions of higher priority (or of equal "
                      "priority later in the deck)");
  }
  detail::drop_unused_nodes(mesh);
  orient_positively(mesh);
  assign_contacts(device, mesh);
  return mesh;
}

}  // namespace tessera
