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

/// Pairs of parallel faces of one region, facing each other closer than
/// `max_thickness`, the follower's centre over the leader: every oblique
/// pair, and the axis-aligned pairs of a film that bends into an oblique
/// one (film_bends). The leader is the face towards a semiconductor, else
/// the far face of a film under it (stacked films: its points are that
/// film's stacks), else the face towards another region. A face is in at
/// most one pair per region.
std::vector<ThinFilm> find_thin_films(const Plc& plc, const std::vector<PlaneFrame>& frames,
                                      const std::vector<bool>& semiconductor_region,
                                      double max_thickness);

/// The films that are one film bent along edges (a film over a kinked
/// surface, a step): pairs of one region and thickness whose leaders share
/// an edge and whose followers share one (the mitre). Extruded one pair at
/// a time, the stacks of the leaders' common edge run along either face's
/// normal and miss the mitre edge, where the followers meet: one lands
/// beyond its follower, the other short of it, and the follower's
/// triangles along the mitre hold both rows in their spheres. Extruded
/// together, the edge's stacks take the blend of both normals, which
/// rises by the thickness over both faces: the mitre edge. Indices into
/// `films`, each group in the order found.
std::vector<std::vector<int>> film_bends(const Plc& plc, const std::vector<ThinFilm>& films);

/// The bent film as a one-layer interface: from its leaders into the film,
/// as thick as the film (its stacks land on the followers).
LayeredInterface film_layer(const std::vector<ThinFilm>& films, const std::vector<int>& bend,
                            size_t n_regions);

}  // namespace tessera::detail
