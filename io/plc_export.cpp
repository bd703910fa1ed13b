// SPDX-License-Identifier: GPL-3.0-or-later
// The PLC of a structure for other meshers: TetGen .poly and Gmsh .geo
// (bench/mesher meshes the same structure with them). Coordinates in µm.
#include <algorithm>
#include <charconv>
#include <cmath>
#include <map>
#include <numeric>

#include "io/detail/mesh_text.hpp"
#include "io/io.hpp"

namespace tessera {

using io_detail::append_number;

namespace {

void append_point(std::string& out, const Vec3& p, const char* separator) {
  for (int a = 0; a < 3; ++a) {
    if (a > 0) out += separator;
    append_number(out, p[a]);
  }
}

/// A name in a comment line must not end the line.
std::string one_line(std::string name) {
  for (char& c : name)
    if (c == '\n' || c == '\r') c = ' ';
  return name;
}

/// The PLC's vertices, merged, numbered from 0 in order of first use.
class VertexNumbering {
 public:
  explicit VertexNumbering(const Plc& plc) {
    for (const PlcPolygon& polygon : plc.polygons) {
      for (const Vec3& p : polygon.vertices) id(p);
      for (const std::vector<Vec3>& hole : polygon.holes)
        for (const Vec3& p : hole) id(p);
    }
  }
  int id(const Vec3& p) {
    const auto [it, inserted] = index_.try_emplace(p, static_cast<int>(points_.size()));
    if (inserted) points_.push_back(p);
    return it->second;
  }
  const std::vector<Vec3>& points() const { return points_; }

 private:
  std::map<Vec3, int> index_;
  std::vector<Vec3> points_;
};

/// Newell normal of a ring (not normalized; its length is twice the area).
Vec3 newell_normal(const std::vector<Vec3>& ring) {
  Vec3 n{0, 0, 0};
  for (std::size_t i = 0; i < ring.size(); ++i) {
    const Vec3& a = ring[i];
    const Vec3& b = ring[(i + 1) % ring.size()];
    n[0] += (a[1] - b[1]) * (a[2] + b[2]);
    n[1] += (a[2] - b[2]) * (a[0] + b[0]);
    n[2] += (a[0] - b[0]) * (a[1] + b[1]);
  }
  return n;
}

/// A point inside a simple planar ring: projected on the plane of the two
/// axes the normal leans on least, cut by the line halfway across the
/// widest gap between vertex heights; the middle of the widest inside span.
Vec3 ring_interior_point(const std::vector<Vec3>& ring) {
  const Vec3 n = newell_normal(ring);
  int drop = 0;
  for (int a = 1; a < 3; ++a)
    if (std::abs(n[a]) > std::abs(n[drop])) drop = a;
  const int u = (drop + 1) % 3, v = (drop + 2) % 3;
  std::vector<double> heights;
  for (const Vec3& p : ring) heights.push_back(p[v]);
  std::sort(heights.begin(), heights.end());
  double cut = heights.front(), gap = -1;
  for (std::size_t i = 1; i < heights.size(); ++i)
    if (heights[i] - heights[i - 1] > gap) {
      gap = heights[i] - heights[i - 1];
      cut = 0.5 * (heights[i] + heights[i - 1]);
    }
  std::vector<double> crossings;
  for (std::size_t i = 0; i < ring.size(); ++i) {
    const Vec3& a = ring[i];
    const Vec3& b = ring[(i + 1) % ring.size()];
    if ((a[v] - cut) * (b[v] - cut) >= 0) continue;
    const double t = (cut - a[v]) / (b[v] - a[v]);
    crossings.push_back(a[u] + t * (b[u] - a[u]));
  }
  std::sort(crossings.begin(), crossings.end());
  double at = 0, width = -1;
  for (std::size_t i = 0; i + 1 < crossings.size(); i += 2)
    if (crossings[i + 1] - crossings[i] > width) {
      width = crossings[i + 1] - crossings[i];
      at = 0.5 * (crossings[i] + crossings[i + 1]);
    }
  Vec3 p{};
  p[u] = at;
  p[v] = cut;
  // On the ring's plane: n . (p - ring[0]) = 0.
  p[drop] = ring[0][drop] - (n[u] * (at - ring[0][u]) + n[v] * (cut - ring[0][v])) / n[drop];
  return p;
}

// ---- TetGen .poly -------------------------------------------------------------

void append_ring(std::string& out, const std::vector<Vec3>& ring, VertexNumbering& numbering) {
  out += std::to_string(ring.size());
  for (const Vec3& p : ring) out += ' ' + std::to_string(numbering.id(p) + 1);
  out += '\n';
}

// ---- Gmsh .geo ------------------------------------------------------------

/// Gmsh lines, one per PLC edge (running from its lower to its higher vertex
/// number), numbered from 1 in order of first use.
class LineNumbering {
 public:
  /// The signed line of the edge a -> b (negative: the line runs b -> a).
  int signed_id(int a, int b, std::string& out) {
    const auto [it, inserted] =
        index_.try_emplace({std::min(a, b), std::max(a, b)}, static_cast<int>(index_.size()) + 1);
    if (inserted)
      out += "Line(" + std::to_string(it->second) + ") = {" + std::to_string(std::min(a, b) + 1) +
             ", " + std::to_string(std::max(a, b) + 1) + "};\n";
    return a < b ? it->second : -it->second;
  }
  /// The unsigned line of an edge already numbered.
  int id(int a, int b) const { return index_.at({std::min(a, b), std::max(a, b)}); }

 private:
  std::map<std::pair<int, int>, int> index_;
};

std::string quoted_name(std::string name) {
  std::replace(name.begin(), name.end(), '"', '\'');
  return '"' + one_line(name) + '"';
}

int find_root(std::vector<int>& parent, int i) {
  while (parent[i] != i) i = parent[i] = parent[parent[i]];
  return i;
}

struct Shell {
  std::vector<int> surfaces;  ///< signed: + when the polygon's normal points out of the region
  Box bounds;
};

bool box_within(const Box& inner, const Box& outer) {
  for (int a = 0; a < 3; ++a)
    if (inner.lo[a] < outer.lo[a] || inner.hi[a] > outer.hi[a]) return false;
  return true;
}

/// The region's polygons, split into shells (connected through shared
/// edges), largest bounding box first.
std::vector<Shell> region_shells(const Plc& plc, int region, VertexNumbering& numbering,
                                 const LineNumbering& lines) {
  std::vector<int> members;
  for (std::size_t k = 0; k < plc.polygons.size(); ++k) {
    const auto& sides = plc.polygons[k].regions;
    if ((sides[0] == region) != (sides[1] == region)) members.push_back(static_cast<int>(k));
  }
  std::vector<int> parent(members.size());
  std::iota(parent.begin(), parent.end(), 0);
  std::map<int, int> owner;  // line -> first member through it
  for (std::size_t m = 0; m < members.size(); ++m) {
    const PlcPolygon& polygon = plc.polygons[members[m]];
    auto visit = [&](const std::vector<Vec3>& ring) {
      for (std::size_t i = 0; i < ring.size(); ++i) {
        const int line = lines.id(numbering.id(ring[i]), numbering.id(ring[(i + 1) % ring.size()]));
        const auto [it, inserted] = owner.try_emplace(line, static_cast<int>(m));
        if (!inserted)
          parent[find_root(parent, static_cast<int>(m))] = find_root(parent, it->second);
      }
    };
    visit(polygon.vertices);
    for (const auto& hole : polygon.holes) visit(hole);
  }
  std::map<int, Shell> by_root;
  for (std::size_t m = 0; m < members.size(); ++m) {
    const PlcPolygon& polygon = plc.polygons[members[m]];
    Shell& shell = by_root[find_root(parent, static_cast<int>(m))];
    if (shell.surfaces.empty()) shell.bounds = {polygon.vertices[0], polygon.vertices[0]};
    shell.surfaces.push_back(polygon.regions[0] == region ? members[m] + 1 : -(members[m] + 1));
    for (const Vec3& p : polygon.vertices)
      for (int a = 0; a < 3; ++a) {
        shell.bounds.lo[a] = std::min(shell.bounds.lo[a], p[a]);
        shell.bounds.hi[a] = std::max(shell.bounds.hi[a], p[a]);
      }
  }
  std::vector<Shell> shells;
  for (auto& [root, shell] : by_root) shells.push_back(std::move(shell));
  std::stable_sort(shells.begin(), shells.end(), [](const Shell& a, const Shell& b) {
    return a.bounds.volume() > b.bounds.volume();
  });
  return shells;
}

std::string id_list(const std::vector<int>& ids) {
  std::string out = "{";
  for (std::size_t i = 0; i < ids.size(); ++i) out += (i ? ", " : "") + std::to_string(ids[i]);
  return out + "}";
}

}  // namespace

Vec3 region_interior_point(const DeviceSpec& device, int region) {
  const Box& box = device.regions.at(region).box;
  for (int n = 2; n <= 128; n *= 2) {
    Vec3 h{};
    for (int a = 0; a < 3; ++a) h[a] = (box.hi[a] - box.lo[a]) / n;
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j)
        for (int k = 0; k < n; ++k) {
          const Vec3 c{box.lo[0] + (i + 0.5) * h[0], box.lo[1] + (j + 0.5) * h[1],
                       box.lo[2] + (k + 0.5) * h[2]};
          bool inside = true;
          for (int corner = 0; corner < 27 && inside; ++corner) {
            const int d[3] = {corner % 3 - 1, corner / 3 % 3 - 1, corner / 9 - 1};
            const Vec3 p{c[0] + 0.45 * d[0] * h[0], c[1] + 0.45 * d[1] * h[1],
                         c[2] + 0.45 * d[2] * h[2]};
            inside = device.region_at(p) == region;
          }
          if (inside) return c;
        }
  }
  throw GeometryError("region '" + device.regions[region].name +
                      "': no interior point found to label it in the exported PLC");
}

void write_plc_poly(const std::filesystem::path& path, const Plc& plc, const DeviceSpec& device) {
  VertexNumbering numbering(plc);
  std::string out = "# tessera PLC of '" + one_line(device.name) +
                    "', coordinates in um; region attribute = region index + 1\n";
  for (std::size_t r = 0; r < device.regions.size(); ++r)
    out += "# region " + std::to_string(r + 1) + ": " + one_line(device.regions[r].name) + "\n";
  out += "# nodes\n" + std::to_string(numbering.points().size()) + " 3 0 0\n";
  for (std::size_t v = 0; v < numbering.points().size(); ++v) {
    out += std::to_string(v + 1) + ' ';
    append_point(out, numbering.points()[v], " ");
    out += '\n';
  }
  out += "# facets: rings, hole points; marker 1 on the outer boundary\n" +
         std::to_string(plc.polygons.size()) + " 1\n";
  for (const PlcPolygon& polygon : plc.polygons) {
    const bool outer = polygon.regions[0] < 0 || polygon.regions[1] < 0;
    out += std::to_string(1 + polygon.holes.size()) + ' ' + std::to_string(polygon.holes.size()) +
           (outer ? " 1\n" : " 0\n");
    append_ring(out, polygon.vertices, numbering);
    for (const auto& hole : polygon.holes) append_ring(out, hole, numbering);
    for (std::size_t h = 0; h < polygon.holes.size(); ++h) {
      out += std::to_string(h + 1) + ' ';
      append_point(out, ring_interior_point(polygon.holes[h]), " ");
      out += '\n';
    }
  }
  out += "# volume holes\n0\n# regions: point, attribute, no volume bound\n" +
         std::to_string(device.regions.size()) + '\n';
  for (std::size_t r = 0; r < device.regions.size(); ++r) {
    out += std::to_string(r + 1) + ' ';
    append_point(out, region_interior_point(device, static_cast<int>(r)), " ");
    out += ' ' + std::to_string(r + 1) + " -1\n";
  }
  write_file_atomically(path, out);
}

void write_plc_geo(const std::filesystem::path& path, const Plc& plc, const DeviceSpec& device,
                   double max_size_um) {
  VertexNumbering numbering(plc);
  std::string out = "// tessera PLC of '" + one_line(device.name) +
                    "', coordinates in um.\n"
                    "// gmsh -3 plc.geo -setnumber lc V sets the characteristic length.\n"
                    "DefineConstant[ lc = ";
  append_number(out, max_size_um);
  out += " ];\nMesh.CharacteristicLengthMax = lc;\n";
  for (std::size_t v = 0; v < numbering.points().size(); ++v) {
    out += "Point(" + std::to_string(v + 1) + ") = {";
    append_point(out, numbering.points()[v], ", ");
    out += ", lc};\n";
  }
  LineNumbering lines;
  int n_loops = 0;
  auto add_loop = [&](const std::vector<Vec3>& ring) {
    std::vector<int> ids;
    for (std::size_t i = 0; i < ring.size(); ++i)
      ids.push_back(
          lines.signed_id(numbering.id(ring[i]), numbering.id(ring[(i + 1) % ring.size()]), out));
    out += "Curve Loop(" + std::to_string(++n_loops) + ") = " + id_list(ids) + ";\n";
    return n_loops;
  };
  for (std::size_t k = 0; k < plc.polygons.size(); ++k) {
    std::vector<int> loops{add_loop(plc.polygons[k].vertices)};
    for (const auto& hole : plc.polygons[k].holes) loops.push_back(add_loop(hole));
    out += "Plane Surface(" + std::to_string(k + 1) + ") = " + id_list(loops) + ";\n";
  }
  int n_shells = 0, n_volumes = 0;
  for (std::size_t r = 0; r < device.regions.size(); ++r) {
    const std::vector<Shell> shells = region_shells(plc, static_cast<int>(r), numbering, lines);
    // A shell inside an earlier one's box is a cavity of it, else a new piece.
    std::vector<std::pair<Box, std::vector<int>>> volumes;
    for (const Shell& shell : shells) {
      out +=
          "Surface Loop(" + std::to_string(++n_shells) + ") = " + id_list(shell.surfaces) + ";\n";
      auto outer = std::find_if(volumes.begin(), volumes.end(),
                                [&](const auto& v) { return box_within(shell.bounds, v.first); });
      if (outer == volumes.end())
        volumes.push_back({shell.bounds, {n_shells}});
      else
        outer->second.push_back(n_shells);
    }
    std::vector<int> ids;
    for (const auto& [bounds, loops] : volumes) {
      out += "Volume(" + std::to_string(++n_volumes) + ") = " + id_list(loops) + ";\n";
      ids.push_back(n_volumes);
    }
    if (!ids.empty())
      out += "Physical Volume(" + quoted_name(device.regions[r].name) + ", " +
             std::to_string(r + 1) + ") = " + id_list(ids) + ";\n";
  }
  write_file_atomically(path, out);
}

}  // namespace tessera
