#include "convex_cells.h"

#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Gmpq.h>
#include <CGAL/Interval_nt.h>
#include <CGAL/Partition_traits_2.h>
#include <CGAL/Polygon_triangulation_decomposition_2.h>
#include <CGAL/convex_hull_2.h>
#include <CGAL/partition_2.h>

#include <algorithm>
#include <list>
#include <set>
#include <stdexcept>

#include "disk_polygon.h"
#include "epick.h"

namespace psoplan::detail {
namespace {
using Epeck = CGAL::Exact_predicates_exact_constructions_kernel;

// Collinear vertices carry no shape and trouble CGAL's partition preconditions.
Ring without_collinear(const Ring& ring) {
  Ring out;
  const std::size_t n = ring.size();
  for (std::size_t i = 0; i < n; ++i)
    if (orient(ring[(i + n - 1) % n], ring[i], ring[(i + 1) % n]) != 0) out.push_back(ring[i]);
  return out;
}

bool convex(const Ring& ring) {
  const std::size_t n = ring.size();
  for (std::size_t i = 0; i < n; ++i)
    if (orient(ring[i], ring[(i + 1) % n], ring[(i + 2) % n]) < 0) return false;
  return true;
}

std::vector<Piece> partition_simple(const Ring& ring) {
  using Traits = CGAL::Partition_traits_2<Epick>;
  std::vector<Traits::Point_2> pts;
  for (Point p : ring) pts.push_back(to_cgal(p));
  std::list<Traits::Polygon_2> parts;
  CGAL::approx_convex_partition_2(pts.begin(), pts.end(), std::back_inserter(parts), Traits());
  std::vector<Piece> out;
  for (const auto& part : parts) {
    Piece piece;
    for (auto v = part.vertices_begin(); v != part.vertices_end(); ++v)
      piece.push_back({v->x(), v->y()});
    out.push_back(piece);
  }
  return out;
}

Epeck::Point_2 exact(Point p) { return Epeck::Point_2(p.x, p.y); }

// Triangles of a polygon with holes; no Steiner points, so vertices stay the input doubles.
std::vector<Piece> triangulate_with_holes(const Polygon& polygon) {
  auto ring_polygon = [](const Ring& ring) {
    CGAL::Polygon_2<Epeck> p;
    for (Point q : ring) p.push_back(exact(q));
    return p;
  };
  CGAL::Polygon_with_holes_2<Epeck> pwh(ring_polygon(polygon.outer));
  for (const Ring& h : polygon.holes) pwh.add_hole(ring_polygon(h));
  std::list<CGAL::Polygon_2<Epeck>> triangles;
  CGAL::Polygon_triangulation_decomposition_2<Epeck>()(pwh, std::back_inserter(triangles));
  std::vector<Piece> out;
  for (const auto& t : triangles) {
    Piece piece;
    for (auto v = t.vertices_begin(); v != t.vertices_end(); ++v) {
      std::pair<double, double> x = CGAL::to_interval(v->x()), y = CGAL::to_interval(v->y());
      if (x.first != x.second || y.first != y.second)
        throw std::logic_error("triangulation introduced a non-input vertex");
      piece.push_back({x.first, y.first});
    }
    out.push_back(piece);
  }
  return out;
}

// x + y as the rounded double and its exact error (Knuth's TwoSum: exact in round-to-nearest
// without overflow, and coordinates are at most 1e150): equal sums give equal pairs.
struct TwoSum {
  double sum, error;
  bool operator==(const TwoSum& o) const { return sum == o.sum && error == o.error; }
};
TwoSum two_sum(double x, double y) {
  const double s = x + y, back = s - x;
  return {s, (x - (s - back)) + (y - back)};
}

// The doubles next to an exact sum: [s, s] when it is a double, else the two around it (what
// an exact number's to_interval gives).
std::pair<double, double> around(TwoSum v) {
  if (v.error == 0) return {v.sum, v.sum};
  return v.error > 0 ? std::pair{v.sum, std::nextafter(v.sum, INFINITY)} : std::pair{std::nextafter(v.sum, -INFINITY), v.sum};
}

// The four double corners around the exact point p + k (one when it is a double already).
void outward_corners(Point p, Point k, std::vector<EPoint>& out) {
  const std::pair<double, double> x = around(two_sum(p.x, k.x)), y = around(two_sum(p.y, k.y));
  out.emplace_back(x.first, y.first);
  if (x.first != x.second) out.emplace_back(x.second, y.first);
  if (y.first != y.second) out.emplace_back(x.first, y.second);
  if (x.first != x.second && y.first != y.second) out.emplace_back(x.second, y.second);
}

// Exact sign of (b - a) x (d - c) for double points: intervals first, then rationals.
int turn(Point a, Point b, Point c, Point d) {
  {
    CGAL::Protect_FPU_rounding<true> upward;
    using I = CGAL::Interval_nt<false>;
    const I t = (I(b.x) - I(a.x)) * (I(d.y) - I(c.y)) - (I(b.y) - I(a.y)) * (I(d.x) - I(c.x));
    if (t.inf() > 0) return 1;
    if (t.sup() < 0) return -1;
  }
  using Q = CGAL::Gmpq;
  const Q t = (Q(b.x) - Q(a.x)) * (Q(d.y) - Q(c.y)) - (Q(b.y) - Q(a.y)) * (Q(d.x) - Q(c.x));
  return CGAL::sign(t);
}

// Which half of the turn the direction b - a lies in: 0 for angles in [0, pi), 1 for [pi, 2 pi).
// The signs of the rounded differences are the exact ones.
int half(Point a, Point b) {
  const double dy = b.y - a.y, dx = b.x - a.x;
  return dy > 0 || (dy == 0 && dx > 0) ? 0 : 1;
}

// The lowest vertex (then the leftmost), where a counter-clockwise walk starts at angle 0.
std::size_t lowest(const std::vector<Point>& v) {
  std::size_t best = 0;
  for (std::size_t i = 1; i < v.size(); ++i)
    if (v[i].y < v[best].y || (v[i].y == v[best].y && v[i].x < v[best].x)) best = i;
  return best;
}

// piece (+) kgon exactly, counter-clockwise, without collinear vertices, as the pairs (piece
// vertex, k-gon vertex) whose sums are its vertices: the two polygons' edges merged by angle
// (O(n + k); a hull of all n k sums costs ~40x more, its orientation filters failing on the many
// collinear sums). Both are convex and counter-clockwise; a piece may be a single point (a
// circle obstacle's centre).
std::vector<std::pair<Point, Point>> sum_vertices(const std::vector<Point>& piece, const std::vector<Point>& kgon) {
  const std::size_t n = piece.size(), m = kgon.size();
  const std::size_t i0 = lowest(piece), j0 = lowest(kgon);
  auto p = [&](std::size_t i) { return piece[(i0 + i) % n]; };
  auto k = [&](std::size_t j) { return kgon[(j0 + j) % m]; };
  std::vector<std::pair<Point, Point>> out;
  const std::size_t edges_p = n > 1 ? n : 0, edges_k = m > 1 ? m : 0;
  std::size_t i = 0, j = 0;
  while (i < edges_p || j < edges_k || out.empty()) {
    out.push_back({p(i), k(j)});
    if (i == edges_p && j == edges_k) break;  // a point plus a point
    int order;  // < 0: the piece's edge comes first; > 0: the k-gon's; 0: parallel, both
    if (i == edges_p) order = 1;
    else if (j == edges_k) order = -1;
    else {
      const int hp = half(p(i), p(i + 1)), hk = half(k(j), k(j + 1));
      order = hp != hk ? (hp < hk ? -1 : 1) : -turn(p(i), p(i + 1), k(j), k(j + 1));
    }
    if (order <= 0) ++i;
    if (order >= 0) ++j;
  }
  auto same = [](const std::pair<Point, Point>& u, const std::pair<Point, Point>& v) {
    return two_sum(u.first.x, u.second.x) == two_sum(v.first.x, v.second.x) &&
           two_sum(u.first.y, u.second.y) == two_sum(v.first.y, v.second.y);
  };
  if (out.size() > 1 && same(out.back(), out.front())) out.pop_back();
  return out;
}

// The same polygon's vertices, exact (Epeck).
std::vector<Epeck::Point_2> exact_sum(const std::vector<Point>& piece, const std::vector<Point>& kgon) {
  std::vector<Epeck::Point_2> out;
  for (auto [p, k] : sum_vertices(piece, kgon))
    out.emplace_back(Epeck::FT(p.x) + Epeck::FT(k.x), Epeck::FT(p.y) + Epeck::FT(k.y));
  return out;
}

// Every exact vertex on the closed inner side of every edge of the double polygon.
bool contains(const std::vector<Point>& cell, const std::vector<Epeck::Point_2>& exact_vertices) {
  for (std::size_t i = 0; i < cell.size(); ++i) {
    Epeck::Point_2 a = exact(cell[i]), b = exact(cell[(i + 1) % cell.size()]);
    for (const auto& v : exact_vertices)
      if (CGAL::orientation(a, b, v) == CGAL::RIGHT_TURN) return false;
  }
  return true;
}

// The rings the pieces were cut from, after the same simplification.
std::vector<Ring> partitioned_rings(const Polygon& polygon) {
  if (!polygon.holes.empty()) {
    std::vector<Ring> rings{polygon.outer};
    rings.insert(rings.end(), polygon.holes.begin(), polygon.holes.end());
    return rings;
  }
  return {without_collinear(polygon.outer)};
}

using Key = std::pair<std::pair<double, double>, std::pair<double, double>>;
Key edge_key(Point a, Point b) {
  std::pair<double, double> u{a.x, a.y}, v{b.x, b.y};
  return u < v ? Key{u, v} : Key{v, u};
}

// Piece edges that are not boundary edges of the polygon, each once.
void add_seams(const Polygon& polygon, const std::vector<Piece>& pieces, std::vector<Seam>& out) {
  std::set<Key> boundary, seen;
  for (const Ring& ring : partitioned_rings(polygon))
    for (std::size_t i = 0; i < ring.size(); ++i)
      boundary.insert(edge_key(ring[i], ring[(i + 1) % ring.size()]));
  for (const Piece& piece : pieces)
    for (std::size_t i = 0; i < piece.size(); ++i) {
      Point a = piece[i], b = piece[(i + 1) % piece.size()];
      Key k = edge_key(a, b);
      if (!boundary.count(k) && seen.insert(k).second) out.push_back({a, b});
    }
}

}  // namespace

std::vector<Piece> convex_pieces(const Polygon& polygon) {
  if (!polygon.holes.empty()) return triangulate_with_holes(polygon);
  Ring ring = without_collinear(polygon.outer);
  if (convex(ring)) return {ring};
  return partition_simple(ring);
}

bool grow_piece(const Piece& piece, const std::vector<Point>& kgon, ConvexCell& cell) {
  std::vector<EPoint> corners;
  for (auto [p, k] : sum_vertices(piece, kgon)) outward_corners(p, k, corners);
  std::vector<EPoint> rounded;
  CGAL::convex_hull_2(corners.begin(), corners.end(), std::back_inserter(rounded));
  if (rounded.size() < 3) return false;
  // It contains the exact sum by construction: each exact vertex lies in the box of its
  // interval's corners, every corner lies in their exact hull (CGAL's, exact predicates), and
  // the hull is convex. A test re-checks it vertex by vertex (cell_contains_exact_sum): here that
  // check cost 97 % of the C-space build, its exact fallbacks on the vertices' own corners.
  cell.vertices.clear();
  for (const auto& p : rounded) cell.vertices.push_back({p.x(), p.y()});
  cell.box = bounding_box(cell.vertices);
  return true;
}

bool cell_contains_exact_sum(const Piece& piece, const std::vector<Point>& kgon) {
  ConvexCell cell;
  return grow_piece(piece, kgon, cell) && contains(cell.vertices, exact_sum(piece, kgon));
}

bool sum_matches_hull(const Piece& piece, const std::vector<Point>& kgon) {
  std::vector<Epeck::Point_2> sums;
  for (Point v : piece)
    for (Point k : kgon) sums.emplace_back(Epeck::FT(v.x) + Epeck::FT(k.x), Epeck::FT(v.y) + Epeck::FT(k.y));
  std::vector<Epeck::Point_2> hull;
  CGAL::convex_hull_2(sums.begin(), sums.end(), std::back_inserter(hull));
  const std::vector<Epeck::Point_2> merged = exact_sum(piece, kgon);
  if (merged.size() != hull.size()) return false;
  const auto start = std::find(merged.begin(), merged.end(), hull.front());
  if (start == merged.end()) return false;
  for (std::size_t i = 0; i < hull.size(); ++i)
    if (merged[(start - merged.begin() + i) % merged.size()] != hull[i]) return false;
  return true;
}

CellSet build_cells(const std::vector<Obstacle>& obstacles, double robot_radius, int disk_sides, bool inscribed) {
  const auto disk_kgon = inscribed ? inscribed_disk_polygon : disk_polygon;
  const std::vector<Point> kgon = disk_kgon(robot_radius, 0, disk_sides);
  CellSet set;
  std::vector<ConvexCell>& cells = set.cells;
  for (std::size_t i = 0; i < obstacles.size(); ++i) {
    const Obstacle& o = obstacles[i];
    ConvexCell cell;
    cell.obstacle = i;
    if (o.kind == Obstacle::Kind::circle) {
      if (grow_piece({o.circle.center}, disk_kgon(o.circle.radius, robot_radius, disk_sides),
                     cell))
        cells.push_back(cell);
      continue;
    }
    for (const Polygon& polygon : o.polygons) {
      const std::vector<Piece> pieces = convex_pieces(polygon);
      for (const Piece& piece : pieces)
        if (grow_piece(piece, kgon, cell)) {
          cell.piece = piece;
          cells.push_back(cell);
        }
      if (kgon.size() == 1) add_seams(polygon, pieces, set.seams);
    }
  }
  return set;
}

}  // namespace psoplan::detail
