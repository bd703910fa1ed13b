// SPDX-License-Identifier: GPL-3.0-or-later
// Contact nodes: ohmic contacts on a semiconductor boundary, gates on an
// insulator face toward the outside or a conductor (and on no semiconductor
// node), inside the contact box.
#include <algorithm>

#include "mesher/detail/topology.hpp"
#include "mesher/mesher.hpp"

namespace tessera {

namespace {

/// Nodes on faces where `inside` holds on exactly one side, and where
/// `outside_ok` holds for the other side's tet (-1: no tet).
template <class Inside, class OutsideOk>
std::vector<char> nodes_on_boundary(const Mesh& mesh, const detail::FaceTable& faces, Inside inside,
                                    OutsideOk outside_ok) {
  std::vector<char> on(mesh.points.size(), 0);
  for (size_t f = 0; f < faces.faces.size(); ++f) {
    const int a = faces.tets[f][0], b = faces.tets[f][1];
    const bool ia = inside(a), ib = inside(b);
    if (ia == ib) continue;
    if (!outside_ok(ia ? b : a)) continue;
    for (int v : faces.faces[f]) on[v] = 1;
  }
  return on;
}

/// Contact nodes inside the contact box: ohmic contacts on a semiconductor
/// boundary; gates on an insulator face toward the outside or a conductor.
}  // namespace

void assign_contacts(const DeviceSpec& device, Mesh& mesh) {
  const Box bounds = device.bounds();
  double extent = 0;
  for (int a = 0; a < 3; ++a) extent = std::max(extent, bounds.hi[a] - bounds.lo[a]);
  const double tol = 1e-9 * extent;
  // Only the tetrahedra around nodes in some contact box can decide a
  // contact node: their faces are all the faces of those nodes.
  std::vector<char> in_a_box(mesh.points.size(), 0);
  for (size_t v = 0; v < mesh.points.size(); ++v)
    for (const Contact& c : device.contacts)
      if (c.box.contains(mesh.points[v], tol)) in_a_box[v] = 1;
  std::vector<Tet> near;
  std::vector<int> near_region;
  for (size_t t = 0; t < mesh.tets.size(); ++t) {
    const Tet& k = mesh.tets[t];
    if (in_a_box[k[0]] || in_a_box[k[1]] || in_a_box[k[2]] || in_a_box[k[3]]) {
      near.push_back(k);
      near_region.push_back(mesh.tet_region[t]);
    }
  }
  const auto faces = detail::build_face_table(near);
  auto kind_of = [&](int tet) {
    return tet < 0 ? MaterialKind::conductor : device.material_of(near_region[tet]).kind;
  };
  auto is = [&](MaterialKind k) {
    return [&, k](int tet) { return tet >= 0 && kind_of(tet) == k; };
  };
  const auto semi_boundary =
      nodes_on_boundary(mesh, faces, is(MaterialKind::semiconductor), [](int) { return true; });
  const auto gate_face = nodes_on_boundary(mesh, faces, is(MaterialKind::insulator), [&](int tet) {
    return kind_of(tet) == MaterialKind::conductor;
  });
  std::vector<char> semi_node(mesh.points.size(), 0);
  for (size_t t = 0; t < near.size(); ++t)
    if (kind_of(static_cast<int>(t)) == MaterialKind::semiconductor)
      for (int v : near[t]) semi_node[v] = 1;
  for (const Contact& c : device.contacts) {
    const bool gate = c.kind == ContactKind::gate;
    const auto& eligible = gate ? gate_face : semi_boundary;
    MeshContact mc{c.name, {}};
    for (size_t v = 0; v < mesh.points.size(); ++v)
      // A gate skips the nodes it shares with a semiconductor: the edge of
      // an oxide over silicon, which a box around a tilted gate cannot
      // leave out; the potential there is the silicon's.
      if (eligible[v] && c.box.contains(mesh.points[v], tol) && !(gate && semi_node[v]))
        mc.nodes.push_back(static_cast<int>(v));
    if (mc.nodes.empty())
      throw MeshError("contact '" + c.name + "' covers no mesh node on " +
                      (gate ? "an insulator face" : "a semiconductor boundary"));
    mesh.contacts.push_back(std::move(mc));
  }
}

}  // namespace tessera
