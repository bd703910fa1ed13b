// SPDX-License-Identifier: GPL-3.0-or-later
// The mesh error of a study's variants: the Richardson estimate from a
// variant's curve and its refined twin's, point by point in mesh_error.csv,
// beside the quantity in figures.csv, and the trends smaller than it.
#include <gtest/gtest.h>

#include "io/deck.hpp"
#include "io/study_results.hpp"

namespace tessera {
namespace {

TEST(StudyMeshError, RichardsonErrorOfHandMadeValues) {
  // |1.1 - 1.0| 2^p / (2^p - 1).
  EXPECT_NEAR(richardson_error(1.1, 1.0, 2, 1), 0.2, 1e-14);
  EXPECT_NEAR(richardson_error(1.1, 1.0, 2, 2), 0.4 / 3, 1e-14);
  EXPECT_NEAR(richardson_error(1.0, 1.1, 2, 1), 0.2, 1e-14) << "the size of the difference";
  EXPECT_NEAR(richardson_error(1.1, 1.0, 3, 1), 0.15, 1e-14);
  EXPECT_NEAR(richardson_error(-2e-9, -1.5e-9, 2, 1), 1e-9, 1e-22);
  EXPECT_EQ(richardson_error(1.0, 1.0, 2, 1), 0);
}

StudySpec study_of(std::vector<std::string> values) {
  StudySpec study;
  study.parameters = {{"Na", "Na", values, values}};
  for (const std::string& v : values) study.variants.push_back({"Na-" + v, {v}, {"Na=" + v}});
  study.quantity = StudyQuantity{"Ia", "iv", "a", "a", {{"a", 0.5}}};
  study.mesh_error = StudyMeshError{"mc", 2, 1, 1};
  return study;
}

CurveText iv(const std::vector<std::pair<const char*, const char*>>& points) {
  CurveText c{"iv", {"V(a)", "V(b)", "I(a)", "I(b)", "newton_iterations"}, {}};
  for (const auto& [v, i] : points) c.rows.push_back({v, "0", i, "-1e-3", "4"});
  return c;
}

TEST(StudyMeshError, MeshErrorCsvPairsEachPointWithTheTwinsAtItsRow) {
  const StudySpec study = study_of({"1e+16"});
  VariantOutcome o{"finished", 0, {}, std::nullopt, {}};
  o.files.curves.push_back(iv({{"0", "1.1"}, {"0.5", "2"}}));
  o.refined.status = "finished";
  o.refined.files.curves.push_back(iv({{"0", "1.0"}}));  // the twin's second point is missing
  EXPECT_EQ(mesh_error_csv(study, {o}),
            "Na,variant,sweep,V(a),V(b),I(a),I(a) refined,I(a) mesh_error,I(a) mesh_error_rel,"
            "I(b),I(b) refined,I(b) mesh_error,I(b) mesh_error_rel\n"
            "1e+16,Na-1e+16,iv,0,0,1.1,1.0,0.2,0.181818181818,-1e-3,-1e-3,0,0\n"
            "1e+16,Na-1e+16,iv,0.5,0,2,,,,-1e-3,,,\n");
  // The order: p = 2 gives 4/3 of the difference.
  StudySpec second = study;
  second.mesh_error->order = 2;
  EXPECT_NE(mesh_error_csv(second, {o}).find(",1.1,1.0,0.133333333333,"), std::string::npos)
      << mesh_error_csv(second, {o});
}

TEST(StudyMeshError, FiguresCsvHasTheRefinedQuantityItsErrorAndTheTwinsStatus) {
  const StudySpec study = study_of({"1e+16", "1e+17"});
  VariantOutcome a{"finished", 0, {}, 1.1, {}};
  a.refined = {"finished", 0, {}, 1.0};
  VariantOutcome b{"finished", 0, {}, 3.0, {}};
  b.refined = {"not_converged", 3, {}, std::nullopt};
  EXPECT_EQ(figures_csv(study, {a, b}),
            "Na,variant,status,exit_status,refined_status,Ia,Ia_refined,Ia_mesh_error\n"
            "1e+16,Na-1e+16,finished,0,finished,1.1,1,0.2\n"
            "1e+17,Na-1e+17,finished,0,not_converged,3,,\n");
  StudySpec plain = study;
  plain.mesh_error.reset();
  EXPECT_EQ(figures_csv(plain, {a, b}).substr(0, 33), "Na,variant,status,exit_status,Ia\n");
}

VariantOutcome with_quantities(double coarse, double fine) {
  VariantOutcome o{"finished", 0, {}, coarse, {}};
  o.refined = {"finished", 0, {}, fine};
  return o;
}

TEST(StudyMeshError, TrendsWithinTheMeshErrorAreFlaggedBetweenNeighbours) {
  // Listed out of order: neighbours go by value, 1e+15, 1e+16, 1e+17.
  const StudySpec study = study_of({"1e+17", "1e+15", "1e+16"});
  // Errors 0.2 (1e+17), 0.2 (1e+15), 0.02 (1e+16).
  const std::vector<VariantOutcome> outcomes{with_quantities(1.3, 1.2), with_quantities(1.0, 0.9),
                                             with_quantities(1.5, 1.49)};
  const auto flags = mesh_error_flags(study, outcomes);
  // 1e+15 -> 1e+16: 0.5 > 0.22, a trend. 1e+16 -> 1e+17: 0.2 < 0.22, within.
  ASSERT_EQ(flags.size(), 1u);
  EXPECT_EQ(flags[0].parameter, "Na");
  EXPECT_EQ(flags[0].variant_a, "Na-1e+16");
  EXPECT_EQ(flags[0].variant_b, "Na-1e+17");
  EXPECT_DOUBLE_EQ(flags[0].q_a, 1.5);
  EXPECT_DOUBLE_EQ(flags[0].q_b, 1.3);
  EXPECT_NEAR(flags[0].difference, -0.2, 1e-12);
  EXPECT_NEAR(flags[0].combined_error, 0.22, 1e-12);
  EXPECT_EQ(mesh_error_flags_csv(flags),
            "parameter,variant_a,variant_b,q_a,q_b,difference,combined_error\n"
            "Na,Na-1e+16,Na-1e+17,1.5,1.3,-0.2,0.22\n");
  EXPECT_EQ(describe_flag(flags[0]),
            "trend from Na-1e+16 to Na-1e+17 (-0.2 A) is within the mesh error (0.22 A)");
  // Without the twin's quantity there is no error to compare with.
  std::vector<VariantOutcome> missing = outcomes;
  missing[0].refined.quantity.reset();
  EXPECT_TRUE(mesh_error_flags(study, missing).empty());
}

TEST(StudyMeshError, OnlyVariantsDifferingInOneParameterAreCompared) {
  StudySpec study;
  study.parameters = {{"Na", "Na", {"1", "2"}, {"1", "2"}}, {"tau", "t", {"1", "2"}, {"1", "2"}}};
  study.variants = {{"Na-1_t-1", {"1", "1"}, {}},
                    {"Na-1_t-2", {"1", "2"}, {}},
                    {"Na-2_t-1", {"2", "1"}, {}},
                    {"Na-2_t-2", {"2", "2"}, {}}};
  study.quantity = StudyQuantity{"Ia", "iv", "a", "a", {{"a", 0.5}}};
  study.mesh_error = StudyMeshError{"mc", 2, 1, 1};
  // Every error is 1, every difference smaller: each of the 4 neighbour
  // pairs is flagged, never the diagonal ones.
  const std::vector<VariantOutcome> outcomes{with_quantities(0, 0.5), with_quantities(0.1, 0.6),
                                             with_quantities(0.2, 0.7), with_quantities(0.3, 0.8)};
  const auto flags = mesh_error_flags(study, outcomes);
  ASSERT_EQ(flags.size(), 4u);
  EXPECT_EQ(flags[0].parameter, "Na");
  EXPECT_EQ(flags[0].variant_a + " " + flags[0].variant_b, "Na-1_t-1 Na-2_t-1");
  EXPECT_EQ(flags[1].variant_a + " " + flags[1].variant_b, "Na-1_t-2 Na-2_t-2");
  EXPECT_EQ(flags[2].parameter, "tau");
  EXPECT_EQ(flags[2].variant_a + " " + flags[2].variant_b, "Na-1_t-1 Na-1_t-2");
  EXPECT_EQ(flags[3].variant_a + " " + flags[3].variant_b, "Na-2_t-1 Na-2_t-2");
  study.mesh_error.reset();
  EXPECT_TRUE(mesh_error_flags(study, outcomes).empty());
}

}  // namespace
}  // namespace tessera
