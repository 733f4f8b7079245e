// The planner's exact point and segment tests against the open interior of the cells.
#include <CGAL/Gmpq.h>

#include <catch2/catch.hpp>
#include <random>

#include "psoplan/geometry.h"
#include "psoplan/geometry/path_validator.h"
#include "psoplan/geometry/polygon_validity.h"
#include "psoplan/geometry/predicates.h"

using namespace psoplan;
using Q = CGAL::Gmpq;

namespace {

// r = 0: the cells are the obstacle's convex pieces themselves, so boundaries are known exactly.
ConfigurationSpace point_robot(const std::vector<Ring>& convex_polygons) {
  std::vector<Obstacle> obs;
  for (const Ring& r : convex_polygons) {
    Obstacle o;
    Polygon p{r, {}};
    REQUIRE(normalise_polygon(p).empty());
    o.polygons.push_back(p);
    obs.push_back(o);
  }
  return ConfigurationSpace(obs, CSpaceOptions{});
}

Q orient(Point a, Point b, Q cx, Q cy) {
  return (Q(b.x) - Q(a.x)) * (cy - Q(a.y)) - (Q(b.y) - Q(a.y)) * (cx - Q(a.x));
}

// Independent reference: does some t in [0,1] put a + t(b - a) strictly inside every edge's
// left half-plane? Each constraint is linear in t; intersect the intervals in rationals.
bool reference_meets_interior(const Ring& ccw, Point a, Point b) {
  Q lo = 0, hi = 1;
  bool lo_open = false, hi_open = false;
  for (std::size_t i = 0; i < ccw.size(); ++i) {
    Point p = ccw[i], q = ccw[(i + 1) % ccw.size()];
    Q f0 = orient(p, q, Q(a.x), Q(a.y)), f1 = orient(p, q, Q(b.x), Q(b.y));
    Q slope = f1 - f0;  // f(t) = f0 + t * slope > 0
    if (slope == 0) {
      if (!(f0 > 0)) return false;
      continue;
    }
    Q t = -f0 / slope;
    if (slope > 0) {  // t > root
      if (t > lo || (t == lo && !lo_open)) lo = t, lo_open = true;
    } else {  // t < root
      if (t < hi || (t == hi && !hi_open)) hi = t, hi_open = true;
    }
  }
  return lo < hi || (lo == hi && !lo_open && !hi_open);
}

}  // namespace

TEST_CASE("touching an edge or a vertex is free, crossing is not", "[predicates]") {
  ConfigurationSpace cs = point_robot({{{0, 0}, {2, 0}, {2, 2}, {0, 2}}});
  SECTION("points") {
    REQUIRE_FALSE(cs.point_free({1, 1}));
    REQUIRE(cs.point_free({2, 1}));  // on an edge
    REQUIRE(cs.point_free({2, 2}));  // on a vertex
    REQUIRE(cs.point_free({2.5, 1}));
    REQUIRE_FALSE(cs.point_free({std::nextafter(2.0, 0.0), 1}));  // one ulp inside
  }
  SECTION("segments") {
    REQUIRE(cs.segment_free({-1, 2}, {3, 2}));    // runs along the top edge (collinear)
    REQUIRE(cs.segment_free({0.5, 2}, {1.5, 2}));  // inside the top edge
    REQUIRE(cs.segment_free({1, 3}, {3, 1}));     // touches the corner (2,2)
    REQUIRE(cs.segment_free({2, 2}, {4, 5}));     // starts on the corner, leaves outward
    REQUIRE_FALSE(cs.segment_free({-1, 1}, {3, 1}));  // crosses
    REQUIRE_FALSE(cs.segment_free({2, 2}, {1, 1}));   // from the corner into the interior
    REQUIRE_FALSE(cs.segment_free({0, 0}, {2, 2}));   // the diagonal, vertex to vertex
    REQUIRE_FALSE(cs.segment_free({-1, 3}, {3, -1}));  // through two corners and the inside
    REQUIRE_FALSE(cs.segment_free({1, 3}, {1, 1.5}));  // ends inside
  }
}

TEST_CASE("segment test agrees with an exact reference on degenerate random cases",
          "[predicates]") {
  std::mt19937_64 rng(11);
  std::uniform_int_distribution<int> coord(0, 6);  // a small grid: many touching cases
  int blocked = 0, free = 0;
  for (int trial = 0; trial < 300; ++trial) {
    Ring tri{{double(coord(rng)), double(coord(rng))},
             {double(coord(rng)), double(coord(rng))},
             {double(coord(rng)), double(coord(rng))}};
    Polygon p{tri, {}};
    if (!normalise_polygon(p).empty()) continue;  // collinear: not a polygon
    ConfigurationSpace cs = point_robot({p.outer});
    for (int s = 0; s < 60; ++s) {
      Point a{double(coord(rng)), double(coord(rng))}, b{double(coord(rng)), double(coord(rng))};
      bool reference = reference_meets_interior(p.outer, a, b);
      INFO("triangle trial " << trial << " segment " << s);
      REQUIRE(cs.segment_free(a, b) == !reference);
      (reference ? blocked : free)++;
    }
  }
  REQUIRE(blocked > 1000);
  REQUIRE(free > 1000);
}

TEST_CASE("point robot: no segment through a concave obstacle slips along a partition seam",
          "[predicates]") {
  std::vector<Obstacle> obs;
  auto add = [&](Ring outer, std::vector<Ring> holes) {
    Obstacle o;
    Polygon p{std::move(outer), std::move(holes)};
    REQUIRE(normalise_polygon(p).empty());
    o.polygons.push_back(p);
    obs.push_back(o);
  };
  add({{0, 0}, {4, 0}, {4, 1}, {1, 1}, {1, 4}, {0, 4}}, {});                         // L
  add({{6, 0}, {10, 0}, {10, 4}, {6, 4}}, {{{7, 1}, {9, 1}, {9, 3}, {7, 3}}});       // frame
  add({{0, 6}, {2, 6.5}, {4, 6}, {4, 10}, {3, 7}, {2, 10}, {1, 7}, {0, 10}}, {});      // comb
  ConfigurationSpace cs(obs, CSpaceOptions{});
  std::vector<Point> vertices;
  for (const Obstacle& o : obs)
    for (const Polygon& p : o.polygons) {
      vertices.insert(vertices.end(), p.outer.begin(), p.outer.end());
      for (const Ring& h : p.holes) vertices.insert(vertices.end(), h.begin(), h.end());
    }
  int accepted = 0;
  for (Point a : vertices)
    for (Point b : vertices) {
      bool free = cs.segment_free(a, b);
      bool valid = validate_path({&obs, 0, std::nullopt, a, b}, {a, b}).valid;
      INFO("(" << a.x << "," << a.y << ") -> (" << b.x << "," << b.y << ")");
      if (free) REQUIRE(valid);  // the planner's test is never more permissive than the judge
      accepted += free;
    }
  REQUIRE(accepted > 50);
}

TEST_CASE("the inline orientation filter agrees with the exact predicate", "[predicates]") {
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u(-1, 1);
  int near_degenerate = 0;
  for (int i = 0; i < 200000; ++i) {
    const double scale = std::ldexp(1.0, static_cast<int>(rng() % 200) - 100);
    Point a{u(rng) * scale, u(rng) * scale}, b{u(rng) * scale, u(rng) * scale};
    // c on (or within a few ulps of) the line ab: the filter must defer to the exact test
    double t = u(rng);
    Point c{a.x + t * (b.x - a.x), a.y + t * (b.y - a.y)};
    if (i % 3 == 0) c.x = std::nextafter(c.x, c.x + 1);
    if (i % 5 == 0) c = {u(rng) * scale, u(rng) * scale};
    near_degenerate += i % 5 != 0;
    REQUIRE(orientation(a, b, c) == orientation_exact(a, b, c));
  }
  REQUIRE(orientation({0, 0}, {1e-300, 0}, {2e-300, 1e-310}) == orientation_exact({0, 0}, {1e-300, 0}, {2e-300, 1e-310}));
  REQUIRE(near_degenerate > 100000);
}

TEST_CASE("line_passes_beside: certain only when the exact orientations of all four corners agree", "[predicates]") {
  // boxes with a corner a few ulps from the line, either side, at scales from 2^-40 to 2^40
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> unit(0, 1);
  int said = 0, clearly = 0;
  for (int n = 0; n < 200000; ++n) {
    const double scale = std::ldexp(1.0, static_cast<int>(unit(rng) * 80) - 40);
    const Point a{scale * (unit(rng) * 200 - 100), scale * (unit(rng) * 200 - 100)};
    const Point b{a.x + scale * (unit(rng) * 20 - 10), a.y + scale * (unit(rng) * 20 - 10)};
    const double t = unit(rng) * 3 - 1, off = (unit(rng) - 0.5) * std::ldexp(scale, -static_cast<int>(20 + unit(rng) * 40));
    const double nx = -(b.y - a.y), ny = b.x - a.x;  // (not unit: the offset is relative)
    const Point corner{a.x + t * (b.x - a.x) + off * nx, a.y + t * (b.y - a.y) + off * ny};
    const double w = scale * unit(rng) * 3, h = scale * unit(rng) * 3;
    // grow the box to the near corner's side, or (every other case) to the other side, so that
    // a corner a hair across the line is the only one there: the filter must not call that beside
    const int o = orientation_exact(a, b, corner);
    const double side = n % 2 ? (o > 0 ? 1 : -1) : (o > 0 ? -1 : 1);
    const double sx = nx * side >= 0 ? 1 : -1, sy = ny * side >= 0 ? 1 : -1;
    const Box q{std::min(corner.x, corner.x + sx * w), std::min(corner.y, corner.y + sy * h),
                std::max(corner.x, corner.x + sx * w), std::max(corner.y, corner.y + sy * h)};
    int pos = 0, neg = 0;
    for (Point p : {Point{q.xmin, q.ymin}, Point{q.xmax, q.ymin}, Point{q.xmin, q.ymax}, Point{q.xmax, q.ymax}}) {
      const int at = orientation_exact(a, b, p);
      pos += at > 0, neg += at < 0;
    }
    const bool beside = pos == 4 || neg == 4;
    INFO("a " << a.x << ", " << a.y << " b " << b.x << ", " << b.y << " box " << q.xmin << ", " << q.ymin << ", " << q.xmax
              << ", " << q.ymax);
    const bool fast = line_passes_beside(q, a, b);
    if (fast) REQUIRE(beside);
    said += fast;
    clearly += beside && std::abs(off) > 1e-9;
  }
  REQUIRE(said > clearly / 2);
}
