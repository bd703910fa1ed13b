// SPDX-License-Identifier: GPL-3.0-or-later
// Round trips: every mesh tessera writes, it reads back. The oblique nMOS
// with layers (a narrow copy, --set W and Wiso) holds a few hundred
// Delaunay slivers at every tilt, 6|V| down to 1e-16 of the longest edge's
// cube, which a volume threshold took for flat; written with --format msh
// and tetgen, `inspect` reads each and finds the counts the mesher
// reported. And `--export-plc` on thin oblique films writes a .poly that
// TetGen meshes with every tetrahedron in a region.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>

#include "io/mesh_files.hpp"
#include "tests/common/inspect_output.hpp"
#include "tests/common/run_tessera.hpp"
#include "tests/common/tetgen_check.hpp"

namespace tessera {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

/// Tetrahedra whose volume is within rounding of zero: |V| <= 1e-12 of the
/// longest edge's cube, what `inspect` used to refuse as "zero volume".
long near_flat_tetrahedra(const Mesh& mesh) {
  long count = 0;
  for (const Tet& t : mesh.tets) {
    double longest = 0;
    for (const auto& e : kTetEdges) {
      const Vec3& a = mesh.points[t[e[0]]];
      const Vec3& b = mesh.points[t[e[1]]];
      longest = std::max(longest, std::hypot(b[0] - a[0], b[1] - a[1], b[2] - a[2]));
    }
    const double v =
        signed_volume(mesh.points[t[0]], mesh.points[t[1]], mesh.points[t[2]], mesh.points[t[3]]);
    count += !(std::abs(v) > 1e-12 * longest * longest * longest);
  }
  return count;
}

/// The six guarantees; those that need the PLC are "n/a" for a mesh file.
const char* const kGuarantees[] = {
    "missing_boundary_faces",       "non_delaunay_faces",
    "circumcenters_outside_region", "face_circumcenters_outside_region",
    "negative_couplings",           "isolated_boundary_nodes"};
const char* const kNeedThePlc[] = {"missing_boundary_faces", "isolated_boundary_nodes"};

bool needs_the_plc(const std::string& check) {
  return std::find(std::begin(kNeedThePlc), std::end(kNeedThePlc), check) != std::end(kNeedThePlc);
}

class RoundTrip : public ::testing::TestWithParam<int> {};

TEST_P(RoundTrip, ObliqueMosWithLayersReadsBackWithTheMeshersCounts) {
  const int tilt = GetParam();
  const fs::path dir = test::fresh_dir("round_trip_" + std::to_string(tilt));
  for (const auto& [format, file] :
       {std::pair<std::string, std::string>{"msh", "mesh.msh"}, {"tetgen", "mesh"}}) {
    SCOPED_TRACE(format + " at " + std::to_string(tilt) + " degrees");
    const fs::path d = dir / format;
    const auto m = test::run_tessera(
        "mesh " + test::deck_path("nmos_oblique.toml") + " -o " + d.string() + " --format " +
        format + " --set tilt=" + std::to_string(tilt) + " --set W=0.1 --set Wiso=0.05");
    ASSERT_EQ(m.status, 0) << m.output;
    const Mesh written = read_mesh_file((d / file).string(), 1.0);
    EXPECT_GT(near_flat_tetrahedra(written), 100) << "the mesh should hold slivers";

    const fs::path out = d / "inspected";
    const auto r = test::run_tessera("inspect " + (d / file).string() + " -o " + out.string());
    const json made = json::parse(test::read_text(d / "mesh_report.json"));
    const json read = json::parse(test::read_text(out / "mesh_report.json"));
    long violations = 0;
    for (const char* check : kGuarantees) {
      if (needs_the_plc(check)) {
        EXPECT_EQ(read["quality"][check], "n/a") << check;
        continue;
      }
      EXPECT_EQ(read["quality"][check], made["quality"][check]) << check;
      violations += made["quality"][check].get<long>();
    }
    EXPECT_EQ(r.status, violations == 0 ? 0 : 4) << r.output;
    EXPECT_EQ(read["nodes"], made["nodes"]);
    EXPECT_EQ(read["tetrahedra"], made["tetrahedra"]);
    EXPECT_EQ(read["boundary_triangles"], made["boundary_triangles"]);
    for (const char* check : test::kTopologyChecks) {
      EXPECT_EQ(made["topology"][check], 0) << check;
      EXPECT_EQ(read["topology"][check], 0) << check;
    }
    for (const auto& [name, region] : made["regions"].items()) {
      EXPECT_EQ(read["regions"][name]["tetrahedra"], region["tetrahedra"]) << name;
      EXPECT_NEAR(read["regions"][name]["volume_um3"].get<double>(),
                  region["volume_um3"].get<double>(), 1e-12)
          << name;
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Tilts, RoundTrip, ::testing::Values(10, 30, 50),
                         [](const auto& info) { return std::to_string(info.param) + "deg"; });

struct Film {
  double tox_um;
  int tilt;
};

class ExportPlc : public ::testing::TestWithParam<Film> {};

// The film's region point used to come from a grid over its box, whose
// cells outgrew the film once it was tilted; now from the film's faces.
TEST_P(ExportPlc, ThinObliqueFilmIsLabelledAndTetgenMeshesIt) {
  const Film film = GetParam();
  const fs::path dir = test::fresh_dir("export_plc_" + std::to_string(film.tilt));
  const auto r = test::run_tessera("mesh " + std::string(TESSERA_SOURCE_DIR) +
                                   "/tests/app/data/oblique_film.toml -o " + dir.string() +
                                   " --export-plc --set tox=" + std::to_string(film.tox_um) +
                                   " --set tilt=" + std::to_string(film.tilt));
  // The PLC is written before meshing; whether the mesh comes out well
  // fitted (exit 0) or not (4) is not this test's subject.
  ASSERT_TRUE(r.status == 0 || r.status == 4) << r.output;
  ASSERT_TRUE(fs::exists(dir / "plc.poly"));
  ASSERT_TRUE(fs::exists(dir / "plc.geo"));
  if (!test::have_tetgen())
    GTEST_SKIP() << "the tetgen binary is not installed (apt-get install tetgen): the .poly "
                    "was written but not meshed";
  const test::TetgenResult t = test::run_tetgen(dir / "plc.poly");
  ASSERT_EQ(t.status, 0) << t.log;
  EXPECT_GT(t.tetrahedra, 0);
  EXPECT_EQ(t.attribute.count(0), 0u) << "tetrahedra in no region";
  EXPECT_EQ(t.attribute.count(1), 1u) << "silicon";
  EXPECT_EQ(t.attribute.count(2), 1u) << "film";
  EXPECT_EQ(t.attribute.size(), 2u);
}

INSTANTIATE_TEST_SUITE_P(Films, ExportPlc,
                         ::testing::Values(Film{0.0005, 20}, Film{0.001, 45}, Film{0.002, 75}),
                         [](const auto& info) {
                           return std::to_string(static_cast<int>(info.param.tox_um * 1e4)) + "A_" +
                                  std::to_string(info.param.tilt) + "deg";
                         });

}  // namespace
}  // namespace tessera
