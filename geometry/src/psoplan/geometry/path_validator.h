#pragma once
// Exact validation of a polyline against the TRUE disk robot, independent of the C-space:
// squared distances compared with r^2 in rational arithmetic. Touching at exactly r is valid.
// Internal (not installed): programs call validate() in solve.h.
#include <cstddef>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "psoplan/geometry/box_grid.h"
#include "psoplan/geometry/primitives.h"
#include "psoplan/geometry/validation.h"

namespace psoplan {

// A spatial index of obstacles and of their long polygons' edges, for validate_path: with it, a
// segment is tested only against what lies near it, with the same verdict, clearance and
// violation as the test against every obstacle (polyline_judge.cpp says why). Made from the
// obstacles as written (not the C-space), once per obstacle list: a World keeps one
// (judge_index_of, world_index.h). The obstacles must outlive it unchanged.
class JudgeIndex {
 public:
  explicit JudgeIndex(const std::vector<Obstacle>& obstacles);
  ~JudgeIndex();
  JudgeIndex(const JudgeIndex&) = delete;
  JudgeIndex& operator=(const JudgeIndex&) = delete;
  struct Impl;
  const Impl& impl() const { return *impl_; }

 private:
  std::unique_ptr<Impl> impl_;
};

struct ValidationProblem {
  const std::vector<Obstacle>* obstacles = nullptr;
  double robot_radius = 0;
  std::optional<Box> bounds;
  Point start, goal;
  const JudgeIndex* index = nullptr;  // of *obstacles, or none (then every obstacle is looked at)
};

ValidationResult validate_path(const ValidationProblem& problem, const std::vector<Point>& path);

// The same verdict for a curve of straight pieces and circular arcs (see CurvedPath), exactly:
// an arc's distances to points and segments are numbers a + b*sqrt(d) in rationals, and the
// disk around an arc must stay in the bounds at the arc's extreme points too. Violation
// `segment` counts pieces (each straight segment and each arc is one) and `curve` is set. An
// arc through repeated or collinear points, a middle point at an end or next to another, or
// an arc with robot radius 0 (a point robot's touching is not decided along arcs) is a
// bad_arc violation, "piece N: <fault>", reported before anything else is judged.
ValidationResult validate_curve(const ValidationProblem& problem, const CurvedPath& path);
// The curve's first structural fault as validate_curve words it ("piece 2: the arc's three
// points are collinear"), or "" when its arcs are all arcs: for readers, which report it as
// bad input.
std::string curve_fault(const CurvedPath& path);

// The first obstacle whose surface is closer than r to p, if any (exact; with the obstacles'
// index, if given, looking only at those near p).
std::optional<std::size_t> obstacle_too_close(const std::vector<Obstacle>& obstacles, double robot_radius, Point p,
                                              const JudgeIndex* index = nullptr);

namespace detail {
// The C-space's exact disk tests (configuration_space.cpp), made with the judge's arithmetic so
// that planners and validate() agree. Is segment ab (a == b: a point) at distance >= r from the
// closed convex polygon `piece` (counter-clockwise; r > 0)? From the circle grown by r?
bool segment_clears_piece(const std::vector<Point>& piece, double r, Point a, Point b);
// A convex piece of many edges (a polygon of a million vertices is one piece) with a grid of its
// edges' boxes: segment_clears_piece then tests only the edges whose boxes come within r of the
// segment's box (the others are farther than r), and whether the segment lies inside by a binary
// search of exact orientations, instead of every edge for every test. The same answers.
inline constexpr std::size_t kIndexedPieceVertices = 64;  // smaller pieces: the plain loop
struct PieceEdges {
  explicit PieceEdges(const std::vector<Point>& piece);
  const std::vector<Point>* piece;  // (not owned)
  BoxGrid grid;                     // item i: the edge from vertex i to vertex i + 1
  // Edge i's direction as an angle, turning on from edge 0's (ascending; doubles: it only
  // picks the edge whose line a segment test tries first as a separating line)
  std::vector<double> turn;
};
bool segment_clears_piece(const PieceEdges& edges, double r, Point a, Point b);
// Is p one of the piece's vertices? From the edges whose boxes hold p.
bool has_vertex(const PieceEdges& edges, Point p);
// Is p strictly inside the closed convex polygon (counter-clockwise, >= 3 vertices, collinear
// vertices allowed)? O(log n) exact orientations.
bool strictly_inside_convex(const std::vector<Point>& polygon, Point p);
bool segment_clears_circle(const Circle& circle, double r, Point a, Point b);
// Certified bounds on the exact squared distance from p to segment cd (a point when c == d),
// in plain doubles (any rounding mode); false for differences beyond 2^200, or cd shorter than
// 2^-200 (not a point): then it says nothing.
bool point_segment_bounds_fast(Point p, Point c, Point d, double& lower, double& upper);
}  // namespace detail

}  // namespace psoplan
