// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Exact one-dimensional electrostatics of a MOS structure on a uniformly
// doped p-type substrate, with Boltzmann statistics — the reference a
// simulated MOS capacitor or long-channel MOSFET is compared with. Every
// constant is an input (MosParams), so a comparison uses exactly the
// constants the simulation used.
//
// Units: lengths in cm, densities in cm^-3, potentials in V, charges in
// C/cm^2, capacitances in F/cm^2, fields in V/cm, permittivities in F/cm.
//
// Potentials. ψ is the band bending: the electrostatic potential relative
// to the neutral bulk, so ψ = 0 deep in the substrate and ψs is its value at
// the oxide interface (ψs > 0: depletion and inversion). In the convention
// ψ_abs = 0 <-> n = ni used by the simulator, ψ_abs = Vb + bulk_potential()
// + ψ with Vb the body contact voltage.
//
// Carriers. V is the electron quasi-Fermi potential relative to the body's
// Fermi level (the channel voltage relative to the body: V = Vc - Vb; V = 0
// for a MOS capacitor in equilibrium), assumed constant through the depth,
// as in Pao–Sah's gradual-channel approximation. Relative to the bulk:
//     p(ψ)    = p0 exp(-ψ/Vt)
//     n(ψ, V) = n0 exp((ψ - V)/Vt)
// with p0, n0 the exact neutral-bulk densities: p0 - n0 = NA, p0 n0 = ni^2,
// i.e. p0 = NA/2 + sqrt(NA^2/4 + ni^2) = ni exp(-bulk_potential()/Vt).
//
// Field. The charge density is taken relative to a neutral bulk at the same
// V, ρ = q (p - p0 - n + n0 e^{-V/Vt}), and Poisson's equation integrated once
// from the bulk (ψ = 0, F = 0) gives, with u = ψ/Vt, v = V/Vt:
//     F(ψ, V)^2 = (2 q Vt / eps_si) [ p0 (e^{-u} + u - 1)
//                                   + n0 e^{-v} (e^{u} - u - 1) ]
//     F has the sign of ψ (the field pointing into the substrate).
// For V = 0 this is the textbook form with NA -> p0 and ni^2/NA^2 -> n0/p0.
// The often-quoted variant with the electron term n0 (e^{-v}(e^u - 1) - u)
// references the bulk to V = 0 instead; the two differ by
// n0 (1 - e^{-v}) u, a relative (ni/NA)^2 ~ 1e-14 effect, but only this form
// keeps F^2 >= 0 and F ∝ ψ near the bulk, which the Pao–Sah integral needs.
//
// Gate. With Cox = eps_ox / tox and the semiconductor charge
// Qs = -eps_si F(ψs, V), the gate-to-body voltage is
//     Vgb(ψs, V) = Vfb + ψs + eps_si F(ψs, V) / Cox,   Vfb = phi_ms - Qf / Cox
// where phi_ms is the gate work-function difference measured so that at
// Vgb = Vfb (and no fixed charge) the bands are flat. In the simulator's
// convention the gate face sits at ψ_abs = Vg - gate_offset, with
// gate_offset = Φm - Φi (the gate's work function minus the semiconductor's
// intrinsic-level one, in V); flat bands need Vg - gate_offset = Vb +
// bulk_potential(), so phi_ms = gate_offset + bulk_potential()
// (work_function_difference below).
namespace tessera::theory {

/// The constants of one MOS structure. Vt is what every formula uses; T is
/// only carried along so a report can print it.
struct MosParams {
  double T = 300;              ///< K (informational)
  double Vt = 0;               ///< thermal voltage k_B T / q, V
  double ni = 0;               ///< intrinsic density, cm^-3
  double eps_si = 0;           ///< semiconductor permittivity, F/cm
  double eps_ox = 0;           ///< oxide permittivity, F/cm
  double tox = 0;              ///< oxide thickness, cm
  double NA = 0;               ///< substrate acceptor density, cm^-3
  double Qf = 0;               ///< fixed oxide charge at the interface, C/cm^2
  double phi_ms = 0;           ///< gate work-function difference, V
  double q = 1.602176634e-19;  ///< elementary charge, C
};

/// Cox = eps_ox / tox, F/cm^2.
double oxide_capacitance(const MosParams& p);

/// Neutral-bulk hole density p0 = NA/2 + sqrt(NA^2/4 + ni^2), cm^-3.
double bulk_hole_density(const MosParams& p);
/// Neutral-bulk electron density n0 = ni^2 / p0, cm^-3.
double bulk_electron_density(const MosParams& p);

/// Absolute potential of the neutral bulk at zero body bias in the
/// ψ = 0 <-> n = ni convention: -Vt asinh(NA / (2 ni)), V.
double bulk_potential(const MosParams& p);

/// phi_ms of a gate whose face the simulator holds at ψ_abs = Vg - gate_offset
/// (gate_offset = Φm - Φi, V): gate_offset + bulk_potential(), V.
double work_function_difference(const MosParams& p, double gate_offset);

/// φF = Vt ln(NA / ni), V (equal to -bulk_potential() to (ni/NA)^2).
double fermi_potential(const MosParams& p);

/// Vfb = phi_ms - Qf / Cox, V.
double flat_band_voltage(const MosParams& p);

/// F(ψ, V) of the header comment, V/cm: the field where the band bending is
/// ψ (at the surface for ψ = ψs), with channel voltage V relative to the body.
double surface_field(const MosParams& p, double psi, double V = 0);

/// Qs = -eps_si F(ψs, V), the semiconductor charge per area, C/cm^2.
double semiconductor_charge(const MosParams& p, double psi_s, double V = 0);

/// Cs = -dQs/dψs = -ρ(ψs) / F(ψs) (from dF^2/dψ = -2ρ/eps_si), F/cm^2;
/// eps_si / L_D at ψs = 0, with L_D the Debye length of p0 + n0 e^{-v}.
double semiconductor_capacitance(const MosParams& p, double psi_s, double V = 0);

/// Vgb(ψs, V) = Vfb + ψs + eps_si F(ψs, V) / Cox, the gate-to-body voltage, V.
double gate_voltage(const MosParams& p, double psi_s, double V = 0);

/// The inverse of gate_voltage: ψs with gate_voltage(ψs, V) = vgb, found by
/// bisection on the bracket between 0 and vgb - Vfb (Vgb is strictly
/// increasing in ψs) down to 1e-13 V.
double surface_potential(const MosParams& p, double vgb, double V = 0);

/// Threshold voltage, gate-to-source: the Vgs at which ψs = 2 φF + Vsb at
/// the source, with the body at vbs relative to the source (V = -vbs there):
///     Vth = Vgb(2 φF - vbs, -vbs) + vbs.
/// For vbs = 0 this is Vg(ψs = 2 φF) of the MOS capacitor.
double threshold_voltage(const MosParams& p, double vbs = 0);

}  // namespace tessera::theory
