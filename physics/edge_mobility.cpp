// SPDX-License-Identifier: GPL-3.0-or-later
#include "physics/detail/edge_mobility.hpp"

#include <cmath>

namespace tessera::detail {

MobilityEvaluator::MobilityEvaluator(const DeviceModel& model)
    : m_(model),
      surface_(model.options.surface_mobility == SurfaceMobility::lombardi &&
               !model.gradient_start.empty()),
      high_field_(model.options.high_field == HighFieldMobility::canali),
      N_(model.mesh.n_nodes),
      S_(static_cast<int>(model.semi_nodes.size())),
      transverse_(model.options.surface_field == SurfaceField::transverse) {}

void MobilityEvaluator::prepare(const std::vector<double>& x) {
  if (!surface_) return;
  e_normal_.assign(S_, 0.0);
  e_sign_.assign(S_, 0.0);
  gradient_.assign(transverse_ ? S_ : 0, Vec3{0, 0, 0});
  for (int s = 0; s < S_; ++s) {
    const double psi_i = x[m_.semi_nodes[s]];
    Vec3 g{0, 0, 0};
    for (int k = m_.gradient_start[s]; k < m_.gradient_start[s + 1]; ++k)
      for (int a = 0; a < 3; ++a)
        g[a] += m_.gradient_coeff[k][a] * (x[m_.gradient_node[k]] - psi_i);
    if (transverse_) {
      gradient_[s] = g;
      continue;
    }
    const Vec3& n = m_.surface_normal[s];
    const double gn = g[0] * n[0] + g[1] * n[1] + g[2] * n[2];
    e_normal_[s] = std::abs(gn);
    e_sign_[s] = gn >= 0 ? 1.0 : -1.0;
  }
}

double MobilityEvaluator::surface_field(const DeviceModel::Edge& e,
                                        std::vector<Sensitivity>& dE) const {
  if (transverse_) return transverse_field(e, dE);
  const int sa = m_.semi_index[e.a], sb = m_.semi_index[e.b];
  // E = mean of the two nodes' |∇ψ·n̂|.
  for (int s : {sa, sb}) {
    const Vec3& n = m_.surface_normal[s];
    const double w = 0.5 * e_sign_[s];
    add_stencil(s, {w * n[0], w * n[1], w * n[2]}, dE);
  }
  return 0.5 * (e_normal_[sa] + e_normal_[sb]);
}

/// |G - (G·t)t| with G the mean of the end nodes' gradients and t the
/// edge's direction.
double MobilityEvaluator::transverse_field(const DeviceModel::Edge& e,
                                           std::vector<Sensitivity>& dE) const {
  const int sa = m_.semi_index[e.a], sb = m_.semi_index[e.b];
  const Vec3 &pa = m_.mesh.points[e.a], &pb = m_.mesh.points[e.b];
  Vec3 t{pb[0] - pa[0], pb[1] - pa[1], pb[2] - pa[2]}, g{}, across{};
  const double len = std::sqrt(t[0] * t[0] + t[1] * t[1] + t[2] * t[2]);
  for (int a = 0; a < 3; ++a) {
    t[a] /= len;
    g[a] = 0.5 * (gradient_[sa][a] + gradient_[sb][a]);
  }
  const double along = g[0] * t[0] + g[1] * t[1] + g[2] * t[2];
  for (int a = 0; a < 3; ++a) across[a] = g[a] - along * t[a];
  const double E = std::sqrt(across[0] * across[0] + across[1] * across[1] + across[2] * across[2]);
  if (E == 0) return 0;
  // dE/dG = across / E (the projection is symmetric); G is linear in ψ.
  const Vec3 w{0.5 * across[0] / E, 0.5 * across[1] / E, 0.5 * across[2] / E};
  for (int s : {sa, sb}) add_stencil(s, w, dE);
  return E;
}

void MobilityEvaluator::add_stencil(int s, const Vec3& w, std::vector<Sensitivity>& dE) const {
  double self = 0;
  for (int k = m_.gradient_start[s]; k < m_.gradient_start[s + 1]; ++k) {
    const Vec3& cf = m_.gradient_coeff[k];
    const double d = cf[0] * w[0] + cf[1] * w[1] + cf[2] * w[2];
    dE.push_back({m_.gradient_node[k], d});
    self -= d;
  }
  dE.push_back({m_.semi_nodes[s], self});
}

void MobilityEvaluator::edge(const std::vector<double>& x, size_t index, bool electrons,
                             CarrierMobility& out) const {
  const DeviceModel::Edge& e = m_.semi_edges[index];
  out.mu = electrons ? e.mu_n : e.mu_p;
  out.d.clear();
  if (surface_) add_surface(e, electrons, out);
  if (high_field_) add_high_field(x, e, electrons, out);
}

void MobilityEvaluator::add_surface(const DeviceModel::Edge& e, bool electrons,
                                    CarrierMobility& out) const {
  const LombardiParams& L = electrons ? e.material->electrons.lombardi : e.material->holes.lombardi;
  std::vector<Sensitivity> dE;
  const double E = surface_field(e, dE);
  // 1/mu_ac = E / (B + c E^(2/3)), 1/mu_sr = E^2 / delta: both smooth at E = 0.
  const double c = L.C * std::pow(std::max(e.total_doping, 1.0), L.lambda) / m_.temperature;
  const double e23 = std::cbrt(E * E);
  const double den = L.B + c * e23;
  const double inv_ac = E / den, inv_sr = E * E / L.delta;
  const double dinv_ac = (L.B + c * e23 / 3.0) / (den * den), dinv_sr = 2 * E / L.delta;
  const double inv = 1.0 / out.mu + inv_ac + inv_sr;
  const double mu = 1.0 / inv;
  const double dmu_dE = -mu * mu * (dinv_ac + dinv_sr);
  out.mu = mu;
  for (const Sensitivity& d : dE) out.d.push_back({d.unknown, dmu_dE * d.d});
}

void MobilityEvaluator::add_high_field(const std::vector<double>& x, const DeviceModel::Edge& e,
                                       bool electrons, CarrierMobility& out) const {
  const CanaliParams& C = electrons ? e.material->electrons.canali : e.material->holes.canali;
  const int sa = m_.semi_index[e.a], sb = m_.semi_index[e.b];
  // Driving force F (V/cm) along the edge and its derivatives.
  double diff = x[e.b] - x[e.a];
  std::vector<Sensitivity> dF{{e.a, -1.0}, {e.b, 1.0}};
  if (m_.options.driving_force == DrivingForce::quasi_fermi) {
    // φn = ψ - Vt ln(n/ni), φp = ψ + Vt ln(p/ni).
    const int ia = electrons ? n_of(sa) : p_of(sa), ib = electrons ? n_of(sb) : p_of(sb);
    const double sign = electrons ? -1.0 : 1.0;
    diff += sign * m_.Vt * std::log((x[ib] / m_.ni[e.b]) / (x[ia] / m_.ni[e.a]));
    dF.push_back({ib, sign * m_.Vt / x[ib]});
    dF.push_back({ia, -sign * m_.Vt / x[ia]});
  }
  const double dir = diff >= 0 ? 1.0 : -1.0;
  const double F = std::abs(diff) / e.length;
  const double mu_low = out.mu;
  const double s = mu_low * F / C.vsat;
  const double sb_ = std::pow(s, C.beta);
  const double factor = std::pow(1.0 + sb_, -1.0 / C.beta);
  const double dmu_dlow = factor / (1.0 + sb_);
  const double dmu_dF = s > 0 ? -mu_low * dmu_dlow * (sb_ / s) * mu_low / C.vsat : 0.0;
  out.mu = mu_low * factor;
  for (Sensitivity& t : out.d) t.d *= dmu_dlow;
  for (const Sensitivity& t : dF) out.d.push_back({t.unknown, dmu_dF * dir * t.d / e.length});
}

}  // namespace tessera::detail
