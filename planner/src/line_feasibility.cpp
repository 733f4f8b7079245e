#include "line_feasibility.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <utility>

#include "psoplan/geometry/path_validator.h"
#include "psoplan/geometry/predicates.h"
#include "rounded_distance.h"

namespace psoplan {
namespace {

using Verdict = LineFeasibility::Verdict;
using Material = LineFeasibility::Material;
constexpr double kInf = std::numeric_limits<double>::infinity();

// Exact: is segment ab at distance >= rho from the material?
bool clears(const Material& m, double rho, Point a, Point b) {
  return m.piece ? detail::segment_clears_piece(*m.piece, rho, a, b) : detail::segment_clears_circle(m.circle, rho, a, b);
}

// Rounded: where to look, never what to decide.
double rough_distance(const Material& m, Point a, Point b) {
  using namespace rounded;
  if (!m.piece) return std::sqrt(point_segment2(m.circle.center, a, b)) - m.circle.radius;
  const std::vector<Point>& q = *m.piece;
  const std::size_t n = q.size();
  bool inside = true;
  double best = kInf;
  for (std::size_t i = 0; i < n; ++i) {
    const Point c = q[i], d = q[(i + 1) % n];
    inside = inside && cross(c, d, a) >= 0;
    best = std::min(best, segment_segment2(a, b, c, d));
  }
  return inside ? 0 : std::sqrt(best);
}

// Where f is least on [lo, hi], roughly: the best of a grid of samples (f may be flat where the
// nearest point is the apex's own), then a ternary search between its neighbours.
template <class F>
double closest_approach(F f, double lo, double hi) {
  constexpr int kSamples = 64;
  int best = 0;
  double best_f = kInf;
  for (int k = 0; k <= kSamples; ++k) {
    const double v = f(lo + (hi - lo) * k / kSamples);
    if (v < best_f) best_f = v, best = k;
  }
  double a = lo + (hi - lo) * std::max(best - 1, 0) / kSamples, b = lo + (hi - lo) * std::min(best + 1, kSamples) / kSamples;
  for (int i = 0; i < 60 && b - a > 1e-10 * (hi - lo); ++i) {
    const double m1 = a + (b - a) / 3, m2 = b - (b - a) / 3;
    if (f(m1) <= f(m2)) b = m2;
    else a = m1;
  }
  return (a + b) / 2;
}

Box box_of(std::initializer_list<Point> points) {
  Box b{kInf, kInf, -kInf, -kInf};
  for (Point p : points) extend(b, p);
  return b;
}

bool apart(const Box& a, const Box& b) {
  return a.xmax < b.xmin || b.xmax < a.xmin || a.ymax < b.ymin || b.ymax < a.ymin;
}

// Is a vertex of the material (a circle: its centre) in the closed triangle apex, a, b?
bool reaches_into(const Material& m, Point apex, Point a, Point b) {
  int o = orientation(apex, a, b);
  if (o == 0) return false;  // a flat triangle: its edges say all
  if (o < 0) std::swap(a, b);
  auto in = [&](Point v) { return orientation(apex, a, v) >= 0 && orientation(a, b, v) >= 0 && orientation(b, apex, v) >= 0; };
  if (!m.piece) return in(m.circle.center);
  return std::any_of(m.piece->begin(), m.piece->end(), in);
}

}  // namespace

// Why the verdicts hold. Let X(s) be the exact line point and P(s) = line.at(s) its rounding,
// |P(s) - X(s)| <= e (a few ulps of the coordinates' scale S, far below delta = 2^-40 S). For
// rho > 0 the set B(rho) = {Y : the segment apex-Y comes within rho of the material} is convex
// (the shadow of the material grown by rho, seen from the apex), so the segment [P(a), P(b)]
// lies in B(rho) when its ends do, and every P(s) for s in [a, b] is within 2e of that segment.
// - blocked on [a, b]: P(a), P(b) in B(r - delta): every P(s) between is in B(r).
// - free beyond the bands: q with P(q) in B(r + delta), and u_lo < q < u_hi with P(u_lo),
//   P(u_hi) outside B(r + 2 delta). A P(s) in B(r) with s < u_lo would put X(s) and X(q) in
//   B(r + delta + e), whose trace on the exact line is an interval, so X(u_lo) would be in it
//   too and P(u_lo) in B(r + delta + 2e): it is not.
// - free everywhere: the triangle apex, P(lo), P(hi) has its three sides outside B(r + 2 delta)
//   and no vertex of the material inside, so the material grown by r + 2 delta misses it (a
//   convex set meeting the triangle but not its sides would lie inside it); every segment
//   apex-P(s) is within 2e of the triangle.
LineFeasibility::LineFeasibility(const ConfigurationSpace& cs, Point apex, const GridLine& line,
                                 const Stop& stop) {
  const CSpaceOptions& o = cs.options();
  const double r = o.robot_radius;
  if (o.cspace != CSpaceModel::disk || !(r > 0) || !(line.lo <= line.hi)) return;
  if (const std::optional<Box> box = cs.free_box())
    if (!inside_closed(*box, apex)) return;
  if (o.bounds && !cs.free_box()) return;
  usable_ = true;
  apex_ = apex;
  line_ = line;
  r_ = r;
  const Margins margins = margins_for(apex, line, r);
  const Point lo_point = line.at(line.lo), hi_point = line.at(line.hi);
  Box reach = box_of({apex, lo_point, hi_point});
  reach = {reach.xmin - margins.slack, reach.ymin - margins.slack, reach.xmax + margins.slack, reach.ymax + margins.slack};
  std::size_t seen = 0;
  for (const ConvexCell& cell : cs.cells()) {
    // on a map of thousands of cells this loop is a grid line's largest cost: a time limit is
    // asked here too
    if (stop.active() && (seen++ & 63) == 0 && stop.reached()) {
      stopped_ = true;
      usable_ = false;
      intervals_.clear();
      return;
    }
    if (apart(cell.box, reach)) continue;  // the cell holds the piece grown by r
    Material m;
    if (!cell.piece.empty()) m.piece = &cell.piece;
    else m.circle = cs.obstacles()[cell.obstacle].circle;
    add_intervals(m, margins, lo_point, hi_point);
  }
  std::stable_partition(intervals_.begin(), intervals_.end(),
                        [](const Interval& i) { return i.verdict == Verdict::blocked; });
}

LineFeasibility::Margins LineFeasibility::margins_for(Point apex, const GridLine& line, double r) {
  const double scale = std::max({std::abs(apex.x), std::abs(apex.y), std::abs(line.origin.x), std::abs(line.origin.y),
                                 std::abs(line.lo), std::abs(line.hi), r});
  const double delta = std::ldexp(scale, -40);
  return {r - delta, r + delta, r + 2 * delta, std::ldexp(scale, -45), 8 * delta};
}

// One piece's intervals: none when the whole line is proven free of it; else the bands round
// where the segments come within r of it (unsure), about the proven core between them (blocked).
void LineFeasibility::add_intervals(const Material& m, const Margins& margins, Point lo_point, Point hi_point) {
  const GridLine& line = line_;
  const double r = r_;
  auto f = [&](double s) { return rough_distance(m, apex_, line.at(s)); };
  const double q = closest_approach(f, line.lo, line.hi);
  if (f(q) > r && clears(m, margins.far, apex_, lo_point) && clears(m, margins.far, apex_, hi_point) &&
      clears(m, margins.far, lo_point, hi_point) && !reaches_into(m, apex_, lo_point, hi_point))
    return;  // free along the whole line
  if (clears(m, margins.near, apex_, line.at(q))) {  // no anchor for the bands: all of it is asked
    intervals_.push_back({-kInf, kInf, Verdict::unsure, m});
    return;
  }
  // where f crosses r on each side of q (rounded: the tests below decide)
  auto crossing = [&](double outside, double inside) {
    for (int i = 0; i < 60; ++i) {
      const double mid = (outside + inside) / 2;
      if (mid == outside || mid == inside) break;
      (f(mid) > r ? outside : inside) = mid;
    }
    return inside;
  };
  const bool blocked_at_q = f(q) <= r;
  const double alpha = !blocked_at_q ? q : f(line.lo) <= r ? line.lo : crossing(line.lo, q);
  const double beta = !blocked_at_q ? q : f(line.hi) <= r ? line.hi : crossing(line.hi, q);
  const std::optional<std::pair<double, double>> core =
      blocked_at_q ? proven_core(m, margins, alpha, beta) : std::nullopt;
  const double band_lo = band_end(m, margins, std::min(alpha, q), -1, line.lo);
  const double band_hi = band_end(m, margins, std::max(beta, q), 1, line.hi);
  if (core) {
    intervals_.push_back({core->first, core->second, Verdict::blocked, m});
    intervals_.push_back({band_lo, core->first, Verdict::unsure, m});
    intervals_.push_back({core->second, band_hi, Verdict::unsure, m});
  } else {
    intervals_.push_back({band_lo, band_hi, Verdict::unsure, m});
  }
}

// The proven core: [alpha, beta] shrunk until both ends are deep inside (none if it vanishes).
std::optional<std::pair<double, double>> LineFeasibility::proven_core(const Material& m, const Margins& margins,
                                                                      double alpha, double beta) const {
  for (double step = 0; step <= (beta - alpha) / 2; step = step ? step * 8 : margins.step0) {
    const double u = alpha == line_.lo && step == 0 ? line_.lo : alpha + step;
    const double v = beta == line_.hi && step == 0 ? line_.hi : beta - step;
    if (u > v) break;
    if (!clears(m, margins.deep, apex_, line_.at(u)) && !clears(m, margins.deep, apex_, line_.at(v)))
      return std::pair{u, v};
  }
  return std::nullopt;
}

// A band's outer end: widened from `from` until it is proven clear (infinite when the band
// reaches the line's end `limit`).
double LineFeasibility::band_end(const Material& m, const Margins& margins, double from, double direction,
                                 double limit) const {
  for (double step = margins.step0;; step *= 8) {
    const double u = from + direction * step;
    if (direction * (u - limit) >= 0) return direction * kInf;  // the band reaches the line's end
    if (clears(m, margins.far, apex_, line_.at(u))) return u;
  }
}

LineFeasibility::Verdict LineFeasibility::segment_to(double s, bool decide) const {
  if (!usable_) return Verdict::unsure;
  bool unsure = false;
  for (const Interval& i : intervals_) {
    if (!(i.from <= s && s <= i.to)) continue;
    if (i.verdict == Verdict::blocked) return Verdict::blocked;  // (blocked intervals come first)
    if (!decide) return Verdict::unsure;
    unsure = true;
    if (!clears(i.material, r_, apex_, line_.at(s))) return Verdict::blocked;
  }
  (void)unsure;
  return Verdict::free;
}

}  // namespace psoplan
