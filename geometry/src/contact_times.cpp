// Each feature of the obstacle (a circle's centre, a polygon's vertex, an edge's line while the
// robot's projection falls on the edge) gives a squared distance alpha t^2 + beta t + gamma, in
// rationals; below the bound it is an open interval between the roots a ± sqrt(d),
// a = -beta / (2 alpha), d = (beta^2 - 4 alpha gamma) / (4 alpha^2). Its ends are clipped to the
// piece (and an edge's to its projection interval) by exact comparisons of a ± sqrt(d) with
// rationals; the violation's infimum is the least left end (the piece's start when the robot
// starts inside the polygon), its supremum the greatest right end, all compared exactly.
#include "contact_times.h"

#include "arc.h"

#include <CGAL/Polygon_2_algorithms.h>

#include <optional>
#include <utility>
#include <vector>

namespace psoplan {
namespace {
using namespace rational;

// A time a ± sqrt(d) (or a rational) is the judge's arc::Surd with b = ±1 (b = 0): compared
// exactly, among themselves and with rationals, by arc::compare.
using Time = arc::Surd;

Time root(const Q& a, const Q& d, int side) { return Time(a, Q(side), d); }

// "p/q", or "p/q - sqrt(p/q)" / "p/q + sqrt(p/q)"
std::string text(const Time& t) {
  if (t.rational()) return fraction(t.a);
  return fraction(t.a) + (CGAL::sign(t.b) < 0 ? " - " : " + ") + "sqrt(" + fraction(t.d) + ")";
}

int compare(const Time& x, const Q& c) { return arc::compare(x, Time(c)); }
bool less(const Time& x, const Time& y) { return arc::compare(x, y) < 0; }

struct Interval {
  Time lo, hi;
};

// {t in [from, to] : alpha t^2 + beta t + gamma < 0}, an open interval clipped to [from, to].
std::optional<Interval> below_zero(const Q& alpha, const Q& beta, const Q& gamma, const Q& from, const Q& to) {
  if (alpha == 0) {  // no relative motion along the feature: all or nothing (beta is 0 too)
    if (gamma + beta * from < 0 || gamma + beta * to < 0) return Interval{Time(from), Time(to)};
    return std::nullopt;
  }
  const Q disc = beta * beta - 4 * alpha * gamma;
  if (disc <= 0) return std::nullopt;  // touching at one instant at most: not closer than r
  const Q a = -beta / (2 * alpha), d = disc / (4 * alpha * alpha);
  Time lo = root(a, d, -1), hi = root(a, d, +1);
  if (compare(hi, from) <= 0 || compare(lo, to) >= 0) return std::nullopt;
  if (compare(lo, from) < 0) lo = Time(from);
  if (compare(hi, to) > 0) hi = Time(to);
  return Interval{lo, hi};
}

struct Motion2 {
  QVector A, B;  // q(t) = A + B t
};

void take(std::optional<Interval>& hull, const std::optional<Interval>& i) {
  if (!i) return;
  if (!hull) return void(hull = i);
  if (less(i->lo, hull->lo)) hull->lo = i->lo;
  if (less(hull->hi, i->hi)) hull->hi = i->hi;
}

// |q(t) - c|^2 < reach2
std::optional<Interval> near_point(const Motion2& m, const QPoint& c, const Q& reach2, const Q& t0, const Q& t1) {
  const QVector A = m.A - (c - CGAL::ORIGIN);
  return below_zero(m.B * m.B, 2 * (A * m.B), A * A - reach2, t0, t1);
}

// distance to the line of edge u -> w below r while the projection falls on the edge
std::optional<Interval> near_edge(const Motion2& m, const QPoint& u, const QPoint& w, const Q& r2, const Q& t0,
                                  const Q& t1) {
  const QVector e = w - u, A = m.A - (u - CGAL::ORIGIN);
  const Q l0 = e.x() * A.y() - e.y() * A.x(), l1 = e.x() * m.B.y() - e.y() * m.B.x();  // cross(e, q - u)
  const Q p0 = e * A, p1 = e * m.B, ee = e * e;  // dot(e, q - u) in [0, |e|^2]
  Q from = t0, to = t1;
  if (p1 == 0) {
    if (p0 < 0 || p0 > ee) return std::nullopt;
  } else {
    Q ta = -p0 / p1, tb = (ee - p0) / p1;
    if (ta > tb) std::swap(ta, tb);
    from = CGAL::max(from, ta), to = CGAL::min(to, tb);
    if (from >= to) return std::nullopt;
  }
  return below_zero(l1 * l1, 2 * l0 * l1, l0 * l0 - r2 * ee, from, to);
}

}  // namespace

bool inside_shape(const Obstacle& o, const QPoint& p) {
  for (const Polygon& poly : o.polygons) {
    auto in_ring = [&](const Ring& ring) {
      std::vector<QPoint> q;
      for (Point v : ring) q.push_back(qpoint(v));
      return CGAL::bounded_side_2(q.begin(), q.end(), p, K()) == CGAL::ON_BOUNDED_SIDE;
    };
    if (!in_ring(poly.outer)) continue;
    bool hole = false;
    for (const Ring& h : poly.holes) hole = hole || in_ring(h);
    if (!hole) return true;
  }
  return false;
}

std::pair<std::string, std::string> exact_contact_times(const Obstacle& shape, double r, const QPoint& q0,
                                                        const QPoint& q1, const Q& t0, const Q& t1) {
  Motion2 m;
  m.B = t1 > t0 ? (q1 - q0) / (t1 - t0) : QVector(0, 0);
  m.A = (q0 - CGAL::ORIGIN) - m.B * t0;
  std::optional<Interval> hull;
  const Q rr = Q(r);
  if (shape.kind == Obstacle::Kind::circle) {
    const Q reach = Q(shape.circle.radius) + rr;
    take(hull, near_point(m, qpoint(shape.circle.center), reach * reach, t0, t1));
  }
  auto ring_features = [&](const Ring& ring) {
    for (std::size_t i = 0; i < ring.size(); ++i) {
      const QPoint u = qpoint(ring[i]), w = qpoint(ring[(i + 1) % ring.size()]);
      take(hull, near_point(m, u, rr * rr, t0, t1));
      take(hull, near_edge(m, u, w, rr * rr, t0, t1));
    }
  };
  for (const Polygon& poly : shape.polygons) {
    ring_features(poly.outer);
    for (const Ring& h : poly.holes) ring_features(h);
  }
  const bool in_at_start = inside_shape(shape, q0), in_at_end = inside_shape(shape, q1);
  if (!hull && !in_at_start) return {"", ""};
  std::string from = in_at_start || !hull ? fraction(t0) : text(hull->lo);
  std::string to = in_at_end || !hull ? fraction(t1) : text(hull->hi);
  return {from, to};
}

}  // namespace psoplan
