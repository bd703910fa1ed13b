// SPDX-License-Identifier: GPL-3.0-or-later
#include "mesher/detail/cells.hpp"

#include "mesher/detail/labelled_grid.hpp"
#include "mesher/detail/vec.hpp"

#include <algorithm>
#include <cmath>
#include <map>

namespace tessera::detail {

namespace {

void sort_unique(std::vector<double>& v) {
  std::sort(v.begin(), v.end());
  v.erase(std::unique(v.begin(), v.end()), v.end());
}

/// Sample coordinates across a cell along each axis: near both faces and
/// at the middle (inset so that a sample never sits on a neighbour's face).
std::array<std::array<double, 3>, 3> sample_coordinates(const Cell& c) {
  std::array<std::array<double, 3>, 3> s{};
  for (int a = 0; a < 3; ++a) {
    const double w = c.hi[a] - c.lo[a];
    s[a] = {c.lo[a] + 1e-3 * w, c.lo[a] + 0.5 * w, c.hi[a] - 1e-3 * w};
  }
  return s;
}

/// A refinement box acts on the cells it overlaps in volume (a cell that
/// only touches its face is not inside it); a flat box on the cells it cuts
/// or touches.
bool boxes_overlap(const Box& b, const Cell& c) {
  for (int a = 0; a < 3; ++a) {
    const bool flat = b.hi[a] == b.lo[a];
    if (flat ? (b.hi[a] < c.lo[a] || b.lo[a] > c.hi[a])
             : (b.hi[a] <= c.lo[a] || b.lo[a] >= c.hi[a]))
      return false;
  }
  return true;
}

/// The size limit per axis for a cell: the global one, those of the
/// regions sampled in it, and those of refinement boxes meeting it.
Vec3 size_limit(const Cell& c, const DeviceSpec& device, const CellOptions& o,
                const std::vector<int>& regions) {
  Vec3 h = o.max_size;
  auto tighten = [&h](const Vec3& limit) {
    for (int a = 0; a < 3; ++a)
      if (limit[a] > 0) h[a] = std::min(h[a], limit[a]);
  };
  for (int r : regions) {
    const auto it = o.region_max_size.find(device.regions[r].name);
    if (it != o.region_max_size.end()) tighten(it->second);
  }
  for (const RefinementBox& b : o.refine)
    if (boxes_overlap(b.box, c)) tighten(b.max_size);
  return h;
}

}  // namespace

std::array<std::vector<double>, 3> structure_lines(const DeviceSpec& device) {
  std::array<std::vector<double>, 3> lines;
  for (int a = 0; a < 3; ++a) lines[a] = region_bounds(device, a);
  for (const Region& r : device.regions) {
    if (!r.prism) continue;
    const int u = r.prism->axis == 0 ? 1 : 0, v = r.prism->axis == 2 ? 1 : 2;
    const auto& poly = r.prism->polygon;
    for (size_t i = 0; i < poly.size(); ++i) {
      // A vertex between two oblique edges (a corner of a turned device)
      // lies on no axis-aligned face: lines through it would only cut the
      // oblique faces next to it into slivers (a row a fraction of a nm from
      // the corner).
      const auto &p = poly[i], &prev = poly[(i + poly.size() - 1) % poly.size()],
                 &next = poly[(i + 1) % poly.size()];
      auto axis_aligned = [&](const std::array<double, 2>& q) {
        return q[0] == p[0] || q[1] == p[1];
      };
      if (!axis_aligned(prev) && !axis_aligned(next)) continue;
      lines[u].push_back(p[0]);
      lines[v].push_back(p[1]);
    }
  }
  for (auto& l : lines) sort_unique(l);
  return lines;
}

CellTree::CellTree(const DeviceSpec& device, const CellOptions& options,
                   std::array<std::vector<double>, 3> root_lines)
    : quantum_(vec::coordinate_quantum(device.bounds())), root_lines_(std::move(root_lines)) {
  for (auto& l : root_lines_) {
    for (double& x : l) x = vec::quantized(x, quantum_);
    l.erase(std::unique(l.begin(), l.end()), l.end());
    if (l.size() < 2) throw MeshError("the structure has no extent along an axis");
  }
  for (size_t r = 0; r < device.regions.size(); ++r) {
    const Material& mat = device.material_of(static_cast<int>(r));
    region_ni_.push_back(
        mat.kind == MaterialKind::semiconductor ? intrinsic_density(mat, device.temperature) : 0.0);
  }
  const size_t nx = root_lines_[0].size() - 1, ny = root_lines_[1].size() - 1,
               nz = root_lines_[2].size() - 1;
  nodes_.reserve(nx * ny * nz * 4);
  for (size_t k = 0; k < nz; ++k)
    for (size_t j = 0; j < ny; ++j)
      for (size_t i = 0; i < nx; ++i) {
        Node n;
        n.cell.lo = {root_lines_[0][i], root_lines_[1][j], root_lines_[2][k]};
        n.cell.hi = {root_lines_[0][i + 1], root_lines_[1][j + 1], root_lines_[2][k + 1]};
        nodes_.push_back(n);
      }
  const size_t n_roots = nodes_.size();
  for (size_t r = 0; r < n_roots; ++r) split(static_cast<int>(r), device, options);
  conform_across_root_faces();
  collect_leaves();
}

void CellTree::split(int index, const DeviceSpec& device, const CellOptions& options) {
  const Cell cell = nodes_[index].cell;
  const auto s = sample_coordinates(cell);
  // Regions and the doping quantity at 3 x 3 x 3 samples.
  std::array<int, 27> region{};
  std::array<double, 27> q{};
  std::vector<int> present;
  for (int k = 0; k < 3; ++k)
    for (int j = 0; j < 3; ++j)
      for (int i = 0; i < 3; ++i) {
        const int m = i + 3 * (j + 3 * k);
        const Vec3 p{s[0][i], s[1][j], s[2][k]};
        region[m] = device.region_at(p);
        q[m] = 0;
        if (region[m] < 0) continue;
        if (std::find(present.begin(), present.end(), region[m]) == present.end())
          present.push_back(region[m]);
        const double ni = region_ni_[region[m]];
        if (ni == 0) continue;
        q[m] = std::asinh(device.doping_at(p, region[m]).net() / (2 * ni));
      }
  const Vec3 h = size_limit(cell, device, options, present);
  std::array<bool, 3> cut{};
  int n_cut = 0;
  for (int a = 0; a < 3; ++a) {
    const double w = cell.hi[a] - cell.lo[a];
    bool too_long = w > h[a] * (1 + 1e-9);
    // min_size bounds the doping criterion only: at a junction the
    // quantity jumps across any cell, however small.
    if (!too_long && options.doping_step > 0 && w / 2 >= options.min_size[a] * (1 - 1e-9)) {
      // The largest change of q between neighbouring samples along a, both
      // in a semiconductor.
      const int stride = a == 0 ? 1 : a == 1 ? 3 : 9;
      for (int m = 0; m < 27 && !too_long; ++m) {
        const int along = (m / stride) % 3;
        if (along == 2) continue;
        const int next = m + stride;
        if (region[m] < 0 || region[next] < 0) continue;
        if (region_ni_[region[m]] == 0 || region_ni_[region[next]] == 0) continue;
        too_long = std::abs(q[next] - q[m]) > options.doping_step;
      }
    }
    cut[a] = too_long;
    n_cut += too_long;
  }
  if (n_cut == 0) return;
  divide(index, cut);
  const int first = nodes_[index].first_child;
  for (int c = 0; c < nodes_[index].n_children; ++c) split(first + c, device, options);
}

void CellTree::divide(int index, const std::array<bool, 3>& cut) {
  const Cell cell = nodes_[index].cell;
  const int n_cut = cut[0] + cut[1] + cut[2];
  const int first = static_cast<int>(nodes_.size());
  const int n_children = 1 << n_cut;
  for (int c = 0; c < n_children; ++c) {
    Node child;
    int bit = 0;
    for (int a = 0; a < 3; ++a) {
      child.cell.lo[a] = cell.lo[a];
      child.cell.hi[a] = cell.hi[a];
      if (!cut[a]) continue;
      const double mid = vec::quantized(0.5 * (cell.lo[a] + cell.hi[a]), quantum_);
      if (c >> bit & 1)
        child.cell.lo[a] = mid;
      else
        child.cell.hi[a] = mid;
      ++bit;
    }
    nodes_.push_back(child);
  }
  nodes_[index].first_child = first;
  nodes_[index].n_children = n_children;
}

bool CellTree::conform_leaf(int index) {
  const Cell c = nodes_[index].cell;
  std::array<bool, 3> cut{};
  for (int a = 0; a < 3; ++a) {
    // Only a film needs it: a leaf spanning a root layer along a that is
    // thinner than the diametral spheres of its faces' triangles are wide.
    const auto& lines = root_lines_[a];
    if (!std::binary_search(lines.begin(), lines.end(), c.lo[a]) ||
        !std::binary_search(lines.begin(), lines.end(), c.hi[a]))
      continue;
    const int b0 = (a + 1) % 3, b1 = (a + 2) % 3;
    const double w0 = c.hi[b0] - c.lo[b0], w1 = c.hi[b1] - c.lo[b1], t = c.hi[a] - c.lo[a];
    if (4 * t * t >= w0 * w0 + w1 * w1) continue;  // thickness >= half the face diagonal
    for (double face : {c.lo[a], c.hi[a]}) {
      // Leaves just across this face, and their corners inside it.
      Vec3 lo = c.lo, hi = c.hi;
      lo[a] = hi[a] = face;
      std::vector<int> across;
      collect_nodes(lo, hi, across);
      for (int other : across) {
        const Cell& o = nodes_[other].cell;
        if (o.hi[a] != face && o.lo[a] != face) continue;
        for (int b = 0; b < 3; ++b) {
          if (b == a) continue;
          for (double x : {o.lo[b], o.hi[b]})
            if (x > c.lo[b] && x < c.hi[b]) cut[b] = true;
        }
      }
    }
  }
  if (!cut[0] && !cut[1] && !cut[2]) return false;
  divide(index, cut);
  return true;
}

void CellTree::conform_across_root_faces() {
  for (bool changed = true; changed;) {
    changed = false;
    const size_t n = nodes_.size();
    for (size_t i = 0; i < n; ++i)
      if (nodes_[i].first_child < 0 && conform_leaf(static_cast<int>(i))) changed = true;
  }
}

void CellTree::collect_leaves() {
  leaves_.clear();
  for (Node& n : nodes_) {
    n.leaf = -1;
    if (n.first_child >= 0) continue;
    n.leaf = static_cast<int>(leaves_.size());
    leaves_.push_back(n.cell);
  }
}

void CellTree::collect(int index, const Vec3& lo, const Vec3& hi, std::vector<int>& out) const {
  const Node& n = nodes_[index];
  for (int a = 0; a < 3; ++a)
    if (n.cell.hi[a] < lo[a] || n.cell.lo[a] > hi[a]) return;
  if (n.first_child < 0) {
    out.push_back(index);
    return;
  }
  for (int c = 0; c < n.n_children; ++c) collect(n.first_child + c, lo, hi, out);
}

std::vector<int> CellTree::leaves_touching(const Vec3& lo, const Vec3& hi) const {
  std::vector<int> nodes;
  collect_nodes(lo, hi, nodes);
  for (int& n : nodes) n = nodes_[n].leaf;
  return nodes;
}

void CellTree::collect_nodes(const Vec3& lo, const Vec3& hi, std::vector<int>& out) const {
  // Root cells in range by binary search on the root lines.
  std::array<size_t, 3> from{}, to{};
  for (int a = 0; a < 3; ++a) {
    const auto& l = root_lines_[a];
    const size_t n = l.size() - 1;
    // Root cell i spans [l[i], l[i+1]]: it touches [lo, hi] when
    // l[i+1] >= lo and l[i] <= hi.
    const size_t first =
        static_cast<size_t>(std::lower_bound(l.begin(), l.end(), lo[a]) - l.begin());
    from[a] = first == 0 ? 0 : first - 1;
    to[a] =
        std::min(n, static_cast<size_t>(std::upper_bound(l.begin(), l.end(), hi[a]) - l.begin()));
  }
  const size_t nx = root_lines_[0].size() - 1, ny = root_lines_[1].size() - 1;
  for (size_t k = from[2]; k < to[2]; ++k)
    for (size_t j = from[1]; j < to[1]; ++j)
      for (size_t i = from[0]; i < to[0]; ++i)
        collect(static_cast<int>(i + nx * (j + ny * k)), lo, hi, out);
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
}

std::vector<Vec3> CellTree::apexes() const {
  std::vector<Vec3> out;
  out.reserve(leaves_.size() * 2);
  for (const Cell& c : leaves_)
    for (int m = 0; m < 8; ++m)
      out.push_back(
          {m & 1 ? c.hi[0] : c.lo[0], m & 2 ? c.hi[1] : c.lo[1], m & 4 ? c.hi[2] : c.lo[2]});
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

double CellTree::local_size(const Vec3& point) const {
  // A point a rounding outside the root box (a stack point on the
  // device's top face) takes the size of the cells it touches there.
  Vec3 p = point;
  for (int a = 0; a < 3; ++a)
    p[a] = std::clamp(p[a], root_lines_[a].front(), root_lines_[a].back());
  double size = 0;
  bool found = false;
  for (int leaf : leaves_touching(p, p)) {
    const Cell& c = leaves_[leaf];
    const double s = c.smallest_side();
    size = found ? std::min(size, s) : s;
    found = true;
  }
  return size;
}

}  // namespace tessera::detail
