// SPDX-License-Identifier: GPL-3.0-or-later
// The study's tables from variant folders' contents: the quantity picked at
// its bias (interpolated along the swept contact, matched on the others),
// columns lined up by name and empty cells for what a variant lacks.
#include <gtest/gtest.h>

#include "io/deck.hpp"
#include "io/study_results.hpp"

namespace tessera {
namespace {

/// An Id-Vg family: gate swept 0..1 by 0.5 at drain 0.05 and 1.
VariantFiles family() {
  VariantFiles files;
  files.exists = files.finished = files.sweeps_completed = true;
  CurveText c{"idvg", {"V(gate)", "V(drain)", "I(gate)", "I(drain)", "newton_iterations"}, {}};
  for (const char* vd : {"0.05", "1"})
    for (int k = 0; k <= 2; ++k)
      c.rows.push_back({std::to_string(0.5 * k), vd, "0",
                        std::to_string((vd[0] == '1' ? 10 : 1) * (k + 1)) + "e-06", "5"});
  files.curves.push_back(c);
  files.figures = {{"idvg:dibl_mV_per_V", 20.5}};
  return files;
}

StudyQuantity id_at(double vg, double vd) {
  return {"Id", "idvg", "drain", "gate", {{"gate", vg}, {"drain", vd}}};
}

TEST(StudyTables, TheQuantityIsTakenAtItsBias) {
  const VariantFiles files = family();
  EXPECT_DOUBLE_EQ(*study_quantity(id_at(0.5, 1), files), 20e-6);
  EXPECT_DOUBLE_EQ(*study_quantity(id_at(0.5, 0.05), files), 2e-6);
  // Between points, linearly in the gate voltage, on the drain's own curve.
  EXPECT_DOUBLE_EQ(*study_quantity(id_at(0.75, 1), files), 25e-6);
  EXPECT_FALSE(study_quantity(id_at(1.5, 1), files)) << "beyond the sweep";
  EXPECT_FALSE(study_quantity(id_at(0.5, 0.5), files)) << "no curve at that drain bias";
  StudyQuantity other = id_at(0.5, 1);
  other.sweep = "idvd";
  EXPECT_FALSE(study_quantity(other, files));
}

StudySpec two_variants() {
  StudySpec study;
  study.parameters = {{"Na", "Na", {"1e+16", "1e+17"}, {"1e+16", "1e+17"}}};
  study.variants = {{"Na-1e+16", {"1e+16"}, {"Na=1e+16"}}, {"Na-1e+17", {"1e+17"}, {"Na=1e+17"}}};
  study.quantity = id_at(0.5, 1);
  return study;
}

TEST(StudyTables, FiguresCsvLeavesEmptyWhatAVariantLacks) {
  const StudySpec study = two_variants();
  VariantOutcome done{"finished", 0, family(), 2e-5, {}};
  VariantOutcome failed{"not_converged", 3, {}, std::nullopt, {}};
  EXPECT_EQ(figures_csv(study, {done, failed}),
            "Na,variant,status,exit_status,Id,idvg:dibl_mV_per_V\n"
            "1e+16,Na-1e+16,finished,0,2e-05,20.5\n"
            "1e+17,Na-1e+17,not_converged,3,,\n");
}

TEST(StudyTables, StudyCsvLinesColumnsUpByName) {
  StudySpec study = two_variants();
  VariantOutcome a{"finished", 0, {}, std::nullopt, {}};
  a.files.curves.push_back({"iv", {"V(a)", "I(a)"}, {{"0", "1e-9"}}});
  VariantOutcome b{"finished", 0, {}, std::nullopt, {}};
  b.files.curves.push_back({"iv", {"I(a)", "V(a)", "extra"}, {{"2e-9", "0.5", "x"}}});
  EXPECT_EQ(study_csv(study, {a, b}),
            "Na,variant,sweep,V(a),I(a),extra\n"
            "1e+16,Na-1e+16,iv,0,1e-9,\n"
            "1e+17,Na-1e+17,iv,0.5,2e-9,x\n");
}

TEST(StudyTables, AFolderShowsItsStatus) {
  VariantFiles none;
  EXPECT_EQ(folder_status(none), "not_run");
  none.exists = true;
  EXPECT_EQ(folder_status(none), "incomplete");
  none.finished = true;
  EXPECT_EQ(folder_status(none), "not_converged");
  none.sweeps_completed = true;
  EXPECT_EQ(folder_status(none), "finished");
}

}  // namespace
}  // namespace tessera
