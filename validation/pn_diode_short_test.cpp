// SPDX-License-Identifier: GPL-3.0-or-later
// The short 1e18 / 1e18 diode of decks/pn_diode_short.toml at low forward
// bias, on four meshes: terminal currents by current integration
// (docs/design.md, "Terminal currents") against the textbook carrier
// balance (the minority currents at both contacts plus the recombination
// between), and anode against cathode down to the smallest currents.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "validation/common.hpp"

namespace tessera {
namespace {

using validation::petsc;

/// Electrons counted at the anode's nodes only (they are its minority
/// carriers), holes at the cathode's: what a device textbook sums.
CurrentBasins carrier_balance_basins(const DeviceModel& m, int anode, int cathode) {
  CurrentBasins b{std::vector<int>(m.semi_nodes.size(), cathode),
                  std::vector<int>(m.semi_nodes.size(), anode)};
  for (int v : m.contact_nodes[anode]) b.electrons[m.semi_index[v]] = anode;
  for (int v : m.contact_nodes[cathode]) b.holes[m.semi_index[v]] = cathode;
  return b;
}

struct LowBias {
  double spacing_um = 0;
  double anode = 0, cathode = 0;  ///< terminal currents at 0.1 V, A
  double carrier_balance = 0;     ///< anode current by the carrier balance, A
  double at_contacts = 0;         ///< anode current from the contact nodes' balance, A
  double at_contacts_cathode = 0;
  std::vector<BiasPoint> points;
};

LowBias run_on_mesh(double spacing_um) {
  petsc();
  validation::Prepared run(validation::deck(
      "pn_diode_short.toml", {"h=" + std::to_string(spacing_um), "sweep.forward.stop=0.5"}));
  EXPECT_TRUE(run.converged);
  const int anode = run.model.contact_index("anode"), cathode = run.model.contact_index("cathode");
  LowBias out;
  out.spacing_um = spacing_um;
  std::vector<double> state = run.equilibrium;
  const SweepResult result = run_sweep(
      run.model, run.deck.sweeps.at(0), state, run.deck.solver,
      [&](const BiasPoint& p, const std::vector<double>& x) {
        out.points.push_back(p);
        if (std::abs(p.voltages[anode] - 0.1) > 1e-9) return;
        out.anode = p.currents[anode];
        out.cathode = p.currents[cathode];
        const CurrentBasins balance = carrier_balance_basins(run.model, anode, cathode);
        out.carrier_balance = basin_currents(run.model, x, balance).amperes[anode];
        const auto contacts = basin_currents(run.model, x, contact_node_basins(run.model));
        out.at_contacts = contacts.amperes[anode];
        out.at_contacts_cathode = contacts.amperes[cathode];
      });
  EXPECT_TRUE(result.completed);
  return out;
}

class ShortDiode : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    // 0.25-2 nm along a 0.1 µm bar whose depletion region is about 50 nm
    // wide; 1.3 nm does not divide the bar, so its cells are uneven.
    for (double h : {0.00025, 0.0005, 0.001, 0.0013, 0.002}) runs_.push_back(run_on_mesh(h));
    std::printf(
        " h (nm)   I(anode) at 0.1 V   carrier balance   -I(cathode)/I(anode)-1   at the "
        "contacts: anode, cathode\n");
    for (const LowBias& r : runs_)
      std::printf("%6.2f   %.9e     %.9e   %+.2e               %.6e %.6e\n", r.spacing_um * 1e3,
                  r.anode, r.carrier_balance, -r.cathode / r.anode - 1, r.at_contacts,
                  r.at_contacts_cathode);
  }
  static std::vector<LowBias> runs_;
};

std::vector<LowBias> ShortDiode::runs_;

// The two sums differ only in which edges they read, so for one converged
// state they agree to the tolerance the currents converge to (1e-7
// relative; measured 1e-9 to 8e-8). The goal was 0.5%; the contact nodes'
// own balance is 2-10% off it at the same state.
TEST_F(ShortDiode, CurrentAtPointOneVoltIsTheCarrierBalanceOnEveryMesh) {
  for (const LowBias& r : runs_) {
    ASSERT_GT(r.carrier_balance, 0) << r.spacing_um;
    EXPECT_NEAR(r.anode / r.carrier_balance, 1.0, 1e-6) << "h = " << r.spacing_um << " um";
  }
}

// Every flux term enters one contact with one sign and the other with the
// other, so the two currents cancel to rounding at every bias point whose
// current is not itself rounding (1e-12 of the sweep's largest).
TEST_F(ShortDiode, AnodeAndCathodeAgreeToOnePartPerMillionAtEveryPoint) {
  for (const LowBias& r : runs_) {
    double largest = 0;
    for (const BiasPoint& p : r.points) largest = std::max(largest, std::abs(p.currents[0]));
    int checked = 0;
    for (const BiasPoint& p : r.points) {
      const double ia = p.currents[0], ic = p.currents[1];
      if (std::max(std::abs(ia), std::abs(ic)) < 1e-12 * largest) continue;
      ++checked;
      EXPECT_LE(std::abs(ia + ic), 1e-6 * std::max(std::abs(ia), std::abs(ic)))
          << "h = " << r.spacing_um << " um, V = " << p.voltages[0] << ": " << ia << " " << ic;
    }
    EXPECT_GE(checked, 10) << "h = " << r.spacing_um << " um";
  }
}

// Meshes of 1 nm and finer resolve the depletion region with 50 points or
// more, so their currents at 0.1 V differ by their discretization error
// alone: measured 0.17% between 0.25 and 1 nm (2 nm is 7.7% high, the
// uneven 1.3 nm mesh 1.8% low). The contact nodes' balance moved by 15%.
TEST_F(ShortDiode, CurrentAtPointOneVoltIsTheSameOnEveryFineMesh) {
  const double finest = runs_.front().anode;
  for (const LowBias& r : runs_) {
    if (r.spacing_um <= 0.001 + 1e-12) {
      EXPECT_NEAR(r.anode / finest, 1.0, 5e-3) << "h = " << r.spacing_um << " um";
    }
  }
}

}  // namespace
}  // namespace tessera
