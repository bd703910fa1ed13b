// SPDX-License-Identifier: GPL-3.0-or-later
// Gmsh 2.x ASCII: $Nodes "id x y z", $Elements "id type ntags tags... nodes...".
// The first tag is the physical group (0: none); a file lists an element
// once per physical group it is in.
#include "io/detail/gmsh.hpp"

namespace tessera::io_detail {

namespace {

long long read_count(MeshText& text, const std::string& what) {
  text.require_next("the number of " + what);
  text.expect_size(1, what + " count");
  return text.integer_in(0, 0, 1LL << 40, what + " count");
}

}  // namespace

void read_v2_nodes(MeshText& text, GmshData& data) {
  const long long n = read_count(text, "nodes");
  for (long long i = 0; i < n; ++i) {
    text.require_next("node " + std::to_string(i + 1) + " of " + std::to_string(n));
    text.expect_size(4, "node (id x y z)");
    add_node(text, data, text.integer(0, "node id"), 1);
  }
  expect_section_end(text, "Nodes");
}

void read_v2_elements(MeshText& text, GmshData& data) {
  const long long n = read_count(text, "elements");
  for (long long i = 0; i < n; ++i) {
    text.require_next("element " + std::to_string(i + 1) + " of " + std::to_string(n));
    text.expect_at_least(3, "element (id type ntags ...)");
    const long long id = text.integer(0, "element id");
    const int type = static_cast<int>(text.integer_in(1, 1, 1 << 20, "element type"));
    const long long n_tags = text.integer_in(2, 0, 1 << 20, "tag count");
    const int dim = element_dimension(type);
    if (dim < 0)
      text.fail("element " + std::to_string(id) + ": unknown element type " + std::to_string(type));
    if (static_cast<long long>(text.size()) < 3 + n_tags)
      text.fail("element " + std::to_string(id) + " announces " + std::to_string(n_tags) +
                " tags but the line is shorter");
    std::vector<int> physicals;
    if (n_tags > 0) {
      const long long physical = text.integer_in(3, 0, 1 << 30, "physical tag");
      if (physical > 0) physicals.push_back(static_cast<int>(physical));
    }
    add_element(text, data, dim, type, id, physicals, 3 + static_cast<std::size_t>(n_tags));
  }
  expect_section_end(text, "Elements");
}

}  // namespace tessera::io_detail
