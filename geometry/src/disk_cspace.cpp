// The true-disk C-space: circle-segment Boolean operations in Epeck (the second heavy
// translation unit; the k-gon one is cspace_union.cpp).
#include "disk_cspace.h"

#include "psoplan/geometry/box_grid.h"
#include "psoplan/geometry/predicates.h"

#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/General_polygon_set_2.h>
#include <CGAL/Gps_circle_segment_traits_2.h>
#include <CGAL/Interval_nt.h>
#include <CGAL/approximated_offset_2.h>
#include <CGAL/convex_hull_2.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <list>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>

#include "disk_polygon.h"

namespace psoplan::detail {
namespace {
using Kernel = CGAL::Exact_predicates_exact_constructions_kernel;
using FT = Kernel::FT;
using Traits = CGAL::Gps_circle_segment_traits_2<Kernel>;
using CPolygon = Traits::Polygon_2;
using CPolygonWithHoles = Traits::Polygon_with_holes_2;
using XCurve = Traits::X_monotone_curve_2;
using TPoint = Traits::Point_2;
using CoordNT = Traits::CoordNT;
using CSet = CGAL::General_polygon_set_2<Traits>;
using LPolygon = CGAL::Polygon_2<Kernel>;
using LPolygonWithHoles = CGAL::Polygon_with_holes_2<Kernel>;

constexpr double kPi = 3.14159265358979323846;
// The k-gon of a polygon beyond the offset's reach, and how far it reaches past the disk:
// 1/cos(pi/64) - 1 = 0.12 %.
constexpr int kFallbackSides = 64;
constexpr double kFallbackReachPercent = 0.13;

// ---- building -------------------------------------------------------------------------------

Kernel::Point_2 exact(Point p) { return Kernel::Point_2(p.x, p.y); }

bool collinear_exactly(Point a, Point b, Point c) { return CGAL::collinear(exact(a), exact(b), exact(c)); }

// The ring without its vertices that lie exactly on the segment between their neighbours (the
// same point set). Needed: approximated_offset_2 joins the offset edges at such a vertex with
// nothing, so a slanted edge with a collinear vertex left a gap in the boundary, and the Boolean
// operations then silently dropped the whole obstacle (seen on the Iron Harvest map). In a valid
// simple ring a collinear vertex lies between its neighbours (no spikes).
Ring without_collinear(const Ring& ring) {
  Ring out;
  for (Point p : ring) {
    out.push_back(p);
    while (out.size() >= 3 && collinear_exactly(out[out.size() - 3], out[out.size() - 2], out.back()))
      out.erase(out.end() - 2);
  }
  for (bool changed = true; changed && out.size() >= 3;) {
    changed = false;
    const std::size_t n = out.size();
    if (collinear_exactly(out[n - 2], out[n - 1], out[0])) out.pop_back(), changed = true;
    else if (collinear_exactly(out[n - 1], out[0], out[1])) out.erase(out.begin()), changed = true;
  }
  return out;
}

LPolygon linear_ring(const Ring& ring) {
  LPolygon p;
  for (Point q : without_collinear(ring)) p.push_back(exact(q));
  return p;
}

// A ring as circle-segment curves (r = 0: the polygon itself). Orientation kept as given.
CPolygon segment_ring(const Ring& input) {
  const Ring ring = without_collinear(input);
  CPolygon p;
  for (std::size_t i = 0; i < ring.size(); ++i)
    p.push_back(XCurve(exact(ring[i]), exact(ring[(i + 1) % ring.size()])));
  return p;
}

// The circle of centre c and radius rho (rational), counter-clockwise, as its two x-monotone
// halves: upper from (cx + rho, cy) to (cx - rho, cy), lower back.
CPolygon circle_ring(Point c, const FT& rho) {
  const FT cx(c.x), cy(c.y);
  const Kernel::Circle_2 circle(Kernel::Point_2(cx, cy), rho * rho);
  const TPoint east(CoordNT(cx + rho), CoordNT(cy)), west(CoordNT(cx - rho), CoordNT(cy));
  CPolygon p;
  p.push_back(XCurve(circle, east, west, CGAL::COUNTERCLOCKWISE));
  p.push_back(XCurve(circle, west, east, CGAL::COUNTERCLOCKWISE));
  return p;
}

// ---- the offset's reach ----------------------------------------------------------------------

// CGAL 5.5's approximated_offset_2 starts its square root of a slanted edge's squared length d^2
// from round(d / sqrt(eps)) in an int: beyond d = 2^31 sqrt(eps) (21,475 for eps = 1e-10) the
// cast overflows and the start becomes 2^30, from where its rational Newton steps halve their
// way down, each one doubling the numbers' bits (an edge of 100,000 took 114 s). Below about
// 3e-10 the start is 1 / 2^30, as far the other way. Inside [2^-27, 2^14] the start is right to
// a part in 24 at worst and two to four steps end it. So a polygon is offset scaled by a power of
// two that brings its slanted edges into that window (exactly: rationals), and scaled back.
constexpr int kLongestEdgeLog2 = 14, kShortestEdgeLog2 = -27;

struct EdgeSpan {
  double shortest = std::numeric_limits<double>::infinity(), longest = 0;
};

// The slanted edges' lengths (CGAL's axis-parallel edges take no square root), in doubles.
EdgeSpan slanted_span(const Polygon& p) {
  EdgeSpan span;
  auto ring = [&](const Ring& r) {
    for (std::size_t i = 0; i < r.size(); ++i) {
      const Point a = r[i], b = r[(i + 1) % r.size()];
      if (a.x == b.x || a.y == b.y) continue;
      const double d = std::hypot(b.x - a.x, b.y - a.y);
      span.shortest = std::min(span.shortest, d), span.longest = std::max(span.longest, d);
    }
  };
  ring(p.outer);
  for (const Ring& h : p.holes) ring(h);
  return span;
}

// The power of two k that brings the span into the window when divided by 2^k; none when no
// power does (or a length is not finite).
std::optional<int> offset_scale_log2(const EdgeSpan& span) {
  if (span.longest == 0) return 0;  // no slanted edge
  if (!std::isfinite(span.longest)) return std::nullopt;
  if (span.longest <= std::ldexp(1.0, kLongestEdgeLog2) && span.shortest >= std::ldexp(1.0, kShortestEdgeLog2))
    return 0;  // as it is
  // longest / 2^k < 2^14; a polygon scaled up goes as far as that too: CGAL places its tangent
  // points to an absolute precision (a triangle of edges 3e-9 came out 0.1 % too large)
  const int k = std::ilogb(span.longest) + 1 - kLongestEdgeLog2;
  if (std::abs(k) > 1000) return std::nullopt;  // (2^k and 2^-k are doubles)
  if (std::ldexp(span.longest, -k) > std::ldexp(1.0, kLongestEdgeLog2) ||
      std::ldexp(span.shortest, -k) < std::ldexp(1.0, kShortestEdgeLog2))
    return std::nullopt;
  return k;
}

FT power_of_two(int k) { return FT(std::ldexp(1.0, k)); }  // |k| <= 1000: exact

LPolygon scaled(const LPolygon& p, const FT& s) {
  LPolygon out;
  for (auto v = p.vertices_begin(); v != p.vertices_end(); ++v) out.push_back(Kernel::Point_2(v->x() * s, v->y() * s));
  return out;
}

CoordNT scaled(const CoordNT& v, const FT& s) {
  if (!v.is_extended()) return CoordNT(v.a0() * s);
  return CoordNT(v.a0() * s, v.a1() * s, v.root());
}

TPoint scaled(const TPoint& p, const FT& s) { return TPoint(scaled(p.x(), s), scaled(p.y(), s)); }

// A curve of the scaled plane in the plane itself (every point times s > 0).
XCurve scaled(const XCurve& c, const FT& s) {
  if (c.is_circular()) {
    const Kernel::Circle_2& circle = c.supporting_circle();
    const Kernel::Circle_2 big(Kernel::Point_2(circle.center().x() * s, circle.center().y() * s),
                               circle.squared_radius() * s * s);
    return XCurve(big, scaled(c.source(), s), scaled(c.target(), s), c.orientation());
  }
  const Kernel::Line_2& l = c.supporting_line();
  return XCurve(Kernel::Line_2(l.a(), l.b(), l.c() * s), scaled(c.source(), s), scaled(c.target(), s));
}

CPolygon scaled(const CPolygon& p, const FT& s) {
  CPolygon out;
  for (auto c = p.curves_begin(); c != p.curves_end(); ++c) out.push_back(scaled(*c, s));
  return out;
}

// A strictly convex polygon's offset is its convolution cycle itself (every turn left: the cycle
// is simple), so it is taken as it is, without the union of curve cycles that
// approximated_offset_2 computes: that arrangement met every arc with its ~2r / (edge length)
// neighbours and took 5.9 s for a 10,000-gon of edges 0.6 at r = 1 (58 s for 100,000).
using OffsetBase = CGAL::Approx_offset_base_2<Kernel, std::vector<Kernel::Point_2>>;
class ConvexOffset : OffsetBase {
  using Base = OffsetBase;

 public:
  ConvexOffset() : Base(kDiskOffsetEps) {}
  CPolygon operator()(const LPolygon& p, const FT& r) const {
    std::list<Base::Labeled_curve_2> cycle;
    _offset_polygon(p, CGAL::COUNTERCLOCKWISE, r, 1, std::back_inserter(cycle));
    CPolygon out;
    for (const Base::Labeled_curve_2& c : cycle) out.push_back(XCurve(c));  // (the label dropped)
    return out;
  }
};

// Pieces of this many vertices or more that are strictly convex take ConvexOffset.
constexpr std::size_t kConvexCycleVertices = 64;

bool strictly_convex(const LPolygonWithHoles& pwh) {
  const LPolygon& p = pwh.outer_boundary();
  const std::size_t n = p.size();
  if (pwh.number_of_holes() > 0 || n < kConvexCycleVertices) return false;
  for (std::size_t i = 0; i < n; ++i)
    if (!CGAL::left_turn(p[i], p[(i + 1) % n], p[(i + 2) % n])) return false;
  return true;
}

CPolygonWithHoles offset_of(const LPolygonWithHoles& pwh, const FT& r) {
  if (strictly_convex(pwh)) return CPolygonWithHoles(ConvexOffset()(pwh.outer_boundary(), r));
  return CGAL::approximated_offset_2(pwh, r, kDiskOffsetEps);
}

// approximated_offset_2 of the polygon, computed on it divided by 2^k (see kLongestEdgeLog2).
CPolygonWithHoles offset_in_window(const LPolygonWithHoles& pwh, const FT& r, int k) {
  if (k == 0) return offset_of(pwh, r);
  const FT down = power_of_two(-k), up = power_of_two(k);
  LPolygonWithHoles small(scaled(pwh.outer_boundary(), down));
  for (auto h = pwh.holes_begin(); h != pwh.holes_end(); ++h) small.add_hole(scaled(*h, down));
  const CPolygonWithHoles grown = offset_of(small, r * down);
  std::vector<CPolygon> holes;
  for (auto h = grown.holes_begin(); h != grown.holes_end(); ++h) holes.push_back(scaled(*h, up));
  return CPolygonWithHoles(scaled(grown.outer_boundary(), up), holes.begin(), holes.end());
}

// Beyond the window: the polygon joined with, for each edge, the convex hull of its two ends
// grown by the certified k-gon (disk_polygon: it contains the disk). It contains the true
// C-space of the polygon, reaches at most r (1/cos(pi/k) - 1) beyond it, and its exact vertices
// are sums of doubles (bounded bits).
void push_kgon_grown(const Polygon& p, double r, std::list<CPolygonWithHoles>& out) {
  std::vector<CPolygon> holes;
  for (const Ring& h : p.holes) holes.push_back(segment_ring(h));
  out.emplace_back(segment_ring(p.outer), holes.begin(), holes.end());
  const std::vector<Point> kgon = disk_polygon(r, 0, kFallbackSides);
  auto edges = [&](const Ring& ring) {
    for (std::size_t i = 0; i < ring.size(); ++i) {
      std::vector<Kernel::Point_2> sums, hull;
      for (Point v : {ring[i], ring[(i + 1) % ring.size()]})
        for (Point q : kgon) sums.emplace_back(FT(v.x) + FT(q.x), FT(v.y) + FT(q.y));
      CGAL::convex_hull_2(sums.begin(), sums.end(), std::back_inserter(hull));
      CPolygon piece;
      for (std::size_t j = 0; j < hull.size(); ++j) piece.push_back(XCurve(hull[j], hull[(j + 1) % hull.size()]));
      out.emplace_back(piece);
    }
  };
  edges(p.outer);
  for (const Ring& h : p.holes) edges(h);
}

std::string kgon_warning(std::size_t obstacle, const EdgeSpan& span) {
  std::ostringstream w;
  w.precision(3);
  w << "obstacle " << obstacle << ": its slanted edges are " << span.shortest << " to " << span.longest
    << " long, more than 2^" << (kLongestEdgeLog2 - kShortestEdgeLog2)
    << " apart, beyond the reach of the curve offset (no scale brings both into CGAL's window): drawn grown by the "
    << kFallbackSides << "-gon that contains the disk (up to " << kFallbackReachPercent
    << " % of r farther out), not by the disk";
  return w.str();
}

std::list<CPolygonWithHoles> grown_obstacles(const std::vector<Obstacle>& obstacles, double r,
                                             const std::vector<bool>& drawn_directly, std::vector<std::string>& warnings) {
  const FT fr(r);
  std::list<CPolygonWithHoles> grown;
  for (std::size_t i = 0; i < obstacles.size(); ++i) {
    if (drawn_directly[i]) continue;
    const Obstacle& o = obstacles[i];
    if (o.kind == Obstacle::Kind::circle) {
      grown.emplace_back(circle_ring(o.circle.center, FT(o.circle.radius) + fr));
      continue;
    }
    bool warned = false;
    for (const Polygon& p : o.polygons) {
      if (r == 0) {
        std::vector<CPolygon> holes;
        for (const Ring& h : p.holes) holes.push_back(segment_ring(h));
        grown.emplace_back(segment_ring(p.outer), holes.begin(), holes.end());
        continue;
      }
      LPolygonWithHoles pwh(linear_ring(p.outer));
      for (const Ring& h : p.holes) pwh.add_hole(linear_ring(h));
      Polygon clean{without_collinear(p.outer), {}};
      for (const Ring& h : p.holes) clean.holes.push_back(without_collinear(h));
      const EdgeSpan span = slanted_span(clean);
      if (const std::optional<int> k = offset_scale_log2(span)) {
        grown.push_back(offset_in_window(pwh, fr, *k));
        continue;
      }
      push_kgon_grown(clean, r, grown);
      if (!warned) warnings.push_back(kgon_warning(i, span)), warned = true;
    }
  }
  return grown;
}

// ---- rounding -------------------------------------------------------------------------------

// A one-root number a0 + a1 sqrt(root) rounded to a neighbouring double, from its EXACT value:
// Epeck's to_double of a lazy number returns the midpoint of its interval once that is narrower
// than 1e-5 relative, which left vertices 5.6e-9 inside the C-space on the Iron Harvest map.
// A rational: the exact quotient rounded. Otherwise a tight interval from the exact parts, then
// exact bisection (the interval of a cancelling sum can be wide relative to its value).
double round_coordinate(const CoordNT& v) {
  const auto a0 = CGAL::exact(v.a0());
  if (!v.is_extended()) return CGAL::to_double(a0);
  const CGAL::Interval_nt<> iv = CGAL::Interval_nt<>(CGAL::to_interval(a0)) +
                                 CGAL::Interval_nt<>(CGAL::to_interval(CGAL::exact(v.a1()))) *
                                     CGAL::sqrt(CGAL::Interval_nt<>(CGAL::to_interval(CGAL::exact(v.root()))));
  double lo = iv.inf(), hi = iv.sup();
  auto cmp = [&](double d) { return CGAL::compare(v, CoordNT(FT(d))); };
  if (cmp(lo) == CGAL::SMALLER || cmp(hi) == CGAL::LARGER)  // not expected
    throw std::logic_error("disk C-space: a coordinate outside its interval");
  for (int i = 0; i < 200 && std::nextafter(lo, hi) < hi; ++i) {
    double mid = lo / 2 + hi / 2;
    if (!(lo < mid && mid < hi)) mid = std::nextafter(lo, hi);
    const CGAL::Comparison_result c = cmp(mid);
    if (c == CGAL::EQUAL) return mid;
    (c == CGAL::SMALLER ? hi : lo) = mid;
  }
  if (lo == hi) return lo;
  // lo < v < hi: the nearer one
  return CGAL::compare(v, CoordNT(FT(lo) / FT(2) + FT(hi) / FT(2))) == CGAL::LARGER ? hi : lo;
}

Point rounded(const TPoint& p) { return {round_coordinate(p.x()), round_coordinate(p.y())}; }

// ---- boundary conversion --------------------------------------------------------------------

// One boundary curve in traversal order.
struct Piece {
  bool circular = false;
  TPoint s, t;
  Kernel::Circle_2 circle;  // circular: supporting circle
  CGAL::Orientation orientation = CGAL::COLLINEAR;
  Kernel::Line_2 line;  // linear: supporting line
};

Piece piece_of(const XCurve& c, bool reversed) {
  Piece p;
  p.circular = c.is_circular();
  p.s = reversed ? c.target() : c.source();
  p.t = reversed ? c.source() : c.target();
  if (p.circular) {
    p.circle = c.supporting_circle();
    p.orientation = c.orientation();
    if (reversed) p.orientation = p.orientation == CGAL::COUNTERCLOCKWISE ? CGAL::CLOCKWISE : CGAL::COUNTERCLOCKWISE;
  } else {
    p.line = c.supporting_line();
  }
  return p;
}

// The curves of a ring, each directed so that it starts where the previous one ends.
std::vector<Piece> chained(const CPolygon& ring) {
  std::vector<XCurve> curves(ring.curves_begin(), ring.curves_end());
  std::vector<Piece> pieces;
  const std::size_t n = curves.size();
  if (n == 0) return pieces;
  if (n == 1) throw std::logic_error("disk C-space: a boundary of one curve");
  // the first curve's direction: its end must touch the second curve
  const bool first_reversed = !(curves[0].target() == curves[1].source() || curves[0].target() == curves[1].target());
  pieces.push_back(piece_of(curves[0], first_reversed));
  for (std::size_t i = 1; i < n; ++i) {
    const TPoint& end = pieces.back().t;
    if (curves[i].source() == end) pieces.push_back(piece_of(curves[i], false));
    else if (curves[i].target() == end) pieces.push_back(piece_of(curves[i], true));
    else throw std::logic_error("disk C-space: boundary curves do not chain");
  }
  if (!(pieces.back().t == pieces.front().s)) throw std::logic_error("disk C-space: boundary does not close");
  return pieces;
}

// Does b continue a on the same circle (same sense) or the same line?
bool continues(const Piece& a, const Piece& b) {
  if (a.circular != b.circular) return false;
  if (a.circular)
    return a.orientation == b.orientation && a.circle.center() == b.circle.center() &&
           a.circle.squared_radius() == b.circle.squared_radius();
  return a.line == b.line || a.line == b.line.opposite();
}

double angle_of(Point c, Point p) { return std::atan2(p.y - c.y, p.x - c.x); }

// The signed angle of one x-monotone arc (|angle| <= pi), from its rounded end points.
double piece_sweep(Point c, Point s, Point t, CGAL::Orientation o) {
  double a = angle_of(c, t) - angle_of(c, s);
  while (a > kPi) a -= 2 * kPi;
  while (a <= -kPi) a += 2 * kPi;
  if (o == CGAL::COUNTERCLOCKWISE) {
    if (a < 0) a = a < -kPi / 2 ? a + 2 * kPi : -a;  // a half circle rounded past -pi, or a sliver
  } else if (a > 0) {
    a = a > kPi / 2 ? a - 2 * kPi : -a;
  }
  return a;
}

bool collinear(Point a, Point b, Point c) {
  return (b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x) == 0;
}

// Appends p unless it repeats the last vertex.
void push(CurvedPath& path, Point p, bool middle = false) {
  if (!middle && !path.empty() && path.back().p == p) return;
  path.push_back({p, middle});
}

// A point where an arc may be split: the exact end of one of its pieces, rounded, and the
// signed angle from the arc's start to it.
struct Joint {
  double turned = 0;
  Point p;
};

// One arc (start already in the path): middle and end, or two halves when it turns more than
// 180 degrees, split at the piece joint nearest its middle when both halves then turn at most
// 180 degrees (an exact point: a whole circle splits at its leftmost or rightmost point), else at
// the computed middle. An arc too small to keep three distinct, non-collinear doubles becomes a
// segment.
void push_arc(CurvedPath& path, Point c, double rho, double sweep, Point end, const std::vector<Joint>& joints) {
  const Point start = path.back().p;
  const double a0 = angle_of(c, start);
  auto at = [&](double turned) { return Point{c.x + rho * std::cos(a0 + turned), c.y + rho * std::sin(a0 + turned)}; };
  auto one = [&](Point from, Point mid, Point to) {
    if (mid == from || mid == to || from == to || collinear(from, mid, to)) return push(path, to);
    push(path, mid, true);
    push(path, to);
  };
  if (std::abs(sweep) <= kPi) return one(start, at(sweep / 2), end);
  Joint split{sweep / 2, at(sweep / 2)};
  double best = kPi;
  for (const Joint& j : joints) {
    const double off = std::abs(j.turned - sweep / 2);
    if (std::abs(j.turned) <= kPi && std::abs(sweep - j.turned) <= kPi && off < best) best = off, split = j;
  }
  one(start, at(split.turned / 2), split.p);
  one(path.back().p, at((split.turned + sweep) / 2), end);
}

CurvedPath convert_ring(const CPolygon& ring) {
  const std::vector<Piece> pieces = chained(ring);
  CurvedPath path;
  const std::size_t n = pieces.size();
  if (n == 0) return path;
  std::size_t start = n;  // the first piece that does not continue its predecessor
  for (std::size_t i = 0; i < n && start == n; ++i)
    if (!continues(pieces[(i + n - 1) % n], pieces[i])) start = i;
  const bool whole_circle = start == n;  // every piece on one circle
  if (whole_circle) start = 0;
  const Point first = rounded(pieces[start].s);
  push(path, first);
  std::size_t i = 0;
  while (i < n) {
    const Piece& head = pieces[(start + i) % n];
    std::size_t j = i + 1;  // the run [i, j)
    while (j < n && continues(pieces[(start + j - 1) % n], pieces[(start + j) % n])) ++j;
    const Point end = j == n ? first : rounded(pieces[(start + j - 1) % n].t);
    if (!head.circular) {
      push(path, end);
    } else {
      // from the exact values (see round_coordinate): the centre is a vertex or a circle's
      // centre (doubles), the squared radius r^2 or (R + r)^2
      const Point c{CGAL::to_double(CGAL::exact(head.circle.center().x())),
                    CGAL::to_double(CGAL::exact(head.circle.center().y()))};
      const double rho = std::sqrt(CGAL::to_double(CGAL::exact(head.circle.squared_radius())));
      double sweep = 0;
      std::vector<Joint> joints;
      for (std::size_t k = i; k < j; ++k) {
        const Piece& p = pieces[(start + k) % n];
        const Point t = rounded(p.t);
        sweep += piece_sweep(c, rounded(p.s), t, p.orientation);
        if (k + 1 < j) joints.push_back({sweep, t});
      }
      if (whole_circle) sweep = head.orientation == CGAL::COUNTERCLOCKWISE ? 2 * kPi : -2 * kPi;
      push_arc(path, c, rho, sweep, end, joints);
    }
    i = j;
  }
  if (path.size() == 1 || path.back().p != first) push(path, first);  // closed ring
  if (path.size() < 3) path.clear();  // collapsed below double resolution
  return path;
}

// ---- a large convex polygon alone -----------------------------------------------------------

// A polygon of many vertices that is strictly convex (counter-clockwise, no holes), alone: its
// grown box meets no other obstacle's. Its grown shape is then a component of the union by
// itself, and that shape is its offset: drawn directly, not through CGAL, whose exact offset
// evaluates every tangent point in rationals (0.3 ms a vertex: over 150 s for a polygon of a
// million vertices, whose planner C-space takes 0.8 s). `reach`: every obstacle's box grown past
// r (reach_boxes).
bool large_convex_alone(const std::vector<Obstacle>& obstacles, const std::vector<Box>& reach, std::size_t i) {
  const Obstacle& o = obstacles[i];
  if (o.kind == Obstacle::Kind::circle || o.polygons.size() != 1 || !o.polygons[0].holes.empty()) return false;
  const Ring& v = o.polygons[0].outer;
  const std::size_t n = v.size();
  if (n < kConvexCycleVertices) return false;
  for (std::size_t k = 0; k < n; ++k)
    if (orientation(v[k], v[(k + 1) % n], v[(k + 2) % n]) <= 0) return false;
  for (std::size_t j = 0; j < obstacles.size(); ++j)
    if (j != i && boxes_meet(reach[i], reach[j])) return false;
  return true;
}

// Each obstacle's box grown by r and a margin past rounding: boxes apart, grown shapes apart.
std::vector<Box> reach_boxes(const std::vector<Obstacle>& obstacles, double r) {
  std::vector<Box> out;
  for (const Obstacle& o : obstacles) {
    Box b{INFINITY, INFINITY, -INFINITY, -INFINITY};
    extend(b, o);
    const double e = widened(r) + 0x1p-40 * std::max({std::abs(b.xmin), std::abs(b.xmax), std::abs(b.ymin), std::abs(b.ymax)});
    out.push_back({b.xmin - e, b.ymin - e, b.xmax + e, b.ymax + e});
  }
  return out;
}

// The offset by r of a strictly convex counter-clockwise ring: at each vertex the arc of radius
// r from the previous edge's outward normal to the next one's (start, middle, end), the offset
// edges between. Coordinates rounded once or twice (CGAL's pieces are rounded to the nearest
// double from exact values). An arc too small for three distinct, non-collinear doubles becomes
// a segment, as in convert_ring.
CurvePolygon convex_offset(const Ring& v, double r) {
  const std::size_t n = v.size();
  std::vector<Point> normal(n);
  for (std::size_t k = 0; k < n; ++k) {
    const Point a = v[k], b = v[(k + 1) % n];
    const double len = std::hypot(b.x - a.x, b.y - a.y);
    normal[k] = {(b.y - a.y) / len, (a.x - b.x) / len};
  }
  CurvePolygon out;
  CurvedPath& path = out.outer;
  for (std::size_t k = 0; k < n; ++k) {
    const Point c = v[k], in = normal[(k + n - 1) % n], on = normal[k];
    const double mx = in.x + on.x, my = in.y + on.y, m = std::hypot(mx, my);
    const Point from{c.x + r * in.x, c.y + r * in.y}, to{c.x + r * on.x, c.y + r * on.y};
    const Point mid{c.x + r * mx / m, c.y + r * my / m};
    push(path, from);
    if (mid != from && mid != to && from != to && !collinear(from, mid, to)) push(path, mid, true);
    push(path, to);
  }
  push(path, path.front().p);  // closed ring
  return out;
}

}  // namespace

DiskCSpaceUnion disk_cspace_union(const std::vector<Obstacle>& obstacles, double robot_radius) {
  if (!(robot_radius >= 0) || !std::isfinite(robot_radius))
    throw std::invalid_argument("robot radius must be finite and >= 0");
  DiskCSpaceUnion result;
  std::vector<bool> drawn_directly(obstacles.size(), false);
  if (robot_radius > 0) {
    const std::vector<Box> reach = reach_boxes(obstacles, robot_radius);
    for (std::size_t i = 0; i < obstacles.size(); ++i) drawn_directly[i] = large_convex_alone(obstacles, reach, i);
  }
  std::list<CPolygonWithHoles> grown = grown_obstacles(obstacles, robot_radius, drawn_directly, result.warnings);
  CSet set;
  set.join(grown.begin(), grown.end());
  // A cheap guard against a construction that lost an obstacle (as the collinear vertices
  // above once did): a vertex of every polygon must lie in the union.
  for (std::size_t i = 0; i < obstacles.size(); ++i) {
    if (drawn_directly[i]) continue;
    const Obstacle& o = obstacles[i];
    const Point v = o.kind == Obstacle::Kind::circle ? o.circle.center : o.polygons.front().outer.front();
    if (set.oriented_side(TPoint(CoordNT(FT(v.x)), CoordNT(FT(v.y)))) == CGAL::ON_NEGATIVE_SIDE)
      throw std::logic_error("disk C-space: an obstacle is missing from the union (CGAL offset failure)");
  }
  std::list<CPolygonWithHoles> parts;
  set.polygons_with_holes(std::back_inserter(parts));
  std::vector<CurvePolygon>& out = result.polygons;
  for (const CPolygonWithHoles& pwh : parts) {
    CurvePolygon p;
    p.outer = convert_ring(pwh.outer_boundary());
    if (p.outer.empty()) continue;
    for (auto h = pwh.holes_begin(); h != pwh.holes_end(); ++h) {
      CurvedPath hole = convert_ring(*h);
      if (!hole.empty()) p.holes.push_back(std::move(hole));
    }
    out.push_back(std::move(p));
  }
  for (std::size_t i = 0; i < obstacles.size(); ++i)
    if (drawn_directly[i]) out.push_back(convex_offset(obstacles[i].polygons[0].outer, robot_radius));
  return result;
}

}  // namespace psoplan::detail
