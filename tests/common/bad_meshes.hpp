// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// The malformed mesh files of tests/io/bad_meshes/: each with the line its
// error names and a part of its message.

namespace tessera::test {

struct BadMesh {
  const char* file;
  int line;
  const char* message;
};

// Every malformed file in tests/io/bad_meshes/ (TetGen pairs once, by the
// file that is wrong); degenerate.msh is read (its flat tetrahedron is
// counted by verification), so it is not here.
inline constexpr BadMesh kBadMeshes[] = {
    {"no_mesh_format.msh", 1, "must begin with $MeshFormat"},
    {"empty.msh", 1, "must begin with $MeshFormat"},
    {"garbage.msh", 1, "must begin with $MeshFormat"},
    {"binary.msh", 2, "binary .msh is not supported"},
    {"version_4_0.msh", 2, "version 4.0 is not supported"},
    {"truncated.msh", 7, "unexpected end of file: expected node 3 of 4"},
    {"too_many_nodes.msh", 8, "expected $EndNodes, found '3'"},
    {"unknown_node.msh", 13, "unknown node 9"},
    {"non_numeric.msh", 8, "'abc' is not a finite number"},
    {"hexahedron.msh", 17, "type 5 (8-node hexahedron)"},
    {"repeated_tetrahedron.msh", 19, "repeats the nodes of tetrahedron 1"},
    {"unterminated_section.msh", 4, "$NodeData section opened here never ends"},
    {"v4_block_total.msh", 14, "hold 4 nodes, the section header says 5"},
    {"quad_contact.msh", 13, "only 3-node triangles can mark a contact"},
    {"tet_unknown_node.ele", 2, "unknown node 0 (points are numbered 1 to 4)"},
    {"tet_gap.node", 4, "expected 3, found 4"},
    {"tet_short_line.ele", 2, "a tetrahedron line has 6 values, found 5"},
};

}  // namespace tessera::test
