// The configuration space: conservative, exact at its boundary, equal to CGAL's Minkowski sum.
#include <CGAL/Gmpq.h>

#include <algorithm>
#include <catch2/catch.hpp>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <random>
#include <string>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/convex_hull_2.h>

#include "convex_cells.h"
#include "cspace_union.h"
#include "disk_polygon.h"
#include "psoplan/geometry.h"
#include "psoplan/search/graphs.h"
#include "psoplan/geometry/path_validator.h"
#include "psoplan/io/wkt.h"
#include "psoplan/planner/random.h"
#include "scene_helpers.h"

using namespace psoplan;
using namespace psoplan::test;

namespace {

ConfigurationSpace make(const std::vector<Obstacle>& obs, double r, int sides = 32) {
  CSpaceOptions o;
  o.robot_radius = r;
  o.disk_sides = sides;
  return ConfigurationSpace(obs, o);
}

std::vector<Obstacle> mixed_scene() {
  return {polygon_obstacle({{0, 0}, {2, 0}, {2, 1}, {0, 1}}),
          // concave L
          polygon_obstacle({{3, 0}, {5, 0}, {5, 0.5}, {3.5, 0.5}, {3.5, 2}, {3, 2}}),
          // square with a square hole, given clockwise
          polygon_obstacle({{0, 3}, {0, 6}, {3, 6}, {3, 3}}, {{{1, 4}, {2, 4}, {2, 5}, {1, 5}}}),
          circle_obstacle(5, 4, 0.7)};
}

}  // namespace

TEST_CASE("disk polygon contains the disk, exactly", "[cspace]") {
  // (radii where its plain-double filter answers, and beyond its range: tiny and huge, where the
  // rationals decide; a sum a + b, as for a circle obstacle grown by r)
  for (int sides : {3, 4, 8, 32, 33, 100}) {
    for (auto [r, plus] : {std::pair{0.2, 0.0}, {1.0, 0.0}, {0.1, 0.0}, {3e-7, 0.0}, {12345.678, 0.0}, {1e-60, 0.0},
                           {1e-120, 3e-121}, {1e70, 0.0}, {1e120, 1e119}, {0.7, 0.2}, {0.30000000000000004, 0.1}}) {
      std::vector<Point> k = detail::disk_polygon(r, plus, sides);
      REQUIRE(k.size() == static_cast<std::size_t>(sides));
      const CGAL::Gmpq exact_r = CGAL::Gmpq(r) + CGAL::Gmpq(plus), r2 = exact_r * exact_r;
      for (std::size_t i = 0; i < k.size(); ++i) {
        Point a = k[i], b = k[(i + 1) % k.size()];
        CGAL::Gmpq cross = CGAL::Gmpq(a.x) * CGAL::Gmpq(b.y) - CGAL::Gmpq(a.y) * CGAL::Gmpq(b.x);
        CGAL::Gmpq dx = CGAL::Gmpq(b.x) - CGAL::Gmpq(a.x), dy = CGAL::Gmpq(b.y) - CGAL::Gmpq(a.y);
        REQUIRE(cross > 0);
        REQUIRE(cross * cross >= r2 * (dx * dx + dy * dy));  // edge line at distance >= r
      }
      // and it is not much larger: the reach is r / cos(pi / k) plus rounding
      double reach = std::hypot(k[0].x, k[0].y);
      REQUIRE(reach <= (r + plus) / std::cos(std::acos(-1.0) / sides) * (1 + 1e-9));
    }
  }
  REQUIRE(detail::disk_polygon(0, 0, 32).size() == 1);
}

TEST_CASE("disk polygon's plain-double filter is never wrong, also a hair from the disk", "[cspace]") {
  // edges whose line lies within a few ulps of distance R from the origin, either side: where the
  // filter says clear, rationals must agree (and it must say so for most lines farther out)
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> unit(0, 1);
  int clear_said = 0, far_lines = 0;
  for (int n = 0; n < 200000; ++n) {
    const double R = std::ldexp(0.5 + unit(rng), static_cast<int>(unit(rng) * 120) - 60);
    const double angle = unit(rng) * 6.283185307179586, half = 0.001 + unit(rng);
    const int k = 20 + static_cast<int>(unit(rng) * 40);
    const double d = R * (1 + (unit(rng) - 0.5) * std::ldexp(1.0, -k));  // the line's distance
    const double c = d / std::cos(half);
    const Point a{c * std::cos(angle - half), c * std::sin(angle - half)};
    const Point b{c * std::cos(angle + half), c * std::sin(angle + half)};
    const CGAL::Gmpq ax(a.x), ay(a.y), bx(b.x), by(b.y), r(R);
    const CGAL::Gmpq cross = ax * by - ay * bx, dx = bx - ax, dy = by - ay;
    const bool exact = cross > 0 && cross * cross >= r * r * (dx * dx + dy * dy);
    const bool fast = detail::edge_clears_disk_fast(a, b, R);
    INFO("R " << R << " a " << a.x << ", " << a.y << " b " << b.x << ", " << b.y);
    if (fast) REQUIRE(exact);
    clear_said += fast;
    far_lines += d > R * (1 + 0x1p-40);
  }
  REQUIRE(clear_said > far_lines / 2);
}

TEST_CASE("cells are conservative: points closer than r to an obstacle are blocked", "[cspace]") {
  const std::vector<Obstacle> obs = mixed_scene();
  for (double r : {0.05, 0.2, 0.5}) {
    ConfigurationSpace cs = make(obs, r, 16);
    std::mt19937_64 rng(7);
    std::uniform_real_distribution<double> x(-1, 6.5), y(-1, 7);
    int close = 0;
    for (int i = 0; i < 20000; ++i) {
      Point p{x(rng), y(rng)};
      if (obstacle_too_close(obs, r, p)) {  // exact: distance < r
        ++close;
        REQUIRE_FALSE(cs.point_free(p));
        REQUIRE_FALSE(cs.segment_free(p, {p.x + 0.01, p.y}));
      }
    }
    REQUIRE(close > 1000);
  }
}

TEST_CASE("a point in a hole far enough from its walls is free", "[cspace]") {
  ConfigurationSpace cs = make(mixed_scene(), 0.2);
  REQUIRE(cs.point_free({1.5, 4.5}));   // centre of the 1x1 hole
  REQUIRE_FALSE(cs.point_free({1.1, 4.5}));  // 0.1 from the hole's wall
  REQUIRE(cs.segment_free({1.4, 4.4}, {1.6, 4.6}));
  REQUIRE_FALSE(cs.segment_free({1.5, 4.5}, {1.5, 7}));  // leaves the hole through the wall
}

TEST_CASE("the cells' exact union is CGAL's minkowski_sum_2 union", "[cspace]") {
  const std::vector<Obstacle> obs = mixed_scene();
  REQUIRE(detail::pieces_match_minkowski_sum(obs, 0.2, 8));
  REQUIRE(detail::pieces_match_minkowski_sum(obs, 0.3, 32));
  REQUIRE(detail::pieces_match_minkowski_sum({obs[1]}, 0.05, 12));
}

TEST_CASE("the exact union is written as polygons with holes", "[cspace]") {
  ConfigurationSpace cs = make(mixed_scene(), 0.2);
  const std::vector<Polygon>& u = cs.exact_union();
  REQUIRE(u.size() == 4);  // all four grown obstacles stay apart
  std::size_t holes = 0;
  for (const Polygon& p : u) holes += p.holes.size();
  REQUIRE(holes == 1);
}

TEST_CASE("bounds shrink by r, exactly", "[cspace]") {
  CSpaceOptions o;
  o.robot_radius = 0.1;  // not dyadic: 0 + 0.1 rounds
  o.bounds = Box{0, 0, 1, 1};
  ConfigurationSpace cs({}, o);
  REQUIRE(cs.point_free({0.5, 0.5}));
  REQUIRE_FALSE(cs.point_free({0.05, 0.5}));
  const Box fb = *cs.free_box();
  // every double inside the free box keeps the disk inside the bounds, exactly
  REQUIRE(CGAL::Gmpq(fb.xmin) >= CGAL::Gmpq(0.1));
  REQUIRE(CGAL::Gmpq(fb.xmax) <= CGAL::Gmpq(1) - CGAL::Gmpq(0.1));
  REQUIRE(CGAL::Gmpq(std::nextafter(fb.xmin, 0.0)) < CGAL::Gmpq(0.1));
  REQUIRE_FALSE(cs.segment_free({0.5, 0.5}, {0.5, 0.95}));
}

// ---- the true disk's C-space (curve polygons) ---------------------------------------------

namespace {

constexpr double kPi = 3.14159265358979323846;

// The circle through three points (double arithmetic: for checks, not decisions).
struct Arc3 {
  Point c;
  double rho = 0, sweep = 0;  // signed: counter-clockwise > 0
  double start = 0;           // angle of the first point
};
Arc3 arc_through(Point a, Point m, Point b) {
  // relative to a: in absolute coordinates the formula cancels badly for a small arc far out
  const double mx = m.x - a.x, my = m.y - a.y, bx = b.x - a.x, by = b.y - a.y;
  const double d = 2 * (mx * by - my * bx), m2 = mx * mx + my * my, b2 = bx * bx + by * by;
  const double ux = (by * m2 - my * b2) / d, uy = (mx * b2 - bx * m2) / d;
  Arc3 r;
  r.c = {a.x + ux, a.y + uy};
  r.rho = std::hypot(ux, uy);
  auto turn = [&](Point p, Point q) {  // signed angle from p to q around c, in (-pi, pi]
    const double px = p.x - r.c.x, py = p.y - r.c.y, qx = q.x - r.c.x, qy = q.y - r.c.y;
    return std::atan2(px * qy - py * qx, px * qx + py * qy);
  };
  r.sweep = turn(a, m) + turn(m, b);
  r.start = std::atan2(-uy, -ux);
  return r;
}

// Calls f(start, middle-or-null, end) for every piece of a closed curve ring.
template <class F>
void for_pieces(const CurvedPath& ring, F f) {
  for (std::size_t i = 0; i + 1 < ring.size(); ++i) {
    if (ring[i + 1].arc_middle) {
      f(ring[i].p, &ring[i + 1].p, ring[i + 2].p);
      ++i;
    } else {
      f(ring[i].p, nullptr, ring[i + 1].p);
    }
  }
}

// The area a ring encloses (signed: counter-clockwise > 0): the polygon of its piece ends plus,
// for every arc, the circular segment between the arc and its chord.
double ring_area(const CurvedPath& ring) {
  double a = 0;
  for_pieces(ring, [&](Point s, const Point* m, Point e) {
    a += (s.x * e.y - e.x * s.y) / 2;
    if (m) {
      const Arc3 c = arc_through(s, *m, e);
      const double t = std::abs(c.sweep);
      a += (c.sweep > 0 ? 1 : -1) * c.rho * c.rho / 2 * (t - std::sin(t));
    }
  });
  return a;
}

double curve_area(const std::vector<CurvePolygon>& ps) {
  double a = 0;
  for (const CurvePolygon& p : ps) {
    a += ring_area(p.outer);
    for (const CurvedPath& h : p.holes) a += ring_area(h);
  }
  return a;
}

struct PieceCount {
  int arcs = 0, segments = 0;
};
PieceCount count_pieces(const CurvedPath& ring) {
  PieceCount n;
  for_pieces(ring, [&](Point, const Point* m, Point) { ++(m ? n.arcs : n.segments); });
  return n;
}

// Distance from p to the nearest obstacle, in doubles (0 inside one).
double segment_distance(Point p, Point a, Point b) {
  const double dx = b.x - a.x, dy = b.y - a.y, l2 = dx * dx + dy * dy;
  double t = l2 > 0 ? ((p.x - a.x) * dx + (p.y - a.y) * dy) / l2 : 0;
  t = std::max(0.0, std::min(1.0, t));
  return std::hypot(p.x - (a.x + t * dx), p.y - (a.y + t * dy));
}
bool inside_ring(Point p, const Ring& ring) {
  bool in = false;
  for (std::size_t i = 0, j = ring.size() - 1; i < ring.size(); j = i++)
    if ((ring[i].y > p.y) != (ring[j].y > p.y) &&
        p.x < (ring[j].x - ring[i].x) * (p.y - ring[i].y) / (ring[j].y - ring[i].y) + ring[i].x)
      in = !in;
  return in;
}
double obstacle_distance(const std::vector<Obstacle>& obs, Point p) {
  double best = std::numeric_limits<double>::infinity();
  for (const Obstacle& o : obs) {
    if (o.kind == Obstacle::Kind::circle) {
      best = std::min(best, std::max(0.0, std::hypot(p.x - o.circle.center.x, p.y - o.circle.center.y) - o.circle.radius));
      continue;
    }
    for (const Polygon& poly : o.polygons) {
      bool in = inside_ring(p, poly.outer);
      for (const Ring& h : poly.holes) in = in && !inside_ring(p, h);
      if (in) return 0;
      auto ring_d = [&](const Ring& r) {
        for (std::size_t i = 0; i < r.size(); ++i) best = std::min(best, segment_distance(p, r[i], r[(i + 1) % r.size()]));
      };
      ring_d(poly.outer);
      for (const Ring& h : poly.holes) ring_d(h);
    }
  }
  return best;
}

// Points along every piece of every ring: the piece ends, the arcs' middles and samples between.
std::vector<Point> boundary_samples(const std::vector<CurvePolygon>& ps, int per_piece = 16) {
  std::vector<Point> out;
  auto ring = [&](const CurvedPath& r) {
    for_pieces(r, [&](Point s, const Point* m, Point e) {
      out.push_back(s);
      if (m) out.push_back(*m);
      const Arc3 c = m ? arc_through(s, *m, e) : Arc3{};
      for (int k = 1; k < per_piece; ++k) {
        const double t = static_cast<double>(k) / per_piece;
        if (m) out.push_back({c.c.x + c.rho * std::cos(c.start + t * c.sweep), c.c.y + c.rho * std::sin(c.start + t * c.sweep)});
        else out.push_back({s.x + t * (e.x - s.x), s.y + t * (e.y - s.y)});
      }
    });
  };
  for (const CurvePolygon& p : ps) {
    ring(p.outer);
    for (const CurvedPath& h : p.holes) ring(h);
  }
  return out;
}

// Every ring closed, never two middles in a row, never a middle first or last.
void require_well_formed(const std::vector<CurvePolygon>& ps) {
  auto ring = [](const CurvedPath& r) {
    REQUIRE(r.size() >= 3);
    REQUIRE(r.front().p == r.back().p);
    REQUIRE_FALSE(r.front().arc_middle);
    REQUIRE_FALSE(r.back().arc_middle);
    for (std::size_t i = 1; i < r.size(); ++i) {
      REQUIRE_FALSE((r[i].arc_middle && r[i - 1].arc_middle));
      REQUIRE(r[i].p != r[i - 1].p);
    }
  };
  for (const CurvePolygon& p : ps) {
    ring(p.outer);
    REQUIRE(ring_area(p.outer) > 0);
    for (const CurvedPath& h : p.holes) {
      ring(h);
      REQUIRE(ring_area(h) < 0);
    }
  }
}

// A small reader of format_curve_polygons' output, for the round trip.
struct CurveWktReader {
  std::string s;
  std::size_t i = 0;
  void space() { while (i < s.size() && std::isspace(static_cast<unsigned char>(s[i]))) ++i; }
  bool word(const std::string& w) {
    space();
    if (s.compare(i, w.size(), w) != 0) return false;
    i += w.size();
    return true;
  }
  void expect(char c) {
    space();
    REQUIRE(i < s.size());
    REQUIRE(s[i] == c);
    ++i;
  }
  bool accept(char c) {
    space();
    if (i < s.size() && s[i] == c) return ++i, true;
    return false;
  }
  Point point() {
    space();
    char* end = nullptr;
    const double x = std::strtod(s.c_str() + i, &end);
    const double y = std::strtod(end, &end);
    REQUIRE(end != s.c_str() + i);
    i = end - s.c_str();
    return {x, y};
  }
  std::vector<Point> points() {
    std::vector<Point> ps;
    expect('(');
    do ps.push_back(point()); while (accept(','));
    expect(')');
    return ps;
  }
  CurvedPath ring() {
    REQUIRE(word("COMPOUNDCURVE"));
    CurvedPath r;
    expect('(');
    do {
      const bool arc = word("CIRCULARSTRING");
      const std::vector<Point> ps = points();
      REQUIRE(ps.size() >= 2);
      if (arc) REQUIRE(ps.size() % 2 == 1);
      if (!r.empty()) REQUIRE(r.back().p == ps.front());  // components connect
      for (std::size_t k = r.empty() ? 0 : 1; k < ps.size(); ++k) r.push_back({ps[k], arc && k % 2 == 1});
    } while (accept(','));
    expect(')');
    return r;
  }
  std::vector<CurvePolygon> all() {
    std::vector<CurvePolygon> out;
    REQUIRE(word("MULTISURFACE"));
    if (word(" EMPTY") || word("EMPTY")) return out;
    expect('(');
    do {
      REQUIRE(word("CURVEPOLYGON"));
      CurvePolygon p;
      expect('(');
      p.outer = ring();
      while (accept(',')) p.holes.push_back(ring());
      expect(')');
      out.push_back(p);
    } while (accept(','));
    expect(')');
    space();
    REQUIRE(i == s.size());
    return out;
  }
};

bool same(const std::vector<CurvePolygon>& a, const std::vector<CurvePolygon>& b) {
  auto ring_eq = [](const CurvedPath& x, const CurvedPath& y) {
    if (x.size() != y.size()) return false;
    for (std::size_t k = 0; k < x.size(); ++k)
      if (x[k].p != y[k].p || x[k].arc_middle != y[k].arc_middle) return false;
    return true;
  };
  if (a.size() != b.size()) return false;
  for (std::size_t k = 0; k < a.size(); ++k) {
    if (!ring_eq(a[k].outer, b[k].outer) || a[k].holes.size() != b[k].holes.size()) return false;
    for (std::size_t h = 0; h < a[k].holes.size(); ++h)
      if (!ring_eq(a[k].holes[h], b[k].holes[h])) return false;
  }
  return true;
}

// A convex polygon with edges in general directions, and a concave one.
std::vector<Obstacle> slanted_scene() {
  return {polygon_obstacle({{0.1, 0.3}, {1.7, 0.1}, {2.3, 1.37}, {0.9, 2.1}, {-0.2, 1.3}}),
          polygon_obstacle({{3.1, 0.2}, {5.3, 0.7}, {4.9, 2.9}, {4.1, 1.3}, {3.3, 2.6}}),
          circle_obstacle(1.3, 4.1, 0.77), polygon_obstacle({{2.5, 3.3}, {3.6, 3.1}, {3.0, 4.4}})};
}

}  // namespace

TEST_CASE("disk C-space of a unit square: 4 arcs, 4 straight pieces, area 5 + pi", "[cspace][disk]") {
  ConfigurationSpace cs = make({square_obstacle(0, 0, 1, 1)}, 1.0);
  const std::vector<CurvePolygon>& u = cs.disk_union();
  REQUIRE(u.size() == 1);
  REQUIRE(u[0].holes.empty());
  require_well_formed(u);
  const PieceCount n = count_pieces(u[0].outer);
  REQUIRE(n.arcs == 4);
  REQUIRE(n.segments == 4);
  REQUIRE(std::abs(curve_area(u) - (5 + kPi)) < 1e-9);
  // every arc is a quarter of the circle of radius 1 around a corner
  for_pieces(u[0].outer, [](Point s, const Point* m, Point e) {
    if (!m) return;
    const Arc3 c = arc_through(s, *m, e);
    REQUIRE(std::abs(c.rho - 1) < 1e-12);
    REQUIRE(std::abs(c.sweep - kPi / 2) < 1e-12);
  });
}

TEST_CASE("disk C-space is outside the true C-space, and hugs it", "[cspace][disk]") {
  Random rnd(11);
  for (const auto& obs : {mixed_scene(), slanted_scene(), random_obstacles(rnd, 12, 0, 10, 0.2, 1.0)}) {
    for (double r : {0.03, 0.2, 0.7}) {
      ConfigurationSpace cs = make(obs, r);
      const std::vector<CurvePolygon>& u = cs.disk_union();
      require_well_formed(u);
      double excess = 0;
      for (Point p : boundary_samples(u)) {
        const double d = obstacle_distance(obs, p);
        REQUIRE(d >= r * (1 - 1e-9));  // never inside the true C-space
        excess = std::max(excess, d - r);
      }
      REQUIRE(excess <= 1e-7);  // and farther out only by the offset's approximation
      // smaller than the k-gon's C-space, larger than the obstacles
      const double disk_area = curve_area(u);
      double kgon_area = 0;
      for (const Polygon& p : cs.exact_union()) {
        auto shoelace = [](const Ring& ring) {
          double a = 0;
          for (std::size_t i = 0; i < ring.size(); ++i) {
            const Point s = ring[i], e = ring[(i + 1) % ring.size()];
            a += (s.x * e.y - e.x * s.y) / 2;
          }
          return a;
        };
        kgon_area += shoelace(p.outer);
        for (const Ring& h : p.holes) kgon_area += shoelace(h);
      }
      REQUIRE(disk_area < kgon_area);
    }
  }
}

TEST_CASE("disk C-space: overlapping obstacles join, holes shrink", "[cspace][disk]") {
  ConfigurationSpace two = make({square_obstacle(0, 0, 2, 1), square_obstacle(1, 0.5, 3, 2)}, 0.25);
  REQUIRE(two.disk_union().size() == 1);
  require_well_formed(two.disk_union());
  // apart by more than 2r: two polygons; closer: one
  REQUIRE(make({square_obstacle(0, 0, 1, 1), square_obstacle(1.6, 0, 2, 1)}, 0.29).disk_union().size() == 2);
  REQUIRE(make({square_obstacle(0, 0, 1, 1), square_obstacle(1.6, 0, 2, 1)}, 0.31).disk_union().size() == 1);
  // a square frame: the hole shrinks by r and keeps its sharp (reflex) corners
  ConfigurationSpace frame = make({polygon_obstacle({{0, 0}, {4, 0}, {4, 4}, {0, 4}}, {{{1, 1}, {3, 1}, {3, 3}, {1, 3}}})}, 0.5);
  const std::vector<CurvePolygon>& u = frame.disk_union();
  REQUIRE(u.size() == 1);
  REQUIRE(u[0].holes.size() == 1);
  require_well_formed(u);
  REQUIRE(count_pieces(u[0].holes[0]).arcs == 0);
  REQUIRE(std::abs(ring_area(u[0].holes[0]) + 1) < 1e-12);  // the 1 x 1 free square, clockwise
  // the hole closes when 2r exceeds its width
  ConfigurationSpace closed = make({polygon_obstacle({{0, 0}, {4, 0}, {4, 4}, {0, 4}}, {{{1, 1}, {3, 1}, {3, 3}, {1, 3}}})}, 1.1);
  REQUIRE(closed.disk_union().size() == 1);
  REQUIRE(closed.disk_union()[0].holes.empty());
}

TEST_CASE("disk C-space of a circle is one circle of radius R + r, and r = 0 gives the obstacles", "[cspace][disk]") {
  for (double r : {0.0, 0.1, 0.3}) {
    ConfigurationSpace cs = make({circle_obstacle(2, -1, 0.7)}, r);
    const std::vector<CurvePolygon>& u = cs.disk_union();
    REQUIRE(u.size() == 1);
    require_well_formed(u);
    const PieceCount n = count_pieces(u[0].outer);
    REQUIRE(n.arcs == 2);
    REQUIRE(n.segments == 0);
    for (const CurveVertex& v : u[0].outer) REQUIRE(std::abs(std::hypot(v.p.x - 2, v.p.y + 1) - (0.7 + r)) < 1e-12);
    REQUIRE(std::abs(curve_area(u) - kPi * (0.7 + r) * (0.7 + r)) < 1e-9);
  }
  ConfigurationSpace point = make(mixed_scene(), 0);
  const std::vector<CurvePolygon>& u = point.disk_union();
  REQUIRE(u.size() == 4);
  require_well_formed(u);
  // the rectangle, the L, the square with its hole, the circle
  const double l_area = 2 * 0.5 + 0.5 * 1.5;
  REQUIRE(std::abs(curve_area(u) - (2 + l_area + 8 + kPi * 0.49)) < 1e-9);
}

TEST_CASE("disk C-space of a polygon with exactly collinear vertices on slanted edges", "[cspace][disk]") {
  // (3, 1) and (4, 6) lie exactly on their edges: CGAL's approximated_offset_2 left a gap
  // there and the union dropped the obstacle
  const std::vector<Obstacle> obs{polygon_obstacle({{0, 0}, {3, 1}, {6, 2}, {4, 6}, {2, 10}, {-1, 3}})};
  ConfigurationSpace cs = make(obs, 0.25);
  const std::vector<CurvePolygon>& u = cs.disk_union();
  REQUIRE(u.size() == 1);
  require_well_formed(u);
  for (Point p : boundary_samples(u)) REQUIRE(obstacle_distance(obs, p) >= 0.25 * (1 - 1e-9));
  // the polygon's area, its perimeter times r and the disk
  const Ring& ring = obs[0].polygons[0].outer;
  double area = 0, perimeter = 0;
  for (std::size_t i = 0; i < ring.size(); ++i) {
    const Point s = ring[i], e = ring[(i + 1) % ring.size()];
    area += (s.x * e.y - e.x * s.y) / 2;
    perimeter += std::hypot(e.x - s.x, e.y - s.y);
  }
  REQUIRE(std::abs(curve_area(u) - (area + perimeter * 0.25 + kPi * 0.0625)) < 1e-8);
}

TEST_CASE("disk C-space vertices are rounded from exact values, not from lazy intervals", "[cspace][disk]") {
  // A corner of the Iron Harvest map: long nearly collinear 45-degree edges. Epeck's to_double
  // of a deep lazy number may return an interval midpoint off by 1e-5 relative; a C-space
  // vertex here came out 5.6e-9 closer than r to the obstacle.
  const std::vector<Obstacle> obs{polygon_obstacle(
      {{89.61057, -95.91948}, {89.38128, -95.8316}, {87.11855, -98.09436}, {84.99724, -100.2157}, {85.06795, -100.2864}, {90.5, -99.5}})};
  for (double r : {0.03, 0.3}) {
    ConfigurationSpace cs = make(obs, r);
    require_well_formed(cs.disk_union());
    for (Point p : boundary_samples(cs.disk_union())) REQUIRE(obstacle_distance(obs, p) >= r * (1 - 1e-12));
  }
}

TEST_CASE("disk C-space WKT reads back", "[cspace][disk][wkt]") {
  REQUIRE(format_curve_polygons({}) == "MULTISURFACE EMPTY\n");
  for (double r : {0.0, 0.2}) {
    ConfigurationSpace cs = make(mixed_scene(), r);
    const std::string wkt = format_curve_polygons(cs.disk_union());
    REQUIRE(wkt.rfind("MULTISURFACE(CURVEPOLYGON(COMPOUNDCURVE(", 0) == 0);
    REQUIRE(wkt.back() == '\n');
    CurveWktReader reader{wkt.substr(0, wkt.size() - 1)};
    const std::vector<CurvePolygon> back = reader.all();
    REQUIRE(same(back, cs.disk_union()));  // 17 digits: the same doubles
    REQUIRE(wkt.find("CIRCULARSTRING(") != std::string::npos);  // the circle, also at r = 0
  }
  const std::string square = format_curve_polygons(make({square_obstacle(0, 0, 1, 1)}, 1).disk_union());
  std::size_t arcs = 0;
  for (std::size_t at = square.find("CIRCULARSTRING("); at != std::string::npos; at = square.find("CIRCULARSTRING(", at + 1)) ++arcs;
  REQUIRE(arcs == 4);  // arcs alternate with straight runs
}

TEST_CASE("grow_piece's sum by merged edges is the hull of all vertex sums, vertex for vertex, and its "
          "outward-rounded cell contains it exactly",
          "[cspace]") {
  std::mt19937_64 rnd(91);
  std::uniform_real_distribution<double> u(-1, 1);
  int checked = 0;
  for (int trial = 0; trial < 200; ++trial) {
    // a random convex piece: the hull of random points (some on a grid, so edges run parallel to
    // the k-gon's and sums fall on one line), and a k-gon of random size and side count
    const bool grid = trial % 2;
    std::vector<Point> points;
    const double scale = trial % 3 == 0 ? 100 : 1;
    for (int k = 0; k < 3 + trial % 9; ++k) {
      double x = u(rnd), y = u(rnd);
      if (grid) x = std::round(4 * x) / 4, y = std::round(4 * y) / 4;
      points.push_back({scale * x + (trial % 5 == 0 ? 73.0625 : 0), scale * y});
    }
    std::vector<CGAL::Epick::Point_2> in, hull;
    for (Point p : points) in.emplace_back(p.x, p.y);
    CGAL::convex_hull_2(in.begin(), in.end(), std::back_inserter(hull));
    std::vector<Point> piece;
    for (const auto& p : hull) piece.push_back({p.x(), p.y()});
    if (piece.size() < 3 && trial % 7) continue;  // (a point or a segment now and then too)
    const int sides = 3 + trial % 40;
    const double r = trial % 4 == 0 ? 0.03 : 0.5 * (1 + u(rnd));
    INFO("trial " << trial);
    REQUIRE(detail::sum_matches_hull(piece, detail::disk_polygon(r, 0, sides)));
    REQUIRE(detail::sum_matches_hull({piece.front()}, detail::disk_polygon(r, 0.1, sides)));
    if (piece.size() >= 3) REQUIRE(detail::cell_contains_exact_sum(piece, detail::disk_polygon(r, 0, sides)));
    REQUIRE(detail::cell_contains_exact_sum({piece.front()}, detail::disk_polygon(r, 0.1, sides)));
    ++checked;
  }
  REQUIRE(checked > 150);
}

TEST_CASE("the index's segment test (a grid, or the R-tree for crowded cells) agrees with a scan over "
          "every cell, for long and grazing segments and large coordinates, also when it tries the recent "
          "blockers first",
          "[cspace][index]") {
  std::mt19937_64 rnd(13);
  for (bool crowded : {false, true})
  for (double scale : {1.0, 1e6}) {
    // a lattice of small squares and circles: hundreds of cells, so the index is used (a grid);
    // crowded: the lattice shrunk into a corner and one obstacle far away, so that a grid
    // cell would hold most cells (the R-tree is used)
    std::vector<Obstacle> obs;
    std::uniform_real_distribution<double> jitter(-0.2, 0.2);
    const double pitch = crowded ? 0.02 : 1;
    for (int i = 0; i < 15; ++i)
      for (int j = 0; j < 15; ++j) {
        const double x = (3 * i + jitter(rnd)) * scale * pitch, y = (3 * j + jitter(rnd)) * scale * pitch,
                     h = 0.6 * scale * pitch;
        if ((i + j) % 3)
          obs.push_back(square_obstacle(x, y, x + h, y + h));
        else
          obs.push_back(make_circle({x, y}, h / 2));
      }
    if (crowded) obs.push_back(square_obstacle(44 * scale, 44 * scale, 45 * scale, 45 * scale));
    for (CSpaceModel model : {CSpaceModel::disk, CSpaceModel::kgon}) {
      CSpaceOptions tree, scan;
      tree.robot_radius = scan.robot_radius = 0.3 * scale * pitch;
      tree.cspace = scan.cspace = model;
      scan.spatial_index = false;
      const ConfigurationSpace a(obs, tree), b(obs, scan);
      REQUIRE(a.cells().size() > 64);
      // ends anywhere, or on cell vertices (segments grazing the cells' boxes and corners), some
      // axis-parallel
      std::vector<Point> corners;
      for (const ConvexCell& c : a.cells())
        for (Point v : c.vertices) corners.push_back(v);
      std::uniform_real_distribution<double> coordinate(-2 * scale, 46 * scale);
      std::uniform_int_distribution<std::size_t> corner(0, corners.size() - 1);
      int disagreements = 0, blocked = 0;
      // (the recent blockers as a search uses them: segments from one point, then from anywhere)
      RecentBlockers recent_a, recent_b;
      const ExactSegmentTest test_a = exact_segment_test(a), test_b = exact_segment_test(b);
      const Point from = {coordinate(rnd), coordinate(rnd)};
      for (int k = 0; k < 4000; ++k) {
        Point p = k % 2 ? corners[corner(rnd)] : Point{coordinate(rnd), coordinate(rnd)};
        if (k < 1000) p = from;
        Point q = k % 3 ? corners[corner(rnd)] : Point{coordinate(rnd), coordinate(rnd)};
        if (k % 5 == 0) q.y = p.y;  // axis-parallel: a piece's box has no height (or width)
        if (k % 7 == 0) q.x = p.x;
        const bool free = a.segment_free(p, q);
        disagreements += free != b.segment_free(p, q);
        disagreements += free != recent_a.segment_free(test_a, p, q);
        disagreements += free != recent_b.segment_free(test_b, p, q);
        blocked += !free;
      }
      REQUIRE(recent_a.size() == RecentBlockers::kKept);
      REQUIRE(recent_b.size() == RecentBlockers::kKept);
      // just below a cell's highest vertex, across it: it meets the cell a hair inside its box
      std::uniform_int_distribution<std::size_t> cell(0, a.cells().size() - 1);
      for (int k = 0; k < 2000; ++k) {
        const ConvexCell& c = a.cells()[cell(rnd)];
        double y = c.box.ymax;
        for (int ulps = 1 + k % 40; ulps > 0; --ulps) y = std::nextafter(y, -INFINITY);
        const double x0 = c.box.xmin - scale * (k % 3), x1 = c.box.xmax + scale * (k % 2);
        for (const auto& [p, q] : {std::pair{Point{x0, y}, Point{x1, y}}, std::pair{Point{x0, y}, Point{x1, y - (k % 4) * scale}}}) {
          const bool free = a.segment_free(p, q);
          disagreements += free != b.segment_free(p, q);
          blocked += !free;
        }
      }
      INFO("scale " << scale << " model " << to_string(model));
      REQUIRE(disagreements == 0);
      REQUIRE(blocked > 100);  // both kinds of answer were asked for
      REQUIRE(blocked < 7900);
    }
  }
}

TEST_CASE("recent blockers: the latest first, each once, the oldest dropped", "[cspace][index]") {
  RecentBlockers r;
  for (std::uint32_t c = 0; c < RecentBlockers::kKept + 2; ++c) r.blocked_by(c, r.size());
  REQUIRE(r.size() == RecentBlockers::kKept);
  for (std::size_t k = 0; k < r.size(); ++k) REQUIRE(r[k] == RecentBlockers::kKept + 1 - k);
  r.blocked_by(r[3], 3);  // a kept cell blocks again: to the front, the rest in order
  REQUIRE(r[0] == RecentBlockers::kKept - 2);
  REQUIRE(r[1] == RecentBlockers::kKept + 1);
  REQUIRE(r[3] == RecentBlockers::kKept - 1);
  REQUIRE(r[4] == RecentBlockers::kKept - 3);
}

TEST_CASE("a robot radius whose square underflows is still decided exactly", "[cspace][disk]") {
  // r^2 = 1e-340 is below the smallest double: a filter that rounds it must not call a segment
  // 5e-171 from the obstacle clear
  const double r = 1e-170;
  const ConfigurationSpace cs = make({square_obstacle(-1, -1, 1, 0)}, r);
  REQUIRE_FALSE(cs.segment_free({-0.5, 5e-171}, {0.5, 5e-171}));
  REQUIRE(cs.segment_free({-0.5, 2e-170}, {0.5, 2e-170}));
  REQUIRE(cs.segment_free({-0.5, 1e-170}, {0.5, 1e-170}));  // exactly r: valid
  REQUIRE_FALSE(cs.segment_free({-0.5, std::nextafter(1e-170, 0.0)}, {0.5, std::nextafter(1e-170, 0.0)}));
  // and the judge agrees
  const std::vector<Obstacle> obs{square_obstacle(-1, -1, 1, 0)};
  for (const auto& [y, valid] : {std::pair{5e-171, false}, std::pair{2e-170, true}, std::pair{1e-170, true}}) {
    const std::vector<Point> path{{-0.5, y}, {0.5, y}};
    REQUIRE(validate_path({&obs, r, std::nullopt, path.front(), path.back()}, path).valid == valid);
  }
}

namespace {
// The true disk's C-space of one convex polygon has the area A + perimeter r + pi r^2; the
// drawn one contains it and lies outside it by at most about kDiskOffsetEps (length + r) along
// each slanted edge.
void require_tight_offset(const Ring& ring, double r) {
  const std::vector<Obstacle> obs{polygon_obstacle(ring)};
  ConfigurationSpace cs = make(obs, r);
  const std::vector<CurvePolygon>& u = cs.disk_union();
  REQUIRE(cs.disk_union_warnings().empty());
  REQUIRE(u.size() == 1);
  require_well_formed(u);
  double area = 0, perimeter = 0, slack = 0;
  for (std::size_t i = 0; i < ring.size(); ++i) {
    const Point s = ring[i], e = ring[(i + 1) % ring.size()];
    area += (s.x * e.y - e.x * s.y) / 2;
    const double length = std::hypot(e.x - s.x, e.y - s.y);
    perimeter += length, slack += 4e-10 * (length + r) * length;
  }
  const double expected = area + perimeter * r + kPi * r * r;
  REQUIRE(curve_area(u) >= expected * (1 - 1e-12));
  REQUIRE(curve_area(u) <= expected * (1 + 1e-12) + slack);
  for (Point p : boundary_samples(u)) REQUIRE(obstacle_distance(obs, p) >= r * (1 - 1e-9));
}
}  // namespace

TEST_CASE("disk C-space of slanted edges beyond CGAL's square-root window is the tight offset, computed scaled",
          "[cspace][disk]") {
  // An edge longer than 21,475 sent CGAL's approximated_offset_2 into rational Newton steps
  // from 2^30 (114 s for this triangle); the polygon is now offset divided by a power of two.
  require_tight_offset({{0, 0}, {100000, 0}, {0, 1}}, 0.2);
  require_tight_offset({{0, 0}, {60000, 1000}, {30000, 50000}}, 0.2);
  // edges below 2^-27 are scaled up (as far as the window allows: CGAL's tangent points are
  // placed to an absolute precision, so a tiny polygon offset as it is came out 0.1 % too large)
  require_tight_offset({{0, 0}, {3, 1}, {1, 3}}, 1);
  require_tight_offset({{0, 0}, {3e-9, 1e-9}, {1e-9, 3e-9}}, 1e-9);
  // a strictly convex polygon of many vertices is offset by its convolution cycle alone (no
  // union of curve cycles): the same tight offset, with r far above the edges' lengths
  for (int n : {64, 1000, 5000}) {
    Ring gon;
    for (int i = 0; i < n; ++i) gon.push_back({10 * std::cos(2 * kPi * i / n), 7 * std::sin(2 * kPi * i / n)});
    require_tight_offset(gon, 1);
    require_tight_offset(gon, 0.001);
  }
}

TEST_CASE("disk C-space of a polygon whose edges span more than 2^41 is its 64-gon growth, with a warning",
          "[cspace][disk]") {
  // edges of 1e4 and 2.2e-9: no power of two brings both into CGAL's window
  const std::vector<Obstacle> obs{polygon_obstacle({{0, 0}, {1e4, 1}, {1e-9, 2e-9}}),
                                  polygon_obstacle({{20, 20}, {21, 20}, {21, 21}})};
  const double r = 0.2;
  ConfigurationSpace cs = make(obs, r);
  const std::vector<CurvePolygon>& u = cs.disk_union();
  REQUIRE(cs.disk_union_warnings().size() == 1);
  REQUIRE(cs.disk_union_warnings()[0].rfind("obstacle 0: ", 0) == 0);
  REQUIRE(cs.disk_union_warnings()[0].find("64-gon") != std::string::npos);
  require_well_formed(u);
  REQUIRE(u.size() == 2);
  // it contains the true C-space and reaches no farther than the 64-gon: r / cos(pi / 64)
  for (Point p : boundary_samples(u)) {
    REQUIRE(obstacle_distance(obs, p) >= r * (1 - 1e-9));
    REQUIRE(obstacle_distance(obs, p) <= r / std::cos(kPi / 64) * (1 + 1e-9));
  }
  // the mutated data/env1 of issue 32 (a coordinate of 2^53 + 1): answers, with the warning
  const std::vector<Obstacle> far{polygon_obstacle({{0.1, 1.5}, {9007199254740993.0, 1.4}, {1.8, 2.6}, {0.2, 2.7}}),
                                  polygon_obstacle({{0.6, 3.7}, {2.9, 3.9}, {1.7, 5.3}})};
  ConfigurationSpace mutated = make(far, 0.2);
  REQUIRE(mutated.disk_union().size() == 2);
  REQUIRE(mutated.disk_union_warnings().size() == 1);
}
