#pragma once
// A uniform grid over boxes, for "which items may meet this box?" queries (the judge's obstacles
// and polygon edges). Internal (not installed).
//
// Why no item is ever missed, whatever the rounding: an item is filed in every cell its box
// meets and a query visits every cell its box meets, both through the same cell function,
// clamp(floor((x - x0) * inv)). That function is monotone (each rounded operation is), so if
// the boxes meet (item.min <= query.max and query.min <= item.max on both axes), their cell
// ranges meet too. A query may report items whose boxes do not meet it; callers test them.
// Each item is reported once: only in the first cell its range shares with the query's.
//
// query_near_segment visits a corridor of cells along a segment instead of its whole box (a
// long slanted segment's box holds a large share of a ring's edges). Per column of cells it
// bounds the segment's y over the column's x range widened by a whole cell, and the rows by one
// more cell each side: the rounding of those bounds is far below a cell (where coordinates or
// the reach are so large against a cell that it would not be, the box query answers). The
// columns' row ranges are made monotone (only ever grown), so the columns in which an item's
// range meets the corridor are consecutive: the item is reported in the first.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#include "psoplan/geometry/primitives.h"

namespace psoplan {

// d widened far past the rounding of the distance tests a grid query stands in for (2^-40
// relative, and 2^-500 for underflow): a query out to widened(d) holds every box that a test
// against d, in rounded arithmetic, can keep.
inline double widened(double d) { return d * (1 + 0x1p-40) + 0x1p-500; }

// The closed box of segment ab (a point when a == b).
inline Box segment_box(Point a, Point b) {
  return {std::min(a.x, b.x), std::min(a.y, b.y), std::max(a.x, b.x), std::max(a.y, b.y)};
}

// Do the closed boxes share a point?
inline bool boxes_meet(const Box& a, const Box& b) {
  return a.xmin <= b.xmax && b.xmin <= a.xmax && a.ymin <= b.ymax && b.ymin <= a.ymax;
}

// The box holding every point within (per axis) distance e of ab's box, rounded outwards.
inline Box grown_box(Point a, Point b, double e) {
  return {std::nextafter(std::min(a.x, b.x) - e, -INFINITY), std::nextafter(std::min(a.y, b.y) - e, -INFINITY),
          std::nextafter(std::max(a.x, b.x) + e, INFINITY), std::nextafter(std::max(a.y, b.y) + e, INFINITY)};
}

class BoxGrid {
 public:
  BoxGrid() = default;
  // Boxes may be points; coordinates may be infinite (clamped into the outer cells).
  explicit BoxGrid(const std::vector<Box>& boxes) {
    Box extent{INFINITY, INFINITY, -INFINITY, -INFINITY};
    for (const Box& b : boxes)
      for (Point p : {Point{b.xmin, b.ymin}, Point{b.xmax, b.ymax}})
        if (std::isfinite(p.x) && std::isfinite(p.y)) extend(extent, p);
    if (!(extent.xmin <= extent.xmax)) extent = {0, 0, 0, 0};
    // about two cells per item, shaped like the extent
    const double cells = std::min(2.0 * boxes.size() + 1, double(1 << 20));
    const double w = extent.xmax - extent.xmin, h = extent.ymax - extent.ymin;
    nx_ = axis_cells(cells, w, h);
    ny_ = std::max<std::uint32_t>(1, static_cast<std::uint32_t>(std::min(cells / nx_, double(1 << 20))));
    if (!(h > 0)) ny_ = 1;
    x0_ = extent.xmin, y0_ = extent.ymin;
    inv_x_ = w > 0 ? nx_ / w : 0, inv_y_ = h > 0 ? ny_ / h : 0;
    fill(boxes);
  }

  std::size_t size() const { return ranges_.size(); }
  // The most items one cell holds (what a small query may have to look at).
  std::size_t densest() const {
    std::size_t most = 0;
    for (std::size_t c = 0; c + 1 < start_.size(); ++c) most = std::max<std::size_t>(most, start_[c + 1] - start_[c]);
    return most;
  }

  // f(item) once for every item whose box may meet q (every one that does).
  template <class F>
  void query(const Box& q, F f) const {
    if (ranges_.empty()) return;
    const Range r = range_of(q);
    for (std::uint32_t cy = r.y0; cy <= r.y1; ++cy)
      for (std::uint32_t cx = r.x0; cx <= r.x1; ++cx) {
        const std::uint32_t cell = cy * nx_ + cx;
        for (std::uint32_t k = start_[cell]; k < start_[cell + 1]; ++k) {
          const std::uint32_t item = items_[k];
          const Range& own = ranges_[item];
          if (cx == std::max(own.x0, r.x0) && cy == std::max(own.y0, r.y0)) f(item);
        }
      }
  }

  // f(item) once for every item whose box may come within e (on each axis) of segment ab: every
  // box that meets the square of half-width e swept along ab (and some in a corridor a few
  // cells wider).
  template <class F>
  void query_near_segment(Point a, Point b, double e, F f) const {
    if (ranges_.empty()) return;
    const Box box = grown_box(a, b, e);
    const Range whole = range_of(box);
    if (std::uint64_t(whole.x1 - whole.x0 + 1) * (whole.y1 - whole.y0 + 1) <= kSmallQueryCells || !corridor_safe(a, b, e))
      return query(box, f);
    if (b.x < a.x) std::swap(a, b);
    thread_local std::vector<Range> column;  // per column from whole.x0: rows y0 .. y1
    column.clear();
    const double cell_w = 1 / inv_x_, cell_h = inv_y_ > 0 ? 1 / inv_y_ : 0;
    const double dx = b.x - a.x, dy = b.y - a.y;
    const double slack = 0x1p-40 * (std::fabs(a.y) + std::fabs(b.y)) + cell_h;
    for (std::uint32_t c = whole.x0; c <= whole.x1; ++c) {
      // the column's x range a cell wider each side (the outer columns: unbounded), then e
      const double lo = c == 0 ? -INFINITY : x0_ + (double(c) - 1) * cell_w - e;
      const double hi = c + 1 == nx_ ? INFINITY : x0_ + (double(c) + 2) * cell_w + e;
      double t0 = 0, t1 = 1;
      if (dx > 0) {
        t0 = std::clamp((std::max(lo, a.x) - a.x) / dx, 0.0, 1.0);
        t1 = std::clamp((std::min(hi, b.x) - a.x) / dx, 0.0, 1.0);
      }
      const double y0 = a.y + t0 * dy, y1 = a.y + t1 * dy;
      column.push_back({c, cell(std::min(y0, y1) - e - slack, y0_, inv_y_, ny_), c,
                        cell(std::max(y0, y1) + e + slack, y0_, inv_y_, ny_)});
    }
    make_monotone(column, dy >= 0);
    for (std::uint32_t c = whole.x0; c <= whole.x1; ++c) {
      const Range& here = column[c - whole.x0];
      for (std::uint32_t cy = here.y0; cy <= here.y1; ++cy) {
        const std::uint32_t at = cy * nx_ + c;
        for (std::uint32_t k = start_[at]; k < start_[at + 1]; ++k) {
          const std::uint32_t item = items_[k];
          const Range& own = ranges_[item];
          if (cy != std::max(own.y0, here.y0)) continue;  // (once a column: in its first shared row)
          const Range* before = c > std::max(own.x0, whole.x0) ? &column[c - 1 - whole.x0] : nullptr;
          if (!before || before->y1 < own.y0 || own.y1 < before->y0) f(item);  // (its first column)
        }
      }
    }
  }

 private:
  struct Range {
    std::uint32_t x0, y0, x1, y1;
  };

  static constexpr std::uint64_t kSmallQueryCells = 16;  // no more: the box query is as quick

  // The corridor's bounds are rounded far below a cell: the grid's origin, the segment and the
  // reach within 2^40 cells (and more than one column).
  bool corridor_safe(Point a, Point b, double e) const {
    if (nx_ < 2 || !(inv_x_ > 0)) return false;
    const double span_x = (std::fabs(x0_) + std::fabs(a.x) + std::fabs(b.x) + e) * inv_x_;
    const double span_y = inv_y_ > 0 ? (std::fabs(y0_) + std::fabs(a.y) + std::fabs(b.y) + e) * inv_y_ : 0;
    return span_x < 0x1p40 && span_y < 0x1p40;
  }
  // Grow the columns' row ranges until both ends run one way (up: nondecreasing), as they do
  // exactly.
  static void make_monotone(std::vector<Range>& column, bool up) {
    const std::size_t n = column.size();
    if (up) {
      for (std::size_t i = n - 1; i-- > 0;) column[i].y0 = std::min(column[i].y0, column[i + 1].y0);
      for (std::size_t i = 1; i < n; ++i) column[i].y1 = std::max(column[i].y1, column[i - 1].y1);
    } else {
      for (std::size_t i = 1; i < n; ++i) column[i].y0 = std::min(column[i].y0, column[i - 1].y0);
      for (std::size_t i = n - 1; i-- > 0;) column[i].y1 = std::max(column[i].y1, column[i + 1].y1);
    }
  }

  static std::uint32_t axis_cells(double cells, double w, double h) {
    if (!(w > 0)) return 1;
    if (!(h > 0)) return static_cast<std::uint32_t>(cells);
    const double n = std::sqrt(cells * w / h);
    return static_cast<std::uint32_t>(std::clamp(n, 1.0, cells));
  }
  static std::uint32_t cell(double x, double x0, double inv, std::uint32_t n) {
    const double v = (x - x0) * inv;
    if (!(v > 0)) return 0;  // (also -inf, and inv == 0)
    if (v >= n) return n - 1;
    return static_cast<std::uint32_t>(v);
  }
  Range range_of(const Box& b) const {
    return {cell(b.xmin, x0_, inv_x_, nx_), cell(b.ymin, y0_, inv_y_, ny_), cell(b.xmax, x0_, inv_x_, nx_),
            cell(b.ymax, y0_, inv_y_, ny_)};
  }

  void fill(const std::vector<Box>& boxes) {
    start_.assign(std::size_t(nx_) * ny_ + 1, 0);
    for (const Box& b : boxes) ranges_.push_back(range_of(b));
    for (const Range& r : ranges_)
      for (std::uint32_t cy = r.y0; cy <= r.y1; ++cy)
        for (std::uint32_t cx = r.x0; cx <= r.x1; ++cx) ++start_[cy * nx_ + cx + 1];
    for (std::size_t c = 1; c < start_.size(); ++c) start_[c] += start_[c - 1];
    items_.resize(start_.back());
    std::vector<std::uint32_t> next(start_.begin(), start_.end() - 1);
    for (std::uint32_t i = 0; i < ranges_.size(); ++i) {
      const Range& r = ranges_[i];
      for (std::uint32_t cy = r.y0; cy <= r.y1; ++cy)
        for (std::uint32_t cx = r.x0; cx <= r.x1; ++cx) items_[next[cy * nx_ + cx]++] = i;
    }
  }

  double x0_ = 0, y0_ = 0, inv_x_ = 0, inv_y_ = 0;
  std::uint32_t nx_ = 1, ny_ = 1;
  std::vector<std::uint32_t> start_;  // per cell, into items_ (one more: the end)
  std::vector<std::uint32_t> items_;
  std::vector<Range> ranges_;  // per item
};

}  // namespace psoplan
