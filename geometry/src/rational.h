#pragma once
// Internal: the judges' exact rationals (GMP through CGAL): the kernel the validators and the
// arc code compute in, and rationals as text for their reports.
#include <CGAL/Gmpq.h>
#include <CGAL/Simple_cartesian.h>
#include <gmp.h>

#include <sstream>
#include <string>

#include "psoplan/geometry/primitives.h"

namespace psoplan {

namespace rational {
using Q = CGAL::Gmpq;
using K = CGAL::Simple_cartesian<Q>;
using QPoint = K::Point_2;
using QVector = K::Vector_2;
using QSegment = K::Segment_2;
// A double point as the rational it is.
inline QPoint qpoint(Point p) { return QPoint(Q(p.x), Q(p.y)); }
}  // namespace rational

// 25 significant digits (computed to 256 bits).
inline std::string decimal(const CGAL::Gmpq& q) {
  mpf_t f;
  mpf_init2(f, 256);
  mpf_set_q(f, q.mpq());
  char buf[128];
  gmp_snprintf(buf, sizeof buf, "%.25Fg", f);
  mpf_clear(f);
  return buf;
}

// "p/q" exactly, an integer too ("9/1": as CGAL writes a Gmpq; reports have always said so).
inline std::string fraction(const CGAL::Gmpq& q) {
  std::ostringstream s;
  s << q;
  return s.str();
}

}  // namespace psoplan
