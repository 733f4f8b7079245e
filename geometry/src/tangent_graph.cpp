#include "psoplan/geometry/tangent_graph.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <stdexcept>
#include <thread>
#include <utility>

#include "psoplan/geometry/box_grid.h"
#include "psoplan/geometry/path_validator.h"
#include "psoplan/geometry/predicates.h"

namespace psoplan {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kTwoPi = 2 * kPi;
// Angular slack of the cone and order tests (radians). Loose on purpose: they only pick the
// candidates; a tangent point a hair outside its cone is judged by the exact segment test, and
// the planner's whole path by the exact validator.
constexpr double kSlack = 1e-9;
// Half-angle of the polylines that stand for arcs in the graph's arc tests (the whole exposed
// arc of a circle, tested once, and a part of one that is not all free); the planner's own
// output is tested piece by piece again.
constexpr double kArcStep = kIsolationHalfAngle;

Point unit(Point v) {
  const double l = std::hypot(v.x, v.y);
  return {v.x / l, v.y / l};
}

// w (a unit direction) inside the circle's exposed cone, within the slack?
bool in_cone(const DiskCircle& c, Point w) {
  if (c.full || c.grown == 0) return true;
  return c.cone_from.x * w.y - c.cone_from.y * w.x >= -kSlack && w.x * c.cone_to.y - w.y * c.cone_to.x >= -kSlack;
}

// Partners of one (circle, side) and what is known of each edge: 0 not tested, 1 free, 2 blocked.
struct PartnerList {
  std::vector<std::uint32_t> ids;
  std::unique_ptr<std::atomic<std::uint8_t>[]> state;
};

// The circles' centres in a uniform grid, so a partner list looks only where partners can be.
// A tangent leaving circle a turning `side` at w (a unit direction in a's cone) runs along
// side * (w turned a quarter counter-clockwise); the partner's centre is a.center +
// (a.grown -+ b.grown) w + L times that direction (L >= 0). So every partner's centre lies
// within a.grown + b.grown of the wedge of those directions from a's centre. A grid cell is
// skipped only when it lies farther than that (with a wide margin for the cone test's slack
// and rounding) outside one of the wedge's two edges.
class CentreGrid {
 public:
  explicit CentreGrid(const std::vector<DiskCircle>& circles) {
    circles_ = circles.size();
    if (circles.empty()) return;
    box_ = {circles[0].center.x, circles[0].center.y, circles[0].center.x, circles[0].center.y};
    for (const DiskCircle& c : circles) {
      extend(box_, c.center);
      max_grown_ = std::max(max_grown_, c.grown);
    }
    side_ = static_cast<std::size_t>(std::clamp(std::sqrt(circles.size() / 8.0), 1.0, 256.0));
    cell_w_ = (box_.xmax - box_.xmin) / side_;
    cell_h_ = (box_.ymax - box_.ymin) / side_;
    cells_.resize(side_ * side_);
    for (std::size_t i = 0; i < circles.size(); ++i)
      cells_[index(circles[i].center)].push_back(static_cast<std::uint32_t>(i));
    // the slack: far above the cone test's (1e-9 radians over the grid's extent) and rounding
    slack_ = 1e-6 * (std::hypot(box_.xmax - box_.xmin, box_.ymax - box_.ymin) + std::abs(box_.xmin) +
                     std::abs(box_.ymin) + std::abs(box_.xmax) + std::abs(box_.ymax));
  }

  // Marks (1 in `near`, one char per circle) every circle whose centre may be a partner of
  // (a, side); a scan of the marks then lists them in ascending order, as a scan of all would.
  void candidates(const DiskCircle& a, int side, std::vector<char>& near) const {
    near.assign(circles_, 0);
    const Point u1 = turned(a.cone_from, side), u2 = turned(a.cone_to, side);
    const double margin = a.grown + max_grown_ + slack_;
    for (std::size_t gy = 0; gy < side_; ++gy)
      for (std::size_t gx = 0; gx < side_; ++gx) {
        const std::vector<std::uint32_t>& here = cells_[gy * side_ + gx];
        if (here.empty()) continue;
        const double x0 = box_.xmin + gx * cell_w_ - a.center.x, y0 = box_.ymin + gy * cell_h_ - a.center.y;
        const double x1 = x0 + cell_w_, y1 = y0 + cell_h_;
        // the most any corner lies inside each edge: the wedge is cross(u1, p) >= 0, cross(p, u2) >= 0
        auto most = [&](auto f) { return std::max({f(x0, y0), f(x1, y0), f(x0, y1), f(x1, y1)}); };
        if (most([&](double x, double y) { return u1.x * y - u1.y * x; }) < -margin) continue;
        if (most([&](double x, double y) { return x * u2.y - y * u2.x; }) < -margin) continue;
        for (std::uint32_t j : here) near[j] = 1;
      }
  }

 private:
  static Point turned(Point w, int side) { return {-side * w.y, side * w.x}; }
  std::size_t index(Point p) const {
    auto at = [&](double v, double lo, double step) {
      const double k = step > 0 ? std::floor((v - lo) / step) : 0;
      return static_cast<std::size_t>(std::clamp(k, 0.0, static_cast<double>(side_ - 1)));
    };
    return at(p.y, box_.ymin, cell_h_) * side_ + at(p.x, box_.xmin, cell_w_);
  }
  Box box_{};
  double max_grown_ = 0, cell_w_ = 0, cell_h_ = 0, slack_ = 0;
  std::size_t side_ = 0, circles_ = 0;
  std::vector<std::vector<std::uint32_t>> cells_;
};

}  // namespace

bool TangentGraph::tangent(const DiskCircle& a, int side_a, const DiskCircle& b, int side_b, Tangent& out) {
  const double dx = b.center.x - a.center.x, dy = b.center.y - a.center.y;
  const double l2 = dx * dx + dy * dy;
  const double k = side_b * b.grown - side_a * a.grown;
  const double d = l2 - k * k;
  if (!(l2 > 0) || d < 0) return false;
  const double root = std::sqrt(d);
  // n: the unit normal of the tangent line, centres at signed distance side * radius from it
  const Point n{(root * -dy + k * dx) / l2, (root * dx + k * dy) / l2};
  const Point wa{-side_a * n.x, -side_a * n.y}, wb{-side_b * n.x, -side_b * n.y};
  if (!in_cone(a, wa) || !in_cone(b, wb)) return false;
  out.from_point = {a.center.x + a.grown * wa.x, a.center.y + a.grown * wa.y};
  out.to_point = {b.center.x + b.grown * wb.x, b.center.y + b.grown * wb.y};
  out.from_dir = wa;
  out.to_dir = wb;
  out.length = root;
  return true;
}

// Both directions inside a cone narrower than pi (tangent() checked): forward iff the cross is
// >= 0 (within the slack). A full circle turns forward all the way round.
bool TangentGraph::sweeps_backwards(const DiskCircle& c, int side, Point from_dir, Point to_dir) {
  if (c.grown == 0 || c.full) return false;
  return side * (from_dir.x * to_dir.y - from_dir.y * to_dir.x) < -kSlack;
}

double TangentGraph::sweep_between(const DiskCircle& c, int side, Point from_dir, Point to_dir) {
  if (c.grown == 0) return 0;
  const double cross = side * (from_dir.x * to_dir.y - from_dir.y * to_dir.x);
  const double dot = from_dir.x * to_dir.x + from_dir.y * to_dir.y;
  if (c.full) {
    double s = std::atan2(cross, dot);
    if (s < 0) s += kTwoPi;
    return s > kTwoPi - kSlack ? 0 : s;
  }
  if (sweeps_backwards(c, side, from_dir, to_dir)) return -1;
  return std::max(std::atan2(cross, dot), 0.0);
}

std::vector<Point> arc_polyline(const DiskCircle& c, int side, double from, double swept, double h) {
  std::vector<Point> out;
  if (!(swept > 1e-15) || c.grown == 0) return out;
  const int n = static_cast<int>(std::min(std::ceil(swept / (2 * h)), 1e7));
  const double half = swept / (2 * std::max(n, 1));
  // every vertex a hair further out than the tangent lines meet: each piece then stays
  // outside the grown circle after rounding
  const double reach = c.grown / std::cos(half) * (1 + 0x1p-44);
  for (int k = 0; k < std::max(n, 1); ++k) {
    const double angle = from + side * (2 * k + 1) * half;
    out.push_back({c.center.x + reach * std::cos(angle), c.center.y + reach * std::sin(angle)});
  }
  return out;
}

namespace {

// The certificate of DiskCircle::isolated, decided exactly piece by piece (a box first).
// A convex piece with the vertex among its own is skipped: its angle there is at most the
// obstacle's, so its normal cone holds the circle's, and from a point in that cone its nearest
// point is the vertex itself (distance >= the radius). Every other piece and circle must stay
// r clear of the whole disk out to the ring.
// The obstacles whose boxes may lie within `reach` of v (a box grid: a superset of those the
// scans below keep, whose test is fl(b.xmin - v.x) <= reach and the like: the query is
// widened, box_grid.h, and rounded outwards).
template <class F>
void for_obstacles_near(const BoxGrid& grid, Point v, double reach, F f) {
  grid.query(grown_box(v, v, widened(reach)), [&](std::uint32_t j) { f(j); });
}

bool isolated(const DiskCircle& c, const std::vector<Obstacle>& obstacles, const std::vector<Box>& boxes,
              const BoxGrid& grid, const std::vector<std::vector<ConvexPiece>>& pieces, double r,
              const std::optional<Box>& free_box) {
  const double ring = c.grown / std::cos(kIsolationHalfAngle) * (1 + 0x1p-40);
  const double reach = (ring + r) * (1 + 0x1p-50);  // a hair up: the sum rounds
  const Point v = c.center;
  if (free_box && !(free_box->xmin <= v.x - ring && v.x + ring <= free_box->xmax && free_box->ymin <= v.y - ring &&
                    v.y + ring <= free_box->ymax))
    return false;
  auto far = [&](const Box& b) {
    return b.xmin - v.x > reach || v.x - b.xmax > reach || b.ymin - v.y > reach || v.y - b.ymax > reach;
  };
  bool clear = true;
  for_obstacles_near(grid, v, reach, [&](std::size_t j) {
    if (!clear || far(boxes[j])) return;
    if (obstacles[j].kind == Obstacle::Kind::circle) {
      if (!c.owns(j, {}) && !detail::segment_clears_circle(obstacles[j].circle, reach, v, v)) clear = false;
      return;
    }
    for (const ConvexPiece& piece : pieces[j]) {
      if (far(piece.box) || c.owns(j, *piece.vertices)) continue;
      if (!detail::segment_clears_piece(*piece.vertices, reach, v, v)) return void(clear = false);
    }
  });
  return clear;
}

// The certificate of DiskCircle::near_pinch: some material not the circle's own (see
// isolated), or the free box's edge, at a distance from the centre inside [radius + r - w,
// radius + r + w). Each side of the window is an exact test; the window itself is wide (2^10
// inflations, far above rounding), so a passage exactly 2r wide is never left out of it.
bool near_pinch(const DiskCircle& c, const std::vector<Obstacle>& obstacles, const std::vector<Box>& boxes,
                const BoxGrid& grid, const std::vector<std::vector<ConvexPiece>>& pieces, double r, double inflation,
                const std::optional<Box>& free_box) {
  const double window = std::ldexp(inflation, 10), touch = c.radius + r;
  const double inner = touch - window, outer = touch + window;
  const Point v = c.center;
  if (free_box) {
    for (double gap : {v.x - free_box->xmin, free_box->xmax - v.x, v.y - free_box->ymin, free_box->ymax - v.y})
      if (gap >= c.radius - window && gap < c.radius + window) return true;
  }
  auto far = [&](const Box& b) {
    return b.xmin - v.x > outer || v.x - b.xmax > outer || b.ymin - v.y > outer || v.y - b.ymax > outer;
  };
  // the material's distance d from v, against the window: d < outer, and inner <= d (inner > 0)
  auto in_window = [&](auto clears) { return !clears(outer) && (!(inner > 0) || clears(inner)); };
  bool near = false;
  for_obstacles_near(grid, v, outer, [&](std::size_t j) {
    if (near || far(boxes[j])) return;
    if (obstacles[j].kind == Obstacle::Kind::circle) {
      near = !c.owns(j, {}) && in_window([&](double reach) {
               return detail::segment_clears_circle(obstacles[j].circle, reach, v, v);
             });
      return;
    }
    for (const ConvexPiece& piece : pieces[j]) {
      if (far(piece.box) || c.owns(j, *piece.vertices)) continue;
      if (in_window([&](double reach) { return detail::segment_clears_piece(*piece.vertices, reach, v, v); }))
        return void(near = true);
    }
  });
  return near;
}

// An isolated circle has no material within (its ring + r) of its centre, and its ring inside
// the free box: beyond the pinch window whenever the window is narrower than the ring's margin.
bool isolation_rules_out_pinch(const DiskCircle& c, double inflation) {
  return c.isolated && std::ldexp(inflation, 10) < c.grown * (1 / std::cos(kIsolationHalfAngle) - 1) / 2;
}

}  // namespace

std::vector<DiskCircle> disk_circles(const std::vector<Obstacle>& obstacles,
                                     const std::vector<std::vector<ConvexPiece>>& pieces, double r, double inflation,
                                     const std::optional<Box>& free_box) {
  std::vector<DiskCircle> out;
  std::vector<Box> boxes;  // each obstacle's, once: every circle's certificate scans them
  for (const Obstacle& o : obstacles) {
    boxes.push_back({INFINITY, INFINITY, -INFINITY, -INFINITY});
    extend(boxes.back(), o);
  }
  const BoxGrid grid(boxes);
  for (std::size_t i = 0; i < obstacles.size(); ++i) {
    const Obstacle& o = obstacles[i];
    if (o.kind == Obstacle::Kind::circle) {
      DiskCircle c;
      c.center = o.circle.center;
      c.radius = o.circle.radius + r;
      c.grown = c.radius + inflation;
      c.full = true;
      c.obstacle = i;
      c.isolated = inflation > 0 && isolated(c, obstacles, boxes, grid, pieces, r, free_box);
      c.near_pinch = inflation > 0 && !isolation_rules_out_pinch(c, inflation) &&
                     near_pinch(c, obstacles, boxes, grid, pieces, r, inflation, free_box);
      out.push_back(c);
      continue;
    }
    auto ring_circles = [&](const Ring& ring) {
      const std::size_t m = ring.size();
      for (std::size_t k = 0; k < m; ++k) {
        const Point u = ring[(k + m - 1) % m], v = ring[k], w = ring[(k + 1) % m];
        if (orientation(u, v, w) <= 0) continue;  // reflex or straight: no path bends there
        DiskCircle c;
        c.center = v;
        c.radius = r;
        c.grown = r + inflation;
        c.cone_from = unit({v.y - u.y, u.x - v.x});  // outward (right) normals: material on the left
        c.cone_to = unit({w.y - v.y, v.x - w.x});
        c.cone_start = std::atan2(c.cone_from.y, c.cone_from.x);
        c.cone_width = std::atan2(c.cone_from.x * c.cone_to.y - c.cone_from.y * c.cone_to.x,
                                  c.cone_from.x * c.cone_to.x + c.cone_from.y * c.cone_to.y);
        c.obstacle = i;
        c.isolated = inflation > 0 && isolated(c, obstacles, boxes, grid, pieces, r, free_box);
        c.near_pinch = inflation > 0 && !isolation_rules_out_pinch(c, inflation) &&
                       near_pinch(c, obstacles, boxes, grid, pieces, r, inflation, free_box);
        out.push_back(c);
      }
    };
    for (const Polygon& p : o.polygons) {
      ring_circles(p.outer);
      for (const Ring& h : p.holes) ring_circles(h);
    }
  }
  return out;
}

struct TangentGraph::Impl {
  std::vector<DiskCircle> circles;
  CentreGrid grid;  // after circles: made from them
  TangentGraph::SegmentTest segment_free;
  std::unique_ptr<std::atomic<PartnerList*>[]> lists;  // 2 per circle: side -1, side +1
  std::unique_ptr<std::atomic<std::uint8_t>[]> arc_state;  // 0 unknown, 1 all free, 2 not
  bool near_pinch = false;  // any circle's
  std::vector<std::vector<TangentGraph::FreeTangent>> free;  // per list, once adopted (else empty)

  Impl(std::vector<DiskCircle> c, TangentGraph::SegmentTest test)
      : circles(std::move(c)), grid(circles), segment_free(std::move(test)) {
    lists = std::make_unique<std::atomic<PartnerList*>[]>(2 * circles.size());
    arc_state = std::make_unique<std::atomic<std::uint8_t>[]>(circles.size());
    for (std::size_t i = 0; i < 2 * circles.size(); ++i) lists[i].store(nullptr);
    for (std::size_t i = 0; i < circles.size(); ++i) arc_state[i].store(0);
    near_pinch = std::any_of(circles.begin(), circles.end(), [](const DiskCircle& d) { return d.near_pinch; });
  }
  ~Impl() {
    for (std::size_t i = 0; i < 2 * circles.size(); ++i) delete lists[i].load();
  }

  static std::size_t slot(std::size_t i, int side) { return 2 * i + (side > 0); }

  const PartnerList& list(std::size_t i, int side) const {
    if (PartnerList* known = lists[slot(i, side)].load(std::memory_order_acquire)) return *known;
    auto fresh = std::make_unique<PartnerList>();
    Tangent t;
    auto consider = [&](std::size_t j) {
      if (j == i) return;
      for (int side_j : {-1, 1})
        if (TangentGraph::tangent(circles[i], side, circles[j], side_j, t))
          fresh->ids.push_back(static_cast<std::uint32_t>(j << 1 | (side_j > 0)));
    };
    const DiskCircle& c = circles[i];
    if (c.full || c.grown == 0) {  // exposed all round: partners anywhere
      for (std::size_t j = 0; j < circles.size(); ++j) consider(j);
    } else {
      static thread_local std::vector<char> near;
      grid.candidates(c, side, near);
      for (std::size_t j = 0; j < circles.size(); ++j)
        if (near[j]) consider(j);
    }
    fresh->state = std::make_unique<std::atomic<std::uint8_t>[]>(fresh->ids.size());
    for (std::size_t k = 0; k < fresh->ids.size(); ++k) fresh->state[k].store(0, std::memory_order_relaxed);
    PartnerList* expected = nullptr;
    // another thread may have built the same list meanwhile: keep one, both are equal
    if (lists[slot(i, side)].compare_exchange_strong(expected, fresh.get(), std::memory_order_acq_rel))
      return *fresh.release();
    return *expected;
  }

  // The circle whose own material a piece of an arc round circle i may skip: on grown circles
  // only (see arc_piece_free).
  const DiskCircle* skippable(std::size_t i) const {
    return circles[i].grown > circles[i].radius ? &circles[i] : nullptr;
  }

  // An arc's circumscribed polyline round circle i.
  bool polyline_free(std::size_t i, const std::vector<Point>& v) const {
    const DiskCircle* round = skippable(i);
    for (std::size_t k = 0; k + 1 < v.size(); ++k)
      if (!segment_free(v[k], v[k + 1], round)) return false;
    return v.size() != 1 || segment_free(v[0], v[0], round);
  }
};

TangentGraph::TangentGraph(std::vector<DiskCircle> circles, SegmentTest segment_free)
    : impl_(std::make_unique<Impl>(std::move(circles), std::move(segment_free))) {}
TangentGraph::~TangentGraph() = default;

std::size_t TangentGraph::size() const { return impl_->circles.size(); }
const DiskCircle& TangentGraph::circle(std::size_t i) const { return impl_->circles[i]; }

bool TangentGraph::near_pinch() const { return impl_->near_pinch; }

const std::vector<std::uint32_t>& TangentGraph::partners(std::size_t i, int side) const {
  return impl_->list(i, side).ids;
}

bool TangentGraph::visible(std::size_t i, int side, std::size_t k) const {
  const PartnerList& l = impl_->list(i, side);
  const std::uint8_t known = l.state[k].load(std::memory_order_relaxed);
  if (known) return known == 1;
  const std::uint32_t id = l.ids[k];
  Tangent t;
  tangent(impl_->circles[i], side, impl_->circles[id >> 1], (id & 1) ? 1 : -1, t);
  const bool free = impl_->segment_free(t.from_point, t.to_point, nullptr);
  l.state[k].store(free ? 1 : 2, std::memory_order_relaxed);
  return free;
}

bool TangentGraph::known_blocked(std::size_t i, int side, std::size_t k) const {
  return impl_->list(i, side).state[k].load(std::memory_order_relaxed) == 2;
}

const std::vector<TangentGraph::FreeTangent>* TangentGraph::free_tangents(std::size_t i, int side) const {
  return impl_->free.empty() ? nullptr : &impl_->free[Impl::slot(i, side)];
}

std::vector<std::vector<std::uint32_t>> TangentGraph::free_partner_ids(unsigned threads) const {
  const std::size_t lists = 2 * size();
  std::vector<std::vector<std::uint32_t>> out(lists);
  std::atomic<std::size_t> next{0};
  auto work = [&] {
    for (std::size_t l; (l = next++) < lists;) {
      const std::size_t i = l / 2;
      const int side = (l & 1) ? 1 : -1;
      const std::vector<std::uint32_t>& ids = partners(i, side);
      for (std::size_t k = 0; k < ids.size(); ++k)
        if (visible(i, side, k)) out[l].push_back(ids[k]);
    }
  };
  std::vector<std::thread> pool;
  for (unsigned t = 1; t < std::max(1u, threads); ++t) pool.emplace_back(work);
  work();
  for (std::thread& t : pool) t.join();
  return out;
}

void TangentGraph::adopt_free_partners(const std::vector<std::vector<std::uint32_t>>& free) {
  if (free.size() != 2 * size())
    throw std::invalid_argument(std::to_string(free.size()) + " tangent lists, the graph has " + std::to_string(2 * size()));
  std::vector<std::vector<FreeTangent>> lists(free.size());
  for (std::size_t l = 0; l < free.size(); ++l) {
    const DiskCircle& c = impl_->circles[l / 2];
    const int side = (l & 1) ? 1 : -1;
    for (std::size_t k = 0; k < free[l].size(); ++k) {
      const std::uint32_t id = free[l][k];
      FreeTangent f{id, {}};
      const bool ascending = k == 0 || free[l][k - 1] < id;
      if (!ascending || (id >> 1) >= size() || (id >> 1) == l / 2 ||
          !tangent(c, side, impl_->circles[id >> 1], (id & 1) ? 1 : -1, f.tangent))
        throw std::invalid_argument("tangent list " + std::to_string(l) + ": entry " + std::to_string(k) +
                                    " is no tangent of this graph");
      lists[l].push_back(f);
    }
  }
  impl_->free = std::move(lists);
}

bool TangentGraph::arc_free(std::size_t i, int side, double from, double swept) const {
  const DiskCircle& c = impl_->circles[i];
  if (!(swept > 1e-15) || c.isolated) return true;
  std::uint8_t state = impl_->arc_state[i].load(std::memory_order_relaxed);
  if (!state) {
    const std::vector<Point> whole = c.full ? arc_polyline(c, 1, 0, kTwoPi, kArcStep)
                                            : arc_polyline(c, 1, c.cone_start, c.cone_width, kArcStep);
    std::vector<Point> ring = whole;
    if (c.full && !ring.empty()) ring.push_back(ring.front());
    state = impl_->polyline_free(i, ring) ? 1 : 2;
    impl_->arc_state[i].store(state, std::memory_order_relaxed);
  }
  return state == 1 || impl_->polyline_free(i, arc_polyline(c, side, from, swept, kArcStep));
}

bool TangentGraph::arc_piece_free(std::size_t i, Point a, Point b) const {
  return impl_->segment_free(a, b, impl_->skippable(i));
}

}  // namespace psoplan
