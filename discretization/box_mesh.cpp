// SPDX-License-Identifier: GPL-3.0-or-later
// Control volumes and edge couplings per region, summed element by element
// from the Voronoi pieces of each tetrahedron.
#include <algorithm>
#include <cmath>

#include "discretization/detail/interfaces.hpp"
#include "discretization/discretization.hpp"
#include "mesher/detail/topology.hpp"

namespace tessera {

namespace {

struct RegionAccumulator {
  std::vector<double> node_volume;  // per global node
  std::vector<double> edge_area;    // per global edge
  std::vector<char> node_used, edge_used;
};

RegionPart finish_part(const Mesh& mesh, int region, const RegionAccumulator& acc,
                       const std::vector<double>& edge_length) {
  RegionPart part;
  part.region = region;
  part.name = mesh.regions[region].name;
  part.material = mesh.regions[region].material;
  for (size_t v = 0; v < acc.node_used.size(); ++v)
    if (acc.node_used[v]) {
      part.nodes.push_back(static_cast<int>(v));
      part.node_volume.push_back(acc.node_volume[v]);
    }
  for (size_t e = 0; e < acc.edge_used.size(); ++e)
    if (acc.edge_used[e]) {
      part.edges.push_back(static_cast<int>(e));
      part.edge_coupling.push_back(acc.edge_area[e] / edge_length[e]);
    }
  return part;
}

}  // namespace

BoxMesh build_box_mesh(const Mesh& mesh) {
  BoxMesh box;
  box.n_nodes = static_cast<int>(mesh.points.size());
  box.points = mesh.points;
  const detail::EdgeTable table = detail::build_edge_table(mesh.tets);
  box.edges = table.edges;
  box.edge_length.resize(box.edges.size());
  for (size_t e = 0; e < box.edges.size(); ++e) {
    const Vec3 &a = mesh.points[box.edges[e][0]], &b = mesh.points[box.edges[e][1]];
    const Vec3 d{b[0] - a[0], b[1] - a[1], b[2] - a[2]};
    box.edge_length[e] = std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
  }
  std::vector<RegionAccumulator> acc(mesh.regions.size());
  for (size_t t = 0; t < mesh.tets.size(); ++t) {
    RegionAccumulator& a = acc[mesh.tet_region[t]];
    if (a.node_used.empty()) {
      a.node_volume.assign(box.n_nodes, 0.0);
      a.node_used.assign(box.n_nodes, 0);
      a.edge_area.assign(box.edges.size(), 0.0);
      a.edge_used.assign(box.edges.size(), 0);
    }
    const Tet& k = mesh.tets[t];
    const VoronoiPieces pieces = voronoi_pieces(
        {mesh.points[k[0]], mesh.points[k[1]], mesh.points[k[2]], mesh.points[k[3]]});
    for (int v = 0; v < 4; ++v) {
      a.node_volume[k[v]] += pieces.vertex_volume[v];
      a.node_used[k[v]] = 1;
    }
    for (int e = 0; e < 6; ++e) {
      a.edge_area[table.tet_edges[t][e]] += pieces.edge_area[e];
      a.edge_used[table.tet_edges[t][e]] = 1;
    }
  }
  box.node_volume.assign(box.n_nodes, 0.0);
  for (size_t r = 0; r < acc.size(); ++r) {
    if (acc[r].node_used.empty()) continue;
    box.parts.push_back(finish_part(mesh, static_cast<int>(r), acc[r], box.edge_length));
    const RegionPart& part = box.parts.back();
    for (size_t i = 0; i < part.nodes.size(); ++i)
      box.node_volume[part.nodes[i]] += part.node_volume[i];
  }
  for (const MeshContact& c : mesh.contacts) box.contacts.push_back({c.name, c.nodes});
  box.interfaces = detail::build_interfaces(mesh);
  return box;
}

}  // namespace tessera
