// SPDX-License-Identifier: GPL-3.0-or-later
// The short 3D nMOS (decks/nmos_idvg.toml, decks/nmos_idvd.toml): every
// point of the Id–Vg and Id–Vd families converges, the terminal currents
// sum to zero within 1e-6 of the largest (or the rounding floor of the
// contact fluxes), and halving the mesh spacing in the channel in each
// direction (length, width, depth: mcx, mcy or mcz = 2 against mc = 1)
// changes the drain current by less than 2% at every point.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "validation/common.hpp"

namespace tessera {
namespace {

struct Family {
  std::vector<BiasPoint> points;
  double worst_imbalance = 0;  ///< |Σ I| / max(1e-6 max|I|, rounding floor)
  long nodes = 0;
  bool completed = false;
  double seconds = 0;
};

/// `refined` is "" for the deck's own mesh or "mcx", "mcy", "mcz" to
/// halve that direction's spacing in the channel.
Family run_family(const std::string& deck, const std::string& refined) {
  std::vector<std::string> sets{"mc=1", "sweep.0.step=0.25", "output.fields=false"};
  if (!refined.empty()) sets.push_back(refined + "=2");
  validation::Prepared run(validation::deck(deck, sets));
  Family f;
  f.nodes = run.box.n_nodes;
  if (!run.converged) return f;
  const auto system = make_drift_diffusion(run.model);
  std::vector<double> state = run.equilibrium;
  const SweepResult r =
      run_sweep(run.model, run.deck.sweeps.at(0), state, run.deck.solver,
                [&](const BiasPoint& p, const std::vector<double>& x) {
                  double sum = 0, largest = 0;
                  for (double i : p.currents) {
                    sum += i;
                    largest = std::max(largest, std::abs(i));
                  }
                  const double floor = system->terminal_currents(x).rounding_floor;
                  f.worst_imbalance =
                      std::max(f.worst_imbalance, std::abs(sum) / std::max(1e-6 * largest, floor));
                });
  f.points = r.points;
  f.completed = r.completed;
  f.seconds = r.seconds;
  return f;
}

void compare(const std::string& deck, const std::string& refined, const Family& coarse,
             const Family& fine) {
  ASSERT_TRUE(fine.completed) << deck << " " << refined;
  ASSERT_EQ(coarse.points.size(), fine.points.size());
  const int drain = 1;  // contacts in deck order: source, drain, gate, body
  double worst = 0;
  long newton = 0;
  std::printf("%s, %s = 2: %ld nodes (mc = 1) vs %ld nodes\n", deck.c_str(), refined.c_str(),
              coarse.nodes, fine.nodes);
  for (size_t k = 0; k < fine.points.size(); ++k) {
    const BiasPoint &a = coarse.points[k], &b = fine.points[k];
    const double change = b.currents[drain] / a.currents[drain] - 1;
    newton += b.newton_iterations;
    std::printf("  Vg %.2f Vd %.2f: Id %.5e A -> %.5e A (%+.2f%%), %d Newton\n", b.voltages[2],
                b.voltages[1], a.currents[drain], b.currents[drain], 100 * change,
                b.newton_iterations);
    // At Vd = 0 the drain current is zero and what is left is rounding
    // (1e-19 A): no ratio to compare.
    if (b.voltages[1] == 0) continue;
    worst = std::max(worst, std::abs(change));
    EXPECT_LT(std::abs(change), 0.02)
        << refined << " Vg " << b.voltages[2] << " Vd " << b.voltages[1];
  }
  std::printf("  worst change %.2f%%; refined mesh: %zu points, %.2f Newton/point, %.2f s/point\n",
              100 * worst, fine.points.size(), double(newton) / fine.points.size(),
              fine.seconds / fine.points.size());
  EXPECT_LE(fine.worst_imbalance, 1.0);
}

void check_family(const std::string& deck) {
  validation::petsc();
  const Family coarse = run_family(deck, "");
  ASSERT_TRUE(coarse.completed) << deck;
  EXPECT_LE(coarse.worst_imbalance, 1.0);
  for (const char* refined : {"mcx", "mcy", "mcz"})
    compare(deck, refined, coarse, run_family(deck, refined));
}

TEST(ShortNmos, IdVgConvergesConservesAndIsMeshConverged) {
  check_family("nmos_idvg.toml");
}

TEST(ShortNmos, IdVdConvergesConservesAndIsMeshConverged) {
  check_family("nmos_idvd.toml");
}

}  // namespace
}  // namespace tessera
