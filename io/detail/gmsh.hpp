// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Reading Gmsh ASCII meshes, versions 2.x and 4.1: what the sections of a
// file add up to, filled section by section, then turned into a RawMesh.
#include <map>
#include <string>
#include <unordered_map>
#include <utility>
#include <vector>

#include "io/detail/mesh_import.hpp"
#include "io/detail/mesh_text.hpp"

namespace tessera::io_detail {

using DimTag = std::pair<int, int>;  ///< (dimension, tag) of an entity or physical group

struct GmshData {
  int major = 0;                                        ///< 2 or 4
  std::map<DimTag, std::string> physical_names;         ///< from $PhysicalNames
  std::map<DimTag, std::vector<int>> entity_physicals;  ///< v4 $Entities
  std::unordered_map<long long, int> node_index;        ///< node tag -> index into points
  std::vector<Vec3> points;                             ///< file units
  std::vector<Tet> tets;                                ///< indices into points
  std::vector<int> tet_physical;                        ///< 3D physical tag, 0: none
  std::vector<ElementOrigin> tet_origin;
  std::map<int, std::vector<int>> surface_nodes;  ///< 2D physical tag -> node indices
};

/// The section bodies, each read after its opening line up to and
/// including its closing line.
void read_physical_names(MeshText& text, GmshData& data);
void read_v2_nodes(MeshText& text, GmshData& data);
void read_v2_elements(MeshText& text, GmshData& data);
void read_v4_entities(MeshText& text, GmshData& data);
void read_v4_nodes(MeshText& text, GmshData& data);
void read_v4_elements(MeshText& text, GmshData& data);

/// Adds the node at the current line with tag `tag` from tokens
/// [first, first + 3); a repeated tag is an error.
void add_node(MeshText& text, GmshData& data, long long tag, std::size_t first);

/// Adds the element of type `type`, in the physical groups `physicals` of
/// dimension `dim`, whose node tags are the tokens from `first` on. Types
/// that do not matter (points, lines, surfaces outside every group) are
/// skipped; volume elements other than linear tetrahedra are an error.
void add_element(MeshText& text, GmshData& data, int dim, int type, long long id,
                 const std::vector<int>& physicals, std::size_t first);

/// The dimension of a Gmsh element type, or -1 for a type unknown here.
int element_dimension(int type);

/// Reads the next line and fails unless it is `$End<name>`.
void expect_section_end(MeshText& text, const std::string& name);

/// Regions from 3D groups (by tag; "unnamed" last), contacts from 2D ones.
RawMesh to_raw_mesh(const GmshData& data, const std::filesystem::path& path, double scale);

}  // namespace tessera::io_detail
