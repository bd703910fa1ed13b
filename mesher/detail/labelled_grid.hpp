// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// A tensor-product grid whose cells carry a region label (-1: outside).
// Used twice: on the structure's own lines, to extract the PLC, and on the
// mesh lines, to label the grid boxes before they are split.
#include <array>
#include <vector>

#include "device/device.hpp"
#include "mesher/mesher.hpp"

namespace tessera::detail {

struct LabelledGrid {
  std::array<std::vector<double>, 3> lines;
  std::vector<int> labels;  ///< per cell, x fastest

  int n_cells(int axis) const { return static_cast<int>(lines[axis].size()) - 1; }
  int cell_index(int i, int j, int k) const { return i + n_cells(0) * (j + n_cells(1) * k); }
  /// Label of cell (i,j,k), -1 outside the grid.
  int label(int i, int j, int k) const;
};

/// Labels each cell with the region that owns its center after priorities
/// (DeviceSpec::region_at: highest priority, then the later region).
LabelledGrid label_grid(const DeviceSpec& device, std::array<std::vector<double>, 3> lines);

/// The faces between differently labelled cells, merged into rectangles.
Plc extract_plc(const LabelledGrid& grid);

/// Sorted, unique region bounds along an axis.
std::vector<double> region_bounds(const DeviceSpec& device, int axis);

}  // namespace tessera::detail
