// SPDX-License-Identifier: GPL-3.0-or-later
// plc_problems (mesher/contracts.hpp): the PLC's polygons one by one, then
// each region's boundary as a closed surface.
#include <cmath>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "mesher/contracts.hpp"
#include "mesher/detail/vec.hpp"

namespace tessera {
namespace {

using namespace vec;

std::string point_text(const Vec3& p) {
  return "(" + std::to_string(p[0]) + ", " + std::to_string(p[1]) + ", " + std::to_string(p[2]) +
         ")";
}

/// Twice the vector area of a closed loop (Newell's sums).
Vec3 newell(const std::vector<Vec3>& loop) {
  Vec3 n{0, 0, 0};
  for (size_t i = 0; i < loop.size(); ++i) n = n + cross(loop[i], loop[(i + 1) % loop.size()]);
  return n;
}

/// What is wrong with one polygon on its own, as "polygon I: ...".
void polygon_problems(const PlcPolygon& p, size_t index, std::vector<std::string>& out) {
  const std::string name = "polygon " + std::to_string(index) + ": ";
  if (p.regions[0] == p.regions[1])
    out.push_back(name + "both sides are region " + std::to_string(p.regions[0]));
  if (p.regions[0] < -1 || p.regions[1] < -1) out.push_back(name + "a side below -1");
  std::vector<const std::vector<Vec3>*> loops{&p.vertices};
  for (const auto& hole : p.holes) loops.push_back(&hole);
  for (const auto* loop : loops) {
    if (loop->size() < 3) out.push_back(name + "a loop of fewer than three vertices");
    for (const Vec3& v : *loop)
      if (!std::isfinite(v[0]) || !std::isfinite(v[1]) || !std::isfinite(v[2]))
        out.push_back(name + "a vertex not finite");
  }
  if (p.vertices.size() < 3) return;
  const Vec3 n = newell(p.vertices);
  const double area2 = norm(n);
  if (!(area2 > 0)) {
    out.push_back(name + "no area");
    return;
  }
  // Off its plane by more than rounding: the vertices sit on a lattice of
  // about 1e-15 of the device, far below this tolerance.
  double extent = 0;
  for (const Vec3& v : p.vertices) extent = std::max(extent, norm(v - p.vertices[0]));
  for (const auto* loop : loops)
    for (const Vec3& v : *loop)
      if (std::abs(dot(v - p.vertices[0], n)) / area2 > 1e-9 * extent) {
        out.push_back(name + "vertex " + point_text(v) + " off the polygon's plane");
        return;
      }
}

using Edge = std::pair<Vec3, Vec3>;

/// Adds loop's edges, walked forwards (or backwards), to `walks`: +1 for
/// each edge walked from its smaller end, -1 from its larger.
void walk(const std::vector<Vec3>& loop, bool backwards, std::map<Edge, int>& walks) {
  for (size_t i = 0; i < loop.size(); ++i) {
    Vec3 a = loop[i], b = loop[(i + 1) % loop.size()];
    if (backwards) std::swap(a, b);
    if (a < b)
      ++walks[{a, b}];
    else
      --walks[{b, a}];
  }
}

/// Region r's polygons, each turned to face out of r, walk every edge once
/// each way when they close around it.
void region_closure_problems(const Plc& plc, int r, std::vector<std::string>& out) {
  std::map<Edge, int> walks;
  for (const PlcPolygon& p : plc.polygons) {
    if (p.regions[0] != r && p.regions[1] != r) continue;
    // The normal points from regions[0] into regions[1]: out of r when r
    // is regions[0]. Holes run the other way round already.
    const bool backwards = p.regions[1] == r;
    walk(p.vertices, backwards, walks);
    for (const auto& hole : p.holes) walk(hole, backwards, walks);
  }
  for (const auto& [edge, count] : walks)
    if (count != 0) {
      out.push_back("region " + std::to_string(r) + ": its boundary is open at the edge " +
                    point_text(edge.first) + " - " + point_text(edge.second));
      return;
    }
}

}  // namespace

std::vector<std::string> plc_problems(const Plc& plc) {
  std::vector<std::string> problems;
  int regions = 0;
  for (size_t i = 0; i < plc.polygons.size(); ++i) {
    polygon_problems(plc.polygons[i], i, problems);
    regions = std::max({regions, plc.polygons[i].regions[0] + 1, plc.polygons[i].regions[1] + 1});
  }
  if (!problems.empty()) return problems;
  for (int r = 0; r < regions; ++r) region_closure_problems(plc, r, problems);
  return problems;
}

std::string describe_problems(const std::vector<std::string>& problems) {
  std::string text = std::to_string(problems.size()) + " problems";
  for (size_t i = 0; i < problems.size() && i < 3; ++i) text += (i ? "; " : ": ") + problems[i];
  return text;
}

}  // namespace tessera
