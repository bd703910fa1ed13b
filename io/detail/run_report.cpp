// SPDX-License-Identifier: GPL-3.0-or-later
// run_report.json: what was run, with which parameters and constants, and
// how each sweep went. Like mesh_report.json, a format other tools read.
#include <string>

#include "device/build_info.hpp"
#include "io/deck.hpp"
#include "io/detail/deck_words.hpp"
#include "io/detail/json_report.hpp"
#include "io/writers.hpp"

namespace tessera {
namespace {

using Json = nlohmann::ordered_json;

const char* kind_name(MaterialKind kind) {
  switch (kind) {
    case MaterialKind::semiconductor:
      return "semiconductor";
    case MaterialKind::insulator:
      return "insulator";
    case MaterialKind::conductor:
      return "conductor";
  }
  return "unknown";
}

// Only the parameters of the model in use: the others do not affect the run.
// Mobilities in cm^2/(V s), Pc, Cr, Cs and Nref in cm^-3.
Json mobility_parameters(MobilityModel model, const CarrierParams& c) {
  switch (model) {
    case MobilityModel::constant:
      return {{"mu_constant", c.mu_constant}};
    case MobilityModel::masetti: {
      const auto& m = c.masetti;
      return {{"mu_max", m.mu_max}, {"mu_min1", m.mu_min1}, {"mu_min2", m.mu_min2},
              {"mu1", m.mu1},       {"Pc", m.Pc},           {"Cr", m.Cr},
              {"Cs", m.Cs},         {"alpha", m.alpha},     {"beta", m.beta}};
    }
    case MobilityModel::caughey_thomas: {
      const auto& m = c.caughey_thomas;
      return {{"mu_min", m.mu_min}, {"mu_max", m.mu_max}, {"Nref", m.Nref}, {"alpha", m.alpha}};
    }
  }
  return Json::object();
}

Json semiconductor_constants(const Material& m, const PhysicsOptions& physics, double T) {
  Json out = Json::object();
  out["band_gap_eV"] = m.band_gap;
  out["Nc_cm3"] = m.Nc;
  out["Nv_cm3"] = m.Nv;
  // The value the physics uses, whether the deck fixed it or not.
  out["ni_cm3"] = intrinsic_density(m, T);
  out["ni_source"] = m.ni ? "deck" : "band_gap, Nc, Nv";
  out["trap_level_eV"] = m.trap_level;
  out["mobility"] = {{"model", io_detail::word_for(io_detail::mobility_words, physics.mobility)},
                     {"electrons", mobility_parameters(physics.mobility, m.electrons)},
                     {"holes", mobility_parameters(physics.mobility, m.holes)}};
  out["srh"] = {{"tau_n_s", m.electrons.tau_srh}, {"tau_p_s", m.holes.tau_srh}};
  return out;
}

Json constants_used(const DeviceSpec& device, const DeviceModel& model) {
  Json materials = Json::object();
  for (const auto& [name, m] : device.materials) {
    Json entry = {{"kind", kind_name(m.kind)}, {"permittivity", m.permittivity}};
    if (m.kind == MaterialKind::semiconductor) {
      entry.update(semiconductor_constants(m, model.options, model.temperature));
    }
    materials[name] = std::move(entry);
  }
  return {{"thermal_voltage_V", model.Vt}, {"materials", std::move(materials)}};
}

Json parameters_object(const Deck& deck, const DeviceModel& model) {
  Json out = Json::object();
  for (const auto& [name, value] : deck.device.parameters) out[name] = value;
  out["constants_used"] = constants_used(deck.device, model);
  return out;
}

/// The settings, and the linear path the drift-diffusion solves took and
/// why (with linear_solver = "auto", chosen by their unknowns).
Json solver_object(const SolverOptions& solver, const DeviceModel& model) {
  const LinearChoice path =
      choose_linear_method(solver.newton, make_drift_diffusion(model)->n_unknowns());
  return {{"newton_max_iterations", solver.newton.max_iterations},
          {"newton_current_relative", solver.newton.current_relative},
          {"reuse_factorization", solver.newton.reuse_factorization},
          {"reuse_across_points", solver.newton.reuse_across_solves},
          {"linear_solver", io_detail::word_for(io_detail::linear_solver_words, path.method)},
          {"linear_solver_why", path.why},
          {"linear_solver_description", linear_method_description(path.method, solver.newton)},
          {"blr_tolerance", solver.newton.blr_tolerance},
          {"petsc_options", solver.petsc_options}};
}

/// MUMPS's INFOG(7), the ordering its analysis used; null if none ran.
Json mumps_ordering_name(int infog7) {
  static const char* const names[] = {"AMD", "user", "AMF", "SCOTCH", "PORD", "METIS", "QAMD"};
  if (infog7 < 0 || infog7 > 6) return nullptr;
  return names[infog7];
}

const SweepSpec* find_spec(const std::vector<SweepSpec>& specs, const std::string& name) {
  for (const auto& s : specs) {
    if (s.name == name) return &s;
  }
  return nullptr;
}

Json sweep_object(const SweepSummary& summary, const SweepSpec* spec) {
  const SweepResult& r = summary.result;
  const long done = static_cast<long>(r.points.size());
  Json out = Json::object();
  out["name"] = r.name;
  if (spec != nullptr) {
    out["contact"] = spec->contact;
    out["start_V"] = spec->start;
    out["stop_V"] = spec->stop;
    out["step_V"] = spec->step;
  }
  out["points_requested"] = r.points_requested;
  out["points_done"] = done;
  out["points_failed"] = r.points_failed;
  out["completed"] = r.completed;
  out["newton_iterations_total"] = r.newton_iterations_total;
  // Per attempted point (done or failed), continuation steps included: the
  // cost of a point, which is what a user tuning a sweep compares.
  const long attempted = done + r.points_failed;
  out["newton_iterations_per_point"] =
      attempted > 0 ? Json(static_cast<double>(r.newton_iterations_total) / attempted)
                    : Json(nullptr);
  long steps = 0;
  for (const auto& p : r.points) steps += p.continuation_steps;
  out["continuation_steps_total"] = steps;
  out["seconds"] = r.seconds;
  // Where the Newton iterations' time went (issue: measure before making
  // solves fast): per sweep, over all its linear solves.
  const LinearStats& l = r.linear;
  out["linear"] = {{"solves", l.solves},
                   {"factorizations", l.factorizations},
                   {"krylov_iterations", l.krylov_iterations},
                   {"krylov_iterations_discarded", l.krylov_iterations_discarded},
                   {"direct_fallbacks", l.direct_fallbacks},
                   {"incomplete_factorizations", l.incomplete_factorizations},
                   {"factorizations_carried_across_solves", l.carried_across_solves},
                   {"mumps_ordering", mumps_ordering_name(l.mumps_ordering)},
                   {"seconds_assembly", l.seconds_assembly},
                   {"seconds_matrix", l.seconds_matrix},
                   {"seconds_factorization", l.seconds_factorization},
                   {"seconds_solve", l.seconds_solve}};
  out["figures"] = Json::object();
  for (const auto& [name, value] : summary.figures) out["figures"][name] = value;
  return out;
}

/// The adaptation's rounds: what was compared and how much it changed.
Json adapt_object(const AdaptHistory& h, const std::vector<std::string>& contacts) {
  Json rounds = Json::array();
  for (const AdaptRound& r : h.rounds) {
    Json points = Json::array();
    for (const AdaptPoint& p : r.points) {
      Json voltages = Json::object(), currents = Json::object();
      for (std::size_t c = 0; c < contacts.size() && c < p.currents.size(); ++c) {
        voltages[contacts[c]] = p.voltages[c];
        currents[contacts[c]] = p.currents[c];
      }
      points.push_back({{"sweep", p.sweep}, {"voltages_V", voltages}, {"currents_A", currents}});
    }
    rounds.push_back({{"round", r.round},
                      {"nodes", r.nodes},
                      {"tetrahedra", r.tetrahedra},
                      {"violations", r.violations},
                      {"change", r.change ? Json(*r.change) : Json(nullptr)},
                      {"max_indicator_kT", r.max_indicator},
                      {"refined_edges", r.refined_edges},
                      {"seconds", r.seconds},
                      {"points", points}});
  }
  const AdaptOptions& o = h.options;
  return {{"accuracy", o.accuracy},
          {"quantity", o.quantity.empty() ? "all" : o.quantity},
          {"points", o.all_points ? "all" : "ends"},
          {"node_budget", o.node_budget},
          {"max_rounds", o.max_rounds},
          {"threshold_kT", o.threshold},
          {"fraction", o.fraction},
          {"stopped", h.stopped},
          {"final_round", h.final_round},
          {"rounds", rounds}};
}

}  // namespace

std::string run_report_json(const Deck& deck, const MeshReport& mesh_report,
                            const DeviceModel& model, const std::vector<SweepSummary>& sweeps,
                            const AdaptHistory* adapt) {
  Json out = Json::object();
  out["format_version"] = detail::kReportFormatVersion;
  const BuildInfo& build = build_info();
  out["tessera"] = {{"version", build.version},
                    {"commit", build.commit},
                    {"build_type", build.build_type},
                    {"libraries", solver_libraries()}};
  out["deck"] = deck.path;
  out["device"] = {{"name", deck.device.name}, {"temperature_K", model.temperature}};
  out["mesh"] = detail::mesh_report_object(mesh_report);
  out["parameters"] = parameters_object(deck, model);
  out["physics"] = {
      {"mobility", io_detail::word_for(io_detail::mobility_words, model.options.mobility)},
      {"srh", model.options.srh}};
  out["solver"] = solver_object(deck.solver, model);
  out["sweeps"] = Json::array();
  for (const auto& s : sweeps) {
    out["sweeps"].push_back(sweep_object(s, find_spec(deck.sweeps, s.result.name)));
  }
  out["contacts"] = model.contact_names;
  if (adapt) out["adapt"] = adapt_object(*adapt, model.contact_names);
  return out.dump(2, ' ', false, nlohmann::json::error_handler_t::replace);
}

}  // namespace tessera
