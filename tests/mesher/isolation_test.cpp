// SPDX-License-Identifier: GPL-3.0-or-later
// The isolation-slope study's structures (decks/nmos_locos.toml and
// decks/nmos_recessed_locos.toml), built here as the decks build them, at
// the sidewall angles and cell sizes where each of three causes showed:
// all six checks and the topology zero.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "mesher/mesher.hpp"
#include "tests/common/prisms.hpp"
#include "tests/common/time_limit.hpp"

namespace tessera {
namespace {

using test::Polygon2;

constexpr double kW = 0.2, kD = 0.5, kTox = 0.005, kL = 0.65, kLsd = 0.2;

/// The deck's cell sizes, its refinement band and, with `doped`, its
/// doping (source and drain Gaussians under the channel's ends), the
/// sizes divided by `mc`.
CellOptions deck_cells(double mc, bool doped) {
  CellOptions o;
  o.max_size = {0.1 / mc, 0.1 / mc, 0.25 / mc};
  o.min_size = {0.005, 0.005, 0.002};
  o.doping_step = doped ? 3.0 : 0;
  o.refine.push_back({Box{{kLsd - 0.05, -0.1, kD - 0.06}, {kL - kLsd + 0.05, kW + 0.1, kD + kTox}},
                      {0.04 / mc, 0.025 / mc, 0.0125 / mc}});
  return o;
}

void add_doping(DeviceSpec& d) {
  DopingProfile substrate;
  substrate.region = "silicon";
  substrate.species = DopingSpecies::acceptor;
  substrate.peak = 5e17;
  d.doping.push_back(substrate);
  for (const auto& [lo, hi] : {std::array<double, 2>{0, kLsd - 0.04}, {kL - kLsd + 0.04, kL}}) {
    DopingProfile sd;
    sd.region = "silicon";
    sd.species = DopingSpecies::donor;
    sd.shape = ProfileShape::gaussian;
    sd.peak = 1e20;
    sd.window = Box{{lo, 0, kD - 0.02}, {hi, kW, kD}};
    sd.depth_axis = 2;
    sd.depth = 0.03;
    sd.lateral = 0.02;
    d.doping.push_back(sd);
  }
}

DeviceSpec with_materials(DeviceSpec d) {
  d.materials["Si"] = material_defaults("Si");
  d.materials["SiO2"] = material_defaults("SiO2");
  return d;
}

/// Recessed LOCOS (decks/nmos_recessed_locos.toml): a mesa with sidewalls
/// `theta` degrees from the vertical, the field oxide's top 20 nm under
/// its top, the gate oxide wrapping its corners down to it, mitred.
DeviceSpec recessed_locos(double theta, bool doped) {
  const double t = std::tan(theta * M_PI / 180), cs = std::cos(theta * M_PI / 180),
               sn = std::sin(theta * M_PI / 180);
  const double wiso = 0.3, step = 0.02, tfox = 0.1, df = kD - step - tfox, run = (step + tfox) * t;
  const double mitre = kTox * (1 - sn) / cs, foot = kTox * cs + (step + kTox * sn) * t;
  DeviceSpec d;
  d.name = "recessed_locos";
  const Polygon2 silicon{{-wiso, 0}, {kW + wiso, 0}, {kW + wiso, df}, {kW + run, df},
                         {kW, kD},   {0, kD},        {-run, df},      {-wiso, df}};
  d.regions.push_back(test::prism_region("silicon", "Si", 0, silicon, 0, kL));
  d.regions.push_back(test::prism_region(
      "field_left", "SiO2", 0,
      {{-wiso, df}, {-run, df}, {-step * t, kD - step}, {-wiso, kD - step}}, 0, kL));
  d.regions.push_back(test::prism_region(
      "field_right", "SiO2", 0,
      {{kW + run, df}, {kW + wiso, df}, {kW + wiso, kD - step}, {kW + step * t, kD - step}}, 0,
      kL));
  d.regions.push_back(test::prism_region("gate_oxide", "SiO2", 0,
                                         {{-step * t, kD - step},
                                          {0, kD},
                                          {kW, kD},
                                          {kW + step * t, kD - step},
                                          {kW + foot, kD - step},
                                          {kW + mitre, kD + kTox},
                                          {-mitre, kD + kTox},
                                          {-foot, kD - step}},
                                         0, kL));
  if (doped) add_doping(d);
  return with_materials(std::move(d));
}

/// LOCOS (decks/nmos_locos.toml): the field oxide's beak tapering to its
/// tip at the channel's edge, the gate oxide ending on its upper face.
DeviceSpec locos(double theta) {
  const double t = std::tan(theta * M_PI / 180);
  const double wiso = 0.2, tfox = 0.1, db = 0.45 * tfox, da = tfox - db;
  DeviceSpec d;
  d.name = "locos";
  d.regions.push_back(
      Region{"silicon", "Si", Box{{0, -wiso, 0}, {kL, kW + wiso, kD}}, std::nullopt, 0});
  d.regions.push_back(test::prism_region(
      "field_left", "SiO2", 0,
      {{-wiso, kD - db}, {-db * t, kD - db}, {0, kD}, {-da * t, kD + da}, {-wiso, kD + da}}, 0, kL,
      1));
  d.regions.push_back(test::prism_region("field_right", "SiO2", 0,
                                         {{kW + db * t, kD - db},
                                          {kW + wiso, kD - db},
                                          {kW + wiso, kD + da},
                                          {kW + da * t, kD + da},
                                          {kW, kD}},
                                         0, kL, 1));
  d.regions.push_back(test::prism_region(
      "gate_oxide", "SiO2", 0,
      {{0, kD}, {kW, kD}, {kW + kTox * t, kD + kTox}, {-kTox * t, kD + kTox}}, 0, kL));
  add_doping(d);
  return with_materials(std::move(d));
}

/// The deck's layers into the silicon under the gate oxide, `mc` as there.
LayerOptions deck_layers(double mc) {
  return {{"silicon", "gate_oxide"}, "silicon", geometric_layers(0.001 / mc, 1.5, 5)};
}

void expect_well_fitted(const DeviceSpec& d, const CellOptions& o, const std::string& what) {
  BoundaryFirstLog log;
  Mesh mesh;
  ASSERT_NO_THROW(mesh = build_boundary_first_mesh(d, o, &log)) << what;
  ASSERT_TRUE(log.quality.has_value()) << what;
  EXPECT_EQ(log.quality->violations(), 0) << what;
  EXPECT_EQ(verify_mesh(mesh).violations(), 0) << what;
}

// A follower's edge takes no cell splits until the film's stacks land on
// it, so every interior point of a face in the diametral circle of one of
// its subsegments must go; dropped one a round, the field oxide's top
// beside the wrapped oxide's 0.65 um foot (cells of 40 nm along it) ran out
// of Gabriel rounds at 10 degrees ("did not become Gabriel after 60 rounds
// of edge splits").
TEST(IsolationStructures, RecessedLocosFootEdgeBecomesGabriel) {
  CellOptions o;
  o.max_size = {0.04, 0.1, 0.25};
  o.min_size = {0.005, 0.005, 0.002};
  o.doping_step = 0;
  expect_well_fitted(recessed_locos(10, false), o, "recessed, 10 degrees, 40 nm cells along x");
}

// At 60 degrees the field oxide's top corner under the oxide's foot is a
// wedge whose face is partly the film's strip: cells split finely along
// the tip by the source's junction put a row (from a cap split) on the
// 10 nm strip, 5.8 nm from the tip, inside the film's prism (794
// violations); the first row is now the strip's far edge. Repair then
// split the strip's edge on the end face at its midpoint (28 left); an
// edge of strips only is never split now. The last 18: a cell plane
// crossed the sidewall's cap edge between the tip and that first row,
// a point with no row beside it (the foot's cap edge not recovered, 4
// tetrahedra under it outside); the sidewall's cap edges now take no cell
// split there. With layers and without.
TEST(IsolationStructures, RecessedLocosFootAt60DegreesKeepsTheStripFree) {
  CellOptions o = deck_cells(1, true);
  expect_well_fitted(recessed_locos(60, true), o, "recessed, 60 degrees");
  o.layers.push_back(deck_layers(1));
  expect_well_fitted(recessed_locos(60, true), o, "recessed, 60 degrees, layers");
}

// LOCOS at mc = 0.5 with layers: the tip's stack, sliding down the beak's
// underside, has its second layer (5 nm deep) where a cell plane crosses
// the underside's edge on the end face; that split, a quantum off the
// stack's exact translate, made the four points of two rows not coplanar,
// and the sliver between them, dropped as flat, a crack (2 polygons
// uncovered, 20-44 topology counts at 10-30 degrees).
TEST(IsolationStructures, LocosBeakUndersideRowsStayCoplanar) {
  for (double theta : {10.0, 20.0}) {
    CellOptions o = deck_cells(0.5, true);
    o.layers.push_back(deck_layers(0.5));
    expect_well_fitted(locos(theta), o, "LOCOS, mc 0.5, " + std::to_string(theta) + " degrees");
  }
}

}  // namespace
}  // namespace tessera
