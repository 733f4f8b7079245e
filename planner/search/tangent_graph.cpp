// The true disk's visibility graph over the certified circles (psoplan/geometry/disk_circles.h):
// their partner lists by region, what is known of each tangent (tested once, kept), the convex
// rings whose inner tangents need no computing, and the arc tests. How a search walks the
// circles, apart from what they are.
#include "psoplan/search/tangent_graph.h"

#include <algorithm>
#include <array>
#include <atomic>
#include <cmath>
#include <stdexcept>
#include <thread>
#include <utility>

#include "psoplan/geometry/box_grid.h"
#include "psoplan/search/graphs.h"

namespace psoplan {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kTwoPi = 2 * kPi;
// arc of a circle, tested once, and a part of one that is not all free); the planner's own
// output is tested piece by piece again.
constexpr double kArcStep = kIsolationHalfAngle;

using Region = TangentGraph::Region;
constexpr std::uint32_t kNoRegion = TangentGraph::kNoRegion;

// The convex rings: runs of consecutive circles that are the convex vertices of one convex
// polygon, in order. Between two circles i, j of such a ring that are not neighbours on it,
// tangent() finds no tangent, proven (so a search need not compute the ring's n^2 of them):
//  - sides alike: both ends touch at the same direction w (tangent(): wa = wb), which in_cone
//    passes only within asin(kSlack) (+ rounding) of each cone. The cones tile the directions
//    (each begins where the one before ends, and they turn once round), so two cones that are
//    not neighbours lie apart by a whole cone between them on either side: at least the ring's
//    narrowest, which must be kMinRingTurn, far above 2 kSlack.
//  - sides opposed: the centres lie on both sides of the line, w pointing from i's centre
//    towards j's: w . (cj - ci) = gi + gj. A direction w' in i's cone has w' . (cj - ci) <= 0
//    (the polygon is convex: i is its vertex furthest along w'), so w within kSlack of it gives
//    w . (cj - ci) <= kSlack |cj - ci| (+ rounding): refused when the two grown radii exceed
//    kRingReach times the ring's centres' box diagonal.
// Anything else (a hole, a reflex vertex, a nearly straight one, a tiny robot on a huge
// polygon) is no ring: its tangents are computed as before.
constexpr double kMinRingTurn = 1e-7;   // radians: 100 times 2 kSlack
constexpr double kRingReach = 1e-8;     // 10 times kSlack
constexpr std::uint32_t kNoRing = kNoRegion;  // (as a Region's ring)

struct ConvexRings {
  std::vector<std::uint32_t> ring, prev, next;  // per circle: its ring's first circle (or kNoRing), neighbours

  explicit ConvexRings(const std::vector<DiskCircle>& c)
      : ring(c.size(), kNoRing), prev(c.size(), kNoRing), next(c.size(), kNoRing) {
    for (std::size_t a = 0, b; a < c.size(); a = b) {
      for (b = a + 1; b < c.size() && c[b].obstacle == c[a].obstacle && !c[b].full;) ++b;
      if (!c[a].full && is_ring(c, a, b))
        for (std::size_t k = a; k < b; ++k) {
          ring[k] = static_cast<std::uint32_t>(a);
          prev[k] = static_cast<std::uint32_t>(k == a ? b - 1 : k - 1);
          next[k] = static_cast<std::uint32_t>(k + 1 == b ? a : k + 1);
        }
    }
  }
  bool refuses(std::size_t i, std::size_t j) const {
    return ring[i] != kNoRing && ring[j] == ring[i] && j != prev[i] && j != next[i];
  }

 private:
  static bool is_ring(const std::vector<DiskCircle>& c, std::size_t a, std::size_t b) {
    const std::size_t m = b - a;
    if (m < 4) return false;  // (a triangle's vertices are all neighbours)
    double turn = 0, least_grown = INFINITY;
    Box box{c[a].center.x, c[a].center.y, c[a].center.x, c[a].center.y};
    for (std::size_t k = a; k < b; ++k) {
      const DiskCircle& u = c[k];
      const DiskCircle& v = c[k + 1 == b ? a : k + 1];
      if (!(u.cone_width >= kMinRingTurn && u.cone_width < 3)) return false;
      // the edge from u to v: its outward normal ends u's cone and begins v's, and runs along it
      if (!(u.cone_to.x == v.cone_from.x && u.cone_to.y == v.cone_from.y)) return false;
      const Point e{v.center.x - u.center.x, v.center.y - u.center.y};
      const double along = -u.cone_to.y * e.x + u.cone_to.x * e.y, across = u.cone_to.x * e.x + u.cone_to.y * e.y;
      if (!(along > 0 && std::abs(across) <= 1e-12 * along)) return false;
      turn += u.cone_width;
      least_grown = std::min(least_grown, u.grown);
      extend(box, u.center);
    }
    const double diagonal = std::hypot(box.xmax - box.xmin, box.ymax - box.ymin);
    return std::abs(turn - kTwoPi) < 1 && 2 * least_grown > kRingReach * diagonal;
  }
};

// The regions (tangent_graph.h): a uniform grid over the centres, about 16 a cell (measured on
// random fields: 8 and 32 are slower), whose non-empty cells are the leaves, and above them a
// quadtree of the cells (a node with one child is that child). The root is nodes[0].
struct RegionTree {
  std::vector<Region> nodes;
  std::vector<std::uint32_t> circles;   // the leaves' circles
  std::vector<std::uint32_t> leaf_of;   // per circle: its leaf's number (leaves in the tree's order)
  std::uint32_t leaves = 0;
  // The slack of the wedge test: far above the cone test's (1e-9 radians over the extent) and
  // rounding.
  double slack = 0;

  RegionTree(const std::vector<DiskCircle>& c, const ConvexRings& rings) {
    leaf_of.assign(c.size(), 0);
    if (c.empty()) return;
    Box box{c[0].center.x, c[0].center.y, c[0].center.x, c[0].center.y};
    for (const DiskCircle& d : c) extend(box, d.center);
    slack = 1e-6 * (std::hypot(box.xmax - box.xmin, box.ymax - box.ymin) + std::abs(box.xmin) +
                    std::abs(box.ymin) + std::abs(box.xmax) + std::abs(box.ymax));
    const std::size_t side = static_cast<std::size_t>(std::clamp(std::sqrt(c.size() / 16.0), 1.0, 256.0));
    const double w = (box.xmax - box.xmin) / side, h = (box.ymax - box.ymin) / side;
    auto at = [&](double v, double lo, double step) {
      const double k = step > 0 ? std::floor((v - lo) / step) : 0;
      return static_cast<std::size_t>(std::clamp(k, 0.0, static_cast<double>(side - 1)));
    };
    std::vector<std::vector<std::uint32_t>> cells(side * side);
    for (std::size_t i = 0; i < c.size(); ++i)
      cells[at(c[i].center.y, box.ymin, h) * side + at(c[i].center.x, box.xmin, w)].push_back(
          static_cast<std::uint32_t>(i));
    nodes.emplace_back();  // the root's place
    const std::uint32_t root = build(c, rings, cells, side, 0, side, 0, side);
    nodes[0] = nodes[root];  // (the copy at `root` is never reached: no node has it as a child)
  }

 private:
  std::uint32_t build(const std::vector<DiskCircle>& c, const ConvexRings& rings,
                      const std::vector<std::vector<std::uint32_t>>& cells, std::size_t side, std::size_t x0,
                      std::size_t x1, std::size_t y0, std::size_t y1) {
    Region r;
    r.disks = r.centres = {INFINITY, INFINITY, -INFINITY, -INFINITY};
    if (x1 - x0 == 1 && y1 - y0 == 1) {
      const std::vector<std::uint32_t>& here = cells[y0 * side + x0];
      if (here.empty()) return kNoRegion;
      r.first = static_cast<std::uint32_t>(circles.size());
      r.count = static_cast<std::uint32_t>(here.size());
      r.leaf_from = leaves;
      r.leaf_to = leaves + 1;
      r.ring = rings.ring[here[0]];
      for (std::uint32_t i : here) {
        if (rings.ring[i] != r.ring) r.ring = kNoRegion;
        const DiskCircle& d = c[i];
        circles.push_back(i);
        leaf_of[i] = leaves;
        extend(r.centres, d.center);
        extend(r.disks, grown_box(d.center, d.center, d.grown));
        r.max_grown = std::max(r.max_grown, d.grown);
      }
      ++leaves;
    } else {
      const std::size_t xm = x1 - x0 > 1 ? (x0 + x1) / 2 : x1, ym = y1 - y0 > 1 ? (y0 + y1) / 2 : y1;
      std::size_t n = 0;
      for (auto [ya, yb] : {std::pair{y0, ym}, std::pair{ym, y1}})
        for (auto [xa, xb] : {std::pair{x0, xm}, std::pair{xm, x1}}) {
          if (xa == xb || ya == yb) continue;
          const std::uint32_t k = build(c, rings, cells, side, xa, xb, ya, yb);
          if (k != kNoRegion) r.child[n++] = k;
        }
      if (n <= 1) return n ? r.child[0] : kNoRegion;
      r.leaf_from = nodes[r.child[0]].leaf_from;
      r.leaf_to = nodes[r.child[n - 1]].leaf_to;  // (the children's leaves, numbered in turn)
      r.ring = nodes[r.child[0]].ring;
      for (std::size_t k = 0; k < n; ++k) {
        const Region& child = nodes[r.child[k]];
        if (child.ring != r.ring) r.ring = kNoRegion;
        extend(r.centres, child.centres);
        extend(r.disks, child.disks);
        r.max_grown = std::max(r.max_grown, child.max_grown);
      }
    }
    nodes.push_back(r);
    return static_cast<std::uint32_t>(nodes.size() - 1);
  }
};

// What is known of each tangent of each partner list (TangentGraph::Known: 0 nothing, 1 free,
// 2 blocked, 3 no tangent there). Per list,
// made on its first test: a row of blocks, one per 16 leaves, each made on the first test of a
// tangent to a circle in it (a search tests the tangents of a few regions of a few lists).
class TangentMemo {
 public:
  static constexpr std::uint32_t kLeavesPerBlock = 16;

  TangentMemo(const RegionTree& tree, std::size_t circles) : lists_(2 * circles) {
    block_size_.assign(tree.leaves / kLeavesPerBlock + 1, 0);
    at_.resize(circles);
    for (std::uint32_t i : tree.circles) {
      const std::uint32_t b = tree.leaf_of[i] / kLeavesPerBlock;
      at_[i] = {b, block_size_[b]};
      block_size_[b] += 2;
    }
    rows_ = std::make_unique<std::atomic<Row>[]>(lists_);
    for (std::size_t l = 0; l < lists_; ++l) rows_[l].store(nullptr);
  }
  ~TangentMemo() {
    for (std::size_t l = 0; l < lists_; ++l)
      if (Row row = rows_[l].load()) {
        for (std::size_t b = 0; b < block_size_.size(); ++b) delete[] row[b].load();
        delete[] row;
      }
  }
  TangentMemo(const TangentMemo&) = delete;
  TangentMemo& operator=(const TangentMemo&) = delete;

  // The states of the circles from region_circles[first] on (a leaf's: one block, in order),
  // two each (side -1, +1), or nullptr while none of the block's is known.
  const std::atomic<std::uint8_t>* states_from(std::size_t list, std::uint32_t circle) const {
    const Row row = rows_[list].load(std::memory_order_acquire);
    if (!row) return nullptr;
    const Where w = at_[circle];
    const Block* block = row[w.block].load(std::memory_order_acquire);
    return block ? block + w.offset : nullptr;
  }
  std::uint8_t get(std::size_t list, std::uint32_t partner) const {
    const Block* states = states_from(list, partner >> 1);
    return states ? states[partner & 1].load(std::memory_order_relaxed) : 0;
  }
  void set(std::size_t list, std::uint32_t partner, std::uint8_t state) {
    const Where w = at_[partner >> 1];
    Block* block = made(made(rows_[list], block_size_.size())[w.block], block_size_[w.block]);
    block[w.offset + (partner & 1)].store(state, std::memory_order_relaxed);
  }

 private:
  using Block = std::atomic<std::uint8_t>;
  using Row = std::atomic<Block*>*;
  struct Where {
    std::uint32_t block, offset;
  };
  // The array at `slot`, made (zeroed) if none yet; another thread may make it meanwhile: one
  // is kept.
  template <class T>
  static std::atomic<T>* made(std::atomic<std::atomic<T>*>& slot, std::size_t n) {
    if (std::atomic<T>* known = slot.load(std::memory_order_acquire)) return known;
    auto* fresh = new std::atomic<T>[n];
    for (std::size_t k = 0; k < n; ++k) fresh[k].store(T{}, std::memory_order_relaxed);
    std::atomic<T>* expected = nullptr;
    if (slot.compare_exchange_strong(expected, fresh, std::memory_order_acq_rel)) return fresh;
    delete[] fresh;
    return expected;
  }
  std::size_t lists_;
  std::vector<std::uint32_t> block_size_;  // states per block
  std::vector<Where> at_;                  // per circle: its two states' place
  std::unique_ptr<std::atomic<Row>[]> rows_;
};

}  // namespace

struct TangentGraph::Impl {
  std::vector<DiskCircle> circles;
  ConvexRings rings;  // after circles: made from them
  RegionTree tree;    // after rings
  ExactSegmentTest test;  // the C-space's
  TangentMemo memo;  // after tree
  std::unique_ptr<std::atomic<std::uint8_t>[]> arc_state;  // 0 unknown, 1 all free, 2 not
  bool tight = false, unresolved = false;  // any circle's
  std::vector<std::vector<TangentGraph::FreeTangent>> free;  // per list, once adopted (else empty)
  // Per list: its partners as one list (flat_partners), kLarge when it is searched by region,
  // nullptr until decided; and how often flat_partners was asked for it before that.
  std::unique_ptr<std::atomic<const std::vector<std::uint32_t>*>[]> flat;
  std::unique_ptr<std::atomic<std::uint8_t>[]> asked;
  // What is known of the tangents from a ring's circle to its two neighbours, per list 4 (prev,
  // next; side -1, +1): kept here, not in the memo, whose blocks hold a leaf's circles each (a
  // search round a polygon of many vertices would make one per list it expands).
  std::unique_ptr<std::atomic<std::uint8_t>[]> ring_known;
  static inline const std::vector<std::uint32_t> kLarge{};

  Impl(std::vector<DiskCircle> c, ExactSegmentTest segment_test)
      : circles(std::move(c)), rings(circles), tree(circles, rings), test(std::move(segment_test)),
        memo(tree, circles.size()) {
    // (a search packs a partner as 2 j + side, below 2^31: its queue marks regions with the top bit)
    if (circles.size() >= (std::size_t(1) << 29)) throw std::length_error("tangent graph: too many circles");
    arc_state = std::make_unique<std::atomic<std::uint8_t>[]>(circles.size());
    for (std::size_t i = 0; i < circles.size(); ++i) arc_state[i].store(0);
    tight = std::any_of(circles.begin(), circles.end(), [](const DiskCircle& d) { return d.tight; });
    unresolved = std::any_of(circles.begin(), circles.end(), [](const DiskCircle& d) { return d.unresolved; });
    flat = std::make_unique<std::atomic<const std::vector<std::uint32_t>*>[]>(2 * circles.size());
    asked = std::make_unique<std::atomic<std::uint8_t>[]>(2 * circles.size());
    for (std::size_t l = 0; l < 2 * circles.size(); ++l) flat[l].store(nullptr), asked[l].store(0);
    ring_known = std::make_unique<std::atomic<std::uint8_t>[]>(8 * circles.size());
    for (std::size_t l = 0; l < 8 * circles.size(); ++l) ring_known[l].store(0);
  }
  // The state of the tangent from (i, side) to `partner` if that is a ring neighbour's, else nullptr.
  std::atomic<std::uint8_t>* ring_state(std::size_t i, int side, std::uint32_t partner) const {
    const std::uint32_t j = partner >> 1;
    if (rings.ring[i] == kNoRing || (j != rings.prev[i] && j != rings.next[i])) return nullptr;
    return &ring_known[4 * slot(i, side) + 2 * (j == rings.next[i]) + (partner & 1)];
  }
  ~Impl() {
    for (std::size_t l = 0; l < 2 * circles.size(); ++l)
      if (const std::vector<std::uint32_t>* f = flat[l].load(); f != &kLarge) delete f;
  }
  Impl(const Impl&) = delete;
  Impl& operator=(const Impl&) = delete;

  // How many circles the regions that may hold partners of (i, side) hold, counted up to `most`
  // (then more than it).
  std::size_t candidates(std::size_t i, int side, std::size_t most) const {
    std::size_t n = 0;
    for_leaves(i, side, 0, [&](const Region& leaf) { return (n += leaf.count) <= most; });
    return n;
  }

  static std::size_t slot(std::size_t i, int side) { return 2 * i + (side > 0); }

  bool segment_free(Point a, Point b, const DiskCircle* round, RecentBlockers* recent) const {
    return recent ? recent->segment_free(test, a, b, round) : test(a, b, round, nullptr);
  }

  // A tangent's segment, tested exactly. One along a door's line (both ends at contacts on the
  // same line, or the zero-length tangent between two touching circles) is tested as a route
  // through it is made: a piece exactly on the line, a little beyond both ends.
  bool tangent_free(std::size_t i, int side, std::uint32_t partner, RecentBlockers* recent = nullptr) const {
    Tangent t;
    const int side_j = (partner & 1) ? 1 : -1;
    disk_tangent(circles[i], side, circles[partner >> 1], side_j, t);
    if (const std::optional<bool> along = along_door(circles[i], side, circles[partner >> 1], t))
      return *along;
    return segment_free(t.from_point, t.to_point, nullptr, recent);
  }
  // nullopt: the tangent is not along a door's line
  std::optional<bool> along_door(const DiskCircle& a, int side, const DiskCircle& b, const Tangent& t) const {
    if (!a.contacts || !b.contacts) return std::nullopt;
    const DiskContact* ka = contact_at(a, t.from_dir);
    const DiskContact* kb = ka ? contact_at(b, t.to_dir) : nullptr;
    if (!kb || !same_line(*ka->line, *kb->line)) return std::nullopt;
    const Point u = travel_direction(ka->dir, side);  // along the line, leaving a
    const double step = std::ldexp(std::min(a.radius, b.radius), -12);
    const std::optional<Point> p = snap_onto(*ka->line, {ka->point.x - step * u.x, ka->point.y - step * u.y});
    const std::optional<Point> q = snap_onto(*ka->line, {kb->point.x + step * u.x, kb->point.y + step * u.y});
    return p && q && segment_free(*p, *q, nullptr, nullptr);
  }

  // f(leaf) for every leaf under `region` that may hold partners of (i, side), until f returns
  // false (then false).
  template <class F>
  bool for_leaves(std::size_t i, int side, std::uint32_t region, F f) const {
    const Region& r = tree.nodes[region];
    if (!may_hold(i, side, r)) return true;
    if (r.leaf()) return f(r);
    for (std::uint32_t child : r.child)
      if (child != kNoRegion && !for_leaves(i, side, child, f)) return false;
    return true;
  }

  // A tangent leaving circle a turning `side` at w (a unit direction in a's cone) runs along
  // side * (w turned a quarter counter-clockwise); the partner's centre is a.center +
  // (a.grown -+ b.grown) w + L times that direction (L >= 0). So every partner's centre lies
  // within a.grown + b.grown of the wedge of those directions from a's centre. A region is
  // skipped only when its centres' box lies farther than that (with a wide margin for the cone
  // test's slack and rounding) outside one of the wedge's two edges.
  bool may_hold(std::size_t i, int side, const Region& r) const {
    const DiskCircle& a = circles[i];
    if (a.full || a.grown == 0) return true;  // exposed all round: partners anywhere
    if (ring_refuses(i, r)) return false;
    auto turned = [side](Point w) { return Point{-side * w.y, side * w.x}; };
    const Point u1 = turned(a.cone_from), u2 = turned(a.cone_to);
    const double margin = a.grown + r.max_grown + tree.slack;
    const double x0 = r.centres.xmin - a.center.x, y0 = r.centres.ymin - a.center.y;
    const double x1 = r.centres.xmax - a.center.x, y1 = r.centres.ymax - a.center.y;
    // the most any corner lies inside each edge: the wedge is cross(u1, p) >= 0, cross(p, u2) >= 0
    auto most = [&](auto f) { return std::max({f(x0, y0), f(x1, y0), f(x0, y1), f(x1, y1)}); };
    if (most([&](double x, double y) { return u1.x * y - u1.y * x; }) < -margin) return false;
    return most([&](double x, double y) { return x * u2.y - y * u2.x; }) >= -margin;
  }

  // Is every circle in r one i has no tangent to (ConvexRings: its own ring's, not its neighbours)?
  bool ring_refuses(std::size_t i, const Region& r) const {
    if (rings.ring[i] == kNoRing || r.ring != rings.ring[i]) return false;
    auto under = [&](std::uint32_t j) { return r.leaf_from <= tree.leaf_of[j] && tree.leaf_of[j] < r.leaf_to; };
    return !under(rings.prev[i]) && !under(rings.next[i]);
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
      if (!segment_free(v[k], v[k + 1], round, nullptr)) return false;
    return v.size() != 1 || segment_free(v[0], v[0], round, nullptr);
  }
};

TangentGraph::TangentGraph(std::vector<DiskCircle> circles, ExactSegmentTest segment_free)
    : impl_(std::make_unique<Impl>(std::move(circles), std::move(segment_free))) {}
TangentGraph::~TangentGraph() = default;

std::size_t TangentGraph::size() const { return impl_->circles.size(); }
const DiskCircle& TangentGraph::circle(std::size_t i) const { return impl_->circles[i]; }

bool TangentGraph::tight() const { return impl_->tight; }
bool TangentGraph::unresolved() const { return impl_->unresolved; }

std::vector<std::uint32_t> TangentGraph::partners(std::size_t i, int side) const {
  std::vector<std::uint32_t> out;
  if (impl_->tree.nodes.empty()) return out;
  Tangent t;
  impl_->for_leaves(i, side, 0, [&](const Region& leaf) {
    for (std::uint32_t k = leaf.first; k < leaf.first + leaf.count; ++k) {
      const std::uint32_t j = impl_->tree.circles[k];
      if (impl_->rings.refuses(i, j)) continue;
      for (int side_j : {-1, 1})
        if (j != i && disk_tangent(impl_->circles[i], side, impl_->circles[j], side_j, t)) out.push_back(j << 1 | (side_j > 0));
    }
    return true;
  });
  std::sort(out.begin(), out.end());
  return out;
}

bool TangentGraph::visible(std::size_t i, int side, std::uint32_t partner, RecentBlockers* recent) const {
  const std::size_t list = Impl::slot(i, side);
  std::atomic<std::uint8_t>* ring = impl_->ring_state(i, side, partner);
  if (const std::uint8_t known = ring ? ring->load(std::memory_order_relaxed) : impl_->memo.get(list, partner))
    return known == static_cast<std::uint8_t>(Known::free);
  const bool free = impl_->tangent_free(i, side, partner, recent);
  const auto state = static_cast<std::uint8_t>(free ? Known::free : Known::blocked);
  if (ring) ring->store(state, std::memory_order_relaxed);
  else impl_->memo.set(list, partner, state);
  return free;
}

TangentGraph::Known TangentGraph::known(std::size_t i, int side, std::uint32_t partner) const {
  if (const std::atomic<std::uint8_t>* ring = impl_->ring_state(i, side, partner))
    return static_cast<Known>(ring->load(std::memory_order_relaxed));
  return static_cast<Known>(impl_->memo.get(Impl::slot(i, side), partner));
}

void TangentGraph::note_absent(std::size_t i, int side, std::uint32_t partner) const {
  const auto absent = static_cast<std::uint8_t>(Known::absent);
  if (std::atomic<std::uint8_t>* ring = impl_->ring_state(i, side, partner)) ring->store(absent, std::memory_order_relaxed);
  else impl_->memo.set(Impl::slot(i, side), partner, absent);
}

bool TangentGraph::refuses_tangent(std::size_t i, std::size_t j) const { return impl_->rings.refuses(i, j); }

const std::vector<std::uint32_t>* TangentGraph::flat_partners(std::size_t i, int side) const {
  std::atomic<const std::vector<std::uint32_t>*>& slot = impl_->flat[Impl::slot(i, side)];
  const std::vector<std::uint32_t>* known = slot.load(std::memory_order_acquire);
  if (!known) {
    // (a list expanded once or twice is searched by region: a one-shot query on a large field
    // reaches a few regions of most lists; one expanded again and again, by the queries of a
    // batch on one map, is worth making whole once)
    if (impl_->asked[Impl::slot(i, side)].fetch_add(1, std::memory_order_relaxed) + 1u < kFlatAfter) return nullptr;
    const bool small = impl_->candidates(i, side, kFlatCandidates) <= kFlatCandidates;
    auto* fresh = small ? new std::vector<std::uint32_t>(partners(i, side)) : &Impl::kLarge;
    // another thread may have made the same list meanwhile: one is kept, both are equal
    if (slot.compare_exchange_strong(known, fresh, std::memory_order_acq_rel)) known = fresh;
    else if (fresh != &Impl::kLarge) delete fresh;
  }
  return known == &Impl::kLarge ? nullptr : known;
}

const std::vector<TangentGraph::Region>& TangentGraph::regions() const { return impl_->tree.nodes; }
const std::vector<std::uint32_t>& TangentGraph::region_circles() const { return impl_->tree.circles; }
const std::atomic<std::uint8_t>* TangentGraph::known_in_leaf(std::size_t i, int side, const Region& leaf) const {
  return impl_->memo.states_from(Impl::slot(i, side), impl_->tree.circles[leaf.first]);
}

bool TangentGraph::may_hold_partners(std::size_t i, int side, const Region& r) const {
  return impl_->may_hold(i, side, r);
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
      // tested here, not kept: each once, and the lists are adopted whole
      for (std::uint32_t id : partners(i, side))
        if (impl_->tangent_free(i, side, id)) out[l].push_back(id);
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
          !disk_tangent(c, side, impl_->circles[id >> 1], (id & 1) ? 1 : -1, f.tangent))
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
    std::optional<std::vector<Point>> ring = c.full ? turn_polyline(c, 1, 0, kTwoPi, kArcStep)
                                                    : turn_polyline(c, 1, c.cone_start, c.cone_width, kArcStep);
    if (ring && c.full && !ring->empty()) ring->push_back(ring->front());
    state = ring && impl_->polyline_free(i, *ring) ? 1 : 2;
    impl_->arc_state[i].store(state, std::memory_order_relaxed);
  }
  if (state == 1) return true;
  // refined where a piece is blocked: an arc past a door a hair wider than 2r is free, though
  // pieces of kArcStep stick out into the door's far side
  const DiskCircle* round = impl_->skippable(i);
  const PieceTest piece_free = [&](Point a, Point b) { return impl_->segment_free(a, b, round, nullptr); };
  return turn_polyline(c, side, from, swept, kArcStep, nullptr, nullptr, piece_free, least_half_angle(c)).has_value();
}

std::optional<bool> TangentGraph::point_tangent_along_door(std::size_t i, int side, Point dir, Point end,
                                                           bool end_first) const {
  const DiskCircle& c = impl_->circles[i];
  if (!c.contacts) return std::nullopt;
  const DiskContact* k = contact_at(c, dir);
  if (!k) return std::nullopt;
  const ExactLine& l = *k->line;
  if (!on_line(l, end)) return std::nullopt;
  // beyond the contact, away from `end`: onwards when the end comes first
  const Point u = travel_direction(k->dir, side);
  const double step = std::ldexp(c.radius, -12) * (end_first ? 1 : -1);
  const std::optional<Point> p = snap_onto(l, {k->point.x + step * u.x, k->point.y + step * u.y});
  return p && impl_->segment_free(end, *p, nullptr, nullptr);
}

bool TangentGraph::arc_piece_free(std::size_t i, Point a, Point b) const {
  return impl_->segment_free(a, b, impl_->skippable(i), nullptr);
}

}  // namespace psoplan
