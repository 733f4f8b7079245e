#include "disk_route.h"

#include "psoplan/search/graphs.h"
#include "psoplan/search/lazy_astar.h"
#include "detour_bound.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <utility>

namespace psoplan {
namespace {

constexpr std::uint32_t kNone = std::numeric_limits<std::uint32_t>::max();
constexpr double kInf = std::numeric_limits<double>::infinity();

DiskCircle point_circle(Point p) {
  DiskCircle c;
  c.center = p;
  return c;
}

// A set of 64-bit keys (open addressing, behind a one-hash bit filter: most lookups are of
// keys not in it), emptied by erasing what was put in: kept from one search to the next, it
// costs what a search used.
class KeySet {
 public:
  bool contains(std::uint64_t key) const {
    const std::uint64_t mixed = key * 0x9e3779b97f4a7c15ull;
    if (!(filter_[(mixed >> 6) & (kFilterWords - 1)] >> (mixed & 63) & 1)) return false;
    for (std::size_t at = home(mixed);; at = (at + 1) & (slots_.size() - 1)) {
      if (slots_[at] == key + 1) return true;
      if (slots_[at] == 0) return false;
    }
  }
  void insert(std::uint64_t key) {
    if (2 * (keys_.size() + 1) > slots_.size()) grow();
    const std::uint64_t mixed = key * 0x9e3779b97f4a7c15ull;
    std::size_t at = home(mixed);
    for (; slots_[at] != 0; at = (at + 1) & (slots_.size() - 1))
      if (slots_[at] == key + 1) return;
    slots_[at] = key + 1;  // (0: empty)
    filter_[(mixed >> 6) & (kFilterWords - 1)] |= std::uint64_t(1) << (mixed & 63);
    keys_.push_back(key);
  }
  void clear() {
    for (std::uint64_t key : keys_) {
      const std::uint64_t mixed = key * 0x9e3779b97f4a7c15ull;
      filter_[(mixed >> 6) & (kFilterWords - 1)] = 0;
      for (std::size_t at = home(mixed);; at = (at + 1) & (slots_.size() - 1))
        if (std::exchange(slots_[at], 0) == 0) break;
    }
    keys_.clear();
  }

 private:
  static constexpr std::size_t kFilterWords = 1024;  // 65,536 bits
  std::size_t home(std::uint64_t mixed) const { return static_cast<std::size_t>(mixed >> 32) & (slots_.size() - 1); }
  void grow() {
    std::vector<std::uint64_t> keys = std::move(keys_);
    slots_.assign(std::max<std::size_t>(1024, 2 * slots_.size()), 0);
    keys_.clear();
    for (std::uint64_t key : keys) insert(key);
  }
  std::vector<std::uint64_t> slots_;  // key + 1, or 0
  std::vector<std::uint64_t> keys_;
  // a key's bit set: maybe in the set (on the heap: the Scratch that holds this set is
  // thread_local, and a large thread-local block does not fit the static TLS of the Python module)
  std::vector<std::uint64_t> filter_ = std::vector<std::uint64_t>(kFilterWords);
};

// A search state: arrived at `circle` (turning `side`) by one tangent segment, or the start or
// the goal (circle kNone).
struct State {
  std::uint32_t circle = kNone;
  int side = 1;
  Point dir;         // arrival direction on the circle (unit, from its centre)
  double angle = NAN;  // dir's angle, an arc's start: computed once, on the first arc test
  Point at;          // arrival point
  double g = kInf;
  std::uint32_t parent = kNone;
  double swept = 0;  // at the parent's circle
  Point leave;                        // the tangent's start on the parent's circle
};

// A* over arrivals, lazily: an offer (a tangent from an expanded state) is a heap entry only;
// its state is made when the offer is taken, the first time its arrival is taken (the
// cheapest: one arrival point, one heuristic value). Most offers are never taken, so the arc
// along the parent's circle and the tangent are both tested then, not when offered. An
// expansion's offers are one stream, a heap of its own whose cheapest is in the queue: the
// queue holds one entry per expansion instead of thousands, and offers are taken in the same
// order as from one queue of them all. An offer's key is first a lower bound (its arc left
// out); when it comes up it is costed and, if dearer, queued again at its cost (kExact), so
// offers are still taken in the order of their cost.
class DiskAStar {
 public:
  DiskAStar(const ConfigurationSpace& cs, const TangentGraph& graph, Point start, Point goal)
      : test_(exact_segment_test(cs)), graph_(graph), start_(start), goal_(goal), start_circle_(point_circle(start)),
        w_(acquire()), open_(w_.open),
        taken_(w_.taken), expanded_at_(w_.expanded_at), states_(w_.states), streams_(w_.streams),
        swept_kept_(w_.swept_kept) {
    if (taken_.size() < 2 * graph.size()) taken_.resize(2 * graph.size());
    magnitude_ = std::max({std::abs(start.x), std::abs(start.y), std::abs(goal.x), std::abs(goal.y)});
    if (!graph.regions().empty()) {
      const Box& b = graph.regions()[0].disks;
      magnitude_ = std::max({magnitude_, std::abs(b.xmin), std::abs(b.ymin), std::abs(b.xmax), std::abs(b.ymax)});
    }
    if (expanded_at_.size() < 2 * graph.size()) expanded_at_.resize(2 * graph.size());
    states_.resize(2);
    states_[0].at = start;
    states_[0].g = 0;
    states_[1].at = goal;
  }

  ~DiskAStar() {
    for (std::uint32_t l : w_.touched_taken) taken_[l].clear();
    for (std::uint32_t l : w_.touched_expanded) expanded_at_[l].clear();
    w_.touched_taken.clear(), w_.touched_expanded.clear(), w_.taken_set.clear();
    states_.clear(), streams_.clear(), swept_kept_.clear(), w_.open.clear();
    w_.recent.clear(), w_.spare.clear(), w_.by_region.clear();
    for (std::size_t i = 0; i < w_.sorted_used; ++i) w_.sorted[i].clear();
    w_.sorted_used = 0;
    w_.in_use = false;
  }
  DiskAStar(const DiskAStar&) = delete;
  DiskAStar& operator=(const DiskAStar&) = delete;

  long long tests() const { return tests_; }

  // The route, or nullopt: none exists, or `stop` ended the search (`stopped`).
  std::optional<DiskRoute> run(const Stop& stop, bool& stopped) {
    const SearchEnd end = lazy_astar(*this, stop);
    stopped = end == SearchEnd::stopped;
    if (end != SearchEnd::goal) return std::nullopt;
    return route();
  }

 private:
  struct Head;

 public:
  // (lazy_astar's environment: an entry is a Head, and the one taken is expanded as the state
  // take() made of it)
  using Entry = Head;
  OpenQueue<Head>& open() { return open_; }
  void begin() { expand(0); }
  void expand(const Head&) { expand(taken_state_); }
  Taken take(const Head& head) {
    if (head.stream < kExact && !is_region(head)) next_of(head.stream);  // (a region: refine() does it)
    const Offer& o = head.offer;
    if (is_region(head)) {
      refine(head);
      return Taken::skip;
    }
    if (o.k == kGoalOffer) return o.f != states_[1].g ? Taken::skip : Taken::goal;  // (or a stale offer)
    if (taken(o)) return Taken::skip;
    // (an offer back at its cost brings its arc's sweep: one atan2 per offer, not two)
    const Arrival a = arrival(o, head.stream == kExact ? &swept_kept_[head.swept] : nullptr);
    if (o.parent != 0 && head.stream != kExact) {  // offered at a lower bound: now its cost
      const double f = a.g + h(a.tangent.to_point);
      if (!(f < states_[1].g)) return Taken::skip;
      // back in the queue at its cost (f >= the bound: rounding is monotone), unless it would
      // come up next anyway (cheaper than the queue's cheapest): then it is taken now
      const Offer exact{f, o.parent, o.k};
      if (f > o.f && !open_.empty() && exact > open_.top().offer) {
        if (dominated(a.circle, a.side, a.tangent.to_dir, a.g)) return Taken::skip;  // (and never worth taking)
        push({exact, kExact, static_cast<std::uint32_t>(swept_kept_.size())});
        swept_kept_.push_back(a.swept);
        return Taken::skip;
      }
    }
    // (an offer from a region is queued at its cost: dominated, it is dropped before its tests,
    // as it would be had it gone back to the queue)
    if (o.parent != 0 && head.stream < kSorted && w_.by_region[head.stream] &&
        dominated(a.circle, a.side, a.tangent.to_dir, a.g))
      return Taken::skip;
    // the arc is tested before the arrival counts as taken: an offer whose arc is blocked
    // leaves the arrival to a later parent whose arc is free
    if (o.parent != 0 && !arc_ok(states_[o.parent], a.swept)) return Taken::skip;
    if (!edge_free(o, a)) return Taken::skip;  // a blocked tangent: no parent can save it
    const std::uint32_t u = take(o, a);
    if (dominated(u)) return Taken::skip;
    taken_state_ = u;
    return Taken::expand;
  }

 private:
  static constexpr std::uint32_t kGoalOffer = kNone;
  // 16 bytes: a query makes up to millions. What it leads to is computed again when it is taken
  // (arrival()), by the same operations on the same values, so to the same bits.
  // Ordered by f, then by (parent, k): a total order, so offers of equal cost are taken in an
  // order that does not depend on which blocked offers an earlier query's tests left out.
  // States are made only for free tangents, so their ids do not either: a query's route is
  // the same whatever the shared graph knew before.
  struct Offer {
    double f;  // the goal's offers: f = g
    std::uint32_t parent;
    std::uint32_t k;  // in the parent's partner list; from the start, 2 circle + (side > 0)
    bool operator>(const Offer& o) const {
      if (f != o.f) return f > o.f;
      return parent != o.parent ? parent > o.parent : k > o.k;
    }
  };
  struct Arrival {
    std::uint32_t circle;
    int side;
    Tangent tangent;
    double swept, g;  // swept: at the parent's circle
  };
  // The queue's entry: the cheapest offer left in stream `stream` (kNone: a goal offer;
  // kExact: an offer back at its exact cost). Streams below kSorted are heaps (streams_: the
  // start's, and a list's partners), from kSorted on sorted vectors (w_.sorted: a prepared
  // graph's free tangents, a few per expansion, where sorting costs less than a heap).
  static constexpr std::uint32_t kExact = kNone - 1;
  static constexpr std::uint32_t kSorted = 1u << 30;
  struct Head {
    Offer offer;
    std::uint32_t stream;
    std::uint32_t swept = 0;  // kExact: its sweep, in swept_kept_ (in the padding: still 24 bytes)
    bool operator>(const Head& o) const { return offer > o.offer; }
  };

  // by_region: the stream holds regions and offers at their cost (else offers at lower bounds)
  void push_stream(std::vector<Offer> offers, bool by_region) {
    if (offers.empty()) return w_.spare.push_back(std::move(offers));
    std::make_heap(offers.begin(), offers.end(), std::greater<Offer>());
    streams_.push_back(std::move(offers));
    w_.by_region.push_back(by_region);
    next_of(static_cast<std::uint32_t>(streams_.size() - 1));
  }
  std::vector<Offer> spare_buffer() {  // empty, with an earlier stream's capacity if any
    std::vector<Offer> v;
    if (!w_.spare.empty()) v = std::move(w_.spare.back()), w_.spare.pop_back(), v.clear();
    return v;
  }
  // Moves stream i's cheapest offer into the queue (none left: a heap stream's buffer is kept
  // for a later stream, a sorted one for the next search).
  void next_of(std::uint32_t i) {
    if (i >= kSorted) {  // a sorted stream: its cheapest last
      std::vector<Offer>& v = w_.sorted[i - kSorted];
      if (v.empty()) return;
      push({v.back(), i});
      return v.pop_back();
    }
    std::vector<Offer>& v = streams_[i];
    if (v.empty()) return w_.spare.push_back(std::move(v));  // (its buffer, for a later stream)
    std::pop_heap(v.begin(), v.end(), std::greater<Offer>());
    push({v.back(), i});
    v.pop_back();
  }

  // (sqrt, not hypot: a third of an expansion's time went to hypot; coordinates are at most
  // 1e150, so the squares do not overflow, and an underflow only lowers the bound)
  double h(Point p) const {
    const double dx = goal_.x - p.x, dy = goal_.y - p.y;
    return std::sqrt(dx * dx + dy * dy);
  }

  // Which arrivals were taken. A prepared graph's list: a flag per free tangent, made on the
  // list's first use. Any other list, and the start's: a set of (list, partner), a few thousand
  // a search (a flag per partner would be one per circle and side for each list).
  static constexpr std::uint32_t kStartList = kNone;
  static std::uint32_t list_of(const State& p) { return p.circle == kNone ? kStartList : 2 * p.circle + (p.side > 0); }
  std::vector<char>& taken_flags(std::uint32_t list) {
    std::vector<char>& flags = taken_[list];
    if (flags.empty()) w_.touched_taken.push_back(list), flags.assign(graph_.free_tangents(list >> 1, (list & 1) ? 1 : -1)->size(), 0);
    return flags;
  }
  // A prepared graph's list of free tangents (offers index it), or nullptr: offers name the
  // partner itself (packed, as in partners()). Either way an expansion's offers are in the order
  // of the partners, so offers of equal cost are taken in the same order and the route is the same.
  const std::vector<TangentGraph::FreeTangent>* free_list(const State& s) const {
    return s.circle == kNone ? nullptr : graph_.free_tangents(s.circle, s.side);
  }
  static std::uint64_t taken_key(std::uint32_t list, std::uint32_t partner) { return std::uint64_t(list) << 32 | partner; }
  bool taken(const Offer& o) {
    const State& p = states_[o.parent];
    return free_list(p) ? taken_flags(list_of(p))[o.k] : w_.taken_set.contains(taken_key(list_of(p), o.k));
  }

  // Where the offer leads, as expand() computed it (with its sweep, when known).
  Arrival arrival(const Offer& o, const double* swept = nullptr) const {
    const State& p = states_[o.parent];
    Arrival a;
    const std::vector<TangentGraph::FreeTangent>* free = free_list(p);
    const std::uint32_t partner = free ? (*free)[o.k].partner : o.k;
    a.circle = partner >> 1;
    a.side = (partner & 1) ? 1 : -1;
    if (o.parent == 0) {
      disk_tangent(start_circle_, 1, graph_.circle(a.circle), a.side, a.tangent);
      a.swept = 0;
      a.g = a.tangent.length;
      return a;
    }
    const DiskCircle& here = graph_.circle(p.circle);
    if (free) a.tangent = (*free)[o.k].tangent;
    else disk_tangent(here, p.side, graph_.circle(a.circle), a.side, a.tangent);
    a.swept = swept ? *swept : sweep_between(here, p.side, p.dir, a.tangent.from_dir);
    a.g = p.g + here.grown * a.swept + a.tangent.length;
    return a;
  }

  // The offer's state, made now (its arrival not taken before).
  std::uint32_t take(const Offer& o, const Arrival& a) {
    const State& p = states_[o.parent];
    if (free_list(p)) taken_flags(list_of(p))[o.k] = 1;
    else w_.taken_set.insert(taken_key(list_of(p), o.k));
    State w;
    w.circle = a.circle;
    w.side = a.side;
    w.dir = a.tangent.to_dir;
    w.at = a.tangent.to_point;
    w.leave = a.tangent.from_point;
    w.g = a.g;
    w.parent = o.parent;
    w.swept = a.swept;
    states_.push_back(w);
    return static_cast<std::uint32_t>(states_.size() - 1);
  }

  bool edge_free(const Offer& o, const Arrival& a) {
    const State& p = states_[o.parent];
    if (free_list(p)) return true;  // a prepared graph offers free tangents only
    ++tests_;
    if (o.parent != 0) return graph_.visible(p.circle, p.side, o.k, &recent_of(o.parent));
    if (const std::optional<bool> along = graph_.point_tangent_along_door(a.circle, a.side, a.tangent.to_dir, start_, true))
      return *along;
    return near_start_.segment_free(test_, a.tangent.from_point, a.tangent.to_point);
  }

  // The cells that blocked state u's latest tangents: its tangents leave one point of one
  // circle, and most are blocked by the same few cells beside it (tried first; the same answer).
  RecentBlockers& recent_of(std::uint32_t u) {
    if (w_.recent.size() <= u) w_.recent.resize(states_.size());
    return w_.recent[u];
  }

  bool goal_free(const State& s, const Tangent& t) {
    if (s.circle != kNone)
      if (const std::optional<bool> along = graph_.point_tangent_along_door(s.circle, s.side, t.from_dir, goal_, false))
        return *along;
    return near_goal_.segment_free(test_, t.from_point, goal_);
  }

  void offer_goal(std::uint32_t u, double g, const Tangent& t, double swept) {
    State& w = states_[1];
    if (!(g < w.g)) return;
    w.g = g;
    w.parent = u;
    w.leave = t.from_point;
    w.swept = swept;
    push({{g, u, kGoalOffer}, kNone});  // goal edges are tested before they are offered
  }

  void expand(std::uint32_t u) {
    const State s = states_[u];
    const DiskCircle& here = s.circle == kNone ? start_circle_ : graph_.circle(s.circle);
    const DiskCircle goal = point_circle(goal_);
    Tangent t;
    // the goal first: its edge is tested now (otherwise it is taken again and again)
    if (disk_tangent(here, s.side, goal, 1, t)) {
      const double swept = s.circle == kNone ? 0 : sweep_between(here, s.side, s.dir, t.from_dir);
      const double g = s.g + here.grown * swept + t.length;
      if (swept >= 0 && g < states_[1].g && (s.circle == kNone || arc_ok(states_[u], swept))) {
        ++tests_;
        if (goal_free(s, t)) offer_goal(u, g, t, swept);
      }
    } else if (s.circle == kNone && start_ == goal_) {
      offer_goal(u, 0, Tangent{start_, goal_, {}, {}, 0}, 0);
    }
    if (const std::vector<TangentGraph::FreeTangent>* free = free_list(s)) return expand_free(u, s, here, *free);
    if (s.circle != kNone)
      if (const std::vector<std::uint32_t>* partners = graph_.flat_partners(s.circle, s.side))
        return expand_flat(u, s, here, *partners);
    offer_regions(u);
  }

  // A small list's offers at once (TangentGraph::flat_partners: a map's lists, kept for later
  // queries), each at a lower bound without its arc: the arc's atan2 waits until the offer
  // comes up, and most never do.
  void expand_flat(std::uint32_t u, const State& s, const DiskCircle& here, const std::vector<std::uint32_t>& partners) {
    std::vector<Offer> offers = spare_buffer();
    const std::uint32_t list = list_of(s);
    Tangent t;
    for (std::uint32_t partner : partners) {
      if (graph_.known(s.circle, s.side, partner) == TangentGraph::Known::blocked) continue;
      if (w_.taken_set.contains(taken_key(list, partner))) continue;
      if (!disk_tangent(here, s.side, graph_.circle(partner >> 1), (partner & 1) ? 1 : -1, t)) continue;
      if (sweeps_backwards(here, s.side, s.dir, t.from_dir)) continue;
      const double bound = s.g + t.length + h(t.to_point);
      if (!(bound < states_[1].g)) continue;  // cannot beat the goal's offer
      offers.push_back({bound, u, partner});
    }
    push_stream(std::move(offers), false);
  }

  // The offers of an expansion from the start or along a list that is not prepared: one stream,
  // first holding the root region at a lower bound on every offer in it. A region that comes up
  // is split (refine): its children, or a leaf's offers, go into the stream. Most regions of a
  // large field are never reached, and their tangents never computed.
  static constexpr std::uint32_t kRegion = 1u << 31;  // marks a region's entry (k: kRegion | region)
  static bool is_region(const Head& h) { return h.stream < kSorted && (h.offer.k & kRegion); }
  void offer_regions(std::uint32_t u) {
    const std::vector<TangentGraph::Region>& regions = graph_.regions();
    if (regions.empty()) return;
    const State& s = states_[u];
    if (s.circle != kNone && !graph_.may_hold_partners(s.circle, s.side, regions[0])) return;
    const double key = region_key(s, regions[0]);
    if (!(key < states_[1].g)) return;
    std::vector<Offer> stream = spare_buffer();
    stream.push_back({key, u, kRegion});
    push_stream(std::move(stream), true);
  }

  // A lower bound on the key of every offer from state s to a circle in region r (whose disks'
  // box holds the tangent's end q): an offer's key is g + |tangent| + |q - goal|, and the
  // tangent starts within `grown` of the centre c, so the key is at least
  // g - grown + |c - q| + |q - goal|, at least g - grown + least_through(c, goal, r's box).
  // Less a margin for the rounding of both (the tangent's end and length are a few ulps off,
  // and up to 2^-26 of the radii where the circles nearly touch): strictly below every offer's
  // key as computed, so the region comes up before any of them would and the offers are taken
  // in the same order as if all had been offered at once.
  double region_key(const State& s, const TangentGraph::Region& r) const {
    const Point c = s.circle == kNone ? start_ : graph_.circle(s.circle).center;
    const double grown = s.circle == kNone ? 0 : graph_.circle(s.circle).grown;
    const double least = least_through(c, goal_, r.disks);
    const double margin = 0x1p-40 * (s.g + least + magnitude_) + 0x1p-16 * (grown + r.max_grown);
    return std::nextafter(s.g - grown + least - margin, -kInf);
  }

  void refine(const Head& head) {
    const std::uint32_t u = head.offer.parent;
    const State& s = states_[u];
    const std::vector<TangentGraph::Region>& regions = graph_.regions();
    const TangentGraph::Region& r = regions[head.offer.k & ~kRegion];
    std::vector<Offer>& stream = streams_[head.stream];
    auto add = [&stream](const Offer& o) {
      stream.push_back(o);
      std::push_heap(stream.begin(), stream.end(), std::greater<Offer>());
    };
    if (!r.leaf()) {
      for (std::uint32_t child : r.child) {
        if (child == TangentGraph::kNoRegion) continue;
        if (s.circle != kNone && !graph_.may_hold_partners(s.circle, s.side, regions[child])) continue;
        const double key = region_key(s, regions[child]);
        if (key < states_[1].g) add({key, u, kRegion | child});
      }
      return next_of(head.stream);
    }
    const bool from_start = s.circle == kNone;
    const DiskCircle& here = from_start ? start_circle_ : graph_.circle(s.circle);
    const int side_here = from_start ? 1 : s.side;
    const std::uint32_t list = list_of(s);
    const std::uint32_t* circles = graph_.region_circles().data();
    Tangent t;
    // what the shared graph knows skips the blocked and the absent without a tangent (the start's
    // tangents change with every query: not kept)
    const std::atomic<std::uint8_t>* known = from_start ? nullptr : graph_.known_in_leaf(s.circle, s.side, r);
    for (std::uint32_t k = r.first; k < r.first + r.count; ++k) {
      const std::uint32_t j = circles[k];
      if (j == s.circle || (!from_start && graph_.refuses_tangent(s.circle, j))) continue;
      for (int side : {-1, 1}) {
        const std::uint32_t partner = j << 1 | (side > 0);
        if (known) {
          const auto state = static_cast<TangentGraph::Known>(
              known[2 * (k - r.first) + (side > 0)].load(std::memory_order_relaxed));
          if (state == TangentGraph::Known::blocked || state == TangentGraph::Known::absent) continue;
        }
        if (w_.taken_set.contains(taken_key(list, partner))) continue;
        if (!disk_tangent(here, side_here, graph_.circle(j), side, t)) {
          if (!from_start) graph_.note_absent(s.circle, s.side, partner);
          continue;
        }
        if (!from_start && sweeps_backwards(here, s.side, s.dir, t.from_dir)) continue;
        // offered at its cost, as arrival() computes it (no offer from a region goes back to the
        // queue at its cost)
        const double swept = from_start ? 0 : sweep_between(here, s.side, s.dir, t.from_dir);
        const double f = (s.g + here.grown * swept + t.length) + h(t.to_point);
        if (!(f < states_[1].g)) continue;  // cannot beat the goal's offer
        add({f, u, partner});
      }
    }
    next_of(head.stream);
  }

  // expand()'s offers from a prepared graph's free tangents: the same offers less the blocked.
  // They go into the queue as one sorted stream (a few each): its cheapest in the queue, the
  // next when that comes up. The queue then holds one entry per expansion, not one per offer
  // (most offers are never taken).
  void expand_free(std::uint32_t u, const State& s, const DiskCircle& here,
                   const std::vector<TangentGraph::FreeTangent>& free) {
    const std::vector<char>& taken_here = taken_flags(list_of(s));
    if (w_.sorted_used == w_.sorted.size()) w_.sorted.emplace_back();
    std::vector<Offer>& v = w_.sorted[w_.sorted_used];
    for (std::uint32_t k = 0; k < free.size(); ++k) {
      const Tangent& t = free[k].tangent;
      if (taken_here[k] || sweeps_backwards(here, s.side, s.dir, t.from_dir)) continue;
      const double bound = s.g + t.length + h(t.to_point);
      if (!(bound < states_[1].g)) continue;
      v.push_back({bound, u, k});
    }
    if (v.empty()) return;
    std::sort(v.begin(), v.end(), std::greater<Offer>());
    next_of(kSorted + static_cast<std::uint32_t>(w_.sorted_used++));
  }

  // Is u's arrival reached as cheaply by an arrival at the same circle and side expanded
  // before, running along the circle to it? Then that one's expansion offered everything u's
  // would (every departure after u's is after its, at no more cost): u need not be expanded.
  bool dominated(std::uint32_t u) {
    const State& s = states_[u];
    if (dominated(s.circle, s.side, s.dir, s.g)) return true;
    std::vector<std::uint32_t>& earlier = expanded_at_[2 * s.circle + (s.side > 0)];
    if (earlier.empty()) w_.touched_expanded.push_back(2 * s.circle + (s.side > 0));
    earlier.push_back(u);
    return false;
  }
  // Would an arrival at (circle, side) in direction dir at cost g be dominated now? Then it is
  // later too (the expansions only grow), and so is any arrival there in that direction at no
  // less cost: an offer that leads to one can be dropped before it is costed again.
  bool dominated(std::uint32_t circle, int side, Point dir, double g) {
    const DiskCircle& c = graph_.circle(circle);
    for (std::uint32_t a : expanded_at_[2 * circle + (side > 0)]) {
      State& e = states_[a];
      const double swept = sweep_between(c, side, e.dir, dir);
      if (swept >= 0 && e.g + c.grown * swept <= g && arc_ok(e, swept)) return true;
    }
    return false;
  }

  bool arc_ok(State& s, double swept) {
    ++tests_;
    if (graph_.circle(s.circle).isolated) return true;
    if (std::isnan(s.angle)) s.angle = angle_of(s.dir);
    return graph_.arc_free(s.circle, s.side, s.angle, swept);
  }

  DiskRoute route() const {
    DiskRoute r;
    r.length = states_[1].g;
    for (std::uint32_t v = 1; states_[v].parent != kNone; v = states_[v].parent) {
      const State& s = states_[v];
      const State& p = states_[s.parent];
      if (p.circle == kNone) break;
      r.turns.push_back({p.circle, p.side, angle_of(p.dir), s.swept, p.at, s.leave});
    }
    std::reverse(r.turns.begin(), r.turns.end());
    return r;
  }

  const ExactSegmentTest test_;  // the C-space's
  const TangentGraph& graph_;
  const Point start_, goal_;
  const DiskCircle start_circle_;  // the start as a circle of radius 0
  double magnitude_ = 0;  // the largest coordinate of the start, the goal and the circles' disks
  // A thread's buffers, kept from one search to the next: made per search, the flags and lists
  // (one per circle and side) were allocated and zeroed whole for every query. A search leaves
  // them empty, clearing only what it touched.
  struct Scratch {
    bool in_use = false;
    std::vector<std::vector<char>> taken;
    std::vector<std::vector<std::uint32_t>> expanded_at;
    std::vector<std::uint32_t> touched_taken, touched_expanded;
    std::vector<State> states;
    std::vector<std::vector<Offer>> streams;
    std::vector<double> swept_kept;
    std::vector<Head> open;  // a binary heap (std::push_heap), cheapest on top
    std::vector<std::vector<Offer>> sorted;  // expand_free's streams, descending (kept for reuse)
    KeySet taken_set;  // taken arrivals of lists not prepared, and of the start (taken_key)
    std::vector<RecentBlockers> recent;  // per state: the cells that blocked its latest tangents
    std::vector<std::vector<Offer>> spare;  // emptied streams' buffers (freed when the search ends)
    std::vector<char> by_region;            // per stream: push_stream's by_region
    std::size_t sorted_used = 0;
  };
  Scratch& acquire() {
    static thread_local Scratch mine;
    Scratch* s = &mine;
    if (s->in_use) s = (own_ = std::make_unique<Scratch>()).get();  // a search within a search
    s->in_use = true;
    return *s;
  }
  void push(const Head& h) { open_.push(h); }
  std::unique_ptr<Scratch> own_;
  Scratch& w_;
  OpenQueue<Head> open_;  // over w_.open
  std::uint32_t taken_state_ = 0;  // the state take() made of the entry it said to expand
  std::vector<std::vector<char>>& taken_;  // by list_of, for prepared lists, each empty until used
  std::vector<std::vector<std::uint32_t>>& expanded_at_;  // by (circle, side)
  std::vector<State>& states_;  // 0: start, 1: goal
  std::vector<std::vector<Offer>>& streams_;  // one per expansion: offers not yet in the queue
  std::vector<double>& swept_kept_;           // the sweeps of offers back at their cost
  static_assert(sizeof(Head) == 24, "a queue entry: 24 bytes");
  long long tests_ = 0;
  RecentBlockers near_start_, near_goal_;  // of the start's tangents, of the legs to the goal
};

// The circle as the route's length counts it: the true one (radius r or R + r).
DiskCircle true_circle(DiskCircle c) {
  c.grown = c.radius;
  return c;
}

}  // namespace

std::optional<DiskRoute> shortest_disk_route(const ConfigurationSpace& cs, const TangentGraph& graph, Point start,
                                             Point goal, long long& tests, const Stop& stop, bool& timed_out) {
  DiskAStar search(cs, graph, start, goal);
  std::optional<DiskRoute> route = search.run(stop, timed_out);
  tests += search.tests();
  return route;
}

LengthBounds true_route_length(const TangentGraph& graph, const DiskRoute& route, Point start, Point goal) {
  // The same chain of circles and sides on the true radii: tangent lengths plus arcs, summed
  // with Neumaier's compensation, each leg's rounding bounded on its own scale (a bound that
  // grew with the whole length times the number of legs could not prove a route of 250,000
  // short legs round a polygon of a million vertices within the arc tolerance).
  constexpr double u = 0x1p-53;
  double sum = 0, compensation = 0, magnitudes = 0, error = 0;
  auto add = [&](double term) {  // Neumaier: the error of the sum is at most 2u times the sum of |term|
    const double t = sum + term;
    compensation += std::abs(sum) >= std::abs(term) ? (sum - t) + term : (term - t) + sum;
    sum = t;
    magnitudes += std::abs(term);
  };
  DiskCircle previous = point_circle(start);
  int previous_side = 1;
  Point arrive;
  double arrive_error = 0;  // of arrive's angle
  auto leg = [&](const DiskCircle& next, int side) {
    Tangent t;
    const double dx = next.center.x - previous.center.x, dy = next.center.y - previous.center.y;
    const double l2 = dx * dx + dy * dy, k = side * next.radius - previous_side * previous.radius;
    // touching exactly (a door exactly 2r wide): the tangent of length 0 at the contact, exact
    const bool door = side == -previous_side && previous.radius > 0 && circles_touch(previous, next);
    const bool touching = !disk_tangent(previous, previous_side, next, side, t);
    if (door) t.length = 0;
    if (touching) {
      // the true circles touch or overlap where the grown ones did not: no chord is shorter
      t.length = distance(previous.center, next.center);
      t.from_dir = t.to_dir = arrive;
    }
    // tangent(): the root of d = l2 - k^2, d rounded by at most 8u (l2 + k^2) (the differences
    // of exact coordinates, the squares, the subtraction); |sqrt(d') - sqrt(d)| is at most
    // min(sqrt(e), e / sqrt(d')): the length's error, and the normal's angle's times the distance
    const double e_d = door ? 0 : 8 * u * (l2 + k * k);
    const double e_root = std::min(std::sqrt(e_d), t.length > 0 ? e_d / t.length : INFINITY) + 4 * u * t.length;
    const double e_angle = l2 > 0 ? e_root / std::sqrt(l2) + 16 * u : 0;  // (plus atan2's and the normal's own)
    if (previous.radius > 0) {
      const double s = sweep_between(previous, previous_side, arrive, t.from_dir);
      add(previous.radius * std::max(s, 0.0));
      error += previous.radius * (e_angle + arrive_error + 4 * u * std::max(s, 0.0));
    }
    add(t.length);
    error += e_root;
    arrive = t.to_dir;
    if (!touching) arrive_error = e_angle;
    previous = next;
    previous_side = side;
  };
  for (const DiskRoute::Turn& turn : route.turns) leg(true_circle(graph.circle(turn.circle)), turn.side);
  leg(point_circle(goal), 1);
  const double length = sum + compensation;
  // the compensated sum's own rounding, the legs' errors, and a margin for the sums of errors
  error = (error + 2 * u * magnitudes + 4 * u * std::abs(length)) * (1 + 0x1p-20);
  return {length - error, length + error};
}

double half_angle_for(const TangentGraph& graph, const DiskRoute& route, double tolerance) {
  // extra length of a circumscribed arc: 2 n rho (tan h - h) ~ rho theta h^2 / 3
  double turned = 0;
  for (const DiskRoute::Turn& t : route.turns) turned += graph.circle(t.circle).grown * t.swept;
  if (!(turned > 0)) return 0.1;
  // aimed at 0.9 of the tolerance: the leading term alone leaves no room for the rest (the
  // tangent pieces, rounding), and a miss costs a second polyline twice as fine
  return std::min(0.1, std::sqrt(3 * 0.9 * tolerance * route.length / turned));
}

std::optional<std::vector<Point>> route_polyline(const TangentGraph& graph, const DiskRoute& route, Point start,
                                                 Point goal, double h, std::vector<std::uint32_t>* round_of,
                                                 const ArcPieceTest* refine) {
  std::vector<Point> out{start};
  if (round_of) round_of->clear();
  for (const DiskRoute::Turn& t : route.turns) {
    const DiskCircle& c = graph.circle(t.circle);
    PieceTest piece_free;
    if (refine) piece_free = [&](Point a, Point b) { return (*refine)(t.circle, a, b); };
    const std::optional<std::vector<Point>> made =
        turn_polyline(c, t.side, t.from, t.swept, h, &t.arrive, &t.leave, piece_free, least_half_angle(c));
    if (!made) return std::nullopt;
    const std::vector<Point>& arc = *made;
    if (round_of && !arc.empty()) {
      round_of->push_back(0);  // the tangent segment into the arc
      round_of->insert(round_of->end(), arc.size() - 1, refine ? kArcPieceTested : static_cast<std::uint32_t>(t.circle + 1));
    }
    out.insert(out.end(), arc.begin(), arc.end());
  }
  out.push_back(goal);
  if (round_of) round_of->push_back(0);
  return out;
}

CurvedPath route_curve(const TangentGraph& graph, const DiskRoute& route, Point start, Point goal) {
  CurvedPath out{{start, false}};
  for (const DiskRoute::Turn& t : route.turns) {
    const DiskCircle& c = graph.circle(t.circle);
    if (t.swept < 1e-4) {  // three points too close to fix a circle well: one tangent vertex
      for (Point p : arc_polyline(c, t.side, t.from, t.swept, 1)) out.push_back({p, false});
      continue;
    }
    const double mid = t.from + t.side * t.swept / 2, reach = c.grown * (1 + 0x1p-44);
    out.push_back({t.arrive, false});
    out.push_back({{c.center.x + reach * std::cos(mid), c.center.y + reach * std::sin(mid)}, true});
    out.push_back({t.leave, false});
  }
  out.push_back({goal, false});
  return out;
}

}  // namespace psoplan
