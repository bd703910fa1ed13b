// SPDX-License-Identifier: GPL-3.0-or-later
// Regions and the interfaces between them as named node sets, for the
// VTU point data and results.h5 (docs/results.md).
#include <algorithm>
#include <iterator>

#include "io/writers.hpp"

namespace tessera {

std::vector<NodeSet> region_node_sets(const Mesh& mesh) {
  std::vector<NodeSet> sets;
  for (const MeshRegion& r : mesh.regions) sets.push_back({r.name, {}});
  for (std::size_t t = 0; t < mesh.tets.size(); ++t)
    for (int v : mesh.tets[t]) sets[mesh.tet_region[t]].nodes.push_back(v);
  for (NodeSet& s : sets) {
    std::sort(s.nodes.begin(), s.nodes.end());
    s.nodes.erase(std::unique(s.nodes.begin(), s.nodes.end()), s.nodes.end());
  }
  return sets;
}

std::vector<NodeSet> interface_node_sets(const Mesh& mesh) {
  const std::vector<NodeSet> regions = region_node_sets(mesh);
  std::vector<NodeSet> sets;
  for (std::size_t a = 0; a < regions.size(); ++a)
    for (std::size_t b = a + 1; b < regions.size(); ++b) {
      NodeSet shared{regions[a].name + "/" + regions[b].name, {}};
      std::set_intersection(regions[a].nodes.begin(), regions[a].nodes.end(),
                            regions[b].nodes.begin(), regions[b].nodes.end(),
                            std::back_inserter(shared.nodes));
      if (!shared.nodes.empty()) sets.push_back(std::move(shared));
    }
  return sets;
}

}  // namespace tessera
