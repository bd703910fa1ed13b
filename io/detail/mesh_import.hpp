// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// What the mesh readers share: a mesh as a file gave it, and the checks
// that turn it into a tessera::Mesh (positive orientation, no repeated
// tetrahedra, only nodes the tetrahedra use). Whether the tetrahedra form a
// valid mesh (flat or overlapping ones, cracks) is verify_mesh's to count.
#include <filesystem>
#include <string>
#include <vector>

#include "mesher/mesher.hpp"

namespace tessera::io_detail {

/// Where an element came from, for messages.
struct ElementOrigin {
  int line = 0;      ///< in the element file
  long long id = 0;  ///< the element's number in the file
};

struct RawMesh {
  std::filesystem::path element_file;  ///< named in messages about tetrahedra
  std::vector<Vec3> points;            ///< µm, already scaled
  std::vector<Tet> tets;               ///< indices into points, any orientation
  std::vector<int> tet_region;         ///< index into region_names
  std::vector<ElementOrigin> tet_origin;
  std::vector<std::string> region_names;  ///< regions no tetrahedron uses are dropped
  std::vector<MeshContact> contacts;      ///< nodes indexed as points, any order, repeats allowed
};

/// Flips inverted tetrahedra (exact orientation; flat ones stay as they
/// are); rejects repeated ones, naming the file and line; drops the nodes
/// no tetrahedron uses and renumbers the rest. Throws IoError.
Mesh finish_import(RawMesh raw);

/// Faces that bound a region (on the hull, or between two regions), each
/// oriented outward of the first tetrahedron it belongs to; interfaces once.
std::vector<Tri> region_boundary_faces(const Mesh& mesh);

/// Those of `faces` whose three nodes all belong to `contact`: how a
/// contact (a node set) is written as a surface.
std::vector<Tri> contact_faces(const std::vector<Tri>& faces, const MeshContact& contact,
                               std::size_t n_points);

/// "region<attr>" style names: integers without a decimal point.
std::string number_name(const std::string& prefix, double value);

}  // namespace tessera::io_detail
