// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Edge mobilities with their derivatives: the bulk low-field value, surface
// degradation by the field normal to the nearest interface (Lombardi,
// Matthiessen's rule), then high-field saturation (Canali) driven by the
// field along the edge or by the quasi-Fermi-potential gradient.
#include <vector>

#include "physics/physics.hpp"

namespace tessera::detail {

struct Sensitivity {
  int unknown;
  double d;  ///< dμ/du
};

struct CarrierMobility {
  double mu = 0;
  std::vector<Sensitivity> d;  ///< empty when μ does not depend on the state
};

class MobilityEvaluator {
 public:
  explicit MobilityEvaluator(const DeviceModel& model);
  /// True if any model makes μ depend on the state.
  bool state_dependent() const { return surface_ || high_field_; }
  /// Normal field per semiconductor slot at state x; call before edge().
  void prepare(const std::vector<double>& x);
  void edge(const std::vector<double>& x, size_t edge, bool electrons, CarrierMobility& out) const;

 private:
  void add_surface(const DeviceModel::Edge& e, bool electrons, CarrierMobility& out) const;
  /// E⊥ of an edge (V/cm), and dE⊥/dψ through the end nodes' stencils
  /// (unscaled sensitivities, to be multiplied by dμ/dE⊥).
  double surface_field(const DeviceModel::Edge& e, std::vector<Sensitivity>& dE) const;
  double transverse_field(const DeviceModel::Edge& e, std::vector<Sensitivity>& dE) const;
  /// Adds d(w·∇ψ)/dψ at slot s's gradient stencil to dE.
  void add_stencil(int s, const Vec3& w, std::vector<Sensitivity>& dE) const;
  void add_high_field(const std::vector<double>& x, const DeviceModel::Edge& e, bool electrons,
                      CarrierMobility& out) const;
  int n_of(int slot) const { return N_ + slot; }
  int p_of(int slot) const { return N_ + S_ + slot; }

  const DeviceModel& m_;
  bool surface_, high_field_;
  int N_, S_;
  std::vector<double> e_normal_;  ///< |E·n̂| per slot, V/cm
  std::vector<double> e_sign_;    ///< sign of E·n̂ per slot
  bool transverse_ = false;
  std::vector<Vec3> gradient_;  ///< ∇ψ per slot, V/cm (transverse field only)
};

}  // namespace tessera::detail
