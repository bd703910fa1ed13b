// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Long-channel MOSFET drain current references on the exact electrostatics
// of mos_theory.hpp: the Pao–Sah double integral (valid from deep
// subthreshold to strong inversion, drift and diffusion, no charge-sheet
// approximation) and the Brews charge-sheet model as a cross-check.
//
// Units: cm, cm^-3, V, A; mobility in cm^2/(V s).
//
// Biases are relative to the source: vgs, vds, and vbs for the body. The
// channel voltage relative to the body, V, then runs from Vs - Vb = -vbs at
// the source to Vd - Vb = vds - vbs at the drain, and the gate-to-body
// voltage is vgb = vgs - vbs. Id > 0 flows into the drain (vds > 0).
//
// Pao–Sah, with the electron sheet density in excess of the bulk
//     N(ψs, V) = ∫_0^{ψs} (n(ψ, V) - n(0, V)) / F(ψ, V) dψ            [cm^-2]
//     n(ψ, V) = n0 exp((ψ - V)/Vt),
//     Id = μ (W/L) q ∫_{-vbs}^{vds - vbs} N(ψs(vgb, V), V) dV,
// where ψs(vgb, V) solves the gate equation at each V. Why the excess over
// the bulk: n(0, V)/F diverges like 1/ψ at the bulk — the neutral bulk's own
// electrons, over an unbounded depth, which are not channel charge —
// whereas (n - n(0))/F tends to a finite limit, so the integral needs no
// arbitrary lower cut-off. The two differ by ~n0 L_D ln(ψs/ψ_cut) (below
// 1 cm^-2 for NA = 1e17), far below any channel charge of interest.
// Both integrals use adaptive Gauss–Legendre quadrature (inner relative
// tolerance 1e-10, outer 1e-8), so Id is accurate to better than 1e-6.
#include "validation/theory/mos_theory.hpp"

namespace tessera::theory {

/// Channel geometry and (constant) mobility.
struct MosfetGeometry {
  double mu = 0;  ///< electron mobility, cm^2/(V s)
  double W = 0;   ///< channel width, cm
  double L = 0;   ///< channel length, cm
};

/// N(ψs, V) above: electrons per area in excess of the bulk, cm^-2. Negative
/// (a deficit) for ψs < 0.
double inversion_sheet_density(const MosParams& p, double psi_s, double V = 0);

/// Pao–Sah drain current, A (formula above).
double pao_sah_drain_current(const MosParams& p, const MosfetGeometry& g, double vgs, double vds,
                             double vbs = 0);

/// Brews' charge-sheet drain current, A — drift plus diffusion of a sheet of
/// electrons at the surface, with ψs at each end from the exact gate
/// equation (ψs0 at V = -vbs, ψsL at V = vds - vbs):
///     Qn(ψs) = Cox (vgb - Vfb - ψs) - sqrt(2 q eps_si NA (ψs - Vt))
///     Id = μ (W/L) [ ∫_{ψs0}^{ψsL} Qn dψs + Vt (Qn(ψs0) - Qn(ψsL)) ]
/// integrated in closed form. Accurate in inversion; in depletion Qn is a
/// difference of nearly equal charges, so use Pao–Sah there.
double charge_sheet_drain_current(const MosParams& p, const MosfetGeometry& g, double vgs,
                                  double vds, double vbs = 0);

}  // namespace tessera::theory
