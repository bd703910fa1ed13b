// SPDX-License-Identifier: GPL-3.0-or-later
// The PLC of a structure for other meshers: TetGen .poly and Gmsh .geo
// (bench/mesher meshes the same structure with them). Coordinates in µm.
#include <algorithm>
#include <charconv>
#include <cmath>
#include <map>
#include <numeric>

#include "io/detail/mesh_text.hpp"
#include "io/detail/plc_interior.hpp"
#include "io/mesh_files.hpp"
#include "io/writers.hpp"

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
      append_point(out, io_detail::polygon_interior_point(polygon.holes[h], {}), " ");
      out += '\n';
    }
  }
  std::vector<std::pair<Vec3, int>> region_points;  // point, region index
  for (std::size_t r = 0; r < device.regions.size(); ++r)
    for (const Vec3& p : region_interior_points(plc, device, static_cast<int>(r)))
      region_points.push_back({p, static_cast<int>(r)});
  out += "# volume holes\n0\n# regions: point, attribute, no volume bound\n" +
         std::to_string(region_points.size()) + '\n';
  for (std::size_t i = 0; i < region_points.size(); ++i) {
    out += std::to_string(i + 1) + ' ';
    append_point(out, region_points[i].first, " ");
    out += ' ' + std::to_string(region_points[i].second + 1) + " -1\n";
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
