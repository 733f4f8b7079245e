#pragma once
// Internal: exact rationals as text, for the validators' reports.
#include <CGAL/Gmpq.h>
#include <gmp.h>

#include <sstream>
#include <string>

namespace psoplan {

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
