#include "arc.h"

#include <CGAL/Interval_nt.h>
#include <CGAL/squared_distance_2.h>
#include <gmp.h>

#include <cmath>
#include <limits>
#include <sstream>

#include "psoplan/geometry/predicates.h"

namespace psoplan::arc {
namespace {
using I = CGAL::Interval_nt<>;
using QSegment = K::Segment_2;

Q cross(const QVector& u, const QVector& v) { return u.x() * v.y() - u.y() * v.x(); }

bool finite(const I& v) { return std::isfinite(v.inf()) && std::isfinite(v.sup()); }

// a + b*sqrt(d) to 512 bits: the report's values, cancellation included, stay accurate.
void evaluate(const Surd& s, mpf_t out) {
  mpf_init2(out, 512);
  mpf_set_q(out, s.a.mpq());
  if (s.rational()) return;
  mpf_t root, b;
  mpf_init2(root, 512);
  mpf_init2(b, 512);
  mpf_set_q(root, s.d.mpq());
  mpf_sqrt(root, root);
  mpf_set_q(b, s.b.mpq());
  mpf_mul(root, root, b);
  mpf_add(out, out, root);
  mpf_clear(root);
  mpf_clear(b);
}

// (sqrt(d2) - sqrt(q))^2, the squared distance from a point at squared distance d2 from the
// centre to the nearest point of the circle.
Surd radial_gap(const Q& d2, const Q& q) { return Surd(d2 + q, Q(-2), d2 * q); }

}  // namespace

std::pair<double, double> Surd::interval() const {
  const double inf = std::numeric_limits<double>::infinity();
  const I ia = CGAL::to_interval(a), ib = CGAL::to_interval(b), id = CGAL::to_interval(d);
  // Checked before any arithmetic: an infinite bound could turn into NaN (inf - inf).
  if (!finite(ia) || !finite(ib) || !finite(id)) return {-inf, inf};
  I v = ia;
  if (!rational()) v += ib * CGAL::sqrt(id);
  if (!finite(v)) return {-inf, inf};
  return {v.inf(), v.sup()};
}

int Surd::sign() const {
  const auto [lo, hi] = interval();
  if (lo > 0) return 1;
  if (hi < 0) return -1;
  const int sa = CGAL::sign(a), sb = rational() ? 0 : CGAL::sign(b);
  if (sb == 0) return sa;
  if (sa == 0 || sa == sb) return sb;
  // opposite signs: the larger of |a| and |b| sqrt(d) wins
  const CGAL::Comparison_result c = CGAL::compare(a * a, b * b * d);
  return c == CGAL::LARGER ? sa : c == CGAL::SMALLER ? sb : 0;
}

double Surd::to_double() const {
  mpf_t v;
  evaluate(*this, v);
  const double out = mpf_get_d(v);
  mpf_clear(v);
  return out;
}

std::string Surd::decimal() const {
  mpf_t v;
  evaluate(*this, v);
  char buf[128];
  gmp_snprintf(buf, sizeof buf, "%.25Fg", v);
  mpf_clear(v);
  return buf;
}

namespace {
// sqrt(d) when d is the square of a rational.
std::optional<Q> rational_root(const Q& d) {
  mpq_srcptr q = d.mpq();
  if (!mpz_perfect_square_p(mpq_numref(q)) || !mpz_perfect_square_p(mpq_denref(q))) return std::nullopt;
  mpq_t root;
  mpq_init(root);
  mpz_sqrt(mpq_numref(root), mpq_numref(q));
  mpz_sqrt(mpq_denref(root), mpq_denref(q));
  Q out(root);
  mpq_clear(root);
  return out;
}
}  // namespace

std::string Surd::exact() const {
  if (rational()) return fraction(a);
  if (std::optional<Q> root = rational_root(d)) return fraction(a + b * *root);
  const bool minus = CGAL::sign(b) < 0;
  return fraction(a) + (minus ? " - " : " + ") + fraction(minus ? Q(-b) : b) + "*sqrt(" + fraction(d) + ")";
}

int compare(const Surd& x, const Surd& y) {
  const auto [xlo, xhi] = x.interval();
  const auto [ylo, yhi] = y.interval();
  if (xhi < ylo) return -1;
  if (xlo > yhi) return 1;
  if (y.rational()) return Surd(x.a - y.a, x.b, x.d).sign();
  if (x.rational()) return Surd(x.a - y.a, -y.b, y.d).sign();
  if (x.d == y.d) return Surd(x.a - y.a, x.b - y.b, x.d).sign();
  // x - y = u - v with u = (x.a - y.a) + x.b sqrt(x.d) and v = y.b sqrt(y.d)
  const Surd u(x.a - y.a, x.b, x.d);
  const int su = u.sign(), sv = CGAL::sign(y.b);
  if (su == 0) return -sv;
  if (su != sv) return su;
  // same signs: compare u^2 = (ua^2 + ub^2 d) + 2 ua ub sqrt(d) with v^2 (rational)
  const Surd gap(u.a * u.a + u.b * u.b * u.d - y.b * y.b * y.d, Q(2) * u.a * u.b, u.d);
  return su > 0 ? gap.sign() : -gap.sign();
}

std::optional<Arc> make_arc(Point p, Point m, Point q, std::string& fault) {
  if (p == m || m == q) {
    fault = "the arc repeats a point";
    return std::nullopt;
  }
  if (p == q) {
    fault = "the arc ends where it starts (a full circle: split it into two arcs)";
    return std::nullopt;
  }
  const int turn = orientation(p, m, q);
  if (turn == 0) {
    fault = "the arc's three points are collinear";
    return std::nullopt;
  }
  Arc arc;
  // counter-clockwise from start to end: the points of the arc do not depend on the direction
  arc.start = turn > 0 ? p : q;
  arc.end = turn > 0 ? q : p;
  arc.c = CGAL::circumcenter(qpoint(p), qpoint(m), qpoint(q));
  arc.a = qpoint(arc.start) - arc.c;
  arc.b = qpoint(arc.end) - arc.c;
  arc.q = arc.a.squared_length();
  arc.turn = CGAL::sign(cross(arc.a, arc.b));
  return arc;
}

// Counter-clockwise from a to b: less than half a turn, u must be left of a and right of b;
// more, it must not be right of a and left of b at once; exactly half, left of a (or on it).
bool in_span(const Arc& arc, int sa, int sb) {
  if (arc.turn > 0) return sa >= 0 && sb >= 0;
  if (arc.turn < 0) return sa >= 0 || sb >= 0;
  return sa >= 0;
}

bool in_span(const Arc& arc, const QVector& u) {
  return in_span(arc, CGAL::sign(cross(arc.a, u)), CGAL::sign(cross(u, arc.b)));
}

// The nearest point of the whole circle is on the arc when p's direction is in its span;
// otherwise the nearest point of the arc is one of its ends.
Surd point_squared_distance(const Arc& arc, const QPoint& p) {
  const QVector u = p - arc.c;
  const Q d2 = u.squared_length();
  if (CGAL::sign(d2) == 0) return Surd(arc.q);
  if (in_span(arc, u)) return radial_gap(d2, arc.q);
  return Surd(std::min(CGAL::squared_distance(p, qpoint(arc.start)), CGAL::squared_distance(p, qpoint(arc.end))));
}

// The line through c and d meets the circle at c + t (d - c), t the roots of a quadratic:
// t = (-(w.e) +- sqrt(disc)) / |e|^2. A root counts when it is in [0, 1] and its point is in
// the arc's span; all of that is signs of numbers in sqrt(disc).
bool meets_segment(const Arc& arc, Point c, Point d) {
  const QVector w = qpoint(c) - arc.c, e = qpoint(d) - qpoint(c);
  const Q we = w * e, len2 = e.squared_length();
  const Q disc = we * we - len2 * (w.squared_length() - arc.q);
  if (CGAL::sign(disc) < 0) return false;
  for (int root : {1, -1}) {
    const Surd t(-we / len2, Q(root) / len2, disc);
    if (t.sign() < 0 || Surd(Q(1) - t.a, -t.b, disc).sign() < 0) continue;
    const Surd vx(w.x() + t.a * e.x(), t.b * e.x(), disc), vy(w.y() + t.a * e.y(), t.b * e.y(), disc);
    const Surd sa(arc.a.x() * vy.a - arc.a.y() * vx.a, arc.a.x() * vy.b - arc.a.y() * vx.b, disc);
    const Surd sb(vx.a * arc.b.y() - vy.a * arc.b.x(), vx.b * arc.b.y() - vy.b * arc.b.x(), disc);
    if (in_span(arc, sa.sign(), sb.sign())) return true;
  }
  return false;
}

// Where the arc and the segment do not meet, the minimum is at an end of one of them vs the
// other, or where the segment's normal through the centre meets both: at the foot f of the
// centre on the segment (when f is on it and in the arc's span), |f - c| - sqrt(q) away.
Surd segment_squared_distance(const Arc& arc, Point c, Point d) {
  if (c == d) return point_squared_distance(arc, qpoint(c));
  if (meets_segment(arc, c, d)) return Surd(Q(0));
  const QSegment cd(qpoint(c), qpoint(d));
  Surd best = min(point_squared_distance(arc, cd.source()), point_squared_distance(arc, cd.target()));
  best = min(best, Surd(std::min(CGAL::squared_distance(qpoint(arc.start), cd),
                                 CGAL::squared_distance(qpoint(arc.end), cd))));
  const QVector w = cd.source() - arc.c, e = cd.target() - cd.source();
  const Q t = -(w * e) / e.squared_length();
  if (CGAL::sign(t) < 0 || t > 1) return best;
  const QVector f = w + e * t;
  const Q h2 = f.squared_length();
  if (CGAL::sign(h2) > 0 && in_span(arc, f)) best = min(best, radial_gap(h2, arc.q));
  return best;
}

// Measured on the smaller angle between a and b, which the exact turn then places.
double length(const Arc& arc) {
  const double ax = CGAL::to_double(arc.a.x()), ay = CGAL::to_double(arc.a.y());
  const double bx = CGAL::to_double(arc.b.x()), by = CGAL::to_double(arc.b.y());
  double theta = std::atan2(std::abs(ax * by - ay * bx), ax * bx + ay * by);
  if (arc.turn < 0) theta = 2 * M_PI - theta;
  if (arc.turn == 0) theta = M_PI;
  return std::sqrt(CGAL::to_double(arc.q)) * theta;
}

Box outer_box(const Arc& arc) {
  Box box = bounding_box({arc.start, arc.end});
  const I cx = CGAL::to_interval(arc.c.x()), cy = CGAL::to_interval(arc.c.y());
  const I radius = CGAL::sqrt(I(CGAL::to_interval(arc.q)));
  if (in_span(arc, QVector(-1, 0))) box.xmin = std::min(box.xmin, (cx - radius).inf());
  if (in_span(arc, QVector(1, 0))) box.xmax = std::max(box.xmax, (cx + radius).sup());
  if (in_span(arc, QVector(0, -1))) box.ymin = std::min(box.ymin, (cy - radius).inf());
  if (in_span(arc, QVector(0, 1))) box.ymax = std::max(box.ymax, (cy + radius).sup());
  return box;
}

// The extreme point along -x is c - (sqrt(q), 0): it is r short of xmin by xmin + r - c.x + sqrt(q).
std::optional<Surd> bounds_shortfall(const Arc& arc, const Box& box, double r) {
  const Q one(1), qr(r);
  const Surd sides[4] = {Surd(Q(box.xmin) + qr - arc.c.x(), one, arc.q), Surd(arc.c.x() + qr - Q(box.xmax), one, arc.q),
                         Surd(Q(box.ymin) + qr - arc.c.y(), one, arc.q), Surd(arc.c.y() + qr - Q(box.ymax), one, arc.q)};
  const QVector directions[4] = {QVector(-1, 0), QVector(1, 0), QVector(0, -1), QVector(0, 1)};
  for (int i = 0; i < 4; ++i)
    if (in_span(arc, directions[i]) && sides[i].sign() > 0) return sides[i];
  return std::nullopt;
}

}  // namespace psoplan::arc
