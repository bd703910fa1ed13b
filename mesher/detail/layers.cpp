// SPDX-License-Identifier: GPL-3.0-or-later
#include "mesher/detail/layers.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <optional>

#include "mesher/detail/vec.hpp"

namespace tessera {

std::vector<double> geometric_layers(double first, double ratio, int count) {
  std::vector<double> out;
  double d = 0, h = first;
  for (int k = 0; k < count; ++k, h *= ratio) out.push_back(d += h);
  return out;
}

}  // namespace tessera

namespace tessera::detail {

namespace {

using namespace vec;

bool names(const Region& r, const std::string& name) {
  return r.name == name || r.material == name;
}

std::vector<char> regions_named(const DeviceSpec& device, const std::string& name) {
  std::vector<char> out(device.regions.size(), 0);
  bool any = false;
  for (size_t r = 0; r < device.regions.size(); ++r)
    any |= (out[r] = names(device.regions[r], name));
  if (!any) throw MeshError("mesh.layer: no region or material is named '" + name + "'");
  return out;
}

void check_distances(const LayerOptions& o, const std::string& label) {
  if (o.distances.empty()) throw MeshError("mesh.layer " + label + ": no layer distances");
  double last = 0;
  for (double d : o.distances) {
    if (!(d > last))
      throw MeshError("mesh.layer " + label +
                      ": layer distances must be positive and increasing (µm)");
    last = d;
  }
}

/// Gaussian elimination with partial pivoting on a system of at most 3.
std::optional<std::vector<double>> solve_small(std::vector<std::vector<double>> a,
                                               std::vector<double> b) {
  const size_t n = b.size();
  for (size_t c = 0; c < n; ++c) {
    size_t pivot = c;
    for (size_t r = c + 1; r < n; ++r)
      if (std::abs(a[r][c]) > std::abs(a[pivot][c])) pivot = r;
    if (std::abs(a[pivot][c]) < 1e-10) return std::nullopt;
    std::swap(a[c], a[pivot]);
    std::swap(b[c], b[pivot]);
    for (size_t r = c + 1; r < n; ++r) {
      const double f = a[r][c] / a[c][c];
      for (size_t k = c; k < n; ++k) a[r][k] -= f * a[c][k];
      b[r] -= f * b[c];
    }
  }
  std::vector<double> x(n);
  for (size_t c = n; c-- > 0;) {
    double s = b[c];
    for (size_t k = c + 1; k < n; ++k) s -= a[c][k] * x[k];
    x[c] = s / a[c][c];
  }
  return x;
}

/// The shortest m with m·n = 1 for every layered normal and m·c = 0 for
/// every constraint plane's normal (rows deduplicated); none if they leave
/// no such vector or make it steeper than 1:10 against the layers.
std::optional<Vec3> stack_direction(const std::vector<Vec3>& normals,
                                    const std::vector<Vec3>& constraints) {
  std::vector<Vec3> rows;
  std::vector<double> rhs;
  // Returns false where a plane repeats a row of the other kind (a wall in
  // a layered face's plane); a repeat of the same kind is dropped.
  auto add = [&](const Vec3& n, double value) {
    for (size_t i = 0; i < rows.size(); ++i)
      if (std::abs(dot(rows[i], n)) > 1 - 1e-9) return rhs[i] == value;
    rows.push_back(n);
    rhs.push_back(value);
    return true;
  };
  for (const Vec3& n : normals)
    if (!add(n, 1)) return std::nullopt;
  for (const Vec3& c : constraints)
    if (!add(c, 0)) return std::nullopt;  // a wall in a layered face's plane
  if (rows.size() > 3) return std::nullopt;
  std::vector<std::vector<double>> gram(rows.size(), std::vector<double>(rows.size()));
  for (size_t i = 0; i < rows.size(); ++i)
    for (size_t j = 0; j < rows.size(); ++j) gram[i][j] = dot(rows[i], rows[j]);
  const auto y = solve_small(gram, rhs);
  if (!y) return std::nullopt;
  Vec3 m{0, 0, 0};
  for (size_t i = 0; i < rows.size(); ++i) m = m + (*y)[i] * rows[i];
  if (norm(m) > 10) return std::nullopt;
  return m;
}

/// The polygon's normal pointing into the growth side.
Vec3 inward_normal(const PlcPolygon& polygon, const PlaneFrame& f, const LayeredInterface& i) {
  const int r1 = polygon.regions[1];
  return r1 >= 0 && i.grows_into[r1] ? f.normal : -1.0 * f.normal;
}

/// A stack point: base plus the offset rounded to the coordinate quantum,
/// so that the sum is exact and every column is an exact translate; on an
/// axis-aligned constraint plane the coordinate is the base's.
Vec3 stack_point(const Vec3& base, const Vec3& offset, const std::vector<int>& constraints,
                 const std::vector<PlaneFrame>& frames, double quantum) {
  Vec3 p = base + quantized(offset, quantum);
  for (int q : constraints)
    if (frames[q].axis >= 0) p[frames[q].axis] = base[frames[q].axis];
  return p;
}

}  // namespace

bool bounds_growth_side(const PlcPolygon& polygon, const LayeredInterface& li) {
  for (int r : polygon.regions)
    if (r >= 0 && li.grows_into[r]) return true;
  return false;
}

std::vector<LayeredInterface> resolve_layers(const DeviceSpec& device, const Plc& plc,
                                             const std::vector<LayerOptions>& layers) {
  std::vector<LayeredInterface> out;
  for (const LayerOptions& o : layers) {
    const std::string label = "'" + o.between[0] + "/" + o.between[1] + "'";
    if (o.side != o.between[0] && o.side != o.between[1])
      throw MeshError("mesh.layer " + label + ": side '" + o.side +
                      "' is not one of the interface's two sides");
    check_distances(o, label);
    const std::string& other = o.side == o.between[0] ? o.between[1] : o.between[0];
    LayeredInterface li{o.between[0] + "/" + o.between[1], o.side, o.distances,
                        regions_named(device, o.side),     {},     {}};
    const std::vector<char> across = regions_named(device, other);
    for (size_t p = 0; p < plc.polygons.size(); ++p) {
      const auto [r0, r1] = plc.polygons[p].regions;
      if (r0 < 0 || r1 < 0) continue;
      if ((li.grows_into[r0] && across[r1]) || (li.grows_into[r1] && across[r0]))
        li.polygons.push_back(static_cast<int>(p));
    }
    if (li.polygons.empty())
      throw MeshError("mesh.layer " + label + ": the two sides share no face");
    li.in_growth_side = [&device, grows = li.grows_into](const Vec3& p) {
      const int r = device.region_at(p);
      return r >= 0 && grows[r];
    };
    out.push_back(std::move(li));
  }
  return out;
}

std::vector<std::vector<int>> polygons_at_points(size_t n_points, const std::vector<Tri>& triangles,
                                                 const std::vector<int>& triangle_polygon) {
  std::vector<std::vector<int>> at(n_points);
  for (size_t t = 0; t < triangles.size(); ++t)
    for (int v : triangles[t]) at[v].push_back(triangle_polygon[t]);
  for (auto& list : at) {
    std::sort(list.begin(), list.end());
    list.erase(std::unique(list.begin(), list.end()), list.end());
  }
  return at;
}

std::vector<LayerStack> plan_stacks(const Plc& plc, const std::vector<PlaneFrame>& frames,
                                    const std::vector<Vec3>& points,
                                    const std::vector<std::vector<int>>& polygons_at,
                                    const std::vector<LayeredInterface>& interfaces,
                                    double quantum) {
  std::vector<LayerStack> stacks;
  for (size_t i = 0; i < interfaces.size(); ++i) {
    const LayeredInterface& li = interfaces[i];
    std::vector<char> layered(plc.polygons.size(), 0);
    for (int p : li.polygons) layered[p] = 1;
    for (size_t v = 0; v < points.size(); ++v) {
      if (!std::any_of(polygons_at[v].begin(), polygons_at[v].end(),
                       [&](int p) { return layered[p] != 0; }))
        continue;
      LayerStack s{static_cast<int>(v), static_cast<int>(i), points[v], {}, {}, {}, {}, {}};
      std::vector<Vec3> normals, planes;
      for (int p : polygons_at[v]) {
        const PlcPolygon& polygon = plc.polygons[p];
        if (layered[p]) {
          normals.push_back(inward_normal(polygon, frames[p], li));
        } else if (bounds_growth_side(polygon, li)) {
          planes.push_back(frames[p].normal);
          s.constraints.push_back(p);
        }
      }
      const auto m = stack_direction(normals, planes);
      if (!m) continue;
      s.direction = *m;
      s.normal = normals.front();
      for (double d : li.distances)
        s.points.push_back(stack_point(s.base, d * s.direction, s.constraints, frames, quantum));
      stacks.push_back(std::move(s));
    }
  }
  return stacks;
}

namespace {

/// The sphere through the prism's two triangles' circumcircles' mean centre
/// that holds all six vertices (for a right prism, the one sphere they all
/// lie on).
KeepOut prism_sphere(const std::array<Vec3, 3>& bottom, const std::array<Vec3, 3>& top) {
  const Vec3 c =
      midpoint(circumcenter(bottom[0], bottom[1], bottom[2]), circumcenter(top[0], top[1], top[2]));
  double r2 = 0;
  for (const auto* tri : {&bottom, &top})
    for (const Vec3& v : *tri) r2 = std::max(r2, norm2(v - c));
  return {c, r2};
}

/// The triangle's diametral sphere, and those of its edges opposite obtuse
/// angles (as the forbidden region holds for boundary triangles).
void add_diametral_spheres(const std::array<Vec3, 3>& t, std::vector<KeepOut>& out) {
  const Vec3 c = circumcenter(t[0], t[1], t[2]);
  out.push_back({c, norm2(t[0] - c)});
  for (int k = 0; k < 3; ++k) {
    const Vec3 &apex = t[k], &a = t[(k + 1) % 3], &b = t[(k + 2) % 3];
    if (dot(a - apex, b - apex) < 0) out.push_back({midpoint(a, b), 0.25 * norm2(b - a)});
  }
}

/// The spheres of the prisms over one triangle, for one interface.
void add_prism_spheres(const std::vector<Vec3>& points, const Tri& tri, int interface,
                       const std::map<std::pair<int, int>, const LayerStack*>& stack_of,
                       std::vector<KeepOut>& out) {
  std::array<const LayerStack*, 3> s{};
  size_t depth = SIZE_MAX;
  for (int k = 0; k < 3; ++k) {
    const auto it = stack_of.find({tri[k], interface});
    s[k] = it == stack_of.end() ? nullptr : it->second;
    depth = std::min(depth, s[k] ? s[k]->points.size() : 0);
  }
  if (depth == 0) return;
  std::array<Vec3, 3> bottom{points[tri[0]], points[tri[1]], points[tri[2]]};
  for (size_t layer = 0; layer < depth; ++layer) {
    const std::array<Vec3, 3> top{s[0]->points[layer], s[1]->points[layer], s[2]->points[layer]};
    out.push_back(prism_sphere(bottom, top));
    bottom = top;
  }
  add_diametral_spheres(bottom, out);
}

}  // namespace

std::vector<KeepOut> layer_keep_out(const std::vector<Vec3>& points,
                                    const std::vector<Tri>& triangles,
                                    const std::vector<int>& triangle_polygon,
                                    const std::vector<LayerStack>& stacks,
                                    const std::vector<LayeredInterface>& interfaces) {
  std::multimap<int, int> layered;  // polygon -> interfaces
  for (size_t i = 0; i < interfaces.size(); ++i)
    for (int p : interfaces[i].polygons) layered.emplace(p, static_cast<int>(i));
  std::map<std::pair<int, int>, const LayerStack*> stack_of;  // (vertex, interface)
  for (const LayerStack& s : stacks) stack_of[{s.vertex, s.interface}] = &s;
  std::vector<KeepOut> out;
  for (size_t t = 0; t < triangles.size(); ++t) {
    const auto [first, last] = layered.equal_range(triangle_polygon[t]);
    for (auto it = first; it != last; ++it)
      add_prism_spheres(points, triangles[t], it->second, stack_of, out);
  }
  return out;
}

}  // namespace tessera::detail
