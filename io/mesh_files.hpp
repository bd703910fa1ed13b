// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Mesh files from and for other tools: Gmsh .msh and TetGen meshes read
// and written, and the PLC written for other meshers (.poly, .geo).
#include <filesystem>
#include <vector>

#include "device/device.hpp"
#include "io/errors.hpp"
#include "mesher/mesher.hpp"

namespace tessera {

// ---- mesh files from and for other tools (Gmsh, TetGen) ---------------------
//
// Read meshes have no PLC and no materials (MeshRegion::material is empty);
// nodes no tetrahedron uses are dropped; inverted tetrahedra are turned
// around. Coordinates in the file times `scale` are µm. Every malformed file
// is an IoError "FILE:LINE: what was wrong". Writers go through
// write_file_atomically.

enum class MshVersion { v2_2, v4_1 };

/// A Gmsh ASCII .msh, version 2.x or 4.1: 4-node tetrahedra; 3D physical
/// groups are regions (named by $PhysicalNames, else "region<tag>";
/// tetrahedra in no group form the region "unnamed"), 2D physical groups of
/// triangles are contacts (their nodes; "contact<tag>" without a name).
Mesh read_msh(const std::filesystem::path& path, double scale = 1);

/// Regions as 3D physical groups; each contact as a 2D one made of the
/// region-boundary triangles whose three nodes are all contact nodes.
void write_msh(const std::filesystem::path& path, const Mesh& mesh,
               MshVersion version = MshVersion::v4_1);

/// TetGen BASE.node, BASE.ele and, if present, BASE.face; `path` is BASE
/// or any of the three files. The first .ele attribute gives the region
/// ("region<attr>"), nonzero .face markers the contacts ("contact<marker>");
/// "# region A: NAME" and "# contact M: NAME" comment lines name them.
Mesh read_tetgen(const std::filesystem::path& path, double scale = 1);

/// BASE.node, BASE.ele (attribute = region index + 1) and BASE.face (the
/// region-boundary triangles, marker = contact index + 1 or 0), numbered
/// from 1, with the naming comments read_tetgen understands.
void write_tetgen(const std::filesystem::path& base, const Mesh& mesh);

/// read_msh for a .msh path, read_tetgen for anything else.
Mesh read_mesh_file(const std::filesystem::path& path, double scale = 1);

// ---- the PLC for other meshers (bench/mesher) -------------------------------
//
// Coordinates in µm, as in tessera. Vertices shared by polygons are merged
// (build_plc lifts them from one arrangement, so they are equal exactly).
// Written atomically; throws IoError.

/// Points strictly inside region `region` (index into device.regions),
/// one for each shell of its polygons in `plc` (polygons connected through
/// shared vertices: one per piece of the region, and one per cavity
/// boundary), each as far from every polygon as it is from the polygon it
/// was found on. Found from the region's own faces, so a region of any
/// nonzero volume has them, however thin or oblique (a 0.3 nm film on
/// tilted silicon). Throws GeometryError for a region with no polygon.
std::vector<Vec3> region_interior_points(const Plc& plc, const DeviceSpec& device, int region);

/// TetGen .poly: the merged vertices, one facet per polygon (its outer ring,
/// its holes as further rings, a hole point inside each), boundary marker 1
/// on the outer boundary and 0 inside, no volume holes, and the region
/// points of region_interior_points, each with attribute region index + 1
/// (read with tetgen -A).
void write_plc_poly(const std::filesystem::path& path, const Plc& plc, const DeviceSpec& device);

/// Gmsh .geo (built-in kernel): Points, Lines, Curve Loops, Plane Surfaces
/// with holes, one Surface Loop per closed shell of each region, Volumes
/// and a Physical Volume named after each region. The characteristic length
/// is `DefineConstant[lc = max_size_um]`, also Mesh.CharacteristicLengthMax,
/// so `gmsh -3 plc.geo -setnumber lc V` changes it.
void write_plc_geo(const std::filesystem::path& path, const Plc& plc, const DeviceSpec& device,
                   double max_size_um);

}  // namespace tessera
