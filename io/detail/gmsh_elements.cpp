// SPDX-License-Identifier: GPL-3.0-or-later
// What the two Gmsh versions share: element types, nodes, elements,
// physical names, and the mapping of physical groups to regions and contacts.
#include <algorithm>
#include <numeric>

#include "io/detail/gmsh.hpp"

namespace tessera::io_detail {

namespace {

constexpr int kTriangle = 2;
constexpr int kTetrahedron = 4;

struct TypeInfo {
  int type, dim;
  const char* name;
};

// The Gmsh element types up to the fourth order (gmsh/src/common/GmshDefines.h numbering).
constexpr TypeInfo kTypes[] = {
    {1, 1, "2-node line"},          {2, 2, "3-node triangle"},      {3, 2, "4-node quadrangle"},
    {4, 3, "4-node tetrahedron"},   {5, 3, "8-node hexahedron"},    {6, 3, "6-node prism"},
    {7, 3, "5-node pyramid"},       {8, 1, "3-node line"},          {9, 2, "6-node triangle"},
    {10, 2, "9-node quadrangle"},   {11, 3, "10-node tetrahedron"}, {12, 3, "27-node hexahedron"},
    {13, 3, "18-node prism"},       {14, 3, "14-node pyramid"},     {15, 0, "point"},
    {16, 2, "8-node quadrangle"},   {17, 3, "20-node hexahedron"},  {18, 3, "15-node prism"},
    {19, 3, "13-node pyramid"},     {20, 2, "9-node triangle"},     {21, 2, "10-node triangle"},
    {22, 2, "12-node triangle"},    {23, 2, "15-node triangle"},    {24, 2, "15-node triangle"},
    {25, 2, "21-node triangle"},    {26, 1, "4-node line"},         {27, 1, "5-node line"},
    {28, 1, "6-node line"},         {29, 3, "20-node tetrahedron"}, {30, 3, "35-node tetrahedron"},
    {31, 3, "56-node tetrahedron"}, {92, 3, "64-node hexahedron"},  {93, 3, "125-node hexahedron"},
};

std::string type_name(int type) {
  for (const TypeInfo& t : kTypes)
    if (t.type == type) return "type " + std::to_string(type) + " (" + t.name + ")";
  return "type " + std::to_string(type);
}

/// Node tokens [first, first + n) as indices into points.
template <std::size_t N>
std::array<int, N> element_nodes(const MeshText& text, const GmshData& data, std::size_t first) {
  std::array<int, N> nodes{};
  for (std::size_t k = 0; k < N; ++k) {
    const long long tag = text.integer(first + k, "node tag");
    const auto it = data.node_index.find(tag);
    if (it == data.node_index.end()) text.fail("unknown node " + std::to_string(tag));
    nodes[k] = it->second;
  }
  return nodes;
}

void expect_node_count(const MeshText& text, std::size_t first, std::size_t n, int type) {
  if (text.size() != first + n)
    text.fail("an element of " + type_name(type) + " has " + std::to_string(n) + " nodes, found " +
              std::to_string(text.size() < first ? 0 : text.size() - first));
}

void add_tetrahedron(MeshText& text, GmshData& data, long long id,
                     const std::vector<int>& physicals, std::size_t first) {
  expect_node_count(text, first, 4, kTetrahedron);
  if (physicals.size() > 1)
    text.fail("tetrahedron " + std::to_string(id) + " is in " + std::to_string(physicals.size()) +
              " 3D physical groups; a tetrahedron belongs to one region");
  data.tets.push_back(element_nodes<4>(text, data, first));
  data.tet_physical.push_back(physicals.empty() ? 0 : physicals.front());
  data.tet_origin.push_back({text.line(), id});
}

void add_triangle(MeshText& text, GmshData& data, const std::vector<int>& physicals,
                  std::size_t first) {
  expect_node_count(text, first, 3, kTriangle);
  const auto nodes = element_nodes<3>(text, data, first);
  for (int p : physicals)
    data.surface_nodes[p].insert(data.surface_nodes[p].end(), nodes.begin(), nodes.end());
}

std::string group_name(const GmshData& data, int dim, int tag, const std::string& prefix) {
  const auto it = data.physical_names.find({dim, tag});
  return it != data.physical_names.end() && !it->second.empty() ? it->second
                                                                : prefix + std::to_string(tag);
}

}  // namespace

int element_dimension(int type) {
  for (const TypeInfo& t : kTypes)
    if (t.type == type) return t.dim;
  return -1;
}

void add_node(MeshText& text, GmshData& data, long long tag, std::size_t first) {
  const Vec3 p{text.real(first, "x coordinate"), text.real(first + 1, "y coordinate"),
               text.real(first + 2, "z coordinate")};
  if (!data.node_index.emplace(tag, static_cast<int>(data.points.size())).second)
    text.fail("node " + std::to_string(tag) + " is defined twice");
  data.points.push_back(p);
}

void add_element(MeshText& text, GmshData& data, int dim, int type, long long id,
                 const std::vector<int>& physicals, std::size_t first) {
  if (type == kTetrahedron) return add_tetrahedron(text, data, id, physicals, first);
  if (dim == 3)
    text.fail("element " + std::to_string(id) + " is of " + type_name(type) +
              ": tessera needs a mesh of 4-node tetrahedra (in Gmsh: Mesh.ElementOrder = 1, "
              "no recombination)");
  if (type == kTriangle) return add_triangle(text, data, physicals, first);
  if (dim == 2 && !physicals.empty())
    text.fail("element " + std::to_string(id) + " is of " + type_name(type) +
              " in a 2D physical group: only 3-node triangles can mark a contact");
  // Points and lines, and surfaces of no group, carry nothing tessera uses.
}

void expect_section_end(MeshText& text, const std::string& name) {
  text.require_next("$End" + name);
  if (text.text() != "$End" + name)
    text.fail("expected $End" + name + ", found " + quote_token(text.token(0)) +
              " (more entries than the section's count says?)");
}

void read_physical_names(MeshText& text, GmshData& data) {
  text.require_next("the number of physical names");
  text.expect_size(1, "physical name count");
  const long long n = text.integer_in(0, 0, 1LL << 40, "physical name count");
  for (long long i = 0; i < n; ++i) {
    text.require_next("a physical name (dimension, tag, \"name\")");
    text.expect_at_least(3, "physical name");
    const int dim = static_cast<int>(text.integer_in(0, 0, 3, "physical group dimension"));
    const int tag = static_cast<int>(text.integer_in(1, 1, 1 << 30, "physical group tag"));
    // The name is quoted and may hold blanks: everything between the quotes.
    const std::string_view line = text.text();
    const std::size_t open = line.find('"'), close = line.rfind('"');
    if (open == std::string_view::npos || close == open)
      text.fail("a physical name must be quoted, as in 3 1 \"silicon\"");
    data.physical_names[{dim, tag}] = std::string(line.substr(open + 1, close - open - 1));
  }
  expect_section_end(text, "PhysicalNames");
}

RawMesh to_raw_mesh(const GmshData& data, const std::filesystem::path& path, double scale) {
  RawMesh raw;
  raw.element_file = path;
  for (const Vec3& p : data.points)
    raw.points.push_back({scale * p[0], scale * p[1], scale * p[2]});
  // In the order of their element tags, which a written mesh keeps as its
  // tetrahedron order (a 4.1 file groups them by entity instead).
  std::vector<std::size_t> order(data.tets.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return data.tet_origin[a].id < data.tet_origin[b].id;
  });
  for (std::size_t t : order) {
    raw.tets.push_back(data.tets[t]);
    raw.tet_origin.push_back(data.tet_origin[t]);
  }
  // Groups of one name are one region (or contact), in the order of their tags.
  std::vector<int> tags(data.tet_physical);
  std::sort(tags.begin(), tags.end());
  tags.erase(std::unique(tags.begin(), tags.end()), tags.end());
  if (!tags.empty() && tags.front() == 0) std::rotate(tags.begin(), tags.begin() + 1, tags.end());
  std::map<int, int> region_of_tag;
  for (int tag : tags) {
    const std::string name = tag == 0 ? "unnamed" : group_name(data, 3, tag, "region");
    const auto it = std::find(raw.region_names.begin(), raw.region_names.end(), name);
    region_of_tag[tag] = static_cast<int>(it - raw.region_names.begin());
    if (it == raw.region_names.end()) raw.region_names.push_back(name);
  }
  for (std::size_t t : order) raw.tet_region.push_back(region_of_tag[data.tet_physical[t]]);
  for (const auto& [tag, nodes] : data.surface_nodes) {
    const std::string name = group_name(data, 2, tag, "contact");
    auto it = std::find_if(raw.contacts.begin(), raw.contacts.end(),
                           [&](const MeshContact& c) { return c.name == name; });
    if (it == raw.contacts.end()) it = raw.contacts.insert(it, MeshContact{name, {}});
    it->nodes.insert(it->nodes.end(), nodes.begin(), nodes.end());
  }
  return raw;
}

}  // namespace tessera::io_detail
