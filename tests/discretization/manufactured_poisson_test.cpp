// SPDX-License-Identifier: GPL-3.0-or-later
// The box method's Laplacian against a manufactured solution: second-order
// convergence of the nodal error under uniform refinement.
#include <gtest/gtest.h>

#include <Eigen/Sparse>
#include <Eigen/SparseLU>
#include <cmath>

#include "discretization/discretization.hpp"
#include "tests/common/devices.hpp"

namespace tessera {
namespace {

double exact(const Vec3& p) {
  return std::sin(M_PI * p[0]) * std::sin(M_PI * p[1]) * std::sin(M_PI * p[2]);
}

bool on_boundary(const Vec3& p) {
  for (double c : p)
    if (c < 1e-12 || c > 1 - 1e-12) return true;
  return false;
}

/// Max nodal error of -Δψ = 3π² ψ_exact, ψ = 0 on the boundary of the unit cube.
double max_error(int cells) {
  DeviceSpec device;
  device.materials["Si"] = material_defaults("Si");
  device.regions.push_back({"cube", "Si", test::box({0, 0, 0}, {1, 1, 1})});
  const double h = 1.0 / cells;
  // Unequal spacings per axis (1 : 1/2 : 2/3 of the x spacing cell counts).
  const BoxMesh box =
      build_box_mesh(build_tensor_mesh(device, test::uniform_options(h, h / 2, h / 1.5)));
  std::vector<Eigen::Triplet<double>> t;
  Eigen::VectorXd b = Eigen::VectorXd::Zero(box.n_nodes);
  for (int v = 0; v < box.n_nodes; ++v)
    if (on_boundary(box.points[v]))
      t.emplace_back(v, v, 1.0);
    else
      b[v] = 3 * M_PI * M_PI * exact(box.points[v]) * box.node_volume[v];
  for (const RegionPart& part : box.parts)
    for (size_t k = 0; k < part.edges.size(); ++k) {
      const auto& e = box.edges[part.edges[k]];
      const double c = part.edge_coupling[k];
      for (int s = 0; s < 2; ++s) {
        const int i = e[s], j = e[1 - s];
        if (on_boundary(box.points[i])) continue;
        t.emplace_back(i, i, c);
        t.emplace_back(i, j, -c);
      }
    }
  Eigen::SparseMatrix<double> A(box.n_nodes, box.n_nodes);
  A.setFromTriplets(t.begin(), t.end());
  Eigen::SparseLU<Eigen::SparseMatrix<double>> lu(A);
  const Eigen::VectorXd psi = lu.solve(b);
  double err = 0;
  for (int v = 0; v < box.n_nodes; ++v)
    err = std::max(err, std::abs(psi[v] - exact(box.points[v])));
  return err;
}

TEST(ManufacturedPoisson, ConvergesAtSecondOrder) {
  const double e1 = max_error(4), e2 = max_error(8), e3 = max_error(16);
  const double order12 = std::log2(e1 / e2), order23 = std::log2(e2 / e3);
  EXPECT_GT(order12, 1.8) << e1 << " " << e2;
  EXPECT_GT(order23, 1.9) << e2 << " " << e3;
  EXPECT_LT(order23, 2.2);
}

}  // namespace
}  // namespace tessera
