#pragma once
// The true disk's visibility graph. A shortest path for a disk of radius r bends only around
// circles: radius r around the obstacles' convex vertices, R + r around circle obstacles. It is
// a chain of segments tangent to two circles (or a circle and the start or goal) and arcs along
// the circles between them, each arc inside its vertex's exposed cone (between the outward
// normals of the vertex's two edges). Internal (not installed): the visibility planner uses it.
//
// The graph works on circles grown by a tiny `inflation` (2^-40 of the scene's coordinate scale,
// far above double rounding; a circle beside a door a hair wider than 2r by a quarter of that
// hair, down to 2^-48 of the scale): tangent points rounded to doubles then stay outside the true
// circles, and a tangent segment is kept exactly when the C-space's exact test finds that
// rounded segment free. Segment tests run on an edge's first use and are kept (thread-safe; no
// answer depends on what was computed before).
#include <atomic>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <vector>

#include "psoplan/geometry/primitives.h"

namespace psoplan {
namespace detail {
struct PieceEdges;  // path_validator.h
bool has_vertex(const PieceEdges& edges, Point p);
}

class RecentBlockers;  // cspace_graphs.h

// A line in exact rationals, a x + b y = c (tangent_graph.cpp).
struct ExactLine;
// A double point exactly on the line, the nearest to `near` found within a few hundred ulps of
// it (along the line's steeper axis), or nullopt: the line holds none there.
std::optional<Point> snap_onto(const ExactLine& line, Point near);
// Is it the same line?
bool same_line(const ExactLine& a, const ExactLine& b);

// Where a tight circle's true circle touches material not its own, exactly (a door exactly 2r
// wide), or where a circle's own edge runs along such a door's line: the point, and the line
// tangent to the circle there, the only line a path through the point can follow. A door a hair
// wider than 2r (too little for the circles to be grown apart) has one too: a line across it.
struct DiskContact {
  Point point;  // rounded
  Point dir;    // unit, from the centre towards the point
  double angle = 0;  // dir's
  std::shared_ptr<const ExactLine> line;
  // the material is a circle obstacle or a vertex: its centre (a door between two circles),
  // else (an edge, the bounds) none
  std::optional<Point> other_center;
  // touching exactly (a door exactly 2r wide); else a door a hair wider: the line then runs
  // through a rational point inside the door, across it, a hair off the true circles
  bool exact = true;
};

struct DiskCircle {
  Point center;
  double radius = 0;       // the true radius: r, or R + r
  double grown = 0;        // radius + the graph's inflation: what the tangents touch
  bool full = false;       // a circle obstacle: exposed all round
  Point cone_from, cone_to;  // unit outward normals of the incoming and outgoing edge (vertices)
  double cone_start = 0, cone_width = 0;  // the same as angles: cone_from's, and the turn to cone_to
  std::size_t obstacle = 0;
  // Certified (exactly): no material but the convex pieces that have the vertex as their own
  // (its own circle obstacle) comes within r of the disk out to grown / cos(kIsolationHalfAngle),
  // and that disk stays inside the bounds (the own pieces: see disk_circles). Every arc polyline round it with half-angle at most
  // that, inside its cone, is then free: no test needed.
  bool isolated = false;
  // Certified (exactly): beside it some material not its own leaves a door of at least 2r but
  // narrower than 2r plus four times the least inflation (2^-8 of the graph's): exactly 2r among
  // them. The circle is grown by that least inflation (else by a quarter of the narrowest door's
  // excess over 2r, at most the graph's inflation, which keeps every door beside it open), and
  // the grown circles still close such a door.
  bool tight = false;
  // A tight circle's doors (and those of the circles at the ends of a door's edge), each
  // exactly: nullptr for most circles. Shared by the circle's copies.
  std::shared_ptr<const std::vector<DiskContact>> contacts;
  // A tight circle beside a door it could not make exact (a vertex of a point robot, a piece of
  // many vertices, a door wider than 2r by less than a double can resolve): a route beside it is
  // not proven the shortest.
  bool unresolved = false;

  // Is this obstacle material the circle's own: its circle obstacle, or a convex piece (of
  // obstacle `of`) with the circle's vertex among its own? The isolation certificate and the
  // arc pieces' segment test both skip exactly this (see disk_circles, arc_piece_free).
  // A piece of many vertices is asked through its edge grid (`edges`, if given).
  bool owns(std::size_t of, const std::vector<Point>& piece, const detail::PieceEdges* edges = nullptr) const {
    if (of != obstacle) return false;
    if (full) return piece.empty();
    if (edges) return detail::has_vertex(*edges, center);
    for (Point q : piece)
      if (q == center) return true;
    return false;
  }
};

// One tangent segment: leaving circle `from` turning `from_side` (+1 counter-clockwise round the
// centre, -1 clockwise), arriving at `to` turning `to_side`. A point end has radius 0.
struct Tangent {
  Point from_point, to_point;  // on the grown circles, rounded to double
  Point from_dir, to_dir;      // unit directions from the centres to those points
  double length = 0;           // between the grown circles
};
inline double angle_of(Point unit_dir) { return std::atan2(unit_dir.y, unit_dir.x); }

inline constexpr double kIsolationHalfAngle = 1e-2;

class TangentGraph {
 public:
  // segment_free(a, b, round): the C-space's exact test (model disk); with a circle given, the
  // material of that circle's own (its convex pieces with its vertex, or its circle obstacle)
  // is skipped: the caller vouches that ab lies in the circle's cone and outside the circle.
  // `recent` (or nullptr): cells to try first, as cspace_graphs.h's segment_free does.
  using SegmentTest = std::function<bool(Point, Point, const DiskCircle*, RecentBlockers*)>;
  TangentGraph(std::vector<DiskCircle> circles, SegmentTest segment_free);
  ~TangentGraph();
  TangentGraph(const TangentGraph&) = delete;
  TangentGraph& operator=(const TangentGraph&) = delete;

  std::size_t size() const;
  const DiskCircle& circle(std::size_t i) const;
  // Is any circle tight (DiskCircle::tight)? Its doors exactly 2r wide are searched through its
  // contacts (a zero-length tangent, arcs with a piece on the door's line, tangents along it).
  bool tight() const;
  // Is any circle unresolved (DiskCircle::unresolved)? Then a search on these circles may miss a
  // passage a hair wider than 2r, and its route is not proven the shortest.
  bool unresolved() const;

  // Partners of (circle i, side): packed as (j << 1) | (side_j > 0), tangent at both ends,
  // ascending. Computed on each call (tests, and prepare's budget): a search looks at them
  // region by region instead.
  std::vector<std::uint32_t> partners(std::size_t i, int side) const;
  // Exact, kept: is the rounded tangent segment from (i, side) to `partner` (packed; a tangent
  // there) free? When it is tested now, `recent`'s cells are tried first (the same answer).
  bool visible(std::size_t i, int side, std::uint32_t partner, RecentBlockers* recent = nullptr) const;
  // What is known of the tangent from (i, side) to `partner` (packed): free or blocked (an
  // earlier visible()), absent (an earlier note_absent()), or nothing yet. A search skips the
  // blocked and the absent without computing them.
  enum class Known : std::uint8_t { nothing, free, blocked, absent };
  Known known(std::size_t i, int side, std::uint32_t partner) const;
  // tangent() found no tangent from (i, side) to `partner` (kept, so that later searches need
  // not compute it again).
  void note_absent(std::size_t i, int side, std::uint32_t partner) const;

  // The circles by region: a tree over their centres (the leaves: cells of a uniform grid of
  // about 16 circles, none empty), so a search can look at a list's partners a region at a time,
  // those whose bound comes up, and skip the rest (most of a large field).
  static constexpr std::uint32_t kNoRegion = 0xffffffffu;
  struct Region {
    Box disks;               // holds every grown circle of the region (rounded outwards)
    Box centres;             // the centres' box
    double max_grown = 0;    // the largest grown radius in it
    std::uint32_t child[4] = {kNoRegion, kNoRegion, kNoRegion, kNoRegion};
    std::uint32_t first = 0, count = 0;  // a leaf (count > 0): region_circles()[first, first + count)
    std::uint32_t leaf_from = 0, leaf_to = 0;  // the leaves under it: numbers [leaf_from, leaf_to)
    // The convex ring (refuses_tangent) every circle in it belongs to, or kNoRegion
    std::uint32_t ring = kNoRegion;
    bool leaf() const { return count > 0; }
  };
  // The partners of (i, side) as partners() gives them, kept, from the kFlatAfter-th call on
  // (a list a batch's searches expand again and again) when the regions that may hold them hold
  // at most kFlatCandidates circles: a search then offers them at once. Otherwise nullptr: the
  // list is searched region by region.
  static constexpr std::size_t kFlatCandidates = 4096;
  static constexpr unsigned kFlatAfter = 3;
  const std::vector<std::uint32_t>* flat_partners(std::size_t i, int side) const;
  // The root is regions()[0]; no region when the graph has no circle.
  const std::vector<Region>& regions() const;
  // The leaves' circles, each leaf's ascending.
  const std::vector<std::uint32_t>& region_circles() const;
  // May region r hold a partner of (i, side)? False only when every centre in it lies too far
  // outside the wedge where i's tangents can end (i's exposed cone, turned towards `side`), or
  // every circle in it is one refuses_tangent(i, .) refuses.
  bool may_hold_partners(std::size_t i, int side, const Region& r) const;
  // Proven: tangent() finds no tangent from circle i to circle j, on any sides. True only when
  // both are vertices of one convex ring of circles (the circles of a convex polygon's vertices,
  // in order, each cone turning on from the one before, once round: their cones tile the
  // directions) and not neighbours on it, and the ring's cones are all wide and its circles
  // large enough that tangent()'s slack cannot join them (tangent_graph.cpp, ConvexRings). A
  // search then skips j (and a region of such circles) without computing the tangent.
  bool refuses_tangent(std::size_t i, std::size_t j) const;
  // known() for every partner in a leaf region at once: element 2 k + (side_j > 0) is what is
  // known of the tangent to its k-th circle (a Known, as a byte), or nullptr while nothing is.
  const std::atomic<std::uint8_t>* known_in_leaf(std::size_t i, int side, const Region& leaf) const;

  // The free tangents of a partner list, all known (a prepared world: every tangent tested once,
  // when it was prepared), in the list's order, each with the tangent partners(i, side) and
  // tangent() give, bit for bit. A search then never offers a blocked one, nor tests one.
  struct FreeTangent {
    std::uint32_t partner;  // packed as in partners()
    Tangent tangent;
  };
  // nullptr until adopt_free_partners.
  const std::vector<FreeTangent>* free_tangents(std::size_t i, int side) const;
  // Tests every tangent of every partner list exactly (on `threads` threads): per list
  // 2 i + (side > 0), the free partners, ascending.
  std::vector<std::vector<std::uint32_t>> free_partner_ids(unsigned threads) const;
  // Takes free_partner_ids' answer (of this graph, or of one made from the same C-space, as a
  // prepared world keeps it), before the graph's first search. Throws std::invalid_argument
  // when it cannot be that: a list too many or too few, ids not ascending or no tangent.
  void adopt_free_partners(const std::vector<std::vector<std::uint32_t>>& free);

  // The tangent from circle i (side) to circle j (side_j); false when there is none, or an end
  // falls outside its circle's cone. A point is a circle of radius 0 (pass a DiskCircle).
  static bool tangent(const DiskCircle& a, int side_a, const DiskCircle& b, int side_b, Tangent& out);
  // Do the two circles touch exactly (each the other's contact: a door exactly 2r wide between
  // them)? Then tangent() gives their inner tangents as one of length 0 at the contact point.
  static bool touching(const DiskCircle& a, const DiskCircle& b);
  // The angle swept turning `side` round c from direction from_dir to to_dir (unit vectors from
  // the centre; radians, >= 0), or -1 when that runs backwards through a vertex's cone (both
  // directions must lie in it: tangent() checks). One atan2, none for a backward turn.
  static double sweep_between(const DiskCircle& c, int side, Point from_dir, Point to_dir);
  // sweep_between(...) < 0, without its atan2.
  static bool sweeps_backwards(const DiskCircle& c, int side, Point from_dir, Point to_dir);
  // A tangent between circle i, touched in direction `dir` (from its centre), and a point `end`
  // (the start or the goal: before the circle when `end_first`), when it runs along a door's
  // line: `end` exactly on the line of i's contact there. Then it is tested as a route along it is
  // made: from `end` to a double exactly on the line a little beyond the contact. nullopt: it is
  // not along a door's line (the caller tests the rounded tangent as usual).
  std::optional<bool> point_tangent_along_door(std::size_t i, int side, Point dir, Point end, bool end_first) const;
  // Is the arc free (exactly, as the circumscribed polyline with half-angle <= h that stands
  // for it)? Kept per circle when the whole exposed arc is free.
  bool arc_free(std::size_t i, int side, double from, double swept) const;
  // Exact: is ab, a piece of a polyline circumscribing an arc round circle i (both ends in its
  // cone), free? On grown circles the circle's own material is skipped: from a point in the
  // cone its nearest point is the vertex, and the piece keeps the inflation's margin beyond r
  // (far above rounding). On true circles (no margin) the whole test runs.
  bool arc_piece_free(std::size_t i, Point a, Point b) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// The polyline that stands for an arc round circle c in a route: arc_polyline's vertices, but
// where a contact of c lies inside the arc it is split there, the vertices either side of the
// contact put exactly on its line (a path through a door exactly 2r wide runs along that line),
// and the first and last vertices on the tangent lines through `arrive` and `leave` (the rounded
// tangent points, if given), or exactly on a contact's line when the arc starts or ends at it.
// nullopt: a contact's line holds no double near where a vertex must go.
// With `piece_free` (an exact test of a piece), every piece is tested, and where one is blocked
// the arc is cut there into finer parts (a quarter of the half-angle each time: the vertices
// stick out a sixteenth as far) until all are free, or nullopt when a part would need a
// half-angle below `least_h`.
using PieceTest = std::function<bool(Point, Point)>;
std::optional<std::vector<Point>> turn_polyline(const DiskCircle& c, int side, double from, double swept, double h,
                                                const Point* arrive = nullptr, const Point* leave = nullptr,
                                                const PieceTest& piece_free = {}, double least_h = 0);
// The least half-angle a refined arc of c goes down to: its pieces then stick out at most a
// quarter of the circle's inflation (a piece still blocked there passes within it of material).
double least_half_angle(const DiskCircle& c);

// The vertices of a polyline circumscribing the arc of c (grown radius) from angle `from`,
// sweeping `swept` radians towards `side`, each piece tangent to the circle, half-angle <= h:
// the first lies on the tangent line at the arc's start, the last on the one at its end.
// No vertex for an arc of (near) zero sweep.
std::vector<Point> arc_polyline(const DiskCircle& c, int side, double from, double swept, double h);

// A convex piece of a polygon obstacle (its vertices are the obstacle's own) and its box.
struct ConvexPiece {
  const std::vector<Point>* vertices = nullptr;
  Box box;
  const detail::PieceEdges* edges = nullptr;  // a piece of many vertices: its edge grid
};

// Circles for every convex vertex (radius r) and circle obstacle (R + r), grown by `inflation`,
// each marked isolated or not (pieces: each obstacle's convex pieces, none for a circle;
// free_box: where the robot's centre must stay, if bounded).
std::vector<DiskCircle> disk_circles(const std::vector<Obstacle>& obstacles,
                                     const std::vector<std::vector<ConvexPiece>>& pieces, double r, double inflation,
                                     const std::optional<Box>& free_box);

}  // namespace psoplan
