// SPDX-License-Identifier: GPL-3.0-or-later
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "io/io.hpp"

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

TEST(MeshReportJson, EmptyReportStillHasObjects) {
  const json j = json::parse(mesh_report_json(MeshReport{}, -1));
  EXPECT_TRUE(j.at("regions").is_object());
  EXPECT_TRUE(j.at("timings_s").is_object());
  EXPECT_TRUE(j.at("layers").is_object());
  EXPECT_EQ(j.at("nodes"), 0);
}

}  // namespace
}  // namespace tessera
