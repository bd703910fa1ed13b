// SPDX-License-Identifier: GPL-3.0-or-later
// Layer stacks that say what they did: per layered interface, how many
// interface triangles stand on their full stack, how many were cut short or
// given up, where and why (mesher/detail/layer_report.hpp).
#include "mesher/detail/layer_report.hpp"

#include <algorithm>
#include <climits>
#include <cstdio>
#include <map>

#include "mesher/detail/vec.hpp"

namespace tessera {

const char* cause_name(StackCutCause cause) {
  switch (cause) {
    case StackCutCause::no_direction:
      return "no_direction";
    case StackCutCause::leaves_wall:
      return "leaves_wall";
    case StackCutCause::dropped_from_wall:
      return "dropped_from_wall";
    case StackCutCause::leaves_region:
      return "leaves_region";
    case StackCutCause::neighbour_sphere:
      return "neighbour_sphere";
    case StackCutCause::meets_layers:
      return "meets_layers";
    case StackCutCause::sliver_foot:
      return "sliver_foot";
    case StackCutCause::leans_over_face:
      return "leans_over_face";
  }
  return "unknown";
}

const char* cause_words(StackCutCause cause) {
  switch (cause) {
    case StackCutCause::no_direction:
      return "the faces there leave it no direction";
    case StackCutCause::leaves_wall:
      return "it would leave its wall";
    case StackCutCause::dropped_from_wall:
      return "its wall's triangulation lost it";
    case StackCutCause::leaves_region:
      return "it would leave the region";
    case StackCutCause::neighbour_sphere:
      return "a neighbouring face's diametral sphere";
    case StackCutCause::meets_layers:
      return "it meets another layered face's stacks";
    case StackCutCause::sliver_foot:
      return "given up at a sliver's foot";
    case StackCutCause::leans_over_face:
      return "given up, its wall leaning over the face";
  }
  return "unknown";
}

namespace {

std::string point_text(const Vec3& p) {
  char text[96];
  std::snprintf(text, sizeof text, "(%.6g, %.6g, %.6g) um", p[0], p[1], p[2]);
  return text;
}

std::string box_text(const Box& b) {
  char text[160];
  std::snprintf(text, sizeof text, "[%.6g, %.6g] x [%.6g, %.6g] x [%.6g, %.6g] um", b.lo[0],
                b.hi[0], b.lo[1], b.hi[1], b.lo[2], b.hi[2]);
  return text;
}

/// "32 given up, 4 cut short (30 the faces there ..., 6 ...) within BOX;
/// shallowest N layers at P (CAUSE)".
std::string shortfall_text(const LayerReport& r) {
  std::string out = std::to_string(r.triangles_given_up) + " given up, " +
                    std::to_string(r.triangles_cut) + " cut short (";
  bool first = true;
  for (int c = 0; c < kStackCutCauses; ++c) {
    if (r.short_by_cause[c] == 0) continue;
    out += (first ? "" : ", ") + std::to_string(r.short_by_cause[c]) + " " +
           cause_words(static_cast<StackCutCause>(c));
    first = false;
  }
  out += ") within " + box_text(r.short_box);
  if (!r.worst.empty()) {
    const ShortStack& w = r.worst.front();
    out += "; shallowest " + std::to_string(w.layers) + " layer" + (w.layers == 1 ? "" : "s") +
           " at " + point_text(w.at) + " (" + cause_words(w.cause) + ")";
  }
  return out;
}

}  // namespace

std::string describe_layers(const LayerReport& l) {
  char line[400];
  std::snprintf(line, sizeof line,
                "layers %s (into %s): %d requested, %d..%d achieved, %ld/%ld interface triangles "
                "on their full stack, first layer %.4g..%.4g µm",
                l.interface.c_str(), l.side.c_str(), l.requested, l.achieved_min, l.achieved_max,
                l.triangles_stacked, l.triangles, l.first_min_um, l.first_max_um);
  std::string out = line;
  if (l.triangles_short() > 0)
    out += "\n  short of " + std::to_string(l.requested) + " layers: " + shortfall_text(l);
  return out;
}

namespace detail {

namespace {

using namespace vec;

/// The vertex's layers and, when it has fewer than requested, what cut it.
struct Depth {
  int layers = 0;
  StackCutCause cause = StackCutCause::no_direction;
};

/// Up to kMaxWorst of the shallowest short triangles, each next one the
/// farthest from those chosen among the shallowest left: the worst places,
/// not one place several times.
std::vector<ShortStack> worst_places(std::vector<ShortStack> pool) {
  std::vector<ShortStack> chosen;
  while (chosen.size() < LayerReport::kMaxWorst && !pool.empty()) {
    int shallowest = INT_MAX;
    for (const ShortStack& s : pool) shallowest = std::min(shallowest, s.layers);
    size_t pick = pool.size();
    double farthest = -1;
    for (size_t i = 0; i < pool.size(); ++i) {
      if (pool[i].layers != shallowest) continue;
      double nearest = 1e300;
      for (const ShortStack& c : chosen) nearest = std::min(nearest, norm2(pool[i].at - c.at));
      if (nearest > farthest) {
        farthest = nearest;
        pick = i;
      }
    }
    chosen.push_back(pool[pick]);
    pool.erase(pool.begin() + static_cast<long>(pick));
  }
  return chosen;
}

void include(Box& box, const Vec3& p, bool first) {
  for (int a = 0; a < 3; ++a) {
    box.lo[a] = first ? p[a] : std::min(box.lo[a], p[a]);
    box.hi[a] = first ? p[a] : std::max(box.hi[a], p[a]);
  }
}

}  // namespace

std::vector<LayerReport> layer_reports(const std::vector<LayeredInterface>& layers,
                                       const BoundaryTriangulation& boundary) {
  std::vector<LayerReport> out;
  for (const auto& li : layers) {
    LayerReport r;
    r.interface = li.name;
    r.side = li.side;
    r.requested = static_cast<int>(li.distances.size());
    r.achieved_min = INT_MAX;
    out.push_back(r);
  }
  std::vector<double> first_sum(layers.size(), 0);
  std::vector<long> with_first(layers.size(), 0);  // stacks with a first layer
  std::map<std::pair<int, int>, Depth> depth;      // (vertex, interface)
  for (const LayerStack& s : boundary.stacks) {
    if (s.interface >= static_cast<int>(out.size())) continue;  // a thin film's
    LayerReport& r = out[s.interface];
    const int n = static_cast<int>(s.points.size());
    depth[{s.vertex, s.interface}] = {n, s.cut.value_or(StackCutCause::no_direction)};
    r.achieved_max = std::max(r.achieved_max, n);
    ++r.stacks;
    if (n == 0) continue;
    const double d = dot(s.points[0] - s.base, s.normal);
    r.first_min_um = with_first[s.interface]++ == 0 ? d : std::min(r.first_min_um, d);
    r.first_max_um = std::max(r.first_max_um, d);
    first_sum[s.interface] += d;
  }
  std::map<int, int> interface_of;
  for (size_t i = 0; i < layers.size(); ++i)
    for (int p : layers[i].polygons) interface_of.emplace(p, static_cast<int>(i));
  std::vector<std::vector<ShortStack>> short_ones(out.size());
  for (size_t t = 0; t < boundary.triangles.size(); ++t) {
    const auto it = interface_of.find(boundary.triangle_polygon[t]);
    if (it == interface_of.end()) continue;
    LayerReport& r = out[it->second];
    ++r.triangles;
    Depth shallowest{INT_MAX, StackCutCause::no_direction};
    Vec3 centroid{0, 0, 0};
    for (int v : boundary.triangles[t]) {
      const auto d = depth.find({v, it->second});
      const Depth here = d == depth.end() ? Depth{} : d->second;  // no stack: no direction
      if (here.layers < shallowest.layers) shallowest = here;
      centroid = centroid + (1.0 / 3) * boundary.points[v];
    }
    r.achieved_min = std::min(r.achieved_min, shallowest.layers);
    if (shallowest.layers >= r.requested) {
      ++r.triangles_stacked;
      continue;
    }
    ++(shallowest.layers == 0 ? r.triangles_given_up : r.triangles_cut);
    ++r.short_by_cause[static_cast<int>(shallowest.cause)];
    for (int k = 0; k < 3; ++k)
      include(r.short_box, boundary.points[boundary.triangles[t][k]],
              k == 0 && short_ones[it->second].empty());
    short_ones[it->second].push_back({centroid, shallowest.layers, shallowest.cause});
  }
  for (size_t i = 0; i < out.size(); ++i) {
    if (out[i].triangles == 0) out[i].achieved_min = 0;
    if (with_first[i] > 0) out[i].first_mean_um = first_sum[i] / with_first[i];
    out[i].worst = worst_places(std::move(short_ones[i]));
  }
  return out;
}

void require_full_stacks(const std::vector<LayerOptions>& options,
                         const std::vector<LayerReport>& reports) {
  for (size_t i = 0; i < options.size() && i < reports.size(); ++i) {
    const LayerReport& r = reports[i];
    if (!options[i].require_full_stacks || r.triangles_short() == 0) continue;
    throw MeshError("mesh.layer '" + r.interface + "': require_full_stacks = true, but " +
                    std::to_string(r.triangles_short()) + " of " + std::to_string(r.triangles) +
                    " interface triangles fell short of " + std::to_string(r.requested) +
                    " layers: " + shortfall_text(r) +
                    "; set require_full_stacks = false to mesh it anyway");
  }
}

}  // namespace detail

}  // namespace tessera
