// SPDX-License-Identifier: GPL-3.0-or-later
#include "mesher/detail/slab_labels.hpp"

#include <algorithm>

namespace tessera::detail {

namespace {

std::vector<double> section_levels(const Extrusion& extrusion) {
  std::vector<double> levels;
  for (const Section& s : extrusion.sections) {
    levels.push_back(s.lo);
    levels.push_back(s.hi);
  }
  std::sort(levels.begin(), levels.end());
  levels.erase(std::unique(levels.begin(), levels.end()), levels.end());
  return levels;
}

}  // namespace

SlabLabels label_slabs(const Extrusion& extrusion, const PlanarGraph& graph) {
  SlabLabels out;
  out.levels = section_levels(extrusion);
  out.n_faces = graph.n_faces;
  out.labels.assign(static_cast<size_t>(std::max(out.n_slabs(), 0)) * out.n_faces, -1);
  const auto inside = face_membership(graph, extrusion.sections.size());
  const auto& sections = extrusion.sections;
  for (int slab = 0; slab < out.n_slabs(); ++slab)
    for (int face = 1; face < out.n_faces; ++face) {
      int& label = out.labels[slab * out.n_faces + face];
      for (size_t i = 0; i < sections.size(); ++i) {
        // Levels are the sections' own bounds, so slabs never straddle one.
        const bool covers =
            sections[i].lo <= out.levels[slab] && sections[i].hi >= out.levels[slab + 1];
        if (!covers || !inside[face][i]) continue;
        if (label < 0 || sections[i].priority >= sections[label].priority)
          label = static_cast<int>(i);
      }
    }
  return out;
}

}  // namespace tessera::detail
