// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// mesher/ — from a DeviceSpec to a labelled tetrahedral Mesh, and the checks
// that prove a mesh fit for the box method (docs/design.md, "The guarantees").
//
// Units: coordinates in µm. Tetrahedra are positively oriented
// (det[b-a, c-a, d-a] > 0).
#include <array>
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "device/device.hpp"

namespace tessera {

struct MeshError : InputError {
  using InputError::InputError;
};

using Tet = std::array<int, 4>;
using Tri = std::array<int, 3>;

/// A planar polygon of the piecewise linear complex; `regions` are the
/// region indices on its two sides (-1 is the outside of the device).
///
/// Orientation: the normal of the outer boundary by the right-hand rule
/// points from regions[0] into regions[1]. Holes run the other way round,
/// so the Newell sums of the outer boundary and of the holes add up to the
/// polygon's vector area (readers that only need areas may ignore hole
/// orientation). Polygons meet only along whole edges and at vertices.
struct PlcPolygon {
  std::vector<Vec3> vertices;            ///< outer boundary, in order around the polygon
  std::vector<std::vector<Vec3>> holes;  ///< inner boundaries, each in order, opposite sense
  std::array<int, 2> regions{-1, -1};
};

struct Plc {
  std::vector<PlcPolygon> polygons;
};

struct MeshRegion {
  std::string name;
  std::string material;
};

struct MeshContact {
  std::string name;
  std::vector<int> nodes;  ///< sorted node indices
};

/// The mesh handed to discretization/. Owns its arrays; plain data.
struct Mesh {
  std::vector<Vec3> points;     ///< µm
  std::vector<Tet> tets;        ///< positively oriented
  std::vector<int> tet_region;  ///< index into regions
  std::vector<MeshRegion> regions;
  std::vector<MeshContact> contacts;
  std::optional<Plc> plc;  ///< absent for a foreign (imported) mesh
  /// Boundary-first with layers: per node, its layer (1 nearest the
  /// interface), 0 for every other node; empty without layers.
  std::vector<int> node_layer;
};

// ---- tensor-product mesher --------------------------------------------

/// Grading away from a plane: spacing `h` at `at`, growing by `ratio` per
/// interval on both sides until the axis' max_spacing is reached.
struct AxisGrading {
  double at = 0;  ///< µm
  double h = 0;   ///< µm
  double ratio = 1.2;
};

/// A finer spacing limit over the interval [from, to] of the axis (e.g.
/// the channel), whose ends become grid lines.
struct AxisZone {
  double from = 0, to = 0;  ///< µm
  double max_spacing = 0;   ///< µm, > 0
};

struct AxisOptions {
  double max_spacing = 0;     ///< µm, > 0
  std::vector<double> lines;  ///< extra explicit lines, µm
  std::vector<AxisGrading> grading;
  std::vector<AxisZone> zones;
};

/// A finer cell-size limit inside a box (per axis, µm).
struct RefinementBox {
  Box box;
  Vec3 max_size{0, 0, 0};
};

/// Layered mesh along one interface (docs/design.md, "The mesher", step 4):
/// each boundary-triangulation vertex of the interface gets points at these
/// distances along the surface normal into one side, so every interface
/// triangle stands on a stack of prisms.
struct LayerOptions {
  /// The interface, by its two sides: region names or materials.
  std::array<std::string, 2> between;
  /// The side the layers grow into: one of `between`.
  std::string side;
  std::vector<double> distances;  ///< µm from the interface, increasing, > 0
  /// Whether every interface triangle must stand on its full stack: a
  /// stack given up or cut short anywhere makes the mesher throw MeshError
  /// (naming the interface, how many triangles fell short and where)
  /// instead of returning the mesh.
  bool require_full_stacks = false;
};

/// Distances of `count` layers, the first `first` thick, each next one
/// `ratio` times the one before.
std::vector<double> geometric_layers(double first, double ratio, int count);

/// The boundary-first mesher (docs/design.md, "The mesher"): recursive cell
/// subdivision, boundary triangulation first, forbidden region, Delaunay.
struct CellOptions {
  Vec3 max_size{0.1, 0.1, 0.1};                 ///< µm per axis, everywhere
  Vec3 min_size{0.0005, 0.0005, 0.0005};        ///< µm per axis: no cell splits below
  std::map<std::string, Vec3> region_max_size;  ///< µm per axis, by region name
  std::vector<RefinementBox> refine;
  /// A cell splits along an axis while asinh(N_net / 2 n_i) changes by more
  /// than this across it (finite at junctions); 0 turns the criterion off.
  double doping_step = 2.0;
  /// Interior polygon points closer to a polygon edge than this fraction of
  /// the local cell size are dropped.
  double edge_clearance = 0.3;
  /// Per axis, optional tensor-style lines (spacing, zones, grading) added
  /// to the structure's planes as the root grid of cells: graded spacing
  /// where a user wants it, and the same nodes as a tensor mesh when the
  /// cells split no further.
  std::array<std::optional<AxisOptions>, 3> grid;
  /// Interfaces that get layered mesh; empty: none (the deck's
  /// `mesh.layers = false` empties it).
  std::vector<LayerOptions> layers;
  /// Where the mesher's counts per stage and repair round go, one line a
  /// call (no newline); empty: nowhere. `tessera` sets it to print to
  /// stderr when TESSERA_MESH_DEBUG is set, so that no library code reads
  /// the environment or prints.
  std::function<void(const std::string&)> debug_log;
};

enum class MeshType { tensor, boundary_first, file };

struct MesherOptions {
  MeshType type = MeshType::tensor;
  std::array<AxisOptions, 3> axes;  ///< tensor
  CellOptions cells;                ///< boundary_first
  std::string file;                 ///< file: a Gmsh .msh or TetGen mesh, read by io/
  double file_scale = 1;            ///< file: µm per length unit of the file
  /// Meshes whose estimated (estimate_nodes) or actual node count exceeds
  /// this are refused; 0: sized to this machine's memory (default_max_nodes).
  double max_nodes = 0;
  /// Run on a mesh that is not fit for the box method instead of refusing
  /// it: a file mesh that fails the topology checks (MeshTopology), a built
  /// mesh (tensor or boundary-first) with any violation (MeshQuality). A
  /// warning gives the counts. The mesher itself ignores it.
  bool allow_violations = false;
};

/// The nodes a mesh of these options will have, estimated from the sizes
/// alone (an overestimate for uniform sizes, no account of doping
/// refinement; a boundary-first mesh counts its prisms' polygon vertices,
/// each a column of points), without meshing: for refusing an absurd mesh
/// up front.
/// 0 for a mesh file.
double estimate_nodes(const DeviceSpec& device, const MesherOptions& options);

/// The node limit when the deck sets none: this machine's memory at 4 KiB a
/// node (mesher, box mesh and model; the solver's factors are estimated
/// apart), at least 1e5.
double default_max_nodes();

/// Grid lines along one axis: region bounds, explicit lines, graded spacing.
std::vector<double> axis_lines(double lo, double hi, const std::vector<double>& region_bounds,
                               const AxisOptions& options);

/// Boxes on a tensor-product grid, each split into six tetrahedra around one
/// diagonal; regions, contacts and the PLC labelled. Throws MeshError.
Mesh build_tensor_mesh(const DeviceSpec& device, const MesherOptions& options);

// ---- quality: what verify_mesh (below) measures -------------------------

/// Whether the tetrahedra form a valid mesh at all, before any question of
/// fitness for the box method: a mesh with a crack, overlapping or flat
/// tetrahedra passes the six guarantees yet is no mesh of the device. Every
/// check works for any mesh (ours or foreign) and needs no PLC; each count
/// is 0 for a valid mesh. Orientation is decided by CGAL's exact predicate.
struct MeshTopology {
  /// Nodes at the place of an earlier node: equal coordinates, or within
  /// kCoincidentTolerance times the mesh's bounding-box extent on every
  /// axis (a file's printing may round the copies of a node differently).
  /// A crack or a tetrahedron soup: tetrahedra that should share the node
  /// each have a copy of it.
  long coincident_nodes = 0;
  /// Tetrahedra whose four nodes are exactly coplanar: no volume, no
  /// circumcentre. A sliver whose exact orientation is positive is valid.
  long flat_tetrahedra = 0;
  /// Tetrahedra of negative exact orientation (a Mesh promises positive
  /// ones; an imported mesh has its inverted tetrahedra turned around).
  long inverted_tetrahedra = 0;
  /// Triangles shared by three or more tetrahedra: tetrahedra that overlap.
  long non_manifold_faces = 0;
  /// Triangles shared by two tetrahedra that lie on the same side of it
  /// (a tetrahedron folded over its neighbour, e.g. a node moved through
  /// the opposite face), by exact orientation.
  long folded_faces = 0;
  /// Edges of the boundary surface (the triangles of exactly one
  /// tetrahedron) that are not shared by exactly two of its triangles:
  /// a hole in the surface (one, three) or a pinch where two parts touch
  /// along an edge (four or more). A valid mesh's boundary is a closed
  /// 2-manifold.
  long non_manifold_boundary_edges = 0;
  /// Edges around which the tetrahedra's dihedral angles do not add up to
  /// one turn (2π at an interior edge, at most 2π on the boundary, to
  /// kWindingTolerance radians): tetrahedra that overlap around the edge
  /// although each face is shared properly (the sum of the tetrahedra's
  /// volumes equals the volume the boundary encloses by the divergence
  /// theorem whenever faces pair properly, so that test sees no more).
  long overlapping_edges = 0;
  /// Boundary triangles (of one tetrahedron) with the mesh on their outer
  /// side too: a point just outside them (1e-5 of their longest edge along
  /// the normal) lies strictly inside another tetrahedron. A crack (also
  /// one whose copies of the nodes are farther apart than coincidence), a
  /// non-conforming interface (hanging nodes), tetrahedra that overlap
  /// without sharing a node.
  long internal_boundary_faces = 0;
  /// 1 when the regions' volumes (the tetrahedra's, summed) differ from the
  /// volume the boundary surface encloses (by the divergence theorem, each
  /// boundary triangle turned outward from its tetrahedron) by more than
  /// kVolumeTolerance of the total; 0 otherwise. Interior triangles shared
  /// properly cancel, so this sees faces shared by three tetrahedra or by
  /// two on one side (also counted above) as lost or doubled volume; it is
  /// the last word that the regions fill exactly what the boundary holds.
  long volume_mismatch = 0;
  /// The two volumes compared (µm^3).
  double tetrahedra_volume_um3 = 0, enclosed_volume_um3 = 0;
  /// For each check with a nonzero count, its first offending object with
  /// index and coordinates ("coincident_nodes: node 57 at (2, 0, 0) um ...").
  std::vector<std::string> first_problems;
  long violations() const;
  static constexpr double kCoincidentTolerance = 1e-12;
  static constexpr double kWindingTolerance = 1e-6;
  static constexpr double kVolumeTolerance = 1e-9;
};

/// Runs the topology checks: O(n log n) in the number of tetrahedra.
MeshTopology check_topology(const Mesh& mesh);

/// The sign of det[b-a, c-a, d-a] by CGAL's exact predicate: +1, -1, or 0
/// only when the four points are exactly coplanar.
int exact_orientation(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d);

/// The six guarantees (docs/design.md, "The guarantees"), the topology
/// checks and shape statistics. A check that needs the PLC is std::nullopt
/// ("n/a") for a foreign mesh. On a mesh with flat tetrahedra or
/// non-manifold faces the six are computed on the other tetrahedra (those
/// beyond the second at a non-manifold face left out), since they are
/// undefined there.
struct MeshQuality {
  std::optional<long> missing_boundary_faces;
  long non_delaunay_faces = 0;
  long circumcenters_outside_region = 0;
  long face_circumcenters_outside_region = 0;
  long negative_couplings = 0;
  std::optional<long> isolated_boundary_nodes;
  double min_dihedral_deg = 0;
  double max_radius_edge_ratio = 0;
  MeshTopology topology;
  /// The six guarantees' counts plus topology.violations().
  long violations() const;
};

/// Per-tetrahedron flags, for the VTU a user opens in ParaView.
struct MeshFlags {
  std::vector<unsigned char> non_delaunay;
  std::vector<unsigned char> circumcenter_outside;
  std::vector<unsigned char> face_circumcenter_outside;
  std::vector<unsigned char> negative_coupling;
  std::vector<double> radius_edge_ratio;
  std::vector<double> min_dihedral_deg;
};

// ---- boundary-first mesher ---------------------------------------------

/// The PLC of the device's regions (boxes and prisms, overlaps resolved by
/// priority): planar polygons, each with the regions on its two sides (-1
/// outside), the outer boundary included. Throws GeometryError for a region
/// that priorities leave empty.
Plc build_plc(const DeviceSpec& device);

/// Stage timings (s) of one boundary-first run, for the mesh report.
using MeshTimings = std::map<std::string, double>;

/// Why a layer stack stopped short of the layers requested: at its first
/// point that did not fit.
enum class StackCutCause {
  /// The faces at the vertex leave the stack no direction: a layered face
  /// continues in the plane of an unlayered face of the growth side, or
  /// more than three planes meet there. The vertex has no stack.
  no_direction,
  /// The stack runs down a wall (a face of the growth side beside the
  /// interface) and its point is not on the wall: the wall ends first.
  leaves_wall,
  /// The stack's point was placed on its wall but is not in the wall's
  /// final triangulation.
  dropped_from_wall,
  /// The point lies outside the growth side's regions.
  leaves_region,
  /// The point lies in the diametral sphere of a triangle of a
  /// neighbouring face without layers (an end face, a wall).
  neighbour_sphere,
  /// The point lies only in diametral spheres of another layered face's
  /// triangles: where layered faces meet (a concave corner), the stacks
  /// run into each other.
  meets_layers,
  /// Given up at the foot of a sliver (a thin wedge of a region between a
  /// face and the face across it): the stack would run down the face
  /// across, inside the tip's first row of points.
  sliver_foot,
  /// Given up: the stack runs down a wall that meets its layered face at an
  /// acute angle inside it, so it leans over the face, into the diametral
  /// spheres of the face's own triangles along the edge.
  leans_over_face,
};
inline constexpr int kStackCutCauses = 8;

/// The cause's name in the mesh report ("no_direction", ...) and its words
/// for a person ("the faces there leave it no direction", ...).
const char* cause_name(StackCutCause cause);
const char* cause_words(StackCutCause cause);

/// An interface triangle whose stack is short: the layers its shallowest
/// vertex has, and what stopped that vertex's stack.
struct ShortStack {
  Vec3 at{};  ///< the triangle's centroid, µm
  int layers = 0;
  StackCutCause cause = StackCutCause::no_direction;
};

/// Per layered interface, what the mesher achieved.
struct LayerReport {
  std::string interface;  ///< "a/b" as the deck named it
  std::string side;
  int requested = 0;
  /// Layers in the shallowest and deepest stacks over the interface's
  /// vertices; a vertex without a stack (no_direction) counts as 0. The
  /// shallowest is also the shallowest interface triangle's.
  int achieved_min = 0, achieved_max = 0;
  long stacks = 0;              ///< vertices with a stack
  long triangles = 0;           ///< interface triangles
  long triangles_stacked = 0;   ///< those whose three vertices have every layer
  long triangles_cut = 0;       ///< with at least one layer but fewer than requested
  long triangles_given_up = 0;  ///< with no layer (some vertex has none)
  /// Per StackCutCause, the triangles short of a full stack whose
  /// shallowest vertex it stopped.
  std::array<long, kStackCutCauses> short_by_cause{};
  /// The bounding box of the short triangles (µm); meaningless when none.
  Box short_box{};
  /// A few of the shallowest short triangles, far apart: the worst places.
  std::vector<ShortStack> worst;
  static constexpr size_t kMaxWorst = 5;
  /// The first layer's distance from the interface along its normal (µm).
  double first_min_um = 0, first_mean_um = 0, first_max_um = 0;
  long triangles_short() const { return triangles_cut + triangles_given_up; }
};

/// What one boundary-first run did, for the mesh report.
struct BoundaryFirstLog {
  MeshTimings timings;
  std::vector<LayerReport> layers;
  long repair_points = 0;      ///< boundary points added by repair
  long repair_unresolved = 0;  ///< encroached triangles left, too small to refine
  /// The mesher verifies what it makes (its repair acts on what
  /// verification finds): the returned mesh's verify_mesh, with flags.
  std::optional<MeshQuality> quality;
  MeshFlags flags;
};

/// The layer report in words for the terminal: one line with the counts,
/// and where stacks fell short a second with their causes, the bounding box
/// of the short triangles and the worst place. No trailing newline.
std::string describe_layers(const LayerReport& report);

/// Meshes the device by the boundary-first method. Throws MeshError, also
/// for an interface with require_full_stacks whose stacks fell short.
Mesh build_boundary_first_mesh(const DeviceSpec& device, const CellOptions& options,
                               BoundaryFirstLog* log = nullptr);

/// Nodes of every contact: the nodes inside the contact's box that lie on
/// the boundary of a region the contact may touch (semiconductor for ohmic,
/// insulator for gate). Throws MeshError for a contact on no node.
void assign_contacts(const DeviceSpec& device, Mesh& mesh);

// ---- Voronoi geometry of a tetrahedron --------------------------------

/// Local edge numbering of a tetrahedron: edge k joins kTetEdges[k][0..1].
inline constexpr std::array<std::array<int, 2>, 6> kTetEdges{
    {{0, 1}, {0, 2}, {0, 3}, {1, 2}, {1, 3}, {2, 3}}};

/// The pieces of the Voronoi diagram that one tetrahedron contributes: for
/// each local edge the signed area of the dual face inside the tetrahedron
/// (µm^2), and for each vertex the signed volume of its Voronoi cell inside
/// it (µm^3). Signed areas sum with neighbours to the true Voronoi face.
struct VoronoiPieces {
  std::array<double, 6> edge_area{};
  /// Σ |parts| of each edge_area: the scale of its rounding error, since
  /// cospherical points make the parts cancel to zero.
  std::array<double, 6> edge_area_scale{};
  std::array<double, 6> edge_length{};
  std::array<double, 4> vertex_volume{};
};

/// The centre of the sphere through a, b, c, d. Where rounding would move
/// it (a sliver: |det| below 1e-6 of its permanent, as the Delaunay slivers
/// of boundary-first meshes are, down to 1e-16 of the edges' cube) it is
/// computed exactly and rounded once, so it is finite for any tetrahedron
/// of nonzero orientation; NaN for four exactly coplanar points.
Vec3 circumcenter(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d);
Vec3 circumcenter(const Vec3& a, const Vec3& b, const Vec3& c);
double signed_volume(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d);
/// The pieces of any tetrahedron of nonzero orientation (by
/// exact_orientation, so a sliver's sides are decided exactly), finite
/// however flat it is: a Delaunay sliver's are tiny (its two faces at each
/// edge nearly cancel). An exactly flat tetrahedron has only edge lengths:
/// no area, no volume.
VoronoiPieces voronoi_pieces(const std::array<Vec3, 4>& v);

// ---- verification --------------------------------------------------------

struct RegionStats {
  std::string name;
  long nodes = 0;
  long tetrahedra = 0;
  double volume_um3 = 0;
};

/// One violation of the six guarantees, located: which check (its cause
/// class), the object, where, the regions involved and, for a
/// circumcentre outside its region, where the centre is and how far out.
struct ViolationSite {
  std::string check;       ///< the MeshQuality field it counts toward
  std::string object;      ///< "tetrahedron", "face", "edge", "node", "polygon" or "plc_edge"
  long tetrahedron = -1;   ///< the tetrahedron (of a face); -1 for another object
  std::vector<int> nodes;  ///< the face's, edge's or node's nodes
  /// The region the object belongs to: the tetrahedron's (where its, or
  /// its face's, circumcentre should be), the edge's or node's; for a
  /// polygon or PLC edge, the first of its sides.
  std::string region;
  /// Further regions involved: across a non-Delaunay face, a polygon's
  /// other side.
  std::vector<std::string> other_regions;
  Vec3 centroid{};  ///< of the object (a polygon's vertices, a PLC edge's midpoint), µm
  /// Circumcentres outside their region: the centre, the region holding it
  /// ("" outside the device) and its distance from the tetrahedron's
  /// region (µm).
  std::optional<Vec3> centre;
  std::string centre_region;
  double outside_um = 0;
  /// non_delaunay_faces: how far (µm) the opposite vertex lies inside the
  /// circumsphere; negative_couplings: the coupling (Voronoi face area over
  /// edge length, µm); missing_boundary_faces: the share of a polygon's
  /// area the mesh covers between its two regions (0 for a PLC edge).
  double value = 0;
};

struct MeshReport {
  /// At most this many sites are listed (every violation of any mesh that
  /// is nearly right); the counts are in `quality`.
  static constexpr size_t kMaxSites = 100000;
  std::vector<ViolationSite> violation_sites;
  long violation_sites_omitted = 0;  ///< violations beyond kMaxSites
  long nodes = 0;
  long tetrahedra = 0;
  long boundary_triangles = 0;
  std::vector<RegionStats> regions;
  MeshQuality quality;
  std::map<std::string, double> timings_s;
  std::vector<LayerReport> layers;    ///< boundary-first with layers
  std::optional<long> repair_points;  ///< boundary-first only
};

/// One of the six guarantees: its name (as in MeshQuality, mesh_report.json
/// and `tessera inspect`) and count; nullopt for a check that needs the PLC,
/// on a foreign mesh ("n/a", never a pass).
struct GuaranteeCount {
  const char* name;
  std::optional<long> count;
};

/// The six guarantees in their documented order (docs/design.md, "The
/// guarantees"): the one list every report and count is made from.
std::vector<GuaranteeCount> guarantee_counts(const MeshQuality& quality);

/// Runs every check. `flags` (optional) receives per-tetrahedron results.
MeshQuality verify_mesh(const Mesh& mesh, MeshFlags* flags = nullptr);

/// Every violation of the six guarantees that `quality` counts, located
/// (the checks with a nonzero count run again, collecting their objects),
/// in the order of the checks in MeshQuality. The topology checks' objects
/// are in quality.topology.first_problems.
std::vector<ViolationSite> locate_violations(const Mesh& mesh, const MeshQuality& quality);

/// With `flags` (the verification's), the report lists every violation
/// (locate_violations, at most kMaxSites).
MeshReport make_mesh_report(const Mesh& mesh, const MeshQuality& quality,
                            const MeshFlags* flags = nullptr);

/// The violations in words for the terminal: per check with a nonzero
/// count, one line with the count and its worst (a centre farthest out) or
/// first site. Empty for a mesh without violations.
std::string describe_violations(const MeshQuality& quality,
                                const std::vector<ViolationSite>& sites);

}  // namespace tessera
