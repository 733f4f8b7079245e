// Which points of one grid line a fixed point sees, decided once per line: the paper's planner
// judges every candidate of line i from the same wp_{i-1}, so the candidates whose segment to it
// is blocked by one obstacle piece form one interval of the line (the piece grown by r is
// convex, so is its shadow from the point). A certified filter, never an epsilon decision: each
// interval's inner part is proven blocked, and the line beyond its bands proven free, by exact
// tests with a margin far above the rounding of line.at(s); a candidate in a band is unsure and
// gets the C-space's own exact test.
#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <utility>
#include <vector>

#include "psoplan/geometry/configuration_space.h"
#include "psoplan/geometry/stop.h"
#include "psoplan/planner/grid_lines.h"

namespace psoplan {

class LineFeasibility {
 public:
  enum class Verdict : std::uint8_t { free, blocked, unsure };

  // Usable on the true disk with r > 0; otherwise every verdict is unsure. `stop`, asked
  // every 64 cells, may end the set-up early: then stopped() and nothing is proven.
  LineFeasibility(const ConfigurationSpace& cs, Point apex, const GridLine& line,
                  const Stop& stop = Stop());
  bool stopped() const { return stopped_; }

  // The segment from the apex to line.at(s), s in [line.lo, line.hi]: at distance >= r from
  // every obstacle (free), < r from one (blocked), or not decided by the proven parts (unsure).
  // With `decide`, an unsure one is decided exactly against the pieces left open there (the
  // others are proven): never unsure then, unless the filter is not usable. The bounds are not
  // checked.
  Verdict segment_to(double s, bool decide = false) const;

  // One obstacle piece: a convex polygon (counter-clockwise), else the circle.
  struct Material {
    const std::vector<Point>* piece = nullptr;
    Circle circle;
  };

 private:
  struct Interval {
    double from, to;  // closed
    Verdict verdict;  // blocked or unsure
    Material material;
  };
  // The distances the verdicts are proven at (r - delta, r + delta, r + 2 delta, with delta
  // 2^-40 of the coordinates' scale), the reach box's slack and the first step of a search.
  struct Margins {
    double deep, near, far, slack, step0;
  };
  static Margins margins_for(Point apex, const GridLine& line, double r);
  void add_intervals(const Material& m, const Margins& margins, Point lo_point, Point hi_point);
  std::optional<std::pair<double, double>> proven_core(const Material& m, const Margins& margins, double alpha,
                                                       double beta) const;
  double band_end(const Material& m, const Margins& margins, double from, double direction, double limit) const;

  std::vector<Interval> intervals_;  // blocked ones first
  bool usable_ = false, stopped_ = false;
  Point apex_;
  GridLine line_;
  double r_ = 0;
};

}  // namespace psoplan
