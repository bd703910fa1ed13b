// SPDX-License-Identifier: GPL-3.0-or-later
#include <algorithm>

#include "mesher/detail/topology.hpp"
#include "mesher/detail/verify_topology.hpp"
#include "mesher/mesher.hpp"

namespace tessera {

MeshReport make_mesh_report(const Mesh& mesh, const MeshQuality& quality, const MeshFlags* flags) {
  MeshReport r;
  r.nodes = static_cast<long>(mesh.points.size());
  r.tetrahedra = static_cast<long>(mesh.tets.size());
  r.quality = quality;
  // Not build_face_table: a broken mesh (a triangle in three tetrahedra) is reported too.
  r.boundary_triangles = detail::count_region_boundary_triangles(mesh);
  for (size_t reg = 0; reg < mesh.regions.size(); ++reg) {
    RegionStats s;
    s.name = mesh.regions[reg].name;
    std::vector<char> used(mesh.points.size(), 0);
    for (size_t t = 0; t < mesh.tets.size(); ++t) {
      if (mesh.tet_region[t] != static_cast<int>(reg)) continue;
      ++s.tetrahedra;
      const Tet& k = mesh.tets[t];
      s.volume_um3 +=
          signed_volume(mesh.points[k[0]], mesh.points[k[1]], mesh.points[k[2]], mesh.points[k[3]]);
      for (int v : k) used[v] = 1;
    }
    s.nodes = std::count(used.begin(), used.end(), 1);
    r.regions.push_back(s);
  }
  if (flags) {
    r.violation_sites = locate_violations(mesh, quality);
    if (r.violation_sites.size() > MeshReport::kMaxSites) {
      r.violation_sites_omitted =
          static_cast<long>(r.violation_sites.size() - MeshReport::kMaxSites);
      r.violation_sites.resize(MeshReport::kMaxSites);
    }
  }
  return r;
}

}  // namespace tessera
