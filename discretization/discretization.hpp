// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// discretization/ — the box (Voronoi control-volume) method on any
// tetrahedral Mesh: per region, each node's control volume and each edge's
// coupling (Voronoi face area / edge length), summed from the
// per-tetrahedron pieces that mesher/ computes.
//
// Units: volumes in µm^3, couplings and lengths in µm. A node on an
// interface has one part per region it touches.
#include <array>
#include <string>
#include <vector>

#include "mesher/mesher.hpp"

namespace tessera {

/// What one region contributes to the box equations.
struct RegionPart {
  int region = -1;  ///< index into Mesh::regions
  std::string name;
  std::string material;
  std::vector<int> nodes;             ///< global node indices, sorted
  std::vector<double> node_volume;    ///< µm^3, parallel to nodes
  std::vector<int> edges;             ///< global edge indices, sorted
  std::vector<double> edge_coupling;  ///< µm, parallel to edges (may be < 0 on a bad mesh)
};

/// The surface between two regions, with each node's share of its area
/// (the Voronoi part of each interface triangle, µm^2), for interface
/// charges and surface terms.
struct BoxInterface {
  std::array<int, 2> regions{-1, -1};  ///< mesh region indices, first < second
  std::vector<int> nodes;              ///< sorted
  std::vector<double> node_area;       ///< µm^2, parallel to nodes
  std::vector<Vec3> node_normal;       ///< unit, area-weighted, from regions[0] toward regions[1]
};

struct BoxContact {
  std::string name;
  std::vector<int> nodes;
};

struct BoxMesh {
  int n_nodes = 0;
  std::vector<Vec3> points;               ///< µm, copied from the mesh
  std::vector<std::array<int, 2>> edges;  ///< node pairs, first < second
  std::vector<double> edge_length;        ///< µm
  std::vector<RegionPart> parts;          ///< one per mesh region with tetrahedra
  std::vector<BoxContact> contacts;
  std::vector<BoxInterface> interfaces;
  /// Total control volume of a node over all regions, µm^3.
  std::vector<double> node_volume;
};

BoxMesh build_box_mesh(const Mesh& mesh);

/// One edge's knowledge of a vector field V: its component along the edge,
/// V·(x_b - x_a)/|x_b - x_a|, and how much that sample counts.
struct EdgeSample {
  int a = -1, b = -1;  ///< global nodes
  double along = 0;    ///< V·t, in V's units
  double weight = 0;   ///< Voronoi face area × length suits; negative counts as 0
};

/// V at every node from the samples on the node's edges: the least-squares
/// fit min Σ w_k (V·t_k − along_k)², with each weight raised by 1e-3 of
/// the node's mean weight so that edges of zero coupling still pin down
/// directions the others miss. Exact for a uniform V on any mesh; with
/// w = Voronoi face area × length it is, at an interior node, the
/// volume-weighted average (1/V_i) Σ_k A_k (L_k/2) t_k along_k. Nodes
/// without samples get zero. Units: those of `along`.
std::vector<Vec3> reconstruct_node_vectors(const BoxMesh& mesh,
                                           const std::vector<EdgeSample>& samples);

}  // namespace tessera
