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
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#include "psoplan/geometry/primitives.h"

namespace psoplan {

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

 private:
  struct Range {
    std::uint32_t x0, y0, x1, y1;
  };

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

// d widened far past the rounding of the distance tests a grid query stands in for (2^-40
// relative, and 2^-500 for underflow): a query out to widened(d) holds every box that a test
// against d, in rounded arithmetic, can keep.
inline double widened(double d) { return d * (1 + 0x1p-40) + 0x1p-500; }

// The box holding every point within (per axis) distance e of ab's box, rounded outwards.
inline Box grown_box(Point a, Point b, double e) {
  return {std::nextafter(std::min(a.x, b.x) - e, -INFINITY), std::nextafter(std::min(a.y, b.y) - e, -INFINITY),
          std::nextafter(std::max(a.x, b.x) + e, INFINITY), std::nextafter(std::max(a.y, b.y) + e, INFINITY)};
}

}  // namespace psoplan
