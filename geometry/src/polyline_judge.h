#pragma once
// Internal: the polyline judge's state (polyline_judge.cpp), which the curve judge
// (curve_judge.cpp) runs its straight pieces through, and the parts of a report both make alike.
#include <cstddef>
#include <cstdint>
#include <limits>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "psoplan/geometry/path_validator.h"
#include "psoplan/geometry/primitives.h"
#include "psoplan/geometry/validation.h"
#include "rational.h"

namespace psoplan {

struct PolygonIndex;  // a long polygon's edge grid (polyline_judge.cpp)

namespace detail {

// f(c, d) for every edge cd of the polygon, its outer ring's and then each hole's.
template <class F>
void for_each_edge(const Polygon& polygon, F f) {
  auto ring_edges = [&](const Ring& ring) {
    for (std::size_t i = 0; i < ring.size(); ++i) f(ring[i], ring[(i + 1) % ring.size()]);
  };
  ring_edges(polygon.outer);
  for (const Ring& h : polygon.holes) ring_edges(h);
}

// Is p in the polygon's open interior (inside its outer ring, outside and off every hole)? Exact.
bool strictly_inside(const Polygon& polygon, Point p);

// Running exact minimum squared distance from the path to one obstacle.
struct ObstacleMinimum {
  bool known = false;
  std::optional<rational::Q> value;  // (set when known: an unset one allocates nothing)
  double upper = std::numeric_limits<double>::infinity();
  void offer(const rational::Q& d) {
    if (known && !(d < *value)) return;
    known = true;
    value = d;
    upper = CGAL::to_interval(d).second;
  }
};

// Which side of a polygon a path's point is on, carried along the path: a segment that does not
// meet the polygon's (closed) boundary has both ends on the same side, so the next segment,
// starting where it ended, needs no ring test (on a map's frame, the costliest part of a test).
struct InsideCache {
  bool known = false;
  Point at;
  bool inside = false;
};

// Per obstacle, `minimum` is exact where it matters: for the obstacle that sets the clearance
// and for any violation. Elsewhere pruning may leave it above the true minimum, so it must not
// be reported per obstacle. (Its members are defined in polyline_judge.cpp, the templates too:
// only that file calls them.)
struct Judge {
  const std::vector<Obstacle>& obstacles;
  double r;
  std::vector<ObstacleMinimum> minimum;
  std::vector<bool> entered;  // point robot only: the path enters this obstacle's interior
  std::vector<Box> own_boxes;  // each obstacle's box (judge_boxes), when there is no index
  const std::vector<Box>* boxes = &own_boxes;
  std::vector<double> required_upper;  // certified upper bounds of required(i), NaN until asked
  struct Prune {
    double clearance = NAN, minimum = NAN, value = 0;  // prune_above(i) for these bounds
  };
  std::vector<Prune> prune;
  // Certified upper bound on the smallest clearance found so far. A segment-obstacle pair
  // whose lower bound exceeds both what obstacle i requires and this cannot decide a
  // violation, nor the reported clearance: it is skipped without exact arithmetic.
  double clearance_upper = std::numeric_limits<double>::infinity();
  const JudgeIndex::Impl* index = nullptr;  // made for these obstacles, or none
  std::vector<std::pair<const PolygonIndex*, InsideCache>> sides;  // of the indexed polygons met so far
  // Only the verdict is asked (obstacle_too_close): nothing beyond what obstacle i requires can
  // change it, so the pruning bound is at most that, however far the clearance is.
  bool verdict_only = false;

  Judge(const std::vector<Obstacle>& o, double radius, const JudgeIndex* judge_index = nullptr);

  bool box_may_pass(std::size_t i, Point a, Point b, double& prune);
  const PolygonIndex* polygon_index_of(std::size_t i, std::size_t k) const;
  InsideCache* side_cache(const PolygonIndex* polygon);
  InsideCache& side_of(const PolygonIndex* polygon);
  double required_up(std::size_t i);

  bool is_circle(std::size_t i) const { return obstacles[i].kind == Obstacle::Kind::circle; }
  double circle_radius(std::size_t i) const { return is_circle(i) ? obstacles[i].circle.radius : 0; }

  rational::Q required(std::size_t i) const {
    rational::Q reach = rational::Q(r) + rational::Q(circle_radius(i));
    return reach * reach;
  }

  double prune_above(std::size_t i);
  void offer(std::size_t i, const rational::Q& d);
  // Checks ab against obstacle i, updating its minimum; returns true on a violation.
  bool check(std::size_t i, Point a, Point b);
  template <class F>
  void for_each_near_obstacle(Point a, Point b, F f);
  template <class F>
  void for_each_obstacle_within(double within, Point a, Point b, F f);

  // ---- The certified-clear judgement (validate_path's first try): intervals only ----
  // A pair of ab and a feature of obstacle i (c == d: a circle's centre) whose exact distance
  // may set i's minimum, kept with its certified lower bound.
  struct Deferred {
    std::uint32_t obstacle;
    double lower;
    Point a, b, c, d;
  };
  std::vector<Deferred> deferred;

  bool defer(std::size_t i, Point a, Point b);
  void seed_clearance(Point p);
  bool keep(std::size_t i, double lower, double upper, Point a, Point b, Point c, Point d);
  void settle(ValidationResult& result);
  double clearance(std::size_t i) const;
};

// How far the disk at p leaves the box on its first short side (positive), if it does.
std::optional<rational::Q> point_bounds_shortfall(const Box& b, double r, Point p);

// An out_of_bounds violation at vertex (or piece) `at`, its shortfall in decimal and exactly.
Violation bounds_fault(std::size_t at, const std::string& decimal_value, const std::string& exact_value);

// Segment (or curve piece) s came closer than r to obstacle i: the first such violation is
// kept, except that when it only grazed an obstacle and the same segment crosses a later one,
// the crossing is what the message must say.
void take_segment_violation(std::optional<Violation>& first, const Judge& judge, std::size_t s, std::size_t i,
                            Point a, Point b, bool curve = false);

// The result's clearance lowered to c, if c is lower (or the first).
void take_clearance(ValidationResult& result, double c);

// The first of: the path does not begin at the start, does not end at the goal. `last` is
// the index reported for the end (its vertex, or a curve's piece).
std::optional<Violation> endpoint_violation(const ValidationProblem& problem, const Point* front,
                                            const Point* back, std::size_t last);

}  // namespace detail
}  // namespace psoplan
