// SPDX-License-Identifier: GPL-3.0-or-later
// Gmsh and TetGen files: round trips of tensor meshes, the naming and
// numbering conventions of each format, and every kind of malformed file.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "io/mesh_files.hpp"
#include "tests/common/bad_meshes.hpp"
#include "tests/common/devices.hpp"
#include "tests/common/test_dirs.hpp"

namespace tessera {
namespace {

namespace fs = std::filesystem;

fs::path write_text(const fs::path& path, const std::string& text) {
  std::ofstream(path) << text;
  return path;
}

/// Equal as a reader gives them back: materials are not part of the formats.
void expect_same_mesh(const Mesh& a, const Mesh& b) {
  EXPECT_EQ(a.points, b.points);
  EXPECT_EQ(a.tets, b.tets);
  EXPECT_EQ(a.tet_region, b.tet_region);
  ASSERT_EQ(a.regions.size(), b.regions.size());
  for (std::size_t r = 0; r < a.regions.size(); ++r)
    EXPECT_EQ(a.regions[r].name, b.regions[r].name);
  ASSERT_EQ(a.contacts.size(), b.contacts.size());
  for (std::size_t c = 0; c < a.contacts.size(); ++c) {
    EXPECT_EQ(a.contacts[c].name, b.contacts[c].name);
    EXPECT_EQ(a.contacts[c].nodes, b.contacts[c].nodes) << a.contacts[c].name;
  }
  EXPECT_FALSE(b.plc.has_value());
}

std::vector<Mesh> tensor_meshes() {
  return {
      build_tensor_mesh(test::silicon_bar(2, 1, 1e16, 1e16), test::uniform_options(0.25, 0.5, 0.5)),
      build_tensor_mesh(test::layered_stack(), test::uniform_options(0.25, 0.25, 0.1)),
      build_tensor_mesh(test::small_nmos(), test::uniform_options(0.125, 0.25, 0.1))};
}

TEST(MeshFormats, MshVersion2RoundTrip) {
  const fs::path dir = test::test_directory("formats");
  for (const Mesh& mesh : tensor_meshes()) {
    write_msh(dir / "m.msh", mesh, MshVersion::v2_2);
    expect_same_mesh(mesh, read_msh(dir / "m.msh"));
  }
}

TEST(MeshFormats, MshVersion4RoundTrip) {
  const fs::path dir = test::test_directory("formats");
  for (const Mesh& mesh : tensor_meshes()) {
    write_msh(dir / "m.msh", mesh, MshVersion::v4_1);
    expect_same_mesh(mesh, read_msh(dir / "m.msh"));
  }
}

TEST(MeshFormats, TetgenRoundTripByAnyOfItsNames) {
  const fs::path dir = test::test_directory("formats");
  for (const Mesh& mesh : tensor_meshes()) {
    write_tetgen(dir / "m", mesh);
    for (const char* name : {"m", "m.node", "m.ele", "m.face"})
      expect_same_mesh(mesh, read_mesh_file(dir / name));
  }
}

TEST(MeshFormats, WritesLeaveNoTemporaryFiles) {
  const fs::path dir = test::test_directory("formats");
  const Mesh mesh = tensor_meshes().front();
  write_msh(dir / "m.msh", mesh);
  write_tetgen(dir / "m", mesh);
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(dir)) names.push_back(e.path().filename().string());
  std::sort(names.begin(), names.end());
  EXPECT_EQ(names, (std::vector<std::string>{"m.ele", "m.face", "m.msh", "m.node"}));
}

TEST(MeshFormats, ScaleConvertsToMicrometres) {
  const fs::path dir = test::test_directory("formats");
  const Mesh mesh = tensor_meshes().front();
  write_msh(dir / "m.msh", mesh);
  const Mesh scaled = read_msh(dir / "m.msh", 1e3);  // as if the file were in mm
  ASSERT_EQ(scaled.points.size(), mesh.points.size());
  for (std::size_t v = 0; v < mesh.points.size(); ++v)
    for (int a = 0; a < 3; ++a) EXPECT_DOUBLE_EQ(scaled.points[v][a], 1e3 * mesh.points[v][a]);
  EXPECT_THROW(read_msh(dir / "m.msh", 0), IoError);
}

constexpr const char* kUnitTet =
    "$Nodes\n5\n1 0 0 0\n2 1 0 0\n3 0 1 0\n4 0 0 1\n5 0 0 -1\n$EndNodes\n";

TEST(MeshFormats, MshGroupsWithoutNamesAndTetrahedraWithoutGroup) {
  const fs::path dir = test::test_directory("formats");
  // Tetrahedron 1 is inverted; 2 is in no physical group; the triangle in group 3.
  const fs::path path =
      write_text(dir / "m.msh", std::string("$MeshFormat\n2.2 0 8\n$EndMeshFormat\n") + kUnitTet +
                                    "$Elements\n4\n"
                                    "1 15 2 0 1 1\n"
                                    "2 4 2 7 1 2 1 3 4\n"
                                    "3 4 0 1 2 3 5\n"
                                    "4 2 2 3 1 1 2 3\n"
                                    "$EndElements\n");
  const Mesh mesh = read_msh(path);
  ASSERT_EQ(mesh.regions.size(), 2u);
  EXPECT_EQ(mesh.regions[0].name, "region7");
  EXPECT_EQ(mesh.regions[1].name, "unnamed");
  EXPECT_EQ(mesh.tet_region, (std::vector<int>{0, 1}));
  for (const Tet& t : mesh.tets)
    EXPECT_GT(
        signed_volume(mesh.points[t[0]], mesh.points[t[1]], mesh.points[t[2]], mesh.points[t[3]]),
        0);
  ASSERT_EQ(mesh.contacts.size(), 1u);
  EXPECT_EQ(mesh.contacts[0].name, "contact3");
  EXPECT_EQ(mesh.contacts[0].nodes, (std::vector<int>{0, 1, 2}));
}

TEST(MeshFormats, Msh4EntitiesParametricNodesAndSkippedElements) {
  const fs::path dir = test::test_directory("formats");
  const fs::path path = write_text(dir / "m.msh",
                                   "$MeshFormat\n4.1 0 8\n$EndMeshFormat\n"
                                   "$PhysicalNames\n1\n3 5 \"bulk silicon\"\n$EndPhysicalNames\n"
                                   "$Entities\n1 0 1 1\n"
                                   "1 0 0 0 0\n"
                                   "1 0 0 0 1 1 0 0 0\n"
                                   "1 0 0 0 1 1 1 1 5 1 1\n"
                                   "$EndEntities\n"
                                   "$Nodes\n2 5 1 5\n"
                                   "0 1 0 1\n1\n0 0 0\n"
                                   "3 1 1 4\n2\n3\n4\n5\n"
                                   "1 0 0 0.1 0.2 0.3\n0 1 0 0.1 0.2 0.3\n"
                                   "0 0 1 0.1 0.2 0.3\n1 1 1 0.1 0.2 0.3\n"
                                   "$EndNodes\n"
                                   "$Elements\n3 3 1 3\n"
                                   "0 1 15 1\n1 1\n"
                                   "2 1 3 1\n2 1 2 3 5\n"
                                   "3 1 4 1\n3 2 1 3 4\n"
                                   "$EndElements\n"
                                   "$NodeData\n1\n\"potential\"\n$EndNodeData\n");
  const Mesh mesh = read_msh(path);
  EXPECT_EQ(mesh.points.size(), 4u);  // node 5 is on no tetrahedron
  ASSERT_EQ(mesh.regions.size(), 1u);
  EXPECT_EQ(mesh.regions[0].name, "bulk silicon");
  ASSERT_EQ(mesh.tets.size(), 1u);
  EXPECT_GT(signed_volume(mesh.points[mesh.tets[0][0]], mesh.points[mesh.tets[0][1]],
                          mesh.points[mesh.tets[0][2]], mesh.points[mesh.tets[0][3]]),
            0);
}

TEST(MeshFormats, TetgenZeroBasedAttributesAndMarkers) {
  const fs::path dir = test::test_directory("formats");
  write_text(dir / "t.node",
             "# zero-based\n5 3 0 1\n0 0 0 0 1\n1 1 0 0 1\n2 0 1 0 1\n"
             "3 0 0 1 1\n4 0 0 -1 1\n");
  write_text(dir / "t.ele", "2 4 1\n0 0 1 2 3 2\n1 0 2 1 4 -1  # a trailing comment\n");
  write_text(dir / "t.face", "2 1\n0 0 1 3 5\n1 0 2 3 0\n");
  const Mesh mesh = read_tetgen(dir / "t");
  ASSERT_EQ(mesh.regions.size(), 2u);
  EXPECT_EQ(mesh.regions[0].name, "region-1");
  EXPECT_EQ(mesh.regions[1].name, "region2");
  EXPECT_EQ(mesh.tet_region, (std::vector<int>{1, 0}));
  ASSERT_EQ(mesh.contacts.size(), 1u);
  EXPECT_EQ(mesh.contacts[0].name, "contact5");
  EXPECT_EQ(mesh.contacts[0].nodes, (std::vector<int>{0, 1, 3}));
}

TEST(MeshFormats, OverlappingTetrahedraAreReadAndCountedByVerification) {
  const fs::path dir = test::test_directory("formats");
  // Three tetrahedra on the triangle 1 2 3: read, so that `inspect` can
  // name the overlap (non_manifold_faces) instead of stopping at it.
  const fs::path path =
      write_text(dir / "m.msh", std::string("$MeshFormat\n2.2 0 8\n$EndMeshFormat\n") +
                                    "$Nodes\n6\n1 0 0 0\n2 1 0 0\n3 0 1 0\n4 0 0 1\n5 0 0 -1\n"
                                    "6 0.1 0.1 2\n$EndNodes\n$Elements\n3\n"
                                    "1 4 0 1 2 3 4\n2 4 0 1 2 3 5\n3 4 0 1 2 3 6\n$EndElements\n");
  const Mesh mesh = read_msh(path);
  ASSERT_EQ(mesh.tets.size(), 3u);
  const MeshQuality q = verify_mesh(mesh);
  EXPECT_EQ(q.topology.non_manifold_faces, 1);
  ASSERT_FALSE(q.topology.first_problems.empty());
  EXPECT_EQ(q.topology.first_problems[0],
            "non_manifold_faces: the triangle of nodes 0 1 2 at (0.333333333, 0.333333333, 0) um "
            "is shared by 3 tetrahedra (0, 1, 2): they overlap");
  EXPECT_GT(q.violations(), 0);
}

TEST(MeshFormats, ExactlyFlatTetrahedronIsReadAndCountedByVerification) {
  // degenerate.msh: its tetrahedron 2 has four nodes in the plane z = 0.
  const Mesh mesh =
      read_mesh_file(fs::path(TESSERA_SOURCE_DIR) / "tests/io/bad_meshes/degenerate.msh");
  const MeshTopology t = check_topology(mesh);
  EXPECT_EQ(t.flat_tetrahedra, 1);
  ASSERT_FALSE(t.first_problems.empty());
  EXPECT_EQ(t.first_problems[0].rfind("flat_tetrahedra: tetrahedron 1 (nodes 0 1 2 4", 0), 0u)
      << t.first_problems[0];
}

TEST(MeshFormats, SliverKeepsItsOrientationAndNegativeOnesAreTurned) {
  const fs::path dir = test::test_directory("formats");
  // Volume 1e-20 of the edge's cube: the old threshold (1e-12) refused it.
  const fs::path path = write_text(
      dir / "m.msh", std::string("$MeshFormat\n2.2 0 8\n$EndMeshFormat\n") +
                         "$Nodes\n5\n1 0 0 0\n2 1 0 0\n3 0 1 0\n4 0.3 0.3 1e-20\n5 0 0 -1\n"
                         "$EndNodes\n$Elements\n2\n1 4 0 1 2 3 4\n2 4 0 1 2 3 5\n$EndElements\n");
  const Mesh mesh = read_msh(path);
  ASSERT_EQ(mesh.tets.size(), 2u);
  for (const Tet& t : mesh.tets)
    EXPECT_EQ(exact_orientation(mesh.points[t[0]], mesh.points[t[1]], mesh.points[t[2]],
                                mesh.points[t[3]]),
              1);
  EXPECT_EQ(mesh.tets[0], (Tet{0, 1, 2, 3}));  // positive as written: unchanged
  EXPECT_EQ(mesh.tets[1], (Tet{0, 2, 1, 4}));  // negative: turned around
  EXPECT_EQ(check_topology(mesh).violations(), 0);
}

TEST(MeshFormats, MalformedFilesNameFileAndLine) {
  const fs::path bad = fs::path(TESSERA_SOURCE_DIR) / "tests/io/bad_meshes";
  std::size_t covered = 0;
  for (const test::BadMesh& b : test::kBadMeshes) {
    SCOPED_TRACE(b.file);
    const fs::path path = bad / b.file;
    ASSERT_TRUE(fs::exists(path));
    try {
      read_mesh_file(path);
      ADD_FAILURE() << "no error";
    } catch (const IoError& e) {
      const std::string where = path.string() + ":" + std::to_string(b.line) + ": ";
      EXPECT_EQ(std::string(e.what()).rfind(where, 0), 0u) << e.what();
      EXPECT_NE(std::string(e.what()).find(b.message), std::string::npos) << e.what();
    }
    ++covered;
  }
  // Each bad file is in kBadMeshes (TetGen pairs once, by the file that is
  // wrong), but for degenerate.msh: read, its flat tetrahedron counted by
  // verification (ExactlyFlatTetrahedronIsReadAndCountedByVerification).
  std::size_t files = 0;
  for (const auto& e : fs::directory_iterator(bad))
    files += e.path().extension() == ".msh" || e.path().stem().string().rfind("tet_", 0) == 0;
  EXPECT_EQ(files, covered + 3 + 1);  // the three TetGen files that are fine, degenerate.msh
}

TEST(MeshFormats, MissingFilesAreIoErrors) {
  const fs::path dir = test::test_directory("formats");
  EXPECT_THROW(read_mesh_file(dir / "absent.msh"), IoError);
  EXPECT_THROW(read_mesh_file(dir / "absent"), IoError);
  EXPECT_THROW(read_mesh_file(dir), IoError);
  write_text(dir / "notes.txt", "hello\n");
  EXPECT_THROW(read_mesh_file(dir / "notes.txt"), IoError);
}

}  // namespace
}  // namespace tessera
