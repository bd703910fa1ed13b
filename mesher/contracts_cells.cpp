// SPDX-License-Identifier: GPL-3.0-or-later
// cell_tree_problems and mesh_problems (mesher/contracts.hpp).
#include <cmath>
#include <string>
#include <vector>

#include "mesher/contracts.hpp"

namespace tessera {
namespace {

bool on_lattice(double x, double q) {
  return std::nearbyint(x / q) * q == x;
}

std::string leaf_name(size_t leaf) {
  return "leaf " + std::to_string(leaf) + ": ";
}

}  // namespace

std::vector<std::string> cell_tree_problems(const detail::CellTree& cells) {
  std::vector<std::string> problems;
  const std::vector<detail::Cell>& leaves = cells.leaves();
  if (leaves.empty()) return {"no leaves"};
  Vec3 lo = leaves[0].lo, hi = leaves[0].hi;
  double volume = 0;
  for (size_t i = 0; i < leaves.size(); ++i) {
    const detail::Cell& c = leaves[i];
    double v = 1;
    for (int a = 0; a < 3; ++a) {
      if (!(c.hi[a] > c.lo[a])) problems.push_back(leaf_name(i) + "no extent along an axis");
      if (!on_lattice(c.lo[a], cells.quantum()) || !on_lattice(c.hi[a], cells.quantum()))
        problems.push_back(leaf_name(i) + "a corner off the coordinate lattice");
      lo[a] = std::min(lo[a], c.lo[a]);
      hi[a] = std::max(hi[a], c.hi[a]);
      v *= c.hi[a] - c.lo[a];
    }
    volume += v;
    // Shrunk by a fraction of its size, a leaf meets no other leaf.
    Vec3 inner_lo = c.lo, inner_hi = c.hi;
    for (int a = 0; a < 3; ++a) {
      const double margin = 1e-3 * (c.hi[a] - c.lo[a]);
      inner_lo[a] += margin;
      inner_hi[a] -= margin;
    }
    if (cells.leaves_touching(inner_lo, inner_hi).size() != 1)
      problems.push_back(leaf_name(i) + "overlaps another leaf");
    if (problems.size() > 10) return problems;
  }
  const double box = (hi[0] - lo[0]) * (hi[1] - lo[1]) * (hi[2] - lo[2]);
  if (std::abs(volume - box) > 1e-9 * box)
    problems.push_back("the leaves cover " + std::to_string(volume) + " of their box's " +
                       std::to_string(box) + " um^3");
  return problems;
}

std::vector<std::string> mesh_problems(const Mesh& mesh) {
  std::vector<std::string> problems;
  const int n = static_cast<int>(mesh.points.size());
  for (const Vec3& p : mesh.points)
    if (!std::isfinite(p[0]) || !std::isfinite(p[1]) || !std::isfinite(p[2])) {
      problems.push_back("a point not finite");
      break;
    }
  if (mesh.tet_region.size() != mesh.tets.size())
    problems.push_back("tet_region has " + std::to_string(mesh.tet_region.size()) +
                       " entries for " + std::to_string(mesh.tets.size()) + " tetrahedra");
  for (size_t t = 0; t < mesh.tets.size(); ++t) {
    const Tet& tet = mesh.tets[t];
    bool distinct = true, in_range = true;
    for (int i = 0; i < 4; ++i) {
      in_range = in_range && tet[i] >= 0 && tet[i] < n;
      for (int j = i + 1; j < 4; ++j) distinct = distinct && tet[i] != tet[j];
    }
    if (!in_range || !distinct) {
      problems.push_back("tetrahedron " + std::to_string(t) + ": nodes out of range or repeated");
      break;
    }
  }
  for (int r : mesh.tet_region)
    if (r < 0 || r >= static_cast<int>(mesh.regions.size())) {
      problems.push_back("a tetrahedron in region " + std::to_string(r) + ", which is none");
      break;
    }
  for (const MeshContact& c : mesh.contacts)
    for (int node : c.nodes)
      if (node < 0 || node >= n) {
        problems.push_back("contact '" + c.name + "': node " + std::to_string(node) +
                           " out of range");
        break;
      }
  return problems;
}

}  // namespace tessera
