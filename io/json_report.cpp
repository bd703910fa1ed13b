// SPDX-License-Identifier: GPL-3.0-or-later
// mesh_report.json. The keys are a file format other tools read: change them
// only together with format_version.
#include <optional>

#include "io/detail/json_report.hpp"
#include "io/writers.hpp"

namespace tessera {
namespace detail {
namespace {

using Json = nlohmann::ordered_json;

// A check that cannot run on this mesh (it needs the PLC of a foreign mesh)
// is "n/a", so that it is never mistaken for a pass.
Json count_or_na(const std::optional<long>& count) {
  return count ? Json(*count) : Json("n/a");
}

Json quality_object(const MeshQuality& q) {
  Json out = Json::object();
  for (const GuaranteeCount& g : guarantee_counts(q)) out[g.name] = count_or_na(g.count);
  out["min_dihedral_deg"] = q.min_dihedral_deg;
  out["max_radius_edge_ratio"] = q.max_radius_edge_ratio;
  return out;
}

/// Whether the tetrahedra form a mesh at all (MeshTopology), beside the
/// six guarantees' "quality" so that object keeps its documented keys.
Json topology_object(const MeshTopology& t) {
  Json out = Json::object();
  out["coincident_nodes"] = t.coincident_nodes;
  out["flat_tetrahedra"] = t.flat_tetrahedra;
  out["inverted_tetrahedra"] = t.inverted_tetrahedra;
  out["non_manifold_faces"] = t.non_manifold_faces;
  out["folded_faces"] = t.folded_faces;
  out["non_manifold_boundary_edges"] = t.non_manifold_boundary_edges;
  out["overlapping_edges"] = t.overlapping_edges;
  out["internal_boundary_faces"] = t.internal_boundary_faces;
  out["volume_mismatch"] = t.volume_mismatch;
  out["tetrahedra_volume_um3"] = t.tetrahedra_volume_um3;
  out["enclosed_volume_um3"] = t.enclosed_volume_um3;
  out["problems"] = t.first_problems;
  return out;
}

Json regions_object(const std::vector<RegionStats>& regions) {
  Json out = Json::object();
  for (const auto& r : regions) {
    out[r.name] = {{"nodes", r.nodes}, {"tetrahedra", r.tetrahedra}, {"volume_um3", r.volume_um3}};
  }
  return out;
}

Json point_json(const Vec3& p) {
  return Json::array({p[0], p[1], p[2]});
}

/// One layered interface: the stacks achieved and, for the interface
/// triangles short of a full stack, how many by cause, where (their
/// bounding box, null when none) and the worst few places.
Json layer_object(const LayerReport& l) {
  Json by_cause = Json::object();
  for (int c = 0; c < kStackCutCauses; ++c)
    by_cause[cause_name(static_cast<StackCutCause>(c))] = l.short_by_cause[c];
  Json worst = Json::array();
  for (const ShortStack& s : l.worst)
    worst.push_back(
        {{"at_um", point_json(s.at)}, {"layers", s.layers}, {"cause", cause_name(s.cause)}});
  return {{"side", l.side},
          {"requested", l.requested},
          {"achieved_min", l.achieved_min},
          {"achieved_max", l.achieved_max},
          {"stacks", l.stacks},
          {"interface_triangles", l.triangles},
          {"interface_triangles_stacked", l.triangles_stacked},
          {"interface_triangles_cut_short", l.triangles_cut},
          {"interface_triangles_given_up", l.triangles_given_up},
          {"short_by_cause", by_cause},
          {"short_box_um", l.triangles_short() > 0 ? Json{{"lo", point_json(l.short_box.lo)},
                                                          {"hi", point_json(l.short_box.hi)}}
                                                   : Json(nullptr)},
          {"short_worst", worst},
          {"first_layer_um",
           {{"min", l.first_min_um}, {"mean", l.first_mean_um}, {"max", l.first_max_um}}}};
}

/// One violation: its check (the cause class), the object and where, the
/// regions involved, and what the check measured there.
Json site_object(const ViolationSite& v) {
  Json out = {{"check", v.check}, {"object", v.object}, {"tetrahedron", v.tetrahedron},
              {"nodes", v.nodes}, {"region", v.region}, {"centroid_um", point_json(v.centroid)}};
  if (!v.other_regions.empty()) out["other_regions"] = v.other_regions;
  if (v.centre) {
    out["centre_um"] = point_json(*v.centre);
    out["centre_region"] = v.centre_region;
    out["outside_um"] = v.outside_um;
  }
  if (v.check == "non_delaunay_faces") out["inside_sphere_um"] = v.value;
  if (v.check == "negative_couplings") out["coupling_um"] = v.value;
  if (v.object == "polygon") out["covered_share"] = v.value;
  return out;
}

}  // namespace

Json mesh_report_object(const MeshReport& report) {
  Json out = Json::object();
  out["format_version"] = kReportFormatVersion;
  out["nodes"] = report.nodes;
  out["tetrahedra"] = report.tetrahedra;
  out["boundary_triangles"] = report.boundary_triangles;
  out["regions"] = regions_object(report.regions);
  out["quality"] = quality_object(report.quality);
  out["topology"] = topology_object(report.quality.topology);
  Json sites = Json::array();
  for (const ViolationSite& v : report.violation_sites) sites.push_back(site_object(v));
  out["violation_sites"] = sites;
  out["violation_sites_omitted"] = report.violation_sites_omitted;
  // Per layered interface, keyed "a/b" as the deck named it.
  out["layers"] = Json::object();
  for (const LayerReport& l : report.layers) out["layers"][l.interface] = layer_object(l);
  if (report.repair_points) out["repair_points"] = *report.repair_points;
  out["timings_s"] = Json::object();
  for (const auto& [stage, seconds] : report.timings_s) out["timings_s"][stage] = seconds;
  return out;
}

}  // namespace detail

std::string mesh_report_json(const MeshReport& report, int indent) {
  // Names come from the deck; a stray invalid UTF-8 byte must not lose the report.
  return detail::mesh_report_object(report).dump(indent, ' ', false,
                                                 nlohmann::json::error_handler_t::replace);
}

}  // namespace tessera
