#include "psoplan/planner/sipp_planner.h"

#include <cmath>
#include <limits>
#include <map>

#include "psoplan/search/corner_graph.h"
#include "psoplan/search/graphs.h"
#include "psoplan/geometry/timed_validator.h"
#include "psoplan/search/lazy_astar.h"
#include "unsafe_times.h"

namespace psoplan {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr std::uint32_t kNone = std::numeric_limits<std::uint32_t>::max();

// Places to wait out of the way: the C-space's pocket corners (the vertices of the grown
// obstacles' union where its boundary turns away from the obstacle: the back of a niche), each
// moved a little into free space along the corner's bisector until the exact point test says it
// is free, and the free box's corners. Only among moving obstacles: a static shortest path
// never bends there.
std::vector<Point> waiting_places(const ConfigurationSpace& cs) {
  std::vector<Point> places;
  const double r = std::max(cs.options().robot_radius, 1e-12);
  auto nudge = [&](Point v, Point d) {
    for (double s = 1e-3 * r; s <= r; s *= 10)
      if (const Point p{v.x + s * d.x, v.y + s * d.y}; cs.point_free(p)) return places.push_back(p);
  };
  auto ring_pockets = [&](const Ring& ring) {
    for (std::size_t i = 0; i < ring.size(); ++i) {
      const Point a = ring[(i + ring.size() - 1) % ring.size()], v = ring[i], b = ring[(i + 1) % ring.size()];
      const double ux = v.x - a.x, uy = v.y - a.y, wx = b.x - v.x, wy = b.y - v.y;
      const double lu = std::hypot(ux, uy), lw = std::hypot(wx, wy);
      if (!(lu > 0 && lw > 0) || ux * wy - uy * wx >= 0) continue;  // a turn round the obstacle
      // the obstacle lies left of the ring: free space is to the right of both edges
      const double dx = uy / lu + wy / lw, dy = -ux / lu - wx / lw, l = std::hypot(dx, dy);
      if (l > 0) nudge(v, {dx / l, dy / l});
    }
  };
  for (const Polygon& p : cs.exact_union()) {
    ring_pockets(p.outer);
    for (const Ring& h : p.holes) ring_pockets(h);
  }
  if (const std::optional<Box> b = cs.free_box())
    for (Point c : {Point{b->xmin, b->ymin}, Point{b->xmax, b->ymin}, Point{b->xmax, b->ymax}, Point{b->xmin, b->ymax}})
      nudge(c, {(b->xmin + b->xmax) / 2 - c.x, (b->ymin + b->ymax) / 2 - c.y});
  return places;
}

// One search state: a place, one of its safe intervals, the earliest arrival found there, and
// how: the state it came from and the departure time from that state's place.
struct State {
  std::uint32_t place, interval;
  double arrival;
  std::uint32_t parent;
  double departure;
};

class SafeIntervalSearch {
 public:
  explicit SafeIntervalSearch(const PlanProblem& p)
      : p_(p), cs_(*p.cspace), graph_(corner_graph_of(cs_)), n_(graph_.size()), start_(n_), goal_(n_ + 1),
        r_(cs_.options().robot_radius), v_(*p.robot_speed), poll_(p.stop) {
    graph_.tangent_towards(p.start, start_partners_);
    if (p.has_motion()) places_ = waiting_places(cs_);
    safe_.resize(n_ + 2 + places_.size());
  }

  long long tests() const { return tests_; }

  // The earliest arrival, or nullopt: none on the graph, or the problem's stop ended the search
  // (`stopped`; asked as lazy_astar asks it and, through unsafe_departures, along each motion's
  // pieces: one edge's unsafe times among long motions can take longer than the limit).
  std::optional<TimedPath> run(bool& stopped) {
    const SearchEnd end = lazy_astar(*this, p_.stop);
    stopped = end == SearchEnd::stopped;
    if (end != SearchEnd::goal) return std::nullopt;
    return path_to(goal_state_);
  }

  // (lazy_astar's environment)
  using Entry = std::pair<double, std::uint32_t>;  // (arrival + heuristic, state)
  OpenQueue<Entry>& open() { return open_; }
  void begin() {
    const std::vector<TimeInterval>& at_start = safe(start_);
    if (at_start.empty() || at_start[0].lo > 0) return;  // nothing to search (solve checks t = 0)
    push({start_, 0, 0, kNone, 0});
  }
  Taken take(const Entry& e) {
    const std::uint32_t s = e.second;
    const State& here = states_[s];
    if (best_.at(key(here.place, here.interval)) != s) return Taken::skip;  // stale
    if (here.place != goal_) return Taken::expand;
    goal_state_ = s;
    return Taken::goal;
  }
  void expand(const Entry& e) { expand(e.second); }

 private:

  Point at(std::uint32_t v) const {
    if (v < n_) return graph_.point(v);
    return v == start_ ? p_.start : v == goal_ ? p_.goal : places_[v - n_ - 2];
  }
  std::uint32_t place(std::size_t k) const { return static_cast<std::uint32_t>(n_ + 2 + k); }
  double duration(std::uint32_t u, std::uint32_t w) const { return distance(at(u), at(w)) / v_; }
  double h(std::uint32_t v) const { return distance(at(v), p_.goal) / v_; }
  static std::uint64_t key(std::uint32_t a, std::uint32_t b) { return (std::uint64_t{a} << 32) | b; }

  const std::vector<TimeInterval>& safe(std::uint32_t v) {
    if (!safe_[v]) {
      TimeSet unsafe;
      for (const MovingObstacle& m : *p_.moving) {
        TimeSet u = unsafe_departures(m, r_, at(v), at(v), 0, &poll_);
        unsafe.insert(unsafe.end(), u.begin(), u.end());
      }
      safe_[v] = safe_times(unsafe);
    }
    return *safe_[v];
  }

  const TimeSet& unsafe_edge(std::uint32_t u, std::uint32_t w) {
    auto [it, fresh] = edges_.try_emplace(key(u, w));
    if (fresh) {
      TimeSet unsafe;
      for (const MovingObstacle& m : *p_.moving) {
        TimeSet e = unsafe_departures(m, r_, at(u), at(w), duration(u, w), &poll_);
        unsafe.insert(unsafe.end(), e.begin(), e.end());
      }
      it->second = merged(std::move(unsafe));
    }
    return it->second;
  }

  void push(const State& s) {
    const std::uint64_t k = key(s.place, s.interval);
    auto it = best_.find(k);
    if (it != best_.end() && !(s.arrival < states_[it->second].arrival)) return;
    states_.push_back(s);
    best_[k] = static_cast<std::uint32_t>(states_.size() - 1);
    open_.push({s.arrival + h(s.place), best_[k]});
  }

  // The earliest departure in [from, to] outside `unsafe`, if any.
  static std::optional<double> earliest_outside(const TimeSet& unsafe, double from, double to) {
    double t = from;
    for (const TimeInterval& i : unsafe) {
      if (i.hi < t) continue;
      if (i.lo > t) break;
      t = std::nextafter(i.hi, kInf);
    }
    if (t <= to && t < kInf) return t;  // unsafe for ever after (a mover parked on the edge): no departure
    return std::nullopt;
  }

  // Moves from state s to place w: for each of w's safe intervals, the earliest arrival in it.
  void move(std::uint32_t s, std::uint32_t w) {
    const State here = states_[s];
    const double wait_until = safe(here.place)[here.interval].hi;
    const double T = duration(here.place, w);
    const TimeSet& unsafe = unsafe_edge(here.place, w);
    const std::vector<TimeInterval>& there = safe(w);
    for (std::uint32_t j = 0; j < there.size(); ++j) {
      if (there[j].hi < here.arrival + T) continue;
      if (there[j].lo - T > wait_until) break;
      const std::optional<double> depart =
          earliest_outside(unsafe, std::max(here.arrival, there[j].lo - T), std::min(wait_until, there[j].hi - T));
      if (depart) push({w, j, *depart + T, s, *depart});
    }
  }

  bool free_edge(std::uint32_t u, std::uint32_t w) {
    auto [it, fresh] = free_.try_emplace(key(std::min(u, w), std::max(u, w)), false);
    if (fresh) ++tests_, it->second = cs_.segment_free(at(u), at(w));
    return it->second;
  }

  // A waiting place sees every place (not only tangent ones): it is a detour's end.
  void expand_place(std::uint32_t s, std::uint32_t u) {
    for (std::uint32_t w = 0; w < n_ + 2 + places_.size(); ++w)
      if (w != u && w != start_ && free_edge(u, w)) move(s, w);
  }

  void expand(std::uint32_t s) {
    const std::uint32_t u = states_[s].place;
    if (u >= n_ + 2) return expand_place(s, u);
    for (std::size_t k = 0; k < places_.size(); ++k)
      if (free_edge(u, place(k))) move(s, place(k));
    if (u == start_) {
      for (std::uint32_t w : start_partners_)
        if (free_edge(u, w)) move(s, w);
    } else {
      const auto& partners = graph_.partners(u);
      for (std::uint32_t k = 0; k < partners.size(); ++k)
        if ((++tests_, graph_.visible(u, k))) move(s, partners[k]);
      if (!graph_.tangent_at(u, p_.goal)) return;
    }
    if (free_edge(u, goal_)) move(s, goal_);
  }

  // The states back to the start as a timed path: a wait where a departure is later than the
  // arrival; each arrival time rounded up until the exact speed test holds.
  TimedPath path_to(std::uint32_t s) {
    std::vector<std::uint32_t> chain;
    for (std::uint32_t k = s; k != kNone; k = states_[k].parent) chain.push_back(k);
    TimedPath path{{p_.start.x, p_.start.y, 0}};
    for (std::size_t i = chain.size() - 1; i-- > 0;) {
      const State& st = states_[chain[i]];
      const Point from = at(states_[chain[i + 1]].place), to = at(st.place);
      const double depart = std::max(st.departure, path.back().t);
      if (depart > path.back().t) path.push_back({from.x, from.y, depart});
      path.push_back(arrival_at({from.x, from.y, depart}, to, v_, v_));
    }
    return path;
  }

  const PlanProblem& p_;
  const ConfigurationSpace& cs_;
  const CornerGraph& graph_;
  const std::uint32_t n_, start_, goal_;
  const double r_, v_;
  StopPoll poll_;  // the problem's stop, along the motions' pieces
  std::vector<Point> places_;  // waiting_places: ids n_ + 2 ...
  std::vector<std::optional<std::vector<TimeInterval>>> safe_;
  std::map<std::uint64_t, TimeSet> edges_;
  std::map<std::uint64_t, bool> free_;
  std::map<std::uint64_t, std::uint32_t> best_;
  std::vector<State> states_;
  std::vector<std::uint32_t> start_partners_;
  std::vector<Entry> heap_;
  OpenQueue<Entry> open_{heap_};
  std::uint32_t goal_state_ = kNone;
  long long tests_ = 0;
};

BoundParameters<SippParameters> sipp_parameters() { return {}; }

}  // namespace

std::optional<TimedPath> earliest_arrival(const PlanProblem& problem, long long& tests, bool& timed_out) {
  SafeIntervalSearch search(problem);
  std::optional<TimedPath> path = search.run(timed_out);
  tests = search.tests();
  return path;
}

PlannerRegistration sipp_registration() {
  PlannerCapabilities can;
  can.honours_time_limit = can.takes_moving_obstacles = true;
  return bound_registration<SippPlanner>(
      {"sipp",
       "earliest arrival among moving obstacles: safe-interval A* over the static corner graph, waits at its places",
       can, {}},
      sipp_parameters());
}

ParameterList SippPlanner::parameters(double robot_radius) const {
  return parameters_as_used(sipp_parameters(), p_, robot_radius);
}

void SippPlanner::prepare(const ConfigurationSpace& cspace) const { corner_graph_of(cspace); }

PlanResult SippPlanner::plan(const PlanProblem& problem) const {
  PlanResult result;
  // a static world: the same search without movers, A* on the corner graph (an untimed path)
  static const std::vector<MovingObstacle> none;
  PlanProblem search = problem;
  if (!problem.has_motion()) search.moving = &none, search.robot_speed = 1;
  bool timed_out = false;
  if (std::optional<TimedPath> path = earliest_arrival(search, result.evaluations, timed_out)) {
    if (problem.has_motion()) result.timed_path = std::move(*path);
    else result.path = timed_points(*path);
    result.status = PlanStatus::ok;
  } else if (timed_out) {
    result.status = PlanStatus::timeout;
    result.reason = "the time limit was reached during the safe-interval search, before it had a path";
  } else {
    result.reason = "no route on the corner graph, with waits at its places, reaches the goal clear of the moving obstacles";
  }
  return result;
}

}  // namespace psoplan
