#include "psoplan/geometry/departures.h"

#include <CGAL/Interval_nt.h>
#include <type_traits>
#include <CGAL/Simple_cartesian.h>
#include <CGAL/squared_distance_2.h>

#include <cmath>
#include <vector>

#include "contact_times.h"
#include "finite_guard.h"
#include "rational.h"

namespace psoplan {
namespace {

// The computations below run first in interval arithmetic (CGAL::Interval_nt: a comparison it
// cannot decide throws) and, only when that cannot decide, again in rationals: the same
// answer, exactly, at the filter's speed for the many departures far from r.
using IK = CGAL::Simple_cartesian<CGAL::Interval_nt<false>>;
using QK = rational::K;

template <class K>
typename K::Point_2 point_of(Point p) {
  using FT = typename K::FT;
  return typename K::Point_2(FT(p.x), FT(p.y));
}

// The robot seen from the obstacle as a function of (departure tau, time since departure s).
template <class K>
struct RelativeMotion {
  using FT = typename K::FT;
  using P2 = typename K::Point_2;
  using V2 = typename K::Vector_2;
  const MotionSpan& span;
  const Departure& d;

  V2 offset(const FT& t) const {
    if (!std::isfinite(span.ka)) return V2(FT(span.at_kb.x), FT(span.at_kb.y));
    if (!std::isfinite(span.kb)) return V2(FT(span.at_ka.x), FT(span.at_ka.y));
    const FT u = (t - FT(span.ka)) / (FT(span.kb) - FT(span.ka));
    return V2(FT(span.at_ka.x) + u * (FT(span.at_kb.x) - FT(span.at_ka.x)),
              FT(span.at_ka.y) + u * (FT(span.at_kb.y) - FT(span.at_ka.y)));
  }
  P2 at(const FT& tau, const FT& s) const {
    const P2 a = point_of<K>(d.a);
    const P2 robot = d.duration > 0 ? a + (point_of<K>(d.b) - a) * (s / FT(d.duration)) : a;
    return robot - offset(tau + s);
  }
  // the times since departure that fall in the span: [s0, s1], empty when s0 > s1
  std::pair<FT, FT> overlap(const FT& tau) const {
    FT s0 = 0, s1 = FT(d.duration);
    if (std::isfinite(span.ka)) s0 = CGAL::max(s0, FT(span.ka) - tau);
    if (std::isfinite(span.kb)) s1 = CGAL::min(s1, FT(span.kb) - tau);
    return {s0, s1};
  }
};

// `single`: p and q are one point (decided by the caller from doubles, not by comparing
// intervals, which cannot tell).
template <class K>
typename K::FT squared_distance_to(const ObstacleFeature& f, const typename K::Point_2& p,
                                   const typename K::Point_2& q, bool single) {
  using S = typename K::Segment_2;
  const auto u = point_of<K>(f.u), w = point_of<K>(f.w);
  const bool point_feature = f.u == f.w;
  if (single) return point_feature ? CGAL::squared_distance(p, u) : CGAL::squared_distance(p, S(u, w));
  if (point_feature) return CGAL::squared_distance(u, S(p, q));
  return CGAL::squared_distance(S(p, q), S(u, w));
}

// In intervals, a lower bound on the same squared distance from decisions the intervals can
// make (CGAL's segment distance asks whether near-parallel segments cross, which they cannot
// tell: an axis-aligned box beside an axis-aligned move): 0 when the segments may cross, else
// the least over each end of its bound to the other segment, the least of its squared
// distances to that segment's ends and to its line (the segment's distance is one of those).
template <class IKernel>
typename IKernel::FT squared_distance_below(const ObstacleFeature& f, const typename IKernel::Point_2& p,
                                            const typename IKernel::Point_2& q, bool single) {
  using FT = typename IKernel::FT;
  using P2 = typename IKernel::Point_2;
  const P2 u = point_of<IKernel>(f.u), w = point_of<IKernel>(f.w);
  auto to_segment = [](const P2& x, const P2& a, const P2& b) {
    const FT ends = CGAL::min(CGAL::squared_distance(x, a), CGAL::squared_distance(x, b));
    const FT l2 = CGAL::squared_distance(a, b);
    if (!(l2 > 0)) return ends;  // a segment of length 0 (uncertain: throws, the rationals decide)
    const FT c = (b.x() - a.x()) * (x.y() - a.y()) - (b.y() - a.y()) * (x.x() - a.x());
    return CGAL::min(ends, c * c / l2);
  };
  const bool point_feature = f.u == f.w;
  if (single) return point_feature ? CGAL::squared_distance(p, u) : to_segment(p, u, w);
  if (point_feature) return to_segment(u, p, q);
  auto apart = [](const P2& a, const P2& b, const P2& c, const P2& d) {  // c, d strictly on one side of ab
    const auto oc = CGAL::orientation(a, b, c), od = CGAL::orientation(a, b, d);
    return CGAL::is_certain(oc) && CGAL::is_certain(od) && CGAL::get_certain(oc) != CGAL::COLLINEAR &&
           CGAL::get_certain(oc) == CGAL::get_certain(od);
  };
  if (!apart(p, q, u, w) && !apart(u, w, p, q)) return FT(0);
  return CGAL::min(CGAL::min(to_segment(p, u, w), to_segment(q, u, w)), CGAL::min(to_segment(u, p, q), to_segment(w, p, q)));
}

// The squared distance the certificates compare: exact in rationals, a lower bound in intervals.
template <class K>
typename K::FT certified_squared_distance(const ObstacleFeature& f, const typename K::Point_2& p,
                                          const typename K::Point_2& q, bool single) {
  if constexpr (std::is_same_v<K, IK>)
    return squared_distance_below<K>(f, p, q, single);
  else
    return squared_distance_to<K>(f, p, q, single);
}

template <class K>
typename K::FT reach2(const ObstacleFeature& f, double r) {
  using FT = typename K::FT;
  const FT reach = FT(f.reach) + FT(r);
  return reach * reach;
}

// The convex polygon {(tau, s): lo <= tau <= hi, 0 <= s <= duration, ka <= tau + s <= kb},
// vertices in order (Sutherland-Hodgman on the rectangle).
// Without `clip`, the whole rectangle: its image under the motion's formula (extended linearly
// past the span) holds the clipped domain's, so a feature clear of it is clear of the departures.
template <class FT>
std::vector<std::pair<FT, FT>> departure_domain(const MotionSpan& span, const Departure& d, const FT& lo, const FT& hi,
                                                bool clip_to_span) {
  const FT T = FT(d.duration);
  std::vector<std::pair<FT, FT>> poly{{lo, FT(0)}, {hi, FT(0)}, {hi, T}, {lo, T}};
  if (!clip_to_span) return poly;
  auto clip = [&](const FT& bound, int side) {  // keep side * (tau + s - bound) >= 0
    std::vector<std::pair<FT, FT>> out;
    for (std::size_t i = 0; i < poly.size(); ++i) {
      const auto& p = poly[i];
      const auto& q = poly[(i + 1) % poly.size()];
      const FT fp = side * (p.first + p.second - bound), fq = side * (q.first + q.second - bound);
      if (fp >= 0) out.push_back(p);
      if ((fp > 0 && fq < 0) || (fp < 0 && fq > 0)) {
        const FT u = fp / (fp - fq);
        out.push_back({p.first + u * (q.first - p.first), p.second + u * (q.second - p.second)});
      }
    }
    poly = out;
  };
  if (std::isfinite(span.ka)) clip(FT(span.ka), +1);
  if (!poly.empty() && std::isfinite(span.kb)) clip(FT(span.kb), -1);
  return poly;
}

template <class K>
bool clears_at(const ObstacleFeature& f, const MotionSpan& span, const Departure& d, double r, double tau) {
  using FT = typename K::FT;
  const RelativeMotion<K> m{span, d};
  const FT t = FT(tau);
  const auto [s0, s1] = m.overlap(t);
  if (s0 > s1) return true;
  return certified_squared_distance<K>(f, m.at(t, s0), m.at(t, s1), d.duration == 0) >= reach2<K>(f, r);
}

// Standing still (duration 0): the departures are the instants of [lo, hi] in the span, and the
// positions a segment.
template <class K>
bool clear_standing(const ObstacleFeature& f, const MotionSpan& span, const Departure& d, double r, double lo,
                    double hi) {
  using FT = typename K::FT;
  const double from = std::max(lo, span.ka), to = std::min(hi, span.kb);
  if (from > to) return true;
  const RelativeMotion<K> m{span, d};
  return certified_squared_distance<K>(f, m.at(FT(from), FT(0)), m.at(FT(to), FT(0)), from == to) >= reach2<K>(f, r);
}

template <class K>
bool clear_over(const ObstacleFeature& f, const MotionSpan& span, const Departure& d, double r, double lo, double hi,
                bool clip_to_span) {
  using FT = typename K::FT;
  if (d.duration == 0) return clear_standing<K>(f, span, d, r, lo, hi);
  if (lo == hi) return clears_at<K>(f, span, d, r, lo);
  const RelativeMotion<K> m{span, d};
  const std::vector<std::pair<FT, FT>> domain = departure_domain<FT>(span, d, FT(lo), FT(hi), clip_to_span);
  if (domain.empty()) return true;
  std::vector<typename K::Point_2> image;
  for (const auto& [tau, s] : domain) image.push_back(m.at(tau, s));
  // the feature's first point strictly inside the image (all turns one way), or an edge of the
  // image closer than the reach: the feature meets the set of positions
  const auto u = point_of<K>(f.u);
  int turns = 0;
  bool mixed = false, first = true;
  FT least = 0;
  for (std::size_t i = 0; i < image.size(); ++i) {
    const auto& p = image[i];
    const auto& q = image[(i + 1) % image.size()];
    const int o = CGAL::orientation(p, q, u);
    if (o != 0) mixed = mixed || (turns != 0 && o != turns), turns = o;
    const FT dist = certified_squared_distance<K>(f, p, q, false);
    if (first || dist < least) least = dist, first = false;
  }
  if (turns != 0 && !mixed) return false;
  return least >= reach2<K>(f, r);
}

// The filtered answer: intervals, then rationals when the intervals cannot decide or say "not
// clear" (their distances are lower bounds: certified_squared_distance).
template <class F>
bool filtered(F&& decide) {
  try {
    CGAL::Protect_FPU_rounding<true> rounding;
    if (decide(IK())) return true;
  } catch (const CGAL::Uncertain_conversion_exception&) {
  }
  return decide(QK());
}

// Every number the rationals take must be finite (finite_guard.h); a span's ends may be
// infinite (before the first key, after the last), which the code tests before converting.
void require_finite_input(const ObstacleFeature& f, const MotionSpan& span, const Departure& d, double r) {
  require_finite(f.u, "feature point"), require_finite(f.w, "feature point"), require_finite(f.reach, "reach");
  if (std::isnan(span.ka)) require_finite(span.ka, "key time");  // (±inf: tested before any conversion)
  if (std::isnan(span.kb)) require_finite(span.kb, "key time");
  require_finite(span.at_ka, "motion offset"), require_finite(span.at_kb, "motion offset");
  require_finite(d.a, "departure point"), require_finite(d.b, "departure point");
  require_finite(d.duration, "departure duration"), require_finite(r, "robot radius");
}

}  // namespace

bool departure_clears(const ObstacleFeature& f, const MotionSpan& span, const Departure& d, double r, double tau) {
  require_finite_input(f, span, d, r);
  require_finite(tau, "departure time");
  return filtered([&](auto kernel) { return clears_at<decltype(kernel)>(f, span, d, r, tau); });
}

bool departures_clear(const ObstacleFeature& f, const MotionSpan& span, const Departure& d, double r, double lo,
                      double hi) {
  require_finite_input(f, span, d, r);
  require_finite(lo, "departure time"), require_finite(hi, "departure time");
  // the filter on the unclipped rectangle (a superset: only its "clear" decides), then exactly
  try {
    CGAL::Protect_FPU_rounding<true> rounding;
    if (clear_over<IK>(f, span, d, r, lo, hi, false)) return true;
  } catch (const CGAL::Uncertain_conversion_exception&) {
  }
  return clear_over<QK>(f, span, d, r, lo, hi, true);
}

bool departure_starts_inside(const Obstacle& shape, const MotionSpan& span, const Departure& d, double tau) {
  require_finite_input({}, span, d, 0);
  require_finite(tau, "departure time");
  const RelativeMotion<QK> m{span, d};
  const rational::Q t = rational::Q(tau);
  const auto [s0, s1] = m.overlap(t);
  return s0 <= s1 && inside_shape(shape, m.at(t, s0));
}

}  // namespace psoplan
