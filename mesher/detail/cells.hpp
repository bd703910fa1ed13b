// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Step 2 of the boundary-first mesher: a box around the device split into
// cells. The root cells are the boxes between the structure's own lines
// (every axis-aligned face of the structure is a cell face, so axis-aligned
// films get aligned points on both faces); each root cell then splits
// recursively into 2, 4 or 8 along the axes where it is too long for the
// size limits or where doping varies too much across it.
#include <algorithm>
#include <array>
#include <vector>

#include "mesher/mesher.hpp"

namespace tessera::detail {

struct Cell {
  Vec3 lo{}, hi{};
  /// The shortest side: the cell's size where one number is needed.
  double smallest_side() const { return std::min({hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2]}); }
};

/// The cell tree. Nodes are stored flat; a node's children are contiguous.
class CellTree {
 public:
  CellTree(const DeviceSpec& device, const CellOptions& options,
           std::array<std::vector<double>, 3> root_lines);

  const std::vector<Cell>& leaves() const { return leaves_; }
  /// Leaves whose closed box meets the closed box [lo, hi].
  std::vector<int> leaves_touching(const Vec3& lo, const Vec3& hi) const;
  /// Corners of every leaf, without duplicates.
  std::vector<Vec3> apexes() const;
  /// Smallest leaf extent over all axes near p (the local cell size); a
  /// point outside the root box takes the cells nearest to it.
  double local_size(const Vec3& p) const;
  /// Every cell plane is a multiple of this (vec::coordinate_quantum).
  double quantum() const { return quantum_; }

 private:
  struct Node {
    Cell cell;
    int first_child = -1;  ///< index into nodes_; -1 for a leaf
    int n_children = 0;
    int leaf = -1;  ///< index into leaves_ for a leaf
  };
  void split(int node, const DeviceSpec& device, const CellOptions& options);
  void divide(int node, const std::array<bool, 3>& cut);
  /// Splits leaves until the two sides of every root-cell face have the
  /// same points on it: across an axis-aligned film (a gate oxide thinner
  /// than its cells are wide) the points of both faces then line up, and
  /// the tetrahedra between them are right prisms, well fitted.
  void conform_across_root_faces();
  bool conform_leaf(int node);
  void collect_leaves();
  /// Leaf nodes (indices into nodes_) meeting the closed box [lo, hi].
  void collect(int node, const Vec3& lo, const Vec3& hi, std::vector<int>& out) const;
  void collect_nodes(const Vec3& lo, const Vec3& hi, std::vector<int>& out) const;

  double quantum_ = 0;
  std::array<std::vector<double>, 3> root_lines_;
  /// Per region: n_i for a semiconductor, 0 otherwise (looked up once, not
  /// per sample).
  std::vector<double> region_ni_;
  std::vector<Node> nodes_;  ///< roots first, x fastest
  std::vector<Cell> leaves_;
};

/// The structure's lines along each axis: region bounds and prism vertex
/// coordinates, sorted and unique.
std::array<std::vector<double>, 3> structure_lines(const DeviceSpec& device);

}  // namespace tessera::detail
