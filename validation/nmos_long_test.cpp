// SPDX-License-Identifier: GPL-3.0-or-later
// decks/nmos_long.toml against the Pao–Sah double integral computed from
// the same constants, L and W: Id–Vg at Vd = 50 mV within 3% from deep
// subthreshold to strong inversion, subthreshold swing within 1 mV/dec,
// and the threshold voltage (same extraction rule on both) within 10 mV
// for body biases of 0, -1 and -2 V.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <map>

#include "solver/extract.hpp"
#include "validation/common.hpp"
#include "validation/theory/pao_sah.hpp"

namespace tessera {
namespace {

/// Channel current: (I_drain - I_source)/2. The reverse-biased junctions'
/// leakage to the body, which the Pao–Sah integral leaves out, flows in at
/// the drain and at the source alike and cancels in the difference.
struct Curve {
  std::vector<double> vg, id_sim, id_theory, leakage;
};

class LongChannel : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    run_ = new validation::Prepared(validation::deck("nmos_long.toml", {"output.fields=false"}));
    ASSERT_TRUE(run_->converged);
    const auto& P = run_->deck.device.parameters;
    const theory::MosParams mos =
        validation::mos_params(*run_, "silicon", P.at("tox"), P.at("Na"), 0);
    const theory::MosfetGeometry geometry{
        run_->deck.device.materials.at("Si").electrons.mu_constant, P.at("W") * 1e-4,
        P.at("Lch") * 1e-4};
    DeviceModel& m = run_->model;
    const int gate = m.contact_index("gate"), drain = m.contact_index("drain"),
              source = m.contact_index("source"), body = m.contact_index("body");
    std::vector<double> state = run_->equilibrium;
    const auto system = make_drift_diffusion(m);
    result_ = run_sweep(
        m, run_->deck.sweeps.at(0), state, run_->deck.solver,
        [&](const BiasPoint& p, const std::vector<double>& x) {
          const double vb = p.voltages[body];
          const double vg = p.voltages[gate], vd = p.voltages[drain];
          Curve& c = curves_[vb];
          c.vg.push_back(vg);
          c.id_sim.push_back(0.5 * (p.currents[drain] - p.currents[source]));
          c.leakage.push_back(std::abs(p.currents[body]));
          c.id_theory.push_back(theory::pao_sah_drain_current(mos, geometry, vg, vd, vb));
          double sum = 0, largest = 0;
          for (double i : p.currents) {
            sum += i;
            largest = std::max(largest, std::abs(i));
          }
          // Relative to the largest current, or to the rounding floor
          // of the cancelling contact fluxes when that is larger.
          const double floor = system->terminal_currents(x).rounding_floor;
          imbalance_ = std::max(imbalance_, std::abs(sum) / std::max(1e-6 * largest, floor));
        });
  }
  // The checks, run from one test: ctest runs each test case in its own
  // process, and the sweep behind them takes minutes.
  static void drain_current_within_three_percent();
  static void swing_within_one_millivolt_per_decade();
  static void threshold_within_ten_millivolts();
  static void currents_conserve_charge();
  static validation::Prepared* run_;
  static SweepResult result_;
  static std::map<double, Curve> curves_;
  static double imbalance_;
};
validation::Prepared* LongChannel::run_;
SweepResult LongChannel::result_;
std::map<double, Curve> LongChannel::curves_;
double LongChannel::imbalance_ = 0;

void LongChannel::drain_current_within_three_percent() {
  ASSERT_TRUE(result_.completed);
  ASSERT_EQ(curves_.size(), 3u);
  for (const auto& [vb, c] : curves_) {
    std::printf("Vsub = %+.1f V:   Vg      Id (A)        Pao-Sah (A)   ratio\n", vb);
    for (size_t k = 0; k < c.vg.size(); ++k) {
      // Deep subthreshold down to where the channel current is 100 times
      // the junction leakage (which also sets the rounding of the
      // difference), or 1e-17 A.
      const bool compared = c.id_theory[k] > std::max(1e-17, 100 * c.leakage[k]);
      std::printf("               %5.2f  %.5e  %.5e  %.4f%s\n", c.vg[k], c.id_sim[k],
                  c.id_theory[k], c.id_sim[k] / c.id_theory[k],
                  compared ? "" : "  (below the junction leakage: not compared)");
      if (compared) {
        EXPECT_NEAR(c.id_sim[k] / c.id_theory[k], 1.0, 0.03) << "Vsub " << vb << " Vg " << c.vg[k];
      }
    }
  }
}

void LongChannel::swing_within_one_millivolt_per_decade() {
  for (const auto& [vb, c] : curves_) {
    // The same rule on both curves: the steepest pair of samples with
    // currents between 1e-15 A and 1e-9 A.
    const auto s_sim = subthreshold_swing_window(c.vg, c.id_sim, 1e-15, 1e-9);
    const auto s_theory = subthreshold_swing_window(c.vg, c.id_theory, 1e-15, 1e-9);
    ASSERT_TRUE(s_sim && s_theory) << vb;
    std::printf("Vsub = %+.1f V: swing %.2f mV/dec (Pao-Sah %.2f)\n", vb, *s_sim, *s_theory);
    EXPECT_NEAR(*s_sim, *s_theory, 1.0) << vb;
  }
}

void LongChannel::threshold_within_ten_millivolts() {
  const double vd = run_->deck.device.parameters.at("Vd");
  for (const auto& [vb, c] : curves_) {
    const auto vt_sim = threshold_max_gm(c.vg, c.id_sim, vd);
    const auto vt_theory = threshold_max_gm(c.vg, c.id_theory, vd);
    ASSERT_TRUE(vt_sim && vt_theory) << vb;
    std::printf("Vsub = %+.1f V: Vth (max gm) %.4f V (Pao-Sah %.4f)\n", vb, *vt_sim, *vt_theory);
    EXPECT_NEAR(*vt_sim, *vt_theory, 0.010) << vb;
  }
}

// Σ I = 0 within 1e-6 of the largest current at every point, or within
// the rounding floor of the contact fluxes (64 eps times the sum of their
// magnitudes), which sets the limit in deep subthreshold.
void LongChannel::currents_conserve_charge() {
  std::printf("largest |sum I| / max(1e-6 max|I|, rounding floor): %.2e\n", imbalance_);
  EXPECT_LE(imbalance_, 1.0);
}

TEST_F(LongChannel, MatchesPaoSahAtThreeBodyBiases) {
  {
    SCOPED_TRACE("drain current within 3% of Pao-Sah");
    drain_current_within_three_percent();
  }
  {
    SCOPED_TRACE("subthreshold swing within 1 mV/dec");
    swing_within_one_millivolt_per_decade();
  }
  {
    SCOPED_TRACE("threshold within 10 mV");
    threshold_within_ten_millivolts();
  }
  {
    SCOPED_TRACE("terminal currents conserve charge");
    currents_conserve_charge();
  }
}

}  // namespace
}  // namespace tessera
