// SPDX-License-Identifier: GPL-3.0-or-later
// read_tetgen: BASE.node, BASE.ele and (if present) BASE.face. Points are
// numbered from the first point's number (0 or 1), as TetGen does; '#'
// starts a comment. The first .ele attribute is the region ("region<a>"),
// nonzero .face boundary markers are contacts ("contact<m>"); comment
// lines "# region A: NAME" / "# contact M: NAME" (as write_tetgen puts
// them) name them instead.
#include <algorithm>
#include <cmath>
#include <map>

#include "io/detail/mesh_import.hpp"
#include "io/detail/mesh_text.hpp"
#include "io/mesh_files.hpp"

namespace tessera {

namespace {

using io_detail::MeshText;

struct Numbering {
  long long first = 0;  ///< number of the first point
  long long count = 0;
};

/// Header values: the first `required`, then optional ones with defaults.
std::vector<long long> header(MeshText& text, const std::string& what,
                              const std::vector<long long>& defaults, std::size_t required) {
  text.require_next("the " + what + " header");
  if (text.size() < required || text.size() > defaults.size())
    text.fail("the " + what + " header has " + std::to_string(required) + " to " +
              std::to_string(defaults.size()) + " values, found " + std::to_string(text.size()));
  std::vector<long long> values = defaults;
  for (std::size_t i = 0; i < text.size(); ++i)
    values[i] = text.integer_in(i, 0, 1LL << 40, what + " header value");
  return values;
}

Numbering read_nodes(MeshText& text, std::vector<Vec3>& points, double scale) {
  const auto h = header(text, ".node", {0, 3, 0, 0}, 1);
  if (h[1] != 3)
    text.fail("the mesh must be 3-dimensional, the header says " + std::to_string(h[1]));
  Numbering numbering{0, h[0]};
  const std::size_t n_values = 4 + static_cast<std::size_t>(h[2] + h[3]);
  for (long long i = 0; i < h[0]; ++i) {
    text.require_next("point " + std::to_string(i + 1) + " of " + std::to_string(h[0]));
    text.expect_size(n_values, "point");
    const long long number = text.integer(0, "point number");
    if (i == 0 && number != 0 && number != 1)
      text.fail("the first point is numbered 0 or 1, found " + std::to_string(number));
    if (i == 0) numbering.first = number;
    if (number != numbering.first + i)
      text.fail("points are numbered consecutively: expected " +
                std::to_string(numbering.first + i) + ", found " + std::to_string(number));
    points.push_back({scale * text.real(1, "x coordinate"), scale * text.real(2, "y coordinate"),
                      scale * text.real(3, "z coordinate")});
  }
  if (text.next()) text.fail("more points than the header's " + std::to_string(h[0]));
  return numbering;
}

int node_at(const MeshText& text, std::size_t i, const Numbering& numbering) {
  const long long v = text.integer(i, "node number");
  if (v < numbering.first || v >= numbering.first + numbering.count)
    text.fail("unknown node " + std::to_string(v) + " (points are numbered " +
              std::to_string(numbering.first) + " to " +
              std::to_string(numbering.first + numbering.count - 1) + ")");
  return static_cast<int>(v - numbering.first);
}

/// "# KIND NUMBER: NAME" comment lines, by number.
std::map<double, std::string> named_numbers(const std::vector<std::string>& comments,
                                            const std::string& kind) {
  std::map<double, std::string> names;
  for (const std::string& c : comments) {
    if (c.rfind(kind + " ", 0) != 0) continue;
    const std::size_t colon = c.find(':');
    if (colon == std::string::npos) continue;
    try {
      std::size_t used = 0;
      const std::string number = c.substr(kind.size() + 1, colon - kind.size() - 1);
      const double value = std::stod(number, &used);
      std::string name = c.substr(colon + 1);
      name.erase(0, name.find_first_not_of(' '));
      if (used == number.find_last_not_of(' ') + 1 && !name.empty()) names[value] = name;
    } catch (const std::exception&) {
      // Not one of ours: an ordinary comment.
    }
  }
  return names;
}

std::string name_of(const std::map<double, std::string>& names, const std::string& prefix,
                    double number) {
  const auto it = names.find(number);
  return it != names.end() ? it->second : io_detail::number_name(prefix, number);
}

/// Regions in the order of their attribute values; without attributes, one.
void assign_regions(const std::vector<double>& attribute, bool has_attribute,
                    const std::map<double, std::string>& names, io_detail::RawMesh& raw) {
  std::vector<double> values(attribute);
  std::sort(values.begin(), values.end());
  values.erase(std::unique(values.begin(), values.end()), values.end());
  for (double a : values)
    raw.region_names.push_back(has_attribute ? name_of(names, "region", a) : "unnamed");
  for (double a : attribute)
    raw.tet_region.push_back(
        static_cast<int>(std::lower_bound(values.begin(), values.end(), a) - values.begin()));
}

void read_elements(MeshText& text, const Numbering& numbering, io_detail::RawMesh& raw) {
  const auto h = header(text, ".ele", {0, 4, 0}, 1);
  if (h[1] != 4 && h[1] != 10)
    text.fail("tetrahedra have 4 (or 10) nodes, the header says " + std::to_string(h[1]));
  const std::size_t n_values = 1 + static_cast<std::size_t>(h[1] + h[2]);
  std::vector<double> attribute;
  for (long long i = 0; i < h[0]; ++i) {
    text.require_next("tetrahedron " + std::to_string(i + 1) + " of " + std::to_string(h[0]));
    text.expect_size(n_values, "tetrahedron");
    const long long id = text.integer(0, "tetrahedron number");
    // The corners come first; a 10-node tetrahedron's edge nodes are not used.
    raw.tets.push_back({node_at(text, 1, numbering), node_at(text, 2, numbering),
                        node_at(text, 3, numbering), node_at(text, 4, numbering)});
    raw.tet_origin.push_back({text.line(), id});
    attribute.push_back(h[2] > 0 ? text.real(1 + h[1], "region attribute") : 0.0);
  }
  if (text.next()) text.fail("more tetrahedra than the header's " + std::to_string(h[0]));
  assign_regions(attribute, h[2] > 0, named_numbers(text.comments(), "region"), raw);
}

void read_faces(MeshText& text, const Numbering& numbering, io_detail::RawMesh& raw) {
  const auto h = header(text, ".face", {0, 0}, 1);
  // With TetGen's -nn, each face also lists its two adjacent tetrahedra.
  const std::size_t plain = 4 + static_cast<std::size_t>(h[1]);
  std::map<long long, std::vector<int>> by_marker;
  for (long long i = 0; i < h[0]; ++i) {
    text.require_next("face " + std::to_string(i + 1) + " of " + std::to_string(h[0]));
    if (text.size() != plain && text.size() != plain + 2)
      text.fail("a face line has " + std::to_string(plain) + " values (or " +
                std::to_string(plain + 2) + " with adjacent tetrahedra), found " +
                std::to_string(text.size()));
    text.integer(0, "face number");
    const int a = node_at(text, 1, numbering), b = node_at(text, 2, numbering),
              c = node_at(text, 3, numbering);
    const long long marker = h[1] > 0 ? text.integer(4, "boundary marker") : 0;
    if (marker != 0) by_marker[marker].insert(by_marker[marker].end(), {a, b, c});
  }
  if (text.next()) text.fail("more faces than the header's " + std::to_string(h[0]));
  const auto names = named_numbers(text.comments(), "contact");
  for (auto& [marker, nodes] : by_marker)
    raw.contacts.push_back(
        {name_of(names, "contact", static_cast<double>(marker)), std::move(nodes)});
}

/// BASE from BASE, BASE.node, BASE.ele or BASE.face.
std::filesystem::path base_of(const std::filesystem::path& path) {
  const std::string ext = path.extension().string();
  if (ext == ".node" || ext == ".ele" || ext == ".face") {
    std::filesystem::path base = path;
    return base.replace_extension();
  }
  return path;
}

}  // namespace

Mesh read_tetgen(const std::filesystem::path& path, double scale) {
  if (!(scale > 0) || !std::isfinite(scale))
    throw IoError(path.string() + ": the length scale must be a positive number");
  const std::string base = base_of(path).string();
  std::error_code ec;
  if (!std::filesystem::exists(base + ".node", ec)) {
    if (std::filesystem::is_regular_file(path, ec))
      throw IoError(path.string() +
                    ": not a mesh tessera reads: expected a Gmsh .msh, or a TetGen "
                    ".node/.ele pair (given by either file or their base name)");
    throw IoError(base +
                  ".node: cannot open: no such file (a TetGen mesh needs BASE.node and "
                  "BASE.ele)");
  }
  io_detail::RawMesh raw;
  raw.element_file = base + ".ele";
  MeshText nodes(base + ".node", '#');
  const Numbering numbering = read_nodes(nodes, raw.points, scale);
  MeshText elements(raw.element_file, '#');
  read_elements(elements, numbering, raw);
  if (std::filesystem::exists(base + ".face", ec)) {
    MeshText faces(base + ".face", '#');
    read_faces(faces, numbering, raw);
  }
  return io_detail::finish_import(std::move(raw));
}

Mesh read_mesh_file(const std::filesystem::path& path, double scale) {
  if (path.extension() == ".msh") return read_msh(path, scale);
  return read_tetgen(path, scale);
}

}  // namespace tessera
