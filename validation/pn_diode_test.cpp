// SPDX-License-Identifier: GPL-3.0-or-later
// The abrupt pn diode of decks/pn_diode.toml against theory: built-in
// voltage, depletion widths, the Shockley law and its ideality factor in
// the window where space-charge recombination and high injection are both
// negligible, and charge conservation of the terminal currents.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "validation/common.hpp"

namespace tessera {
namespace {

using validation::petsc;

struct DiodePoint {
  double V, I_anode, I_cathode;
  double scr_recombination_current;  ///< q ∫_depletion R dV, A
  double injection_level;            ///< minority / majority at the p-side depletion edge
  int newton;
};

/// Nodes on the bar's y = z = 0 edge, sorted by x: the 1D profile.
std::vector<int> axis_nodes(const BoxMesh& box) {
  std::vector<int> nodes;
  for (int v = 0; v < box.n_nodes; ++v)
    if (std::abs(box.points[v][1]) < 1e-12 && std::abs(box.points[v][2]) < 1e-12)
      nodes.push_back(v);
  std::sort(nodes.begin(), nodes.end(),
            [&](int a, int b) { return box.points[a][0] < box.points[b][0]; });
  return nodes;
}

/// Where f crosses `level` along the profile, by linear interpolation,
/// searching from index `from` in direction `dir`.
double crossing(const BoxMesh& box, const std::vector<int>& nodes, const std::vector<double>& f,
                double level) {
  for (size_t k = 0; k + 1 < nodes.size(); ++k) {
    const double a = f[nodes[k]] - level, b = f[nodes[k + 1]] - level;
    if (a == 0) return box.points[nodes[k]][0];
    if (a * b < 0) {
      const double xa = box.points[nodes[k]][0], xb = box.points[nodes[k + 1]][0];
      return xa + (xb - xa) * a / (a - b);
    }
  }
  return NAN;
}

struct Theory {
  double Vt, ni, Na, Nd, eps, Dn, Dp, tau_n, tau_p, xj, L, area_cm2;
  double vbi() const { return Vt * std::log(Na * Nd / (ni * ni)); }
  /// Depletion approximation, µm.
  double width(double V) const {
    const double q = constants::q;
    return std::sqrt(2 * eps * (vbi() - V) / q * (1 / Na + 1 / Nd)) * 1e4;
  }
  double xp(double V) const { return width(V) * Nd / (Na + Nd); }
  double xn(double V) const { return width(V) * Na / (Na + Nd); }
  /// Shockley with finite quasi-neutral widths: coth covers long and short.
  double current(double V) const {
    const double Ln = std::sqrt(Dn * tau_n), Lp = std::sqrt(Dp * tau_p);
    const double Wp = (xj - xp(V)) * 1e-4, Wn = (L - xj - xn(V)) * 1e-4;
    const double jn = constants::q * ni * ni / Na * Dn / Ln / std::tanh(Wp / Ln);
    const double jp = constants::q * ni * ni / Nd * Dp / Lp / std::tanh(Wn / Lp);
    return area_cm2 * (jn + jp) * std::expm1(V / Vt);
  }
};

class PnDiode : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    petsc();
    deck_ = new Deck(load_deck(std::string(TESSERA_SOURCE_DIR) + "/decks/pn_diode.toml",
                               {"sweep.forward.step=0.025"}));
    mesh_ = new Mesh(build_tensor_mesh(deck_->device, deck_->mesh));
    box_ = new BoxMesh(build_box_mesh(*mesh_));
    model_ = new DeviceModel(deck_->device, *box_, deck_->physics);
    ASSERT_TRUE(solve_equilibrium(*model_, equilibrium_, deck_->solver));
    const Material& si = deck_->device.materials.at("Si");
    const auto& P = deck_->device.parameters;
    theory_ = {model_->Vt,
               intrinsic_density(si, deck_->device.temperature),
               P.at("Na"),
               P.at("Nd"),
               constants::eps0 * si.permittivity,
               model_->Vt * mobility(deck_->physics.mobility, si.electrons, P.at("Na")),
               model_->Vt * mobility(deck_->physics.mobility, si.holes, P.at("Nd")),
               si.electrons.tau_srh,
               si.holes.tau_srh,
               P.at("xj"),
               P.at("L"),
               P.at("A") * P.at("A") * 1e-8};
    std::vector<double> state = equilibrium_;
    const auto nodes = axis_nodes(*box_);
    result_ = run_sweep(*model_, deck_->sweeps.at(0), state, deck_->solver,
                        [&](const BiasPoint& p, const std::vector<double>& x) {
                          points_.push_back(analyse(p, x, nodes));
                        });
  }

  static DiodePoint analyse(const BiasPoint& p, const std::vector<double>& x,
                            const std::vector<int>& nodes) {
    const FieldView f = split_state(*model_, x);
    const double V = p.voltages[0];
    const double x_lo = theory_.xj - theory_.xp(V), x_hi = theory_.xj + theory_.xn(V);
    double scr = 0;
    for (size_t s = 0; s < model_->semi_nodes.size(); ++s) {
      const int v = model_->semi_nodes[s];
      const double xv = box_->points[v][0];
      if (xv < x_lo || xv > x_hi) continue;
      const double n = f.n[v], pp = f.p[v], ni = model_->ni[v];
      const double r = (n * pp - ni * ni) / (model_->semi_tau_p[s] * (n + model_->semi_n1[s]) +
                                             model_->semi_tau_n[s] * (pp + model_->semi_p1[s]));
      scr += constants::q * r * model_->semi_volume_cm3[s];
    }
    // Electron density at the p-side depletion edge, relative to Na.
    double injection = 0;
    for (size_t k = 0; k + 1 < nodes.size(); ++k)
      if (box_->points[nodes[k + 1]][0] >= x_lo) {
        injection = f.n[nodes[k + 1]] / theory_.Na;
        break;
      }
    return {V, p.currents[0], p.currents[1], scr, injection, p.newton_iterations};
  }

  static Deck* deck_;
  static Mesh* mesh_;
  static BoxMesh* box_;
  static DeviceModel* model_;
  static std::vector<double> equilibrium_;
  static Theory theory_;
  static SweepResult result_;
  static std::vector<DiodePoint> points_;
};

Deck* PnDiode::deck_;
Mesh* PnDiode::mesh_;
BoxMesh* PnDiode::box_;
DeviceModel* PnDiode::model_;
std::vector<double> PnDiode::equilibrium_;
Theory PnDiode::theory_;
SweepResult PnDiode::result_;
std::vector<DiodePoint> PnDiode::points_;

// ψ in the middle of each quasi-neutral region differs by the built-in voltage.
TEST_F(PnDiode, BuiltInVoltageWithinOneMillivolt) {
  const auto nodes = axis_nodes(*box_);
  auto psi_at = [&](double x) {
    int best = nodes[0];
    for (int v : nodes)
      if (std::abs(box_->points[v][0] - x) < std::abs(box_->points[best][0] - x)) best = v;
    return equilibrium_[best];
  };
  const double vbi = psi_at(0.75 * theory_.L) - psi_at(0.25 * theory_.L);
  std::printf("built-in voltage: simulated %.6f V, theory %.6f V\n", vbi, theory_.vbi());
  EXPECT_NEAR(vbi, theory_.vbi(), 1e-3);
}

// Depletion edges where the space charge falls to half the doping.
TEST_F(PnDiode, DepletionWidthWithinTenPercent) {
  const auto nodes = axis_nodes(*box_);
  const FieldView f = split_state(*model_, equilibrium_);
  std::vector<double> holes(f.p), electrons(f.n);
  const double x_p = theory_.xj - crossing(*box_, nodes, holes, 0.5 * theory_.Na);
  const double x_n = crossing(*box_, nodes, electrons, 0.5 * theory_.Nd) - theory_.xj;
  std::printf("depletion at 0 V: x_p %.4f um (theory %.4f), x_n %.4f um (theory %.4f)\n", x_p,
              theory_.xp(0), x_n, theory_.xn(0));
  EXPECT_NEAR(x_p / theory_.xp(0), 1.0, 0.10);
  EXPECT_NEAR(x_n / theory_.xn(0), 1.0, 0.10);
}

TEST_F(PnDiode, ShockleyLawAndIdealityInTheCleanWindow) {
  ASSERT_TRUE(result_.completed);
  // The window: space-charge recombination and high injection each below 1%.
  std::vector<const DiodePoint*> window;
  std::printf("   V      I_sim (A)      I_theory (A)   ratio    SCR/I     n_p/Na   Newton\n");
  for (const DiodePoint& p : points_) {
    const double theory = theory_.current(p.V);
    const double scr = p.V > 0 ? p.scr_recombination_current / p.I_anode : 1.0;
    std::printf("%6.3f  %.6e  %.6e  %.5f  %.2e  %.2e  %d\n", p.V, p.I_anode, theory,
                p.V > 0 ? p.I_anode / theory : 0.0, scr, p.injection_level, p.newton);
    if (p.V > 0 && scr < 0.01 && p.injection_level < 0.01) window.push_back(&p);
  }
  ASSERT_GE(window.size(), 2u);
  const double width = window.back()->V - window.front()->V;
  std::printf("clean window: %.3f V to %.3f V\n", window.front()->V, window.back()->V);
  EXPECT_GE(width, 0.1 - 1e-9);
  for (const DiodePoint* p : window) EXPECT_NEAR(p->I_anode / theory_.current(p->V), 1.0, 0.02);
  for (size_t k = 0; k + 1 < window.size(); ++k) {
    const double n = (window[k + 1]->V - window[k]->V) /
                     (theory_.Vt * std::log(window[k + 1]->I_anode / window[k]->I_anode));
    EXPECT_NEAR(n, 1.0, 0.01) << "between " << window[k]->V << " and " << window[k + 1]->V;
  }
}

// Σ I = 0 within 1e-6 of the largest current at every point whose current
// is not itself rounding (1e-12 of the sweep's largest): the currents are
// summed over carrier basins that cover the bar (docs/design.md, "Terminal
// currents"), so every flux enters both with opposite signs.
TEST_F(PnDiode, TerminalCurrentsConserveCharge) {
  double sweep_largest = 0;
  for (const DiodePoint& p : points_) sweep_largest = std::max(sweep_largest, std::abs(p.I_anode));
  int checked = 0;
  for (const DiodePoint& p : points_) {
    const double largest = std::max(std::abs(p.I_anode), std::abs(p.I_cathode));
    if (largest < 1e-12 * sweep_largest) continue;
    ++checked;
    EXPECT_LE(std::abs(p.I_anode + p.I_cathode), 1e-6 * largest) << p.V;
  }
  EXPECT_GE(checked, 20);
}

}  // namespace
}  // namespace tessera
