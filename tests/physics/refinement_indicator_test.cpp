// SPDX-License-Identifier: GPL-3.0-or-later
// refinement_indicators (docs/design.md, "Solution-adaptive refinement"):
// a linear potential gives each edge its variation along each axis in
// kT/q, and a quasi-Fermi potential counts only as far as its carrier is
// there.
#include <gtest/gtest.h>

#include <cmath>

#include "physics/physics.hpp"
#include "tests/common/devices.hpp"
#include "tests/common/states.hpp"

namespace tessera {
namespace {

using test::state_of;

class RefinementIndicator : public testing::Test {
 protected:
  const DeviceSpec device_ = test::small_nmos();
  const Mesh mesh_ = build_tensor_mesh(device_, test::uniform_options(0.1, 0.125, 0.05));
  const BoxMesh box_ = build_box_mesh(mesh_);
  const DeviceModel model_{device_, box_, PhysicsOptions{}};
  static constexpr double kG = 0.2;  ///< V/µm along x

  double extent(std::size_t edge, int axis) const {
    const auto& e = model_.semi_edges[edge];
    return std::abs(box_.points[e.b][axis] - box_.points[e.a][axis]);
  }
};

TEST_F(RefinementIndicator, LinearPotentialGivesEachAxisItsVariationInThermalVoltages) {
  // Equal uniform densities: φn and φp are as linear as ψ.
  const auto x = state_of(
      model_, [](const Vec3& r) { return kG * r[0]; }, [](const Vec3&) { return 1e15; },
      [](const Vec3&) { return 1e15; });
  const std::vector<Vec3> eta = refinement_indicators(model_, x);
  ASSERT_EQ(eta.size(), model_.semi_edges.size());
  long along_x = 0;
  for (std::size_t k = 0; k < eta.size(); ++k) {
    const double expected = kG * extent(k, 0) / model_.Vt;
    EXPECT_NEAR(eta[k][0], expected, 1e-6 * (1 + expected)) << "edge " << k;
    EXPECT_NEAR(eta[k][1], 0, 1e-6) << "edge " << k;
    EXPECT_NEAR(eta[k][2], 0, 1e-6) << "edge " << k;
    along_x += extent(k, 0) > 0;
  }
  EXPECT_GT(along_x, 0);
}

TEST_F(RefinementIndicator, QuasiFermiPotentialCountsByItsCarriersShare) {
  // ψ flat; φn linear in x: n = n0 exp(-G x / Vt), holes uniform.
  const double Vt = model_.Vt, ni = model_.ni[model_.semi_nodes[0]];
  auto n_of = [&](double n0) {
    return [=](const Vec3& r) { return n0 * std::exp(-kG * r[0] / Vt); };
  };
  double majority = 0, minority = 0, largest_variation = 0;
  const auto as_majority =
      refinement_indicators(model_, state_of(
                                        model_, [](const Vec3&) { return 0.0; }, n_of(1e17),
                                        [&](const Vec3&) { return ni * ni / 1e17; }));
  const auto as_minority = refinement_indicators(
      model_,
      state_of(
          model_, [](const Vec3&) { return 0.0; }, n_of(1e3), [](const Vec3&) { return 1e17; }));
  for (std::size_t k = 0; k < as_majority.size(); ++k) {
    largest_variation = std::max(largest_variation, kG * extent(k, 0) / Vt);
    majority = std::max(majority, as_majority[k][0]);
    minority = std::max(minority, as_minority[k][0]);
  }
  // Electrons the majority: φn's full variation; a vanishing minority
  // (n/p below 1e-13): nothing to refine.
  EXPECT_NEAR(majority, largest_variation, 1e-3 * largest_variation);
  EXPECT_LT(minority, 1e-9 * largest_variation);
}

}  // namespace
}  // namespace tessera
