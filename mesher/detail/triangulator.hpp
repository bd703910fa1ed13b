// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// The boundary triangulator's state and steps (boundary_triangulation.hpp
// is the stage's contract; this header is private to it). Its member
// functions live in three files: boundary_triangulation.cpp (the pipeline:
// edges, films, Gabriel and repair rounds, the polygons' CDTs, the result),
// wedge_bands.cpp (rows at wedge tips, films' sheared ends and layered
// walls) and layer_walls.cpp (layer stacks placed on walls, and cut).
#include <array>
#include <map>
#include <optional>
#include <set>
#include <utility>
#include <vector>

#include "mesher/detail/boundary_triangulation.hpp"
#include "mesher/detail/cell_points.hpp"
#include "mesher/detail/films.hpp"
#include "mesher/detail/plane_frame.hpp"
#include "mesher/detail/polygon_cdt.hpp"
#include "mesher/detail/wall.hpp"

namespace tessera::detail {

/// A PLC edge and its chain of points from one end to the other.
struct PlcEdge {
  std::vector<int> chain;
  std::vector<int> polygons;
};

/// One loop of a polygon: its edges, each with the direction it is walked.
struct LoopEdge {
  int edge = -1;
  bool reversed = false;
};

struct PolygonWork {
  PlaneFrame frame;
  std::vector<std::vector<LoopEdge>> loops;
  std::vector<Vec3> interior;
  bool dirty = true;
  PolygonCdt cdt;
  std::vector<int> local_to_global;  ///< of the last CDT's points
};

class Triangulator {
 public:
  Triangulator(const Plc& plc, const CellTree& cells, const CellOptions& options,
               const std::vector<LayeredInterface>& layers, std::vector<bool> semiconductor,
               const std::vector<PolygonPoint>& requested)
      : plc_(plc),
        requested_(requested),
        cells_(cells),
        options_(options),
        layers_(layers),
        semiconductor_(std::move(semiconductor)),
        grid_(grid_coordinates(cells)),
        registry_(cells.quantum()) {}

  BoundaryTriangulation run();

 private:
  static constexpr int kMaxRounds = 60;
  static constexpr int kMaxRepairPasses = 40;
  static constexpr int kMaxLayerRounds = 6;
  /// Splits in a row a point verification asked for may make.
  static constexpr int kMaxRequestCascade = 8;
  /// Points this many coordinate quanta apart (about 1e-9 of the device's
  /// extent) are one point.
  static constexpr double kSamePoint = 1 << 20;
  static constexpr long kMinRepairBudget = 2000;
  /// A film thinner than this fraction of the smallest maximum cell size
  /// is extruded from one face to the other.
  static constexpr double kThinFilm = 0.5;

  /// Thin oblique films become one-layer interfaces after the user's
  /// layers; their followers and strips take no cell points, and the
  /// follower's edges no cell splits (films.hpp).
  void extrude_thin_films();

  void split_edges();

  void make_conforming();

  std::vector<PlaneFrame> frames() const;

  /// A tip edge and its rows (wedges.hpp), or a thin film's sheared end
  /// (one face: the second is -1).
  struct Wedge {
    /// A sharp wedge's tip, whose rows follow from its spacing, angle and
    /// cell (wedge_rows); a thin film's sheared end, or a face across a
    /// layered wall, whose rows are given; a film's end overhanging its
    /// leader (add_overhang_rows), whose points on a strip and on a far
    /// face are given as offsets from the edge's chain.
    enum class Kind { tip, film_end, layered_wall, stacked_end };
    Kind kind = Kind::tip;
    int edge = -1;
    int region = -1;  ///< the wedge's; -1 for a film's end
    std::array<int, 2> faces{};
    std::array<Vec3, 2> into{};
    std::vector<double> rows;
    /// Per face, a coplanar polygon of the wedge's region that continues
    /// it across an edge (the beak's upper face past a gate oxide's end),
    /// which takes the face's rows beyond that edge; -1 for none.
    std::array<int, 2> beyond{-1, -1};
    /// A row the tip must have (that edge's distance from it), or 0.
    double forced_row = 0;
    /// A film end's first rows that do not give way to a cap split
    /// farther out (add_cap_splits_as_rows).
    size_t kept_rows = 0;
    /// A film's end on an oblique face: its one row's exact offset.
    std::optional<Vec3> exact_offset;
    std::array<double, 2> depth{};  ///< how far each face reaches from the edge
    double longest = 0;             ///< a tip's longest subsegment
    double radians = 0;             ///< a tip's angle
    double cell = 0;                ///< the cell size at a tip; 0 for given rows
    /// Per row and face, the offset of its points from their tip point
    /// (set_row_offsets).
    std::vector<std::array<Vec3, 2>> offsets;
    /// How far from the tip the band is cleared of cell points; 0 for 1.5
    /// times the last row (band_reach).
    double band = 0;
  };

  /// How far from its tip a band is cleared of cell points and mirrored.
  static double band_reach(const Wedge& w) { return w.band > 0 ? w.band : 1.5 * w.rows.back(); }

  /// A point of a face's cap edge (an edge that leaves the tip's end along
  /// the rows): its distance from that end and its offset from it, exact on
  /// the lattice.
  struct CapSplit {
    int face = 0;  ///< 0 or 1, as in Wedge::faces
    double distance = 0;
    Vec3 offset{};
    Vec3 point{};  ///< where it is
  };

  /// A thin film ending on an oblique face of another region: its top
  /// face meets that face (`slope`) at an acute angle along `edge`, and
  /// its bottom face leaves the slope's far edge (`foot`), where the
  /// region across the slope has its own wedge (a gate oxide ending on a
  /// bird's beak: silicon, field oxide and gate oxide meet at the foot).
  struct SliverEnd {
    int edge = -1, top = -1, slope = -1, bottom = -1, foot = -1;
    int film = -1;    ///< the film's region
    int across = -1;  ///< the region across the slope
    int beyond = -1;  ///< the polygon continuing the slope past `edge` (across's), or -1
    double slope_length = 0;
    Vec3 offset{};  ///< from the edge's front to the foot's point dropped onto the top
  };

  /// Thin films that end on an oblique face. Meshed as wedges, the
  /// slope (as short as the film is thin) left the film's sliver and the
  /// wedge across it no room for rows: both edges were split as finely as
  /// the slope is short along their whole length, the long faces beside
  /// them kept only two rows, and repair cascaded along the film (seed 1 of
  /// locos_gate_oxide: 3792 repair points on a one-cell slice, 11000
  /// violations). Instead the film's end is a right prism: the top face
  /// takes the foot's points dropped onto it (a film-end row), and the
  /// wedge across has its rows run on along the slope's continuation, with
  /// one row at the film's edge, whose chain it is.
  void find_sliver_ends();

  /// The edges where two faces of one region meet at a sharp angle (any
  /// pair of the edge's faces: a wedge tip that ends on a third face too).
  void find_wedges();

  /// Where a thin film's side face (strip) is not at right angles to the
  /// film, the stacks at the leader's edge against it slide along the strip
  /// by thickness x tan(tilt), which shears the prisms of the leader's
  /// triangles at that edge, and their circumcentres leave the film unless
  /// those triangles are narrow. Measured on a 1.75 nm film whose end is
  /// tilted by 10 and 30 degrees: cells of 10 and 2.5 nm there, about
  /// thickness / tan(tilt), were the widest with all six checks zero. So
  /// the leader gets rows at power-of-two distances from that edge, from
  /// that width up to its cells.
  /// Rows on the film's leader along its edge `e` with a strip (or the
  /// mitre of a bend) whose plane has the normal `n_strip`; `strip` is
  /// that polygon (the other leader at a bend).
  void add_film_end(const ThinFilm& film, int e, const Vec3& n_strip, int strip);

  /// Where a strip overhangs the leader of stacked films, each upper
  /// film's top corner lies beyond the edge by the overhang of the films
  /// below (their tops times the tangent), and its leader's first point
  /// inside is the lifted first row, farther still: that film's prisms
  /// from its corner are sheared by its own thickness times the tangent
  /// and wider than its thickness over the tangent, so their circumcentres
  /// leave it, whatever the lowest leader's rows (t1 tan > t2 / tan: 24
  /// tetrahedra up to 1.7 nm outside the cap on stacked_films seeds 2, 4,
  /// 9). So the film below gets a row of its own under the corner: a point
  /// on its far face (the upper film's leader, whose stacks lift it) within
  /// that width of the corner, and its foot along the film's normal on the
  /// strip, so that the film below keeps a right triangle there. And
  /// where another film's corner lies on the strip below this film's top
  /// corner, a row on the far face over it (the comments inside say why).
  /// `into` points into the leader from `e`, `tops` are film_tops(film),
  /// `first` the leader's first row there.
  void add_overhang_rows(const ThinFilm& film, int e, int strip, const Vec3& into,
                         const std::vector<double>& tops, const std::vector<double>& corners,
                         double first);

  /// At a film's end whose strip leans over its leader by `lean` per unit
  /// thickness, rows where the stacks meet the strip's plane at other
  /// films' corners there (heights `corners`), where the film's own rows
  /// would leave an obtuse triangle or a point in a strip's sphere (two
  /// films meeting on a face; the comments inside say which). `rows` are
  /// sorted; returns how many of the first rows now never give way to a
  /// cap split (Wedge::kept_rows).
  static size_t add_corner_rows(std::vector<double>& rows, size_t kept,
                                const std::vector<double>& corners, double lean, double thickness);

  /// The heights over the leader of the edges parallel to `e` on the
  /// film's strips in the plane of `strip`, and on the polygons in that
  /// plane beside them: other films' top corners (two films meeting on a
  /// face), below or above this film's top (itself and the tops of films
  /// stacked on it left out).
  std::vector<double> strip_corners(const ThinFilm& film, int e, int strip) const;

  /// The rows of add_overhang_rows and of a corner on the strip make right
  /// triangles with a strip's subsegment as the hypotenuse, whose third
  /// vertex then lies on that subsegment's diametral sphere: a tie that
  /// the Delaunay step may break against the strip (films_side_by_side
  /// seed 37: 6 strip faces missing). They go 2% farther from the
  /// corner, outside the sphere; measured on the films' cross-sections,
  /// as good as the right angle (tilts 3-60 degrees, films 0.5-5 nm).
  static constexpr double kPastRightAngle = 1.02;

  /// Where a film bends (film_bends), the stacks of the leaders' common
  /// edge run in the mitre, the plane half way between the two faces, not
  /// along either face's normal: the prisms of the triangles at that edge
  /// are sheared as at a film's end on a strip tilted by half the bend,
  /// and their circumcentres leave the film unless those triangles are
  /// narrow. Each leader gets the film-end rows from that edge.
  void add_film_bends();

  /// Where a layered face ends on a wall of its growth side (the channel's
  /// edge against the isolation beside it), the wall takes the stacks'
  /// points in rows a layer apart, while the face of the region across the
  /// wall that leaves the same edge (the isolation's top) has only its
  /// cells: its tetrahedra on the wall's thin rows then have faces whose
  /// circumcentres leave the region. That face gets the same rows, at the
  /// distances from the edge at which the stacks meet the wall.
  void add_layer_edges(const LayeredInterface& li);

  /// Whether the wall stands at right angles to the layered face along the
  /// edge, so that the stacks run straight down it, each point at its
  /// layer's distance from the edge.
  bool wall_at_right_angles(const LayeredInterface& li, int face, int wall, int edge) const;

  /// Whether `across` is a face, not in the wall's plane, of a region on
  /// the wall's far side from the growth side.
  bool faces_across_wall(const LayeredInterface& li, int wall, int across) const;

  void add_layer_edge(const LayeredInterface& li, int edge, int across);

  /// Given rows on one face from an edge (a film's end, a face across a
  /// layered wall), as far as the face reaches.
  Wedge one_face_band(Wedge::Kind kind, int edge, int face, std::vector<double> rows) const;

  /// Along the leader, from its edge with the strip, how far per unit
  /// thickness the stack of that edge sits when it slides along the strip:
  /// positive where the strip leans over the leader (the top corner lies
  /// over the leader's inside), negative where it overhangs.
  double lean_over_leader(const ThinFilm& film, const Vec3& n_strip, const Vec3& into) const;

  /// The leader's unit normal pointing into the film.
  Vec3 into_film(const ThinFilm& film) const;

  /// The tops of the film and of the films stacked on it (a film whose
  /// leader is this one's follower, and so on), from its leader: the
  /// distances at which its stacks land on each far face.
  std::vector<double> film_tops(const ThinFilm& film) const;

  /// The tangent of the angle between the film's normal and a strip.
  double end_tangent(const ThinFilm& film, const Vec3& n_strip) const;

  /// Where the strip leans over the leader so far that the stacks of
  /// points nearer its edge `e` than the lean would leave the film: the
  /// distances from that edge at which the stacks meet the strip at each
  /// stacked film's top corner (film_tops); else none. None for a
  /// stacked film's leader (its points are the film's below).
  std::vector<double> lean_rows(const ThinFilm& film, int e, const Vec3& n_strip) const;

  void add_wedge(int e, int a, int b);
  /// The sharp wedge between faces a and b at edge e, if they make one.
  std::optional<Wedge> make_tip(int e, int a, int b) const;

  /// Where `strip` is a thin film's strip, the face of `region` in its
  /// plane that continues it across one of its edges (the field oxide's
  /// top beside a gate oxide's foot), or -1.
  int strip_continued(int strip, int region) const;

  /// Rows run to half a cell short of a face's far side, or to 0.45 of its
  /// depth where a wedge at the far side has rows on it too. Measured on
  /// the stress set (37 of 50 well fitted) against rows within a third of
  /// the depth (35 of 50), which left the faces' unmirrored cell points
  /// where a short wedge is thinner than its cells.
  void fit_wedge_rows();

  /// Splits each subsegment of the edge's chain longer than `longest` into
  /// equal parts no longer than it.
  void split_chain_finer(int edge, double longest);

  /// Where the tip edge ends on an end cap, the two faces' edges that leave
  /// it along the rows (the cap's edges) get the same cell splits inside
  /// the band: each takes the other's distances from the end, but for one
  /// within 5% of a split of its own (a cell plane crossing both edges near
  /// one distance), which would leave a subsegment far shorter than its
  /// neighbours, held in the spheres of the cap's triangles (4 faces
  /// outside on the oxide wedge at 24 degrees).
  void mirror_end_chains(const Wedge& w);

  /// The edge of face f that leaves tip point `end` along the rows, or -1.
  int end_edge(const Wedge& w, int f, int end) const;

  double longest_subsegment(int edge) const;

  /// How far the polygon reaches from a line through `from` along `into`.
  double depth(int polygon, const Vec3& from, const Vec3& into) const;

  /// The unit vector in the polygon's plane, at right angles to its edge,
  /// pointing into it: left of the edge as its loop walks it, the loops
  /// running counterclockwise about the frame's normal (holes clockwise).
  Vec3 into_polygon(int polygon, int edge) const;

  /// Rows on both faces of every wedge beside each tip chain point that has
  /// none yet, as far as both faces reach; the faces' own points in the
  /// band are dropped. Returns whether any row was added.
  bool add_wedge_bands();

  /// A band of a film's end or of a face across a layered wall has rows
  /// that ignore the cell splits of its faces' cap edges (the edges that
  /// leave the band's edge at its ends). A split between two rows makes an
  /// obtuse triangle with the next row's point inside the face, and in a
  /// film's prism over it the diagonal face from the obtuse corner has its
  /// circumcentre outside the film. So the splits become rows, as far as
  /// the band is cleared; a row near a split gives way to it. Measured on
  /// the stress set: 49 of 50 well fitted, against 37 of 50 without (45
  /// with film ends alone; on the oxide wedge in silicon, wedges sharing a
  /// face with the silicon sliver's failed at 20-41 degrees with it).
  void add_cap_splits_as_rows(Wedge& w, const std::vector<CapSplit>& cap) const;

  /// The chain points of the faces' cap edges at both ends of the tip (the
  /// far end first), but the tip's own ends.
  std::vector<CapSplit> cap_splits(const Wedge& w) const;

  /// A tip's cap splits within its band as its own rows make it (1.5
  /// times the last) that lie nearer its own edge than the edge of any
  /// other band on their face. A tip that shares a face with other bands
  /// takes no other cap splits as rows (their rows meet on the face, and
  /// the splits near them are theirs; taking every split, the band grew
  /// with them and 12 cases of the stress run failed); but a split within
  /// its own band with no row through it is an obtuse triangle on the
  /// face (a tilted film's leader ending on the silicon's sharp end face,
  /// its film end band on the same edge: 4 faces outside the film beside
  /// the cap).
  std::vector<CapSplit> own_cap_splits(const Wedge& w, const std::vector<CapSplit>& splits) const;

  /// After a tip took its own cap splits as rows: its band ends before the
  /// first cap split beyond its last row, whose points inside the faces
  /// are cell points then, kept (cleared to 1.5 times a last row that was
  /// a split, the cell points of the next split went, and the cap's point
  /// there had no row beside it: 2-16 faces outside on 6 cases of the
  /// stress run).
  void end_band_before_next_split(Wedge& w, const std::vector<CapSplit>& splits) const;

  /// Each row's offsets along the faces: a row through a cap split takes
  /// the split's own offset, exact on the lattice, else the rounded row
  /// distance along `into`. Rounded from the distance, a split's offset
  /// would miss it by a rounding, so the row's points would not be on one
  /// line, and the four points of two rows beside the cap not on one plane:
  /// a sliver on the face, dropped as flat, leaves a hole in the film. So
  /// does a row taken from one face's split where the other face has a
  /// split at the same distance that it did not take (own_cap_splits): the
  /// row moved that split a quantum off its cell row (a 27-degree oxide
  /// wedge whose upper face leaves the silicon's top, the second tip's band
  /// on that face: a face missing and a crack). `splits` are all the cap
  /// splits.
  void set_row_offsets(Wedge& w, const std::vector<CapSplit>& splits) const;

  /// Whether p lies on the polygon: in its plane, inside it or on its edges.
  bool lies_on(int polygon, const Vec3& p) const;

  /// Drops the cell points within 1.5 times the last row's distance of a
  /// tip edge from its two faces and from the faces of its region at the
  /// edge's ends (the wedge's end caps).
  void clear_wedge_bands();

  static double distance_to_segment(const Vec3& p, const Vec3& a, const Vec3& b);

  /// Places the stack points that lie on walls and wall edges, then makes
  /// the triangulation conforming again; repeated while new edge vertices
  /// (from Gabriel splits or repair) bring new stacks.
  void add_layers();

  /// Where a stack runs down a wall Q and, across Q, another face R of the
  /// same region meets Q at an acute angle (the isolation oxide's top
  /// corner beside a sloped wall), R gets the stack's points mirrored at
  /// the same distances from the edge: concentric shells, so that the
  /// wedge's triangles pair a row of Q with a row of R and keep their
  /// circumcentres inside the wedge.
  /// The wall a stack slides down: its one constraint, or at a cap's
  /// corner the one of its two whose edge with the layered face the cap
  /// crosses at right angles (a shell on the face across it then runs
  /// along that face's cap edge, as its rows do); else -1.
  int sliding_face(const LayerStack& s) const;

  void add_wedge_shells(const std::vector<std::vector<int>>& polygons_at,
                        std::vector<LayerStack>& stacks) const;

  static bool shares_region(const PlcPolygon& a, const PlcPolygon& b);

  bool contains_point(int polygon, const Vec3& p) const;

  /// Adds a stack point to the target polygon whose plane it lies in
  /// (strictly inside it), or to the chain of a target's edge it lies on,
  /// snapped exactly onto that plane or edge; where it went, or nothing if
  /// it is on neither (the stack has left its walls).
  std::optional<Vec3> place_on_boundary(const Vec3& p, const std::vector<int>& targets,
                                        std::set<int>& walls);

  /// A stack point within rounding of point i of the edge's chain: a cell
  /// split there (a layer's depth on a cell plane, where a beak's
  /// underside crosses it) gives way to the stack's exact translate of its
  /// base, so that the layer's row along the wall stays on one line: the
  /// split, a quantum off, left the four points of two rows not coplanar,
  /// and the sliver between them, dropped as flat, a crack under the LOCOS
  /// beak (mc = 0.5, 10-30 degrees: 2 polygons uncovered, 44 topology
  /// counts). The chain's ends, rows and points placed before stay.
  /// Returns where the stack's point is.
  Vec3 take_chain_point(PlcEdge& e, size_t i, const Vec3& p, std::set<int>& walls);

  /// p exactly on an axis-aligned polygon's plane (its quantized
  /// coordinate); on an oblique one p stays where the stack put it, an
  /// exact translate of its base.
  Vec3 snap_onto_polygon(Vec3 p, int polygon) const;

  /// p exactly on the coordinates that segment ab keeps fixed.
  static Vec3 snap_onto_segment(Vec3 p, const Vec3& a, const Vec3& b);

  /// Drops a wall's own (cell) points inside the band that its stacks
  /// sweep: the quadrilaterals between neighbouring stacks along each
  /// chain, widened by a third of the last layer's thickness.
  void clear_layer_bands(const std::vector<LayerStack>& stacks, const std::set<int>& walls);

  /// Drops the polygon's interior points for which `drop` holds, counted
  /// in the result; the polygon is triangulated again if any went.
  template <class Drop>
  void drop_interior(PolygonWork& w, Drop drop) {
    std::vector<Vec3> kept;
    for (const Vec3& x : w.interior)
      if (!drop(x)) kept.push_back(x);
    if (kept.size() == w.interior.size()) return;
    result_.interior_points_dropped += static_cast<long>(w.interior.size() - kept.size());
    w.interior = std::move(kept);
    w.dirty = true;
  }

  /// At a sliver's foot (find_sliver_ends) the stacks are given up: they
  /// would run down the face across, inside the tip's first row, whose
  /// points there would have to be mirrored onto the slope, inside the
  /// film's right prism (stress seed 2 of locos_gate_oxide: 2500 repair
  /// points on two cells' width).
  void give_up_at_sliver_feet(std::vector<LayerStack>& stacks,
                              const std::vector<Vec3>& points) const;

  /// The final stacks, each cut at its first point that is not in the
  /// boundary triangulation (for a wall point) or that lies outside the
  /// growth side or inside a boundary triangle's diametral sphere (for an
  /// interior point).
  void finish_stacks();
  /// Repair stops refining a triangle whose circumradius is below this
  /// fraction of the local cell size; what is left is reported.
  static constexpr double kSmallestRepair = 1.0 / 64;

  void make_gabriel();

  /// The current triangles over the registry's points followed by every
  /// polygon's interior points, and the polygon of each triangle.
  struct Snapshot {
    std::vector<Vec3> points;
    std::vector<Tri> triangles;
    std::vector<int> polygon;
  };

  Snapshot snapshot() const;

  /// Boundary repair (docs/design.md, "Step 7: verification and repair"):
  /// a boundary point strictly inside the diametral sphere of another
  /// polygon's triangle (faces meeting at an edge, an oblique wall beside an
  /// axis-aligned cap) can keep that triangle out of the Delaunay
  /// tetrahedralization. The triangle's circumcentre joins its polygon, or,
  /// where the centre would encroach a subsegment, that subsegment is split
  /// (Ruppert's rule). Returns whether anything was added.
  bool repair_round();
  /// Whether p lies within a band of rows (a wedge's tip, a film's end).
  bool in_a_band(const Vec3& p) const;

  /// Places each triangle's circumcentre in its polygon (or splits the
  /// subsegment it encroaches), except in a follower (which follows its
  /// leader) and for a triangle already below the smallest repair size
  /// (counted in `unresolved`). Returns how many were refined.
  long refine_triangles(const Snapshot& snap, const std::set<int>& triangles,
                        long* unresolved = nullptr);

  /// A stack inside its region is cut at its first point in the forbidden
  /// region (finish_stacks). Where that point lies in the sphere of a
  /// boundary triangle, or of an edge opposite its obtuse angle (a coarse
  /// triangle of an end face just below the rows at which the stacks meet
  /// it), the triangle is refined instead, as repair refines a triangle
  /// that a boundary point encroaches. Returns whether anything was added.
  bool refine_under_free_stacks(const Snapshot& snap, const std::vector<LayerStack>& stacks);

  /// Gives up (empties) the user's stacks that a wall slides over one of
  /// their own layered faces: where a wall of the growth side meets a
  /// layered face at an acute angle inside it (the silicon's end face under
  /// a surface tilted towards it), the stack of an edge vertex, running down
  /// the wall, leans over the face by d tan(90 - angle) and lies in the
  /// diametral spheres of the face's triangles along the edge. Repair then
  /// refines them to the layers' thickness along the whole edge, each new
  /// edge vertex bringing a stack of its own (a 56-degree tilt with one
  /// 0.66 nm layer: 1000 of 1006 interface triangles unstacked, 1200 faces
  /// outside, 28 s, against 0.3 s and all six zero without layers).
  void give_up_leaning_stacks(std::vector<LayerStack>& stacks) const;

  /// Whether the stack runs inside its region, on no wall and towards no
  /// film's far face (its points are placed after the boundary).
  bool runs_inside(const LayerStack& s) const;

  /// Per PLC polygon, whether it is a face of one of the interfaces.
  std::vector<char> layered_polygons(const std::vector<LayeredInterface>& interfaces) const;

  /// The points verification asked for, placed as repair places a
  /// triangle's circumcentre. A point that splits a subsegment instead is
  /// tried again on the split chain, until it is placed or splits no more:
  /// points asked for in later rounds of centre repair near one subsegment
  /// all split it once, so without this they add nothing and the repair
  /// stalls (the beak's 64-degree base corners of stress seed 29).
  void add_requested();

  /// A point asked for on a thin film's far face, dropped along the film's
  /// normal onto its leader (through the films under a stacked one), whose
  /// stacks lift it back: the far face follows its leader, and a
  /// triangle's circumcentre there is its leader triangle's lifted. A face
  /// over an obtuse leader triangle at a film's cap edge (a cell plane
  /// crossing that edge with no point beside it inside) has its
  /// circumcentre above the film, and the path to it crosses the far face
  /// first (tilted_film seed 32, 70 deg: 4 faces 0.29 nm outside). Nothing
  /// for a strip, or a point not over the leader.
  std::optional<PolygonPoint> onto_leader(PolygonPoint r) const;

  /// A repair point joins its polygon, or, where it lies in a subsegment's
  /// diametral circle, that subsegment is marked for splitting instead
  /// (Ruppert's rule); but an edge only of a film's strips is never split
  /// (strip_edge_): its points are the film's stacks, and a split at its
  /// midpoint, asked for by centre repair at a wrapped gate oxide's foot,
  /// was a point inside the film's prism at the end face (28 circumcentres
  /// and faces outside). A follower's own edges still are: a repair split
  /// there kept wrapped films at 30 degrees well fitted (sti_recessed
  /// seeds 2 and 8: 4 faces outside without).
  /// Returns what it did.
  enum class Placed { point, split, nothing };
  Placed place_repair_point(PolygonWork& w, const Vec3& p, std::map<int, std::set<int>>& splits);

  /// A subsegment of the polygon (edge, chain position) whose diametral
  /// circle holds p, if any.
  std::optional<std::pair<int, int>> encroached_segment(const PolygonWork& w, const Vec3& p) const;

  /// Splits the given subsegments (edge -> chain positions), in every
  /// polygon that shares them: at their midpoints, or on concentric shells
  /// where they touch an acute corner (split_point).
  void apply_splits(const std::map<int, std::set<int>>& splits, long& counter);

  /// Where subsegment i of an edge's chain is split. Midpoint splitting
  /// of two segments that meet at an angle below 60 degrees never ends:
  /// each split leaves the neighbour's subsegment encroached. A subsegment
  /// that starts at such a corner is split at a power-of-two distance from
  /// the corner instead (Ruppert's concentric shells), so the subsegments
  /// on both sides of the corner come to equal lengths, and segments of
  /// equal length at any angle do not encroach each other.
  Vec3 split_point(int edge, const std::vector<int>& chain, size_t i) const;

  /// Whether the edge meets another edge of one of its polygons at PLC
  /// vertex v at an angle below 60 degrees.
  bool acute_corner(int edge, int v) const;

  int edge_id(int a, int b);

  void collect_edges();

  /// Triangulates every dirty polygon and applies the fixes it asks for.
  /// Returns whether anything changed.
  bool refine_round();

  /// Drops interior points within a rounding (a millionth of a cell at
  /// the finest) of an earlier one or of a chain point. Two triangles of a
  /// cocircular pair share their circumcentre, so repair can ask for one
  /// point twice; the CDT would keep both and make a triangle of zero area,
  /// whose circumcentre, asked for in the next round, can lie anywhere, off
  /// the polygon's plane too.
  void drop_repeated_interior(PolygonWork& w) const;

  /// A follower's edge takes no splits until the film's stacks land on it
  /// (add_layers), so an interior point in the diametral circle of one of
  /// its subsegments can only go, and so must every other one there: one
  /// at a time, a round each (the CDT names only the apex of the triangle
  /// on the subsegment), a face beside a long unsplit follower edge ran out
  /// of rounds (the field oxide's top beside a wrapped gate oxide's foot,
  /// 0.65 um long, with cells of 40 nm along it: "did not become Gabriel
  /// after 60 rounds"). Adds to `drop` every interior point of the polygon
  /// strictly inside that circle but the rows' points.
  void drop_inside_circle(const PolygonWork& w, int edge, int position, std::set<Vec3>& drop) const;

  /// The polygon's boundary chain points first, then its interior points.
  PolygonCdtInput cdt_input(PolygonWork& w, std::vector<std::pair<int, int>>& segment_edge);

  void emit();

  const Plc& plc_;
  const std::vector<PolygonPoint>& requested_;
  const CellTree& cells_;
  const CellOptions& options_;
  const std::vector<LayeredInterface>& layers_;
  const std::vector<bool> semiconductor_;  ///< per region
  const GridCoordinates grid_;
  std::map<Vec3, Vec3> placed_;  ///< stack points given to walls and edges: where they went
  std::set<Vec3> placed_at_;     ///< the places
  std::vector<LayeredInterface> all_layers_;  ///< the user's, then thin films'
  std::vector<std::vector<int>> far_faces_;   ///< per layer: a film's followers, else none
  std::vector<char> follower_;                ///< per polygon: a film's follower or strip
  std::vector<char> follower_edge_;           ///< per edge: not split by cells (a film's)
  std::vector<char> strip_edge_;  ///< per edge: a follower edge of strips only, no follower's
  bool films_placed_ = false;
  std::vector<ThinFilm> films_;
  std::vector<Wedge> wedges_;
  std::vector<SliverEnd> slivers_;
  std::set<std::pair<int, int>> banded_;  ///< (wedge, tip chain point) with rows
  std::set<Vec3> wedge_points_;           ///< the rows' points: never dropped
  std::set<Vec3> end_rows_;  ///< stacked_end bands' points and their stacks' (add_overhang_rows)
  std::optional<WallLines> lines_;         ///< once the polygons' frames exist
  long repair_budget_ = kMinRepairBudget;  ///< repair points allowed in all
  PointRegistry registry_;
  std::map<std::pair<int, int>, int> edge_index_;
  std::vector<PlcEdge> edges_;
  std::vector<PolygonWork> work_;
  Vec3 last_split_{};  ///< named when splitting does not end
  BoundaryTriangulation result_;
};

}  // namespace tessera::detail
