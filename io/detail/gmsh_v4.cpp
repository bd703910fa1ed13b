// SPDX-License-Identifier: GPL-3.0-or-later
// Gmsh 4.1 ASCII: entities carry the physical tags; nodes and elements come
// in blocks, one per entity, each opened by a header line.
#include "io/detail/gmsh.hpp"

namespace tessera::io_detail {

namespace {

constexpr long long kMaxCount = 1LL << 40;
constexpr long long kMaxTag = 1LL << 30;  // tags are ints in Gmsh

/// An entity line: its tag, then (after its coordinates or bounding box,
/// `skip` values) the count of physical tags and the tags themselves.
void read_entity(MeshText& text, GmshData& data, int dim) {
  const std::size_t skip = dim == 0 ? 3 : 6;
  text.expect_at_least(2 + skip, "entity");
  const int tag = static_cast<int>(text.integer_in(0, -kMaxTag, kMaxTag, "entity tag"));
  for (std::size_t k = 0; k < skip; ++k) text.real(1 + k, "entity coordinate");
  const std::size_t count_at = 1 + skip;
  const long long n = text.integer_in(count_at, 0, 1 << 20, "physical tag count");
  if (text.size() < count_at + 1 + static_cast<std::size_t>(n))
    text.fail("entity " + std::to_string(tag) + " announces " + std::to_string(n) +
              " physical tags but the line is shorter");
  std::vector<int>& physicals = data.entity_physicals[{dim, tag}];
  physicals.clear();
  for (long long k = 0; k < n; ++k) {
    // Gmsh writes a negative tag for a group that holds the entity reversed.
    const long long p = text.integer_in(count_at + 1 + k, -kMaxTag, kMaxTag, "physical tag");
    if (p != 0) physicals.push_back(static_cast<int>(p < 0 ? -p : p));
  }
}

/// Physical groups of the entity (dim, tag); an entity not in $Entities has none.
std::vector<int> physicals_of(const GmshData& data, int dim, int tag) {
  const auto it = data.entity_physicals.find({dim, tag});
  return it == data.entity_physicals.end() ? std::vector<int>{} : it->second;
}

struct BlockHeader {
  int dim = 0, tag = 0;
  long long third = 0;  ///< parametric flag (nodes) or element type (elements)
  long long count = 0;
};

BlockHeader read_block_header(MeshText& text, const std::string& what) {
  text.require_next(what + " block header");
  text.expect_size(4, what + " block header");
  BlockHeader h;
  h.dim = static_cast<int>(text.integer_in(0, 0, 3, "entity dimension"));
  h.tag = static_cast<int>(text.integer_in(1, -kMaxTag, kMaxTag, "entity tag"));
  h.third = text.integer_in(2, 0, kMaxTag, what == "node" ? "parametric flag" : "element type");
  h.count = text.integer_in(3, 0, kMaxCount, what + " count");
  return h;
}

struct SectionHeader {
  long long blocks = 0, total = 0;
};

/// The first line of $Nodes and $Elements: blocks, total, minimum and maximum tag.
SectionHeader read_section_header(MeshText& text, const std::string& what) {
  text.require_next("the " + what + " section header");
  text.expect_size(4, what + " section header");
  SectionHeader h;
  h.blocks = text.integer_in(0, 0, kMaxCount, "block count");
  h.total = text.integer_in(1, 0, kMaxCount, what + " count");
  text.integer(2, "minimum tag");
  text.integer(3, "maximum tag");
  return h;
}

/// After the blocks: their sizes must add up to the header's total.
void check_total(MeshText& text, const std::string& what, long long found, long long total) {
  if (found != total)
    text.fail("the " + what + " blocks hold " + std::to_string(found) + " " + what +
              "s, the section header says " + std::to_string(total));
}

long long read_node_block(MeshText& text, GmshData& data) {
  const BlockHeader h = read_block_header(text, "node");
  if (h.third != 0 && h.third != 1) text.fail("the parametric flag is 0 or 1");
  std::vector<long long> tags;
  for (long long i = 0; i < h.count; ++i) {
    text.require_next("a node tag");
    text.expect_size(1, "node tag");
    tags.push_back(text.integer(0, "node tag"));
  }
  // Parametric nodes add their (u, v, w) after x y z; only x y z are used.
  const std::size_t n_values = 3 + (h.third == 1 ? static_cast<std::size_t>(h.dim) : 0);
  for (long long tag : tags) {
    text.require_next("the coordinates of node " + std::to_string(tag));
    text.expect_size(n_values, "node coordinate");
    add_node(text, data, tag, 0);
  }
  return h.count;
}

long long read_element_block(MeshText& text, GmshData& data) {
  const BlockHeader h = read_block_header(text, "element");
  const int type = static_cast<int>(h.third);
  const int known_dim = element_dimension(type);
  if (known_dim >= 0 && known_dim != h.dim)
    text.fail("element type " + std::to_string(type) + " is " + std::to_string(known_dim) +
              "-dimensional, but the block is on a " + std::to_string(h.dim) + "D entity");
  const std::vector<int> physicals = physicals_of(data, h.dim, h.tag);
  for (long long i = 0; i < h.count; ++i) {
    text.require_next("element " + std::to_string(i + 1) + " of a block of " +
                      std::to_string(h.count));
    text.expect_at_least(1, "element");
    add_element(text, data, h.dim, type, text.integer(0, "element tag"), physicals, 1);
  }
  return h.count;
}

}  // namespace

void read_v4_entities(MeshText& text, GmshData& data) {
  text.require_next("the entity counts");
  text.expect_size(4, "entity count (points curves surfaces volumes)");
  long long counts[4];
  for (int d = 0; d < 4; ++d) counts[d] = text.integer_in(d, 0, kMaxCount, "entity count");
  for (int d = 0; d < 4; ++d)
    for (long long i = 0; i < counts[d]; ++i) {
      text.require_next("a " + std::to_string(d) + "D entity");
      read_entity(text, data, d);
    }
  expect_section_end(text, "Entities");
}

/// A $Nodes or $Elements section: a header, then blocks whose sizes must
/// add up to the header's total.
void read_v4_blocks(MeshText& text, GmshData& data, const std::string& what,
                    const std::string& section, long long (*read_block)(MeshText&, GmshData&)) {
  const SectionHeader h = read_section_header(text, what);
  long long found = 0;
  for (long long b = 0; b < h.blocks; ++b) found += read_block(text, data);
  check_total(text, what, found, h.total);
  expect_section_end(text, section);
}

void read_v4_nodes(MeshText& text, GmshData& data) {
  read_v4_blocks(text, data, "node", "Nodes", read_node_block);
}

void read_v4_elements(MeshText& text, GmshData& data) {
  read_v4_blocks(text, data, "element", "Elements", read_element_block);
}

}  // namespace tessera::io_detail
