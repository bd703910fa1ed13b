// SPDX-License-Identifier: GPL-3.0-or-later
// Layered mesh at the Si/SiO2 interface (mesh.layers): on the planar and
// the sloped-isolation nMOS, with layers on, the silicon under the gate
// oxide is a stack of prisms (checked on the mesh itself, not on the
// mesher's report), the first layer is at the requested distance, and all
// six checks are zero; with layers off (the same deck), all six are zero
// too. The planar nMOS Id–Vg with layers matches the tensor mesh with the
// same lines within 1%.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <map>
#include <set>

#include "io/deck.hpp"
#include "io/run_state.hpp"
#include "mesher/detail/topology.hpp"
#include "mesher/detail/vec.hpp"
#include "tests/common/drain_currents.hpp"
#include "tests/common/mesh_checks.hpp"
#include "tests/common/run_tessera.hpp"

namespace tessera {
namespace {

namespace fs = std::filesystem;
using namespace vec;

std::string deck(const std::string& name) {
  return std::string(TESSERA_SOURCE_DIR) + "/decks/" + name;
}

int region_index(const Mesh& mesh, const std::string& name) {
  for (size_t r = 0; r < mesh.regions.size(); ++r)
    if (mesh.regions[r].name == name) return static_cast<int>(r);
  return -1;
}

/// What the mesh shows of the layers in region `grow` along its planar
/// interface with `across` (normal `n` into `grow`, through `origin`).
struct StackFindings {
  long interface_faces = 0;
  long interface_nodes = 0;
  long first_layer_off = 0;  ///< faces whose growth-side apex is not at d1 within 5%
  long slab_tets = 0;
  long stray_nodes = 0;        ///< slab nodes at no layer distance
  long tets_not_adjacent = 0;  ///< slab tets not between two neighbouring layers
  long of_them_on_walls = 0;   ///< those with a node on another face of the region
  std::vector<long> nodes_per_layer;
};

/// Index k (0: the interface) with |h - d_k| <= 5% of d_k, or -1.
int layer_of(double h, const std::vector<double>& d, double tiny) {
  if (std::abs(h) <= tiny) return 0;
  for (size_t k = 0; k < d.size(); ++k)
    if (std::abs(h - d[k]) <= 0.05 * d[k]) return static_cast<int>(k) + 1;
  return -1;
}

StackFindings find_stacks(const Mesh& mesh, int grow, int across, const Vec3& origin, const Vec3& n,
                          const std::vector<double>& d) {
  StackFindings f;
  f.nodes_per_layer.assign(d.size() + 1, 0);
  const double tiny = 1e-9;
  auto height = [&](int v) { return dot(mesh.points[v] - origin, n); };
  const auto faces = detail::build_face_table(mesh.tets);
  std::set<int> interface_nodes, wall_nodes;
  for (size_t i = 0; i < faces.faces.size(); ++i) {
    const auto [a, b] = faces.tets[i];
    const int ra = a < 0 ? -1 : mesh.tet_region[a], rb = b < 0 ? -1 : mesh.tet_region[b];
    if ((ra == grow) != (rb == grow) && ra != across && rb != across)
      wall_nodes.insert(faces.faces[i].begin(), faces.faces[i].end());
    if (a < 0 || b < 0) continue;
    if (!((ra == grow && rb == across) || (ra == across && rb == grow))) continue;
    ++f.interface_faces;
    interface_nodes.insert(faces.faces[i].begin(), faces.faces[i].end());
    const int t = ra == grow ? a : b;
    for (int v : mesh.tets[t])
      if (std::find(faces.faces[i].begin(), faces.faces[i].end(), v) == faces.faces[i].end())
        f.first_layer_off += std::abs(height(v) - d[0]) > 0.05 * d[0];
  }
  f.interface_nodes = static_cast<long>(interface_nodes.size());
  std::set<int> slab_nodes;  // every node of the region within the layers' depth
  for (size_t t = 0; t < mesh.tets.size(); ++t)
    if (mesh.tet_region[t] == grow)
      for (int v : mesh.tets[t])
        if (height(v) <= 1.05 * d.back() && height(v) >= -tiny) slab_nodes.insert(v);
  for (size_t t = 0; t < mesh.tets.size(); ++t) {
    if (mesh.tet_region[t] != grow) continue;
    bool in_slab = true;
    for (int v : mesh.tets[t]) in_slab &= height(v) <= 1.05 * d.back() && height(v) >= -tiny;
    if (!in_slab) continue;
    ++f.slab_tets;
    std::set<int> layers;
    bool on_wall = false;
    for (int v : mesh.tets[t]) {
      layers.insert(layer_of(height(v), d, tiny));
      on_wall |= wall_nodes.count(v) > 0;
    }
    const bool adjacent =
        layers.size() == 2 && *layers.begin() >= 0 && *layers.rbegin() == *layers.begin() + 1;
    f.tets_not_adjacent += !adjacent;
    f.of_them_on_walls += !adjacent && on_wall;
  }
  for (int v : slab_nodes) {
    const int k = layer_of(height(v), d, tiny);
    if (k < 0)
      ++f.stray_nodes;
    else
      ++f.nodes_per_layer[k];
  }
  return f;
}

/// `sheared_walls`: the walls beside the interface slope, so the stacks on
/// them are sheared prisms, which the tetrahedralization may cut across
/// layers; every other stack must be whole prisms.
void expect_prism_stacks(const Mesh& mesh, const std::vector<double>& d, const std::string& what,
                         bool sheared_walls = false) {
  const int si = region_index(mesh, "silicon"), ox = region_index(mesh, "gate_oxide");
  ASSERT_GE(si, 0);
  ASSERT_GE(ox, 0);
  // The interface is the plane z = D, silicon below.
  double top = 0;
  for (size_t t = 0; t < mesh.tets.size(); ++t)
    if (mesh.tet_region[t] == ox)
      for (int v : mesh.tets[t]) top = std::max(top, mesh.points[v][2]);
  double bottom = top;
  for (size_t t = 0; t < mesh.tets.size(); ++t)
    if (mesh.tet_region[t] == ox)
      for (int v : mesh.tets[t]) bottom = std::min(bottom, mesh.points[v][2]);
  const StackFindings f = find_stacks(mesh, si, ox, {0, 0, bottom}, {0, 0, -1}, d);
  EXPECT_GT(f.interface_faces, 50) << what;
  EXPECT_EQ(f.first_layer_off, 0) << what;
  EXPECT_GT(f.slab_tets, 3 * f.interface_faces * static_cast<long>(d.size()) / 2) << what;
  EXPECT_EQ(f.stray_nodes, 0) << what;
  EXPECT_EQ(f.tets_not_adjacent - f.of_them_on_walls, 0) << what;
  if (!sheared_walls) {
    EXPECT_EQ(f.of_them_on_walls, 0) << what;
  }
  std::printf(
      "%s: %ld interface faces, %ld slab tetrahedra, %ld of them across layers (all "
      "at a wall)\n",
      what.c_str(), f.interface_faces, f.slab_tets, f.tets_not_adjacent);
  // One node per layer over every interface node: each stands on a stack.
  for (size_t k = 0; k <= d.size(); ++k)
    EXPECT_EQ(f.nodes_per_layer[k], f.interface_nodes) << what << " layer " << k;
  // The mesh's own layer index (the VTU's "layer") says the same.
  ASSERT_EQ(mesh.node_layer.size(), mesh.points.size()) << what;
  std::vector<long> labelled(d.size() + 1, 0);
  for (size_t v = 0; v < mesh.points.size(); ++v) {
    const int k = mesh.node_layer[v];
    if (k <= 0) continue;
    ++labelled[k];
    EXPECT_NEAR(bottom - mesh.points[v][2], d[k - 1], 0.05 * d[k - 1]) << what << " node " << v;
  }
  for (size_t k = 1; k <= d.size(); ++k)
    EXPECT_EQ(labelled[k], f.interface_nodes) << what << " layer " << k;
}

Mesh mesh_deck(const std::string& name, const std::vector<std::string>& overrides,
               BoundaryFirstLog* log = nullptr) {
  const Deck d = load_deck(deck(name), overrides);
  return build_boundary_first_mesh(d.device, d.mesh.cells, log);
}

TEST(LayeredDecks, PlanarNmosHasItsPrismStacksWithAndWithoutLayersAllSixZero) {
  BoundaryFirstLog log;
  const Mesh on = mesh_deck("nmos_layers.toml", {}, &log);
  test::expect_all_six_zero(on, "layers on");
  expect_prism_stacks(on, {0.001, 0.0026, 0.00516, 0.009256, 0.0158096}, "planar");
  ASSERT_EQ(log.layers.size(), 1u);
  EXPECT_EQ(log.layers[0].achieved_min, 5);
  EXPECT_EQ(log.layers[0].triangles_stacked, log.layers[0].triangles);
  test::expect_all_six_zero(mesh_deck("nmos_layers.toml", {"mesh.layers=false"}), "layers off");
}

TEST(LayeredDecks, SlopedIsolationNmosHasItsPrismStacksWithAndWithoutLayersAllSixZero) {
  const Mesh on = mesh_deck("nmos_sloped.toml", {"mesh.layers=true"});
  test::expect_all_six_zero(on, "sloped, layers on");
  expect_prism_stacks(on, geometric_layers(0.001, 1.5, 5), "sloped", /*sheared_walls=*/true);
  test::expect_all_six_zero(mesh_deck("nmos_sloped.toml", {}), "sloped, layers off");
}

// The planar nMOS turned in the length–depth plane (decks/nmos_oblique.toml):
// an oblique silicon surface under an oblique 1–5 nm oxide film, extruded
// from the interface to its top face. Without layers the mesh is well
// fitted at every tilt from 10° to 60°; with layers too, every interface
// triangle on its full stack, and at 30° for 2 and 5 nm. Each tilt once
// failed: at 10° faces in the isolation beside the channel edge (until the
// isolation's top got the rows at which the stacks meet the channel's side
// wall), at 45° 12 triangles short of a layer (a coarse drain end-face
// triangle below the rows, now refined), at 60° faces in the isolation
// where the channel walls meet the source end (until repair from
// verification retried its points on split chains).
TEST(LayeredDecks, ObliqueSurfaceNmosThinFilmsAllSixZero) {
  for (const char* tilt : {"10", "30", "45", "60"})
    for (const char* tox : {"0.001", "0.002", "0.005"}) {
      const std::string what = std::string("tilt ") + tilt + ", tox " + tox;
      test::expect_all_six_zero(
          mesh_deck("nmos_oblique.toml",
                    {"mesh.layers=false", std::string("tilt=") + tilt, std::string("tox=") + tox}),
          what);
    }
  for (const char* tilt : {"10", "30", "45", "60"}) {
    BoundaryFirstLog log;
    const Mesh on = mesh_deck("nmos_oblique.toml", {std::string("tilt=") + tilt}, &log);
    const std::string what = std::string("tilt ") + tilt + ", layers on";
    test::expect_all_six_zero(on, what);
    ASSERT_EQ(log.layers.size(), 1u) << what;
    EXPECT_EQ(log.layers[0].triangles_stacked, log.layers[0].triangles) << what;
    EXPECT_NEAR(log.layers[0].first_min_um, 0.001, 0.05 * 0.001) << what;
    EXPECT_NEAR(log.layers[0].first_max_um, 0.001, 0.05 * 0.001) << what;
  }
  for (const char* tox : {"0.002", "0.005"})
    test::expect_all_six_zero(
        mesh_deck("nmos_oblique.toml", {"tilt=30", std::string("tox=") + tox}),
        std::string("tilt 30, layers on, tox ") + tox);
}

// At 30° an obtuse triangle of the isolation's drain end face, beside the
// finer wall along the channel edge, has a wall point in the sphere of its
// long edge: without repair 12 faces there have their circumcentre beyond
// the end face. The mesher's own verification finds them and refines the
// end-face triangles they lie across (centre_repair.hpp).
TEST(LayeredDecks, ObliqueSurfaceAt30DegreesIsRepairedFromVerification) {
  BoundaryFirstLog log;
  const Mesh mesh =
      mesh_deck("nmos_oblique.toml", {"mesh.layers=false", "tilt=30", "tox=0.001"}, &log);
  test::expect_all_six_zero(mesh, "tilt 30, tox 0.001");
  EXPECT_GT(log.repair_points, 0);
  ASSERT_TRUE(log.quality.has_value());
  EXPECT_EQ(log.quality->violations(), verify_mesh(mesh).violations());
}

// The pn diode under an uncharged oxide, with layers in the silicon under
// it and without (decks/pn_diode_layers.toml): the current runs along the
// bar, so the layers must not change it. Measured: at most 0.0041% apart
// over the 15 points (0-0.7 V).
TEST(LayeredDecks, PnDiodeUnderOxideConvergesWithLayersAndMatchesWithout) {
  BoundaryFirstLog log;
  test::expect_all_six_zero(mesh_deck("pn_diode_layers.toml", {}, &log), "diode, layers on");
  ASSERT_EQ(log.layers.size(), 1u);
  EXPECT_EQ(log.layers[0].achieved_min, 5);
  EXPECT_EQ(log.layers[0].triangles_stacked, log.layers[0].triangles);
  const fs::path on = test::fresh_dir("pn_layers"), off = test::fresh_dir("pn_no_layers");
  const auto l = test::run_tessera("run " + deck("pn_diode_layers.toml") + " -o " + on.string());
  ASSERT_EQ(l.status, 0) << l.output;
  const auto n = test::run_tessera("run " + deck("pn_diode_layers.toml") + " -o " + off.string() +
                                   " --set mesh.layers=false");
  ASSERT_EQ(n.status, 0) << n.output;
  const CurveTable a = read_curve_csv(on / "forward.csv"), b = read_curve_csv(off / "forward.csv");
  ASSERT_EQ(a.rows.size(), 15u);
  ASSERT_EQ(a.rows.size(), b.rows.size());
  const size_t anode = 2;  // V(anode), V(cathode), I(anode), ...
  for (size_t k = 1; k < a.rows.size(); ++k)
    EXPECT_NEAR(a.rows[k][anode] / b.rows[k][anode], 1.0, 1e-3) << "V " << a.rows[k][0];
}

// The tensor mesh with the layered deck's lines and the layer planes as z
// lines: the same nodes in the silicon, so the two must agree closely.
// Both grade the width from 2.5 nm at the trench sides (the decks' own
// 40 nm at mc = 0.5 leaves the channel's corner against the isolation
// under-resolved: weak-inversion Id rises 8.6-9.3% when it is refined, on
// both meshes alike). Only with the corner resolved is the comparison
// about the layers rather than about how each mesh happens to share that
// error: the layered mesh's rows on the isolation's top beside the
// channel edge moved it 2.7% from the coarse tensor mesh, but only 0.03%
// with the corner resolved (worst point 0.44% from the tensor mesh).
TEST(LayeredDecks, PlanarNmosIdVgWithLayersMatchesTheTensorMeshWithinOnePercent) {
  const fs::path layered = test::fresh_dir("nmos_layers"), tensor = test::fresh_dir("nmos_lines");
  // mc = 0.5: the CI size (the deck's own mc = 1, 28800 nodes, is the
  // mesh-convergence study's coarser mesh).
  const std::string common =
      " --set sweep.0.step=0.25 --set output.fields=false --set mc=0.5"
      " --set 'mesh.y.grading=[{at=0,h=0.0025,ratio=1.6},{at=\"W\",h=0.0025,ratio=1.6}]'";
  const auto l =
      test::run_tessera("run " + deck("nmos_layers.toml") + " -o " + layered.string() + common);
  ASSERT_EQ(l.status, 0) << l.output;
  const auto t = test::run_tessera(
      "run " + deck("nmos_idvg.toml") + " -o " + tensor.string() + common +
      " --set mesh.z.grading=[] --set mesh.z.zones=[] --set 'mesh.z.lines=[\"D - 0.001\","
      "\"D - 0.0026\",\"D - 0.00516\",\"D - 0.009256\",\"D - 0.0158096\",\"D - 0.0258096\","
      "\"D - 0.04\",\"D - 0.06\",\"D - 0.1\"]'");
  ASSERT_EQ(t.status, 0) << t.output;
  test::expect_same_drain_currents(tensor, layered, 0.01, 14);
}

}  // namespace
}  // namespace tessera
