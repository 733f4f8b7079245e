// The curve judge: validate_curve's verdict for a curve of straight pieces and circular arcs.
// Straight pieces go through the polyline judge's Judge as segments (polyline_judge.h); arcs are
// judged here with the exact arc distances of arc.h (numbers a + b*sqrt(d)). Apart from the
// polyline judge because only curves have arcs: their pieces, their faults, their bounds at the
// arcs' extreme points, and the arcs' minima beside the Judge's.
#include <CGAL/Interval_nt.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "arc.h"
#include "exact_distance.h"
#include "polyline_judge.h"
#include "psoplan/geometry/path_validator.h"
#include "rational.h"

namespace psoplan {
namespace {
using namespace rational;
using namespace detail;  // the Judge and the reports' parts (polyline_judge.h), the box bound
using I = CGAL::Interval_nt<>;

struct Piece {
  Point a, b;                    // its ends, in the curve's order
  std::optional<arc::Arc> arc;   // set for an arc
};

Violation bad_piece(std::size_t piece, std::string fault) {
  Violation v;
  v.kind = Violation::Kind::bad_arc;
  v.curve = true;
  v.arc = true;
  v.segment = piece;
  v.fault = std::move(fault);
  return v;
}

// The arc of path[i - 1], path[i], path[i + 1] (path[i] its middle), or the reason there is none.
std::optional<Violation> arc_piece(const CurvedPath& path, std::size_t i, double r, std::vector<Piece>& pieces) {
  const std::size_t n = pieces.size();
  if (i + 1 >= path.size()) return bad_piece(n, "the curve ends at an arc's middle point");
  if (path[i + 1].arc_middle) return bad_piece(n, "two arc middles in a row");
  std::string fault;
  std::optional<arc::Arc> arc = arc::make_arc(path[i - 1].p, path[i].p, path[i + 1].p, fault);
  if (!arc) return bad_piece(n, fault);
  // A point robot may touch a polygon but not enter it; deciding that along an arc (its
  // contacts with edges are irrational points) is not implemented.
  if (r == 0) return bad_piece(n, "an arc is judged only for a robot radius > 0");
  pieces.push_back({path[i - 1].p, path[i + 1].p, arc});
  return std::nullopt;
}

// Splits the curve into pieces (a single vertex: one point piece, as validate_path does);
// the first structural fault, if any, instead.
std::optional<Violation> split_pieces(const CurvedPath& path, double r, std::vector<Piece>& pieces) {
  if (!path.empty() && path.front().arc_middle) return bad_piece(0, "the curve begins with an arc's middle point");
  if (path.size() == 1) pieces.push_back({path[0].p, path[0].p, std::nullopt});
  for (std::size_t i = 0; i + 1 < path.size();) {
    if (path[i + 1].arc_middle) {
      if (auto fault = arc_piece(path, i + 1, r, pieces)) return fault;
      i += 2;
    } else {
      pieces.push_back({path[i].p, path[i + 1].p, std::nullopt});
      i += 1;
    }
  }
  return std::nullopt;
}

double curve_length(const std::vector<Piece>& pieces) {
  double l = 0;
  for (const Piece& p : pieces) l += p.arc ? arc::length(*p.arc) : distance(p.a, p.b);
  return l;
}

Violation curve_bounds_fault(std::size_t piece, bool is_arc, const arc::Surd& s) {
  Violation v = bounds_fault(piece, s.decimal(), s.exact());
  v.curve = true;
  v.arc = is_arc;
  return v;
}

// Piece k answers for its end vertex (piece 0 for the start too) and, for an arc, for its
// extreme points within its span.
std::optional<Violation> curve_bounds_violation(const Box& box, double r, const std::vector<Piece>& pieces) {
  for (std::size_t k = 0; k < pieces.size(); ++k) {
    const Piece& p = pieces[k];
    const bool is_arc = p.arc.has_value();
    if (k == 0)
      if (auto s = point_bounds_shortfall(box, r, p.a)) return curve_bounds_fault(k, is_arc, arc::Surd(*s));
    if (is_arc)
      if (auto s = arc::bounds_shortfall(*p.arc, box, r)) return curve_bounds_fault(k, is_arc, *s);
    if (auto s = point_bounds_shortfall(box, r, p.b)) return curve_bounds_fault(k, is_arc, arc::Surd(*s));
  }
  return std::nullopt;
}

// Exact minimum squared distance from the arc to a closed polygon region (0 if it meets it),
// or nothing when every edge's certified lower bound exceeds prune_above.
std::optional<arc::Surd> arc_polygon_distance(const Polygon& polygon, const arc::Arc& arc, const Box& arc_box,
                                              double prune_above) {
  std::optional<arc::Surd> best;
  double bound = prune_above;
  const Point lo{arc_box.xmin, arc_box.ymin}, hi{arc_box.xmax, arc_box.ymax};
  for_each_edge(polygon, [&](Point c, Point d) {
    if (box_distance_lower_bound(lo, hi, c, d) > bound) return;
    arc::Surd e = arc::segment_squared_distance(arc, c, d);
    if (best && arc::compare(e, *best) >= 0) return;
    bound = std::min(bound, e.interval().second);
    best = std::move(e);
  });
  // no edge met: the arc is wholly inside or wholly outside
  if (strictly_inside(polygon, arc.start)) return arc::Surd(Q(0));
  return best;
}

// Per obstacle, the exact minimum over the curve's arcs (exact where it matters, as the
// Judge's minimum is), beside the Judge's over its straight pieces.
struct ArcJudge {
  Judge& judge;
  std::vector<std::optional<arc::Surd>> minimum;
  std::vector<double> upper;

  explicit ArcJudge(Judge& j)
      : judge(j), minimum(j.obstacles.size()), upper(j.obstacles.size(), std::numeric_limits<double>::infinity()) {}

  void offer(std::size_t i, const arc::Surd& d) {
    if (minimum[i] && arc::compare(d, *minimum[i]) >= 0) return;
    minimum[i] = d;
    upper[i] = d.interval().second;
    const I c = CGAL::sqrt(I(upper[i])) - I(judge.circle_radius(i));
    if (std::isfinite(upper[i])) judge.clearance_upper = std::min(judge.clearance_upper, c.sup());
  }

  // The arc's exact distance to obstacle i, or nothing when it cannot matter.
  std::optional<arc::Surd> distance(std::size_t i, const arc::Arc& arc, const Box& arc_box) const {
    const double prune = std::min(judge.prune_above(i), upper[i]);
    const Box& box = (*judge.boxes)[i];
    const Point lo{arc_box.xmin, arc_box.ymin}, hi{arc_box.xmax, arc_box.ymax};
    if (box_distance_lower_bound(lo, hi, {box.xmin, box.ymin}, {box.xmax, box.ymax}) > prune) return std::nullopt;
    const Obstacle& o = judge.obstacles[i];
    if (judge.is_circle(i)) return arc::point_squared_distance(arc, arc::qpoint(o.circle.center));
    std::optional<arc::Surd> best;
    for (const Polygon& p : o.polygons) {
      std::optional<arc::Surd> d = arc_polygon_distance(p, arc, arc_box, prune);
      if (d && (!best || arc::compare(*d, *best) < 0)) best = std::move(d);
    }
    return best;
  }

  // Checks the arc against obstacle i; returns the squared-distance shortfall on a violation.
  std::optional<arc::Surd> check(std::size_t i, const arc::Arc& arc, const Box& arc_box) {
    std::optional<arc::Surd> d = distance(i, arc, arc_box);
    if (!d) return std::nullopt;
    offer(i, *d);
    const arc::Surd shortfall(judge.required(i) - d->a, -d->b, d->d);
    if (shortfall.sign() > 0) return shortfall;
    return std::nullopt;
  }

  // The smaller of the arcs' and the straight pieces' clearance to obstacle i, if any.
  std::optional<double> clearance(std::size_t i) const {
    std::optional<double> c;
    if (judge.minimum[i].known) c = judge.clearance(i);
    if (minimum[i]) {
      const double d = std::sqrt(std::max(0.0, minimum[i]->to_double())) - judge.circle_radius(i);
      if (!c || d < *c) c = d;
    }
    return c;
  }
};

Violation arc_violation(std::size_t piece, std::size_t i, const arc::Surd& shortfall) {
  Violation v;
  v.curve = true;
  v.arc = true;
  v.segment = piece;
  v.obstacle = i;
  v.shortfall = shortfall.decimal();
  v.shortfall_exact = shortfall.exact();
  return v;
}

// The first obstacle violation in piece order; every piece is still measured for the clearance.
std::optional<Violation> curve_obstacle_violation(ArcJudge& arcs, const std::vector<Piece>& pieces) {
  std::optional<Violation> first;
  Judge& judge = arcs.judge;
  for (std::size_t k = 0; k < pieces.size(); ++k) {
    const Piece& p = pieces[k];
    const Box arc_box = p.arc ? arc::outer_box(*p.arc) : Box{};
    for (std::size_t i = 0; i < judge.obstacles.size(); ++i) {
      if (!p.arc) {
        if (judge.check(i, p.a, p.b)) take_segment_violation(first, judge, k, i, p.a, p.b, true);
      } else if (auto shortfall = arcs.check(i, *p.arc, arc_box); shortfall && !first) {
        first = arc_violation(k, i, *shortfall);
      }
    }
  }
  return first;
}

}  // namespace

std::string curve_fault(const CurvedPath& path) {
  std::vector<Piece> pieces;
  const std::optional<Violation> fault = split_pieces(path, 1, pieces);  // any radius > 0
  return fault ? fault->message() : "";
}

ValidationResult validate_curve(const ValidationProblem& problem, const CurvedPath& path) {
  ValidationResult result;
  std::vector<Piece> pieces;
  if (auto fault = split_pieces(path, problem.robot_radius, pieces)) {
    result.violation = fault;
    return result;
  }
  result.length = curve_length(pieces);
  std::optional<Violation> first;
  if (path.empty()) first = endpoint_violation(problem, nullptr, nullptr, 0);
  else first = endpoint_violation(problem, &path.front().p, &path.back().p, pieces.size() - 1);
  if (first) first->curve = true;
  if (problem.bounds && !first) first = curve_bounds_violation(*problem.bounds, problem.robot_radius, pieces);

  Judge judge(*problem.obstacles, problem.robot_radius);
  ArcJudge arcs(judge);
  std::optional<Violation> obstacle = curve_obstacle_violation(arcs, pieces);
  if (!first) first = obstacle;
  for (std::size_t i = 0; i < problem.obstacles->size(); ++i)
    if (std::optional<double> c = arcs.clearance(i)) take_clearance(result, *c);
  result.violation = first;
  result.valid = !first;
  return result;
}

}  // namespace psoplan
