// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Thin oblique films (docs/design.md, "The mesher", step 3): a region between
// two parallel oblique faces closer than its cells are wide, such as a gate
// oxide on a tilted silicon surface. Triangulating each face from the cells
// on its own gives two unrelated point sets a few nm apart, and each face's
// triangles then hold the other face's points in their diametral spheres. So
// the triangulation of one face (the leader) is extruded to the other (the
// follower), as one layer as thick as the film: the follower and the film's
// side faces (strips) take no points of their own.
#include <vector>

#include "mesher/detail/layers.hpp"
#include "mesher/detail/plane_frame.hpp"
#include "mesher/mesher.hpp"

namespace tessera::detail {

struct ThinFilm {
  int leader = -1, follower = -1;  ///< PLC polygons
  int region = -1;                 ///< the film's region
  double thickness = 0;            ///< µm
  std::vector<int> strips;         ///< side faces, sharing an edge with both
};

/// Pairs of parallel oblique faces of one region, facing each other closer
/// than `max_thickness`, the follower's centre over the leader. The leader
/// is the face towards a semiconductor, else towards another region.
std::vector<ThinFilm> find_thin_films(const Plc& plc, const std::vector<PlaneFrame>& frames,
                                      const std::vector<bool>& semiconductor_region,
                                      double max_thickness);

/// The film as a one-layer interface: from the leader into the film, as
/// thick as the film (its stacks land on the follower).
LayeredInterface film_layer(const ThinFilm& film, size_t n_regions);

}  // namespace tessera::detail
