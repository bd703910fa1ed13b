// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Structures drawn the way device engineers draw them, for the mesher's
// tests and its stress run (tests/stress, scripts/stress): parametrized
// families of prisms (a cross-section in the (u, v) plane, v up, extruded
// along x or y), each case fixed by its family and a seed. Regions never
// overlap, so each region's exact volume is its polygon's area times the
// width. The families:
//
// - locos_beak: a field oxide ending in a bird's beak (tip 3-60 degrees,
//   grown partly into the silicon) on flat silicon;
// - locos_gate_oxide: the same with a gate oxide 1-3 nm thick on the active
//   silicon ending on the beak's upper face, layers on or off;
// - sti_flush, sti_raised, sti_recessed: a silicon mesa between trenches
//   whose sidewalls lean 0-60 degrees from the vertical, filled with field
//   oxide to the mesa's top, above it, or below it (recessed LOCOS: the
//   gate oxide wraps the exposed sidewall or not), a 2 nm gate oxide,
//   layers on;
// - tilted_film: an oxide 0.5-3 nm thick on silicon tilted 0-80 degrees,
//   ending on vertical end faces, no layers; tilted_film_layers: the same
//   with layers into the silicon;
// - thin_film: a 0.3 nm film, or a 1 nm film over 10 µm;
// - wedge_film: a tilted film over silicon holding a buried oxide wedge;
// - films_side_by_side: two films of different thickness meeting on a
//   tilted surface (three regions at one edge);
// - kinked_film: a film over a surface with a kink (convex or concave);
// - step_film: a film over a silicon step (a convex and a concave corner);
// - stacked_films: two films on each other on a tilted surface.
#include <array>
#include <string>
#include <vector>

#include "device/device.hpp"
#include "mesher/mesher.hpp"

namespace tessera::test {

/// One case: the device, how to mesh it, and what its volumes must be.
struct Structure {
  std::string family;
  unsigned seed = 0;
  std::string what;  ///< the parameters drawn, for a person
  DeviceSpec device;
  CellOptions options;
  std::vector<double> expected_volume;  ///< per region, µm³
};

/// Every family's name, in a fixed order.
const std::vector<std::string>& structure_families();

/// The case `seed` of `family` (seeds from 1). Throws std::invalid_argument
/// for an unknown family.
Structure make_structure(const std::string& family, unsigned seed);

/// What meshing one case gave.
struct StructureResult {
  MeshQuality quality;
  double worst_volume_error = 0;  ///< µm³, the largest over the regions
  long nodes = 0;
  double seconds = 0;
  std::vector<LayerReport> layers;
  bool well_fitted() const;  ///< all six and topology zero, volumes exact
};

/// Meshes the case and checks it (throws what the mesher throws).
StructureResult mesh_structure(const Structure& s);

/// The case as a deck that `tessera mesh` meshes the same way: regions as
/// prisms with every coordinate written exactly, the [mesh] table.
std::string structure_deck(const Structure& s);

}  // namespace tessera::test
