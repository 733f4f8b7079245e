#pragma once
// Internal: the true disk's bending places. A shortest path for a disk of radius r bends only
// around circles: radius r around the obstacles' convex vertices, R + r around circle obstacles.
// It is a chain of segments tangent to two circles (or a circle and the start or goal) and arcs
// along the circles between them, each arc inside its vertex's exposed cone (between the outward
// normals of the vertex's two edges). Here: the circles, certified against the world (isolated,
// tight, their exact contacts), the tangents between two of them, and the polylines that stand
// for arcs. The search over them is planner/search's TangentGraph.
//
// The circles are grown by a tiny `inflation` (2^-40 of the scene's coordinate scale, far above
// double rounding; a circle beside a door a hair wider than 2r by a quarter of that hair, down
// to 2^-48 of the scale): tangent points rounded to doubles then stay outside the true circles,
// and a tangent segment is kept exactly when the C-space's exact test finds that rounded
// segment free.
#include <cmath>
#include <cstddef>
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

// A line in exact rationals, a x + b y = c (disk_circles.cpp).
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

// The tangent from circle a (turning side_a: +1 counter-clockwise round the centre, -1
// clockwise) to circle b (side_b); false when there is none, or an end falls outside its
// circle's cone. A point is a circle of radius 0 (pass a DiskCircle).
bool disk_tangent(const DiskCircle& a, int side_a, const DiskCircle& b, int side_b, Tangent& out);
// Do the two circles touch exactly (each the other's contact: a door exactly 2r wide between
// them)? Then disk_tangent() gives their inner tangents as one of length 0 at the contact point.
bool circles_touch(const DiskCircle& a, const DiskCircle& b);
// The angle swept turning `side` round c from direction from_dir to to_dir (unit vectors from
// the centre; radians, >= 0), or -1 when that runs backwards through a vertex's cone (both
// directions must lie in it: disk_tangent() checks). One atan2, none for a backward turn.
double sweep_between(const DiskCircle& c, int side, Point from_dir, Point to_dir);
// sweep_between(...) < 0, without its atan2.
bool sweeps_backwards(const DiskCircle& c, int side, Point from_dir, Point to_dir);
// The direction of travel round a circle turning `side` where the radius points along `dir`:
// the radius turned a quarter towards the side.
inline Point travel_direction(Point dir, int side) { return {-side * dir.y, side * dir.x}; }
// c's contact (one with a line) at direction `dir` from its centre, within a hair (a route's
// tangent points are computed in doubles on grown circles: at a contact they lie within ~2^-40
// of it), or nullptr.
const DiskContact* contact_at(const DiskCircle& c, Point dir);
// Is p exactly on the line?
bool on_line(const ExactLine& line, Point p);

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
