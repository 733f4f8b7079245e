// The judge: decides validity against the true disk in rational arithmetic (GMP), independent of
// the k-gon C-space. Double intervals only skip edges that are certainly farther than the
// current minimum; every distance that decides anything is computed exactly.
#include "psoplan/geometry/path_validator.h"

#include <CGAL/Gmpq.h>
#include <CGAL/Interval_nt.h>
#include <CGAL/Simple_cartesian.h>
#include <CGAL/intersections.h>
#include <CGAL/squared_distance_2.h>
#include <gmp.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include <CGAL/Polygon_2_algorithms.h>

#include "epick.h"

namespace psoplan {
namespace {
using Q = CGAL::Gmpq;
using K = CGAL::Simple_cartesian<Q>;
using QPoint = K::Point_2;
using QSegment = K::Segment_2;
using I = CGAL::Interval_nt<>;

QPoint qpoint(Point p) { return QPoint(Q(p.x), Q(p.y)); }

std::string decimal(const Q& q) {
  mpf_t f;
  mpf_init2(f, 256);
  mpf_set_q(f, q.mpq());
  char buf[128];
  gmp_snprintf(buf, sizeof buf, "%.25Fg", f);
  mpf_clear(f);
  return buf;
}

std::string fraction(const Q& q) {
  std::ostringstream s;
  s << q;
  return s.str();
}

// Exact squared distance between segments ab and cd, either possibly a single point.
Q squared_distance(Point a, Point b, Point c, Point d) {
  if (a == b && c == d) return CGAL::squared_distance(qpoint(a), qpoint(c));
  if (a == b) return CGAL::squared_distance(qpoint(a), QSegment(qpoint(c), qpoint(d)));
  if (c == d) return CGAL::squared_distance(qpoint(c), QSegment(qpoint(a), qpoint(b)));
  return CGAL::squared_distance(QSegment(qpoint(a), qpoint(b)), QSegment(qpoint(c), qpoint(d)));
}

// A certified lower bound on the squared distance between the bounding boxes of ab and cd.
double box_distance_lower_bound(Point a, Point b, Point c, Point d) {
  auto gap = [](double lo1, double hi1, double lo2, double hi2) {
    double g1 = (I(lo2) - I(hi1)).inf(), g2 = (I(lo1) - I(hi2)).inf();
    return std::max({0.0, g1, g2});
  };
  double gx = gap(std::min(a.x, b.x), std::max(a.x, b.x), std::min(c.x, d.x), std::max(c.x, d.x));
  double gy = gap(std::min(a.y, b.y), std::max(a.y, b.y), std::min(c.y, d.y), std::max(c.y, d.y));
  return (I(gx) * I(gx) + I(gy) * I(gy)).inf();
}

bool strictly_inside(const Polygon& polygon, Point p) {
  auto side = [p](const Ring& ring) {
    std::vector<detail::EPoint> pts;
    for (Point q : ring) pts.push_back(detail::to_cgal(q));
    return CGAL::bounded_side_2(pts.begin(), pts.end(), detail::to_cgal(p), detail::Epick());
  };
  if (side(polygon.outer) != CGAL::ON_BOUNDED_SIDE) return false;
  for (const Ring& h : polygon.holes)
    if (side(h) != CGAL::ON_UNBOUNDED_SIDE) return false;
  return true;
}

template <class F>
void for_each_edge(const Polygon& polygon, F f) {
  auto ring_edges = [&](const Ring& ring) {
    for (std::size_t i = 0; i < ring.size(); ++i) f(ring[i], ring[(i + 1) % ring.size()]);
  };
  ring_edges(polygon.outer);
  for (const Ring& h : polygon.holes) ring_edges(h);
}

// For a point robot: does segment ab (touching the boundary) enter the polygon's interior?
// Split ab at every boundary contact and test each piece's midpoint exactly.
bool enters_interior(const Polygon& polygon, Point a, Point b) {
  const QPoint qa = qpoint(a), qb = qpoint(b);
  const K::Vector_2 ab = qb - qa;
  const Q len2 = ab.squared_length();
  std::vector<Q> cuts{Q(0), Q(1)};
  auto param = [&](const QPoint& p) { return ((p - qa) * ab) / len2; };
  for_each_edge(polygon, [&](Point c, Point d) {
    auto hit = CGAL::intersection(QSegment(qa, qb), QSegment(qpoint(c), qpoint(d)));
    if (!hit) return;
    if (const QPoint* p = boost::get<QPoint>(&*hit)) cuts.push_back(param(*p));
    if (const QSegment* s = boost::get<QSegment>(&*hit)) {
      cuts.push_back(param(s->source()));
      cuts.push_back(param(s->target()));
    }
  });
  std::sort(cuts.begin(), cuts.end());
  for (std::size_t i = 0; i + 1 < cuts.size(); ++i) {
    if (cuts[i] == cuts[i + 1]) continue;
    QPoint m = qa + ab * ((cuts[i] + cuts[i + 1]) / 2);
    // The midpoint is rational, not a double: test it with the exact kernel.
    auto side = [&](const Ring& ring) {
      std::vector<QPoint> pts;
      for (Point q : ring) pts.push_back(qpoint(q));
      return CGAL::bounded_side_2(pts.begin(), pts.end(), m, K());
    };
    bool in = side(polygon.outer) == CGAL::ON_BOUNDED_SIDE;
    for (const Ring& h : polygon.holes) in = in && side(h) == CGAL::ON_UNBOUNDED_SIDE;
    if (in) return true;
  }
  return false;
}

// Running exact minimum squared distance from the path to one obstacle.
struct ObstacleMinimum {
  bool known = false;
  Q value;
  double upper = std::numeric_limits<double>::infinity();
  void offer(const Q& d) {
    if (known && !(d < value)) return;
    known = true;
    value = d;
    upper = CGAL::to_interval(d).second;
  }
};

// Exact min squared distance from ab to a closed polygon region (0 if ab meets it), or nothing
// when every edge's certified lower bound exceeds prune_above (it cannot lower the minimum).
std::optional<Q> segment_polygon_distance(const Polygon& polygon, Point a, Point b,
                                          double prune_above) {
  std::optional<Q> best;
  for_each_edge(polygon, [&](Point c, Point d) {
    if (box_distance_lower_bound(a, b, c, d) > prune_above) return;
    Q d2 = squared_distance(a, b, c, d);
    if (!best || d2 < *best) best = d2;
  });
  if (best && *best == 0) return best;
  if (strictly_inside(polygon, a)) return Q(0);  // no boundary contact: all inside or all out
  return best;
}

// A point robot may touch a polygon; it is invalid only if it enters the open interior.
bool enters(const Polygon& p, Point a, Point b) {
  return strictly_inside(p, a) || strictly_inside(p, b) || (a != b && enters_interior(p, a, b));
}

struct Judge {
  const std::vector<Obstacle>& obstacles;
  double r;
  std::vector<ObstacleMinimum> minimum;
  std::vector<bool> entered;  // point robot only: the path enters this obstacle's interior

  Judge(const std::vector<Obstacle>& o, double radius)
      : obstacles(o), r(radius), minimum(o.size()), entered(o.size(), false) {}

  bool is_circle(std::size_t i) const { return obstacles[i].kind == Obstacle::Kind::circle; }

  Q required(std::size_t i) const {
    Q reach = Q(r) + (is_circle(i) ? Q(obstacles[i].circle.radius) : Q(0));
    return reach * reach;
  }

  // Checks ab against obstacle i, updating its minimum; returns true on a violation.
  bool check(std::size_t i, Point a, Point b) {
    const Obstacle& o = obstacles[i];
    if (is_circle(i)) {
      Q d = squared_distance(a, b, o.circle.center, o.circle.center);
      minimum[i].offer(d);
      return d < required(i);
    }
    std::optional<Q> best;
    bool in = false;
    for (const Polygon& p : o.polygons) {
      std::optional<Q> d = segment_polygon_distance(p, a, b, minimum[i].upper);
      if (!d) continue;
      if (r == 0 && *d == 0) in = in || enters(p, a, b);
      if (!best || *d < *best) best = d;
    }
    if (!best) return false;  // pruned: no closer than a minimum already checked
    minimum[i].offer(*best);
    entered[i] = entered[i] || in;
    return r == 0 ? in : *best < required(i);
  }

  double clearance(std::size_t i) const {
    const Obstacle& o = obstacles[i];
    if (entered[i]) return 0;
    double d = std::sqrt(CGAL::to_double(minimum[i].value));
    return is_circle(i) ? d - o.circle.radius : d;
  }
};

std::optional<Violation> bounds_violation(const Box& b, double r, const std::vector<Point>& path) {
  const Q qr(r);
  for (std::size_t i = 0; i < path.size(); ++i) {
    const Q x(path[i].x), y(path[i].y);
    Q shortfalls[4] = {Q(b.xmin) + qr - x, x + qr - Q(b.xmax), Q(b.ymin) + qr - y,
                       y + qr - Q(b.ymax)};
    for (const Q& s : shortfalls)
      if (s > 0) {
        Violation v;
        v.kind = Violation::Kind::out_of_bounds;
        v.segment = i;
        v.shortfall = decimal(s);
        v.shortfall_exact = fraction(s);
        return v;
      }
  }
  return std::nullopt;
}

}  // namespace

std::string Violation::message(const std::string& obstacle_name) const {
  switch (kind) {
    case Kind::start_mismatch: return "the path does not begin at the start";
    case Kind::goal_mismatch: return "the path does not end at the goal";
    case Kind::out_of_bounds:
      return "vertex " + std::to_string(segment) + " puts the disk outside the bounds by " +
             shortfall;
    case Kind::obstacle:
      return "segment " + std::to_string(segment) + " comes closer than r to " +
             (obstacle_name.empty() ? "obstacle " + std::to_string(obstacle) : obstacle_name) +
             ": squared-distance shortfall " + shortfall;
  }
  return "";
}

ValidationResult validate_path(const ValidationProblem& problem, const std::vector<Point>& path) {
  ValidationResult result;
  result.length = path_length(path);
  std::optional<Violation> first;
  auto record = [&](Violation v) {
    if (!first) first = v;
  };
  if (path.empty() || path.front() != problem.start) {
    Violation v;
    v.kind = Violation::Kind::start_mismatch;
    record(v);
  }
  if (path.empty() || path.back() != problem.goal) {
    Violation v;
    v.kind = Violation::Kind::goal_mismatch;
    v.segment = path.empty() ? 0 : path.size() - 1;
    record(v);
  }
  if (problem.bounds)
    if (auto v = bounds_violation(*problem.bounds, problem.robot_radius, path)) record(*v);

  const std::vector<Obstacle>& obstacles = *problem.obstacles;
  Judge judge(obstacles, problem.robot_radius);
  const std::size_t segments = path.size() < 2 ? path.size() : path.size() - 1;
  for (std::size_t s = 0; s < segments; ++s) {
    Point a = path[s], b = path.size() < 2 ? path[s] : path[s + 1];
    for (std::size_t i = 0; i < obstacles.size(); ++i) {
      if (!judge.check(i, a, b) || first) continue;
      Violation v;
      v.segment = s;
      v.obstacle = i;
      // For a point robot inside a polygon the distance is 0 and the shortfall is 0 as well.
      Q shortfall = judge.required(i) - judge.minimum[i].value;
      v.shortfall = decimal(shortfall);
      v.shortfall_exact = fraction(shortfall);
      first = v;
    }
  }
  for (std::size_t i = 0; i < obstacles.size(); ++i) {
    if (!judge.minimum[i].known) continue;
    double c = judge.clearance(i);
    if (!result.has_clearance || c < result.clearance) result.clearance = c;
    result.has_clearance = true;
  }
  result.violation = first;
  result.valid = !first;
  return result;
}

std::optional<std::size_t> obstacle_too_close(const std::vector<Obstacle>& obstacles,
                                              double robot_radius, Point p) {
  Judge judge(obstacles, robot_radius);
  for (std::size_t i = 0; i < obstacles.size(); ++i)
    if (judge.check(i, p, p)) return i;
  return std::nullopt;
}

}  // namespace psoplan
