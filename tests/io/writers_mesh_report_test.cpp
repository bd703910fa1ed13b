// SPDX-License-Identifier: GPL-3.0-or-later
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "io/writers.hpp"

namespace tessera {
namespace {

using nlohmann::json;

MeshReport sample_report() {
  MeshReport r;
  r.nodes = 8;
  r.tetrahedra = 6;
  r.boundary_triangles = 12;
  r.regions = {{"silicon", 8, 4, 0.75}, {"oxide", 6, 2, 0.25}};
  r.quality.missing_boundary_faces = 0;
  r.quality.non_delaunay_faces = 1;
  r.quality.circumcenters_outside_region = 2;
  r.quality.face_circumcenters_outside_region = 3;
  r.quality.negative_couplings = 4;
  r.quality.isolated_boundary_nodes = 5;
  r.quality.min_dihedral_deg = 35.26;
  r.quality.max_radius_edge_ratio = 0.866;
  r.timings_s = {{"tetrahedralize", 0.5}, {"verify", 0.25}};
  return r;
}

TEST(MeshReportJson, HasEveryKeyWithItsType) {
  const json j = json::parse(mesh_report_json(sample_report()));
  ASSERT_TRUE(j.is_object());
  EXPECT_TRUE(j.at("format_version").is_number_integer());
  EXPECT_EQ(j.at("format_version"), 1);
  EXPECT_EQ(j.at("nodes"), 8);
  EXPECT_EQ(j.at("tetrahedra"), 6);
  EXPECT_EQ(j.at("boundary_triangles"), 12);
  for (const char* key : {"nodes", "tetrahedra", "boundary_triangles"}) {
    EXPECT_TRUE(j.at(key).is_number_integer()) << key;
  }
  EXPECT_TRUE(j.at("layers").is_object());
  EXPECT_TRUE(j.at("layers").empty());
  ASSERT_TRUE(j.at("timings_s").is_object());
  EXPECT_DOUBLE_EQ(j.at("timings_s").at("tetrahedralize"), 0.5);
  EXPECT_DOUBLE_EQ(j.at("timings_s").at("verify"), 0.25);
}

TEST(MeshReportJson, RegionsAreKeyedByName) {
  const json regions = json::parse(mesh_report_json(sample_report())).at("regions");
  ASSERT_TRUE(regions.is_object());
  ASSERT_EQ(regions.size(), 2u);
  EXPECT_EQ(regions.at("silicon").at("nodes"), 8);
  EXPECT_EQ(regions.at("silicon").at("tetrahedra"), 4);
  EXPECT_DOUBLE_EQ(regions.at("silicon").at("volume_um3"), 0.75);
  EXPECT_TRUE(regions.at("oxide").at("nodes").is_number_integer());
  EXPECT_TRUE(regions.at("oxide").at("tetrahedra").is_number_integer());
  EXPECT_TRUE(regions.at("oxide").at("volume_um3").is_number());
}

TEST(MeshReportJson, QualityHasTheSixChecksAndShapeStatistics) {
  const json q = json::parse(mesh_report_json(sample_report())).at("quality");
  EXPECT_EQ(q.at("missing_boundary_faces"), 0);
  EXPECT_EQ(q.at("non_delaunay_faces"), 1);
  EXPECT_EQ(q.at("circumcenters_outside_region"), 2);
  EXPECT_EQ(q.at("face_circumcenters_outside_region"), 3);
  EXPECT_EQ(q.at("negative_couplings"), 4);
  EXPECT_EQ(q.at("isolated_boundary_nodes"), 5);
  EXPECT_DOUBLE_EQ(q.at("min_dihedral_deg"), 35.26);
  EXPECT_DOUBLE_EQ(q.at("max_radius_edge_ratio"), 0.866);
  EXPECT_EQ(q.size(), 8u);
}

TEST(MeshReportJson, ChecksThatNeedThePlcAreNotApplicableOnAForeignMesh) {
  MeshReport r = sample_report();
  r.quality.missing_boundary_faces.reset();
  r.quality.isolated_boundary_nodes.reset();
  const json q = json::parse(mesh_report_json(r)).at("quality");
  EXPECT_EQ(q.at("missing_boundary_faces"), "n/a");
  EXPECT_EQ(q.at("isolated_boundary_nodes"), "n/a");
  EXPECT_TRUE(q.at("non_delaunay_faces").is_number_integer());
}

TEST(MeshReportJson, LayersSayHowManyTrianglesFellShortWhereAndWhy) {
  MeshReport r = sample_report();
  LayerReport l;
  l.interface = "silicon/oxide";
  l.side = "silicon";
  l.requested = 4;
  l.triangles = 10;
  l.triangles_stacked = 7;
  l.triangles_cut = 1;
  l.triangles_given_up = 2;
  l.short_by_cause[static_cast<int>(StackCutCause::no_direction)] = 2;
  l.short_by_cause[static_cast<int>(StackCutCause::meets_layers)] = 1;
  l.short_box = {{0, 0.1, 0.2}, {0.3, 0.4, 0.5}};
  l.worst = {{{0.1, 0.2, 0.3}, 0, StackCutCause::no_direction}};
  LayerReport full = l;
  full.interface = "silicon/nitride";
  full.triangles_stacked = 10;
  full.triangles_cut = full.triangles_given_up = 0;
  full.short_by_cause = {};
  full.worst.clear();
  r.layers = {l, full};
  const json layers = json::parse(mesh_report_json(r)).at("layers");
  const json& j = layers.at("silicon/oxide");
  EXPECT_EQ(j.at("interface_triangles"), 10);
  EXPECT_EQ(j.at("interface_triangles_stacked"), 7);
  EXPECT_EQ(j.at("interface_triangles_cut_short"), 1);
  EXPECT_EQ(j.at("interface_triangles_given_up"), 2);
  EXPECT_EQ(j.at("short_by_cause").size(), static_cast<size_t>(kStackCutCauses));
  EXPECT_EQ(j.at("short_by_cause").at("no_direction"), 2);
  EXPECT_EQ(j.at("short_by_cause").at("meets_layers"), 1);
  EXPECT_EQ(j.at("short_by_cause").at("neighbour_sphere"), 0);
  EXPECT_DOUBLE_EQ(j.at("short_box_um").at("hi").at(2), 0.5);
  ASSERT_EQ(j.at("short_worst").size(), 1u);
  EXPECT_EQ(j.at("short_worst").at(0).at("cause"), "no_direction");
  EXPECT_EQ(j.at("short_worst").at(0).at("layers"), 0);
  EXPECT_DOUBLE_EQ(j.at("short_worst").at(0).at("at_um").at(1), 0.2);
  EXPECT_TRUE(layers.at("silicon/nitride").at("short_box_um").is_null());
  EXPECT_TRUE(layers.at("silicon/nitride").at("short_worst").empty());
}

TEST(MeshReportJson, ViolationSitesNameTheCheckThePlaceAndTheCentre) {
  MeshReport r = sample_report();
  ViolationSite centre;
  centre.check = "face_circumcenters_outside_region";
  centre.object = "face";
  centre.tetrahedron = 3;
  centre.nodes = {1, 2, 5};
  centre.region = "oxide";
  centre.centroid = {0.5, 0.5, 0.1};
  centre.centre = Vec3{0.5, 0.5, -0.02};
  centre.centre_region = "silicon";
  centre.outside_um = 0.02;
  ViolationSite edge;
  edge.check = "negative_couplings";
  edge.object = "edge";
  edge.nodes = {4, 7};
  edge.region = "silicon";
  edge.value = -0.003;
  r.violation_sites = {centre, edge};
  const json sites = json::parse(mesh_report_json(r)).at("violation_sites");
  ASSERT_EQ(sites.size(), 2u);
  EXPECT_EQ(sites[0].at("check"), "face_circumcenters_outside_region");
  EXPECT_EQ(sites[0].at("object"), "face");
  EXPECT_EQ(sites[0].at("tetrahedron"), 3);
  EXPECT_EQ(sites[0].at("nodes").size(), 3u);
  EXPECT_EQ(sites[0].at("region"), "oxide");
  EXPECT_EQ(sites[0].at("centre_region"), "silicon");
  EXPECT_DOUBLE_EQ(sites[0].at("outside_um"), 0.02);
  EXPECT_DOUBLE_EQ(sites[0].at("centre_um").at(2), -0.02);
  EXPECT_EQ(sites[1].at("tetrahedron"), -1);
  EXPECT_DOUBLE_EQ(sites[1].at("coupling_um"), -0.003);
  EXPECT_FALSE(sites[1].contains("centre_um"));
  EXPECT_EQ(json::parse(mesh_report_json(r)).at("violation_sites_omitted"), 0);
}

TEST(MeshReportJson, EmptyReportStillHasObjects) {
  const json j = json::parse(mesh_report_json(MeshReport{}, -1));
  EXPECT_TRUE(j.at("regions").is_object());
  EXPECT_TRUE(j.at("timings_s").is_object());
  EXPECT_TRUE(j.at("layers").is_object());
  EXPECT_EQ(j.at("nodes"), 0);
}

}  // namespace
}  // namespace tessera
