#include "psoplan/search/corner_graph.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <utility>

#include "psoplan/geometry/configuration_space.h"
#include "psoplan/geometry/predicates.h"

namespace psoplan {
namespace {

// Partners of one corner and what is known of each edge: 0 not tested, 1 free, 2 blocked.
struct PartnerList {
  std::vector<std::uint32_t> ids;
  std::unique_ptr<std::atomic<std::uint8_t>[]> state;
};

struct KdNode {
  Box box;
  std::uint32_t begin, end;   // range in the permuted corner order
  std::uint32_t left, right;  // children, 0 for a leaf (node 0 is the root, never a child)
};

// Could the linear function f(w) = cross(w - u, c - u) take a value <= 0 on the box? Answered
// from the box's corners (a linear function's extremes), with a margin far above the rounding
// error, so "no" is certain and a region is never skipped wrongly.
bool certainly_positive(const Box& b, Point u, Point c, double sign) {
  const double ax = c.x - u.x, ay = c.y - u.y;
  double lowest = INFINITY, scale = 0;
  for (double x : {b.xmin, b.xmax})
    for (double y : {b.ymin, b.ymax}) {
      const double l = (x - u.x) * ay, r = (y - u.y) * ax;
      if (!std::isfinite(l) || !std::isfinite(r)) return false;  // (coordinates <= 1e150: never)
      lowest = std::min(lowest, sign * (l - r));
      scale = std::max(scale, std::abs(l) + std::abs(r));
    }
  return lowest > 1e-9 * scale + 1e-300;
}

}  // namespace

struct CornerGraph::Impl {
  const std::vector<ConfigurationSpace::Corner>& corners;
  std::function<bool(Point, Point)> segment_free;
  std::vector<std::uint32_t> order;  // corners permuted into k-d tree leaves
  std::vector<KdNode> nodes;
  std::unique_ptr<std::atomic<PartnerList*>[]> lists;
  std::vector<char> touching;  // per corner (empty: none)

  Impl(const std::vector<ConfigurationSpace::Corner>& all, std::function<bool(Point, Point)> test,
       std::vector<char> touching_corners)
      : corners(all), segment_free(std::move(test)), touching(std::move(touching_corners)) {
    lists = std::make_unique<std::atomic<PartnerList*>[]>(corners.size());
    for (std::size_t i = 0; i < corners.size(); ++i) lists[i].store(nullptr);
    order.resize(corners.size());
    for (std::uint32_t i = 0; i < order.size(); ++i) order[i] = i;
    if (!corners.empty()) build(0, static_cast<std::uint32_t>(order.size()));
  }

  ~Impl() {
    for (std::size_t i = 0; i < corners.size(); ++i) delete lists[i].load();
  }

  Point point(std::uint32_t corner) const { return corners[corner].p; }

  std::uint32_t build(std::uint32_t begin, std::uint32_t end) {
    const std::uint32_t id = static_cast<std::uint32_t>(nodes.size());
    nodes.push_back({Box{INFINITY, INFINITY, -INFINITY, -INFINITY}, begin, end, 0, 0});
    Box box = nodes[id].box;
    for (std::uint32_t i = begin; i < end; ++i) extend(box, point(order[i]));
    nodes[id].box = box;
    if (end - begin <= 8) return id;
    const bool by_x = box.xmax - box.xmin >= box.ymax - box.ymin;
    const std::uint32_t mid = begin + (end - begin) / 2;
    std::nth_element(order.begin() + begin, order.begin() + mid, order.begin() + end,
                     [&](std::uint32_t a, std::uint32_t b) {
                       const Point p = point(a), q = point(b);
                       return by_x ? (p.x < q.x || (p.x == q.x && a < b)) : (p.y < q.y || (p.y == q.y && a < b));
                     });
    const std::uint32_t left = build(begin, mid), right = build(mid, end);
    nodes[id].left = left;
    nodes[id].right = right;
    return id;
  }

  bool touches(std::uint32_t corner) const { return !touching.empty() && touching[corner]; }

  // A touching corner's pairs: every w whose direction from it enters none of its cells (a
  // segment that does is blocked; any other may be a shortest path's, through the pinch).
  bool leaves_freely(const ConfigurationSpace::Corner& c, Point w) const {
    for (const auto& [prev, next] : c.neighbours) {
      const int turn = orientation(c.p, prev, next);  // the cell's cone at c: from prev's side to next's
      if (turn != 0 && orientation(c.p, prev, w) == turn && orientation(c.p, next, w) == -turn) return false;
    }
    return true;
  }

  bool tangent(std::uint32_t corner, Point w) const {
    if (touches(corner)) return leaves_freely(corners[corner], w);
    const ConfigurationSpace::Corner& c = corners[corner];
    for (const auto& [prev, next] : c.neighbours)
      if (orientation(c.p, w, prev) * orientation(c.p, w, next) < 0) return false;
    return true;
  }

  // Every point of the box sees one cell's previous and next vertex of u strictly on opposite
  // sides: no corner in it can be tangent from u.
  bool region_excluded(std::uint32_t u, const Box& box) const {
    const ConfigurationSpace::Corner& c = corners[u];
    if (touches(u)) {  // the box certainly inside one cell's cone at u (leaves_freely)
      for (const auto& [prev, next] : c.neighbours) {
        const int turn = orientation(c.p, prev, next);
        if (turn != 0 && certainly_positive(box, c.p, prev, -turn) && certainly_positive(box, c.p, next, turn))
          return true;
      }
      return false;
    }
    for (const auto& [prev, next] : c.neighbours)
      for (double s : {1.0, -1.0})
        if (certainly_positive(box, c.p, prev, s) && certainly_positive(box, c.p, next, -s)) return true;
    return false;
  }

  void collect(std::uint32_t u, std::uint32_t node, std::vector<std::uint32_t>& out) const {
    const KdNode& n = nodes[node];
    if (region_excluded(u, n.box)) return;
    if (!n.left) {
      for (std::uint32_t i = n.begin; i < n.end; ++i) {
        const std::uint32_t w = order[i];
        if (w != u && tangent(u, point(w)) && tangent(w, point(u))) out.push_back(w);
      }
      return;
    }
    collect(u, n.left, out);
    collect(u, n.right, out);
  }

  const PartnerList& list(std::size_t u) const {
    if (PartnerList* known = lists[u].load(std::memory_order_acquire)) return *known;
    auto fresh = std::make_unique<PartnerList>();
    collect(static_cast<std::uint32_t>(u), 0, fresh->ids);
    std::sort(fresh->ids.begin(), fresh->ids.end());
    fresh->state = std::make_unique<std::atomic<std::uint8_t>[]>(fresh->ids.size());
    for (std::size_t k = 0; k < fresh->ids.size(); ++k) fresh->state[k].store(0, std::memory_order_relaxed);
    PartnerList* expected = nullptr;
    // another thread may have built the same list meanwhile: keep one, both are equal
    if (lists[u].compare_exchange_strong(expected, fresh.get(), std::memory_order_acq_rel))
      return *fresh.release();
    return *expected;
  }
};

CornerGraph::CornerGraph(const std::vector<ConfigurationSpace::Corner>& corners,
                         std::function<bool(Point, Point)> segment_free, std::vector<char> touching)
    : impl_(std::make_unique<Impl>(corners, std::move(segment_free), std::move(touching))) {}
CornerGraph::~CornerGraph() = default;

std::size_t CornerGraph::size() const { return impl_->corners.size(); }
Point CornerGraph::point(std::size_t corner) const { return impl_->corners[corner].p; }

const std::vector<std::uint32_t>& CornerGraph::partners(std::size_t corner) const {
  return impl_->list(corner).ids;
}

bool CornerGraph::visible(std::size_t corner, std::size_t k) const {
  const PartnerList& l = impl_->list(corner);
  const std::uint8_t known = l.state[k].load(std::memory_order_relaxed);
  if (known) return known == 1;
  const std::uint32_t w = l.ids[k];
  const bool free = impl_->segment_free(impl_->corners[corner].p, impl_->corners[w].p);
  l.state[k].store(free ? 1 : 2, std::memory_order_relaxed);
  // the same edge seen from its other end, if that list exists already
  if (const PartnerList* other = impl_->lists[w].load(std::memory_order_acquire)) {
    auto it = std::lower_bound(other->ids.begin(), other->ids.end(), static_cast<std::uint32_t>(corner));
    if (it != other->ids.end() && *it == corner)
      other->state[it - other->ids.begin()].store(free ? 1 : 2, std::memory_order_relaxed);
  }
  return free;
}

bool CornerGraph::tangent_at(std::size_t corner, Point p) const {
  return impl_->tangent(static_cast<std::uint32_t>(corner), p);
}

void CornerGraph::tangent_towards(Point p, std::vector<std::uint32_t>& out) const {
  out.clear();
  for (std::uint32_t i = 0; i < impl_->corners.size(); ++i)
    if (impl_->tangent(i, p)) out.push_back(i);
}

}  // namespace psoplan
