#pragma once
// Exact geometry of circular arcs for the judge (validate_curve). An arc through three double
// points has a rational centre and a rational squared radius q, so its distances to points and
// segments are numbers a + b*sqrt(d) with rational a, b, d: their signs are decided exactly.
// Internal (CGAL types): not installed.
#include <optional>
#include <string>

#include "psoplan/geometry/primitives.h"
#include "rational.h"

namespace psoplan::arc {

using namespace rational;  // Q, K, QPoint, QVector, qpoint

// a + b*sqrt(d), d >= 0. A double interval filter decides the sign first; when it cannot, the
// sign follows from comparing a^2 with b^2 d in rationals.
struct Surd {
  Q a, b, d;
  Surd() = default;
  explicit Surd(const Q& rational) : a(rational) {}
  Surd(const Q& a_, const Q& b_, const Q& d_) : a(a_), b(b_), d(d_) {}

  int sign() const;
  bool rational() const { return CGAL::sign(b) == 0 || CGAL::sign(d) == 0; }
  // Certified double bounds (infinite when the filter's doubles would overflow).
  std::pair<double, double> interval() const;
  double to_double() const;
  std::string decimal() const;  // 25 significant digits (for reports)
  std::string exact() const;    // "p/q", or "p/q + p/q*sqrt(p/q)"
};

// Sign of x - y, exactly; x and y may have different roots.
int compare(const Surd& x, const Surd& y);
inline const Surd& min(const Surd& x, const Surd& y) { return compare(y, x) < 0 ? y : x; }

// The arc from `start` counter-clockwise to `end` on the circle (centre c, squared radius q).
// A clockwise arc is stored reversed: the set of points is what matters to the judge.
struct Arc {
  Point start, end;
  QPoint c;
  Q q;
  QVector a, b;  // start - c, end - c
  int turn = 0;  // sign of cross(a, b): > 0 the arc is less than half the circle, < 0 more, 0 half
};

// The arc from p through m to q, or the reason there is none (a repeated point, or collinear).
std::optional<Arc> make_arc(Point p, Point m, Point q, std::string& fault);

// Does the ray from the centre along u (u != 0) meet the arc? sa, sb: the signs of cross(a, u)
// and cross(u, b), so that u may be rational or not.
bool in_span(const Arc& arc, int sa, int sb);
bool in_span(const Arc& arc, const QVector& u);

// Exact squared distances from the arc.
Surd point_squared_distance(const Arc& arc, const QPoint& p);
Surd segment_squared_distance(const Arc& arc, Point c, Point d);  // c == d: a point
// Do the arc and the closed segment cd share a point?
bool meets_segment(const Arc& arc, Point c, Point d);

// The arc's length and a certified box around it (doubles; the box is outward-rounded).
double length(const Arc& arc);
Box outer_box(const Arc& arc);

// How far the disk of radius r around the arc leaves the box, per side, as exact values:
// positive is a shortfall. Only the arc's extreme points inside its span count; its end
// points are vertices of the curve and are checked as such.
std::optional<Surd> bounds_shortfall(const Arc& arc, const Box& box, double r);

}  // namespace psoplan::arc
