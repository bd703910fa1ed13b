// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Two Id–Vg runs of the short nMOS (DIR/idvg.csv) compared point by point.
#include <gtest/gtest.h>

#include <filesystem>

#include "io/run_state.hpp"

namespace tessera::test {

/// The runs have the same bias points, at least `min_points`, and at each
/// the drain current of `run` is that of `reference` within `relative`.
inline void expect_same_drain_currents(const std::filesystem::path& reference,
                                       const std::filesystem::path& run, double relative,
                                       size_t min_points) {
  const CurveTable x = read_curve_csv(reference / "idvg.csv"), y = read_curve_csv(run / "idvg.csv");
  ASSERT_EQ(x.rows.size(), y.rows.size());
  ASSERT_GE(x.rows.size(), min_points);
  const size_t drain = 5;  // V(source), V(drain), V(gate), V(body), I(source), I(drain)
  for (size_t k = 0; k < x.rows.size(); ++k)
    EXPECT_NEAR(y.rows[k][drain] / x.rows[k][drain], 1.0, relative)
        << "Vg " << x.rows[k][2] << " Vd " << x.rows[k][1];
}

}  // namespace tessera::test
