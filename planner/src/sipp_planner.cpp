#include "psoplan/planner/sipp_planner.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <set>

#include "psoplan/search/corner_graph.h"
#include "psoplan/search/graphs.h"
#include "psoplan/geometry/timed_validator.h"
#include "psoplan/search/lazy_astar.h"
#include "unsafe_times.h"
#include "waiting_places.h"

namespace psoplan {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr std::uint32_t kNone = std::numeric_limits<std::uint32_t>::max();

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
    safe_.resize(n_ + 2), links_.resize(n_ + 2);
    if (!p.has_motion()) return;
    met_.assign(p.moving->size(), false), given_corners_.assign(p.moving->size(), false);
    for (const MovingObstacle& m : *p.moving) indexes_.emplace_back(m);
    try {
      link_nearest(goal_);  // (a goal passed through is left like a place)
      add_route(p.static_route);
      add_places(static_waiting_places(cs_));
    } catch (const Stopped&) {
      set_up_stopped_ = true;  // (run says so)
    }
    first_added_ = n_ + 2 + static_cast<std::uint32_t>(places_.size());
    blocked_.assign(first_added_, false);
  }

  long long tests() const { return tests_; }

  // The earliest arrival, or nullopt: none on the graph, or the problem's stop ended the search
  // (`stopped`; asked as lazy_astar asks it and, through unsafe_departures, along each motion's
  // pieces: one edge's unsafe times among long motions can take longer than the limit).
  //
  // The graph grows with what the robot meets: after a search, every mover that came closer than
  // r to an edge or place it tested and has no corners in the graph yet gets them
  // (mover_corner_places), the first nodes whose way a mover blocked get places to step aside
  // to, and the search runs again on the larger graph (the unsafe times already found are kept),
  // until a search adds nothing, arrives by the static optimum or no earlier than the one before
  // (whose plan is kept: the graph only grows, so a later search never arrives later), or kRounds
  // searches have run, or the searches after the first have searched the unsafe times of
  // kGrowthWork times as many motion pieces near their edges as the first, and kGrowthWorkFloor
  // more (the costly part: in a crowd each place added meets many movers). Stopped on the way
  // (or over that budget), it returns the plan of the last search that had one (and says
  // `stopped` when the problem's stop struck).
  static constexpr int kRounds = 6;
  static constexpr std::size_t kGrowthWork = 4, kGrowthWorkFloor = 20000;
  std::optional<TimedPath> run(bool& stopped) {
    std::optional<TimedPath> best;
    stopped = set_up_stopped_;
    if (stopped) return best;
    for (int round = 1;; ++round) {
      const SearchEnd end = lazy_astar(*this, p_.stop);
      if (end == SearchEnd::stopped) return stopped = !over_budget_, best;
      if (end == SearchEnd::goal) {
        const double arrival = states_[goal_state_].arrival;
        if (best && !(arrival < best_arrival_)) break;  // the round's places made it no earlier
        best = path_to(goal_state_), best_arrival_ = arrival;
        if (p_.static_time_upper && arrival <= *p_.static_time_upper) break;
      }
      if (round == kRounds || !grow()) {
        stopped = grow_stopped_;
        break;
      }
      if (round == 1) work_budget_ = kGrowthWork * pieces_searched_ + kGrowthWorkFloor;
      reset();
    }
    return best;
  }

  // The met movers' corners and the step-aside places, asking the stop along their segment tests
  // (the limit ends the growing: false, as when nothing was added).
  bool grow() {
    try {
      const bool corners = add_met_corners();
      return add_step_aside_places() || corners;
    } catch (const Stopped&) {
      grow_stopped_ = true;
      return false;
    }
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
    if (here.place != goal_ || !final_arrival(here)) return Taken::expand;
    goal_state_ = s;
    return Taken::goal;
  }
  void expand(const Entry& e) { expand(e.second); }

 private:
  // Is an arrival at the goal the plan's end? A robot that stays there needs the goal's last
  // safe interval (safe for ever); one that leaves the floor, any. Else the goal is a place to
  // pass through (and come back to once the mover that comes there has gone).
  bool final_arrival(const State& at_goal) {
    return p_.after_arrival == AfterArrival::leave || !std::isfinite(safe(goal_)[at_goal.interval].hi);
  }

  Point at(std::uint32_t v) const {
    if (v < n_) return graph_.point(v);
    return v == start_ ? p_.start : v == goal_ ? p_.goal : places_[v - n_ - 2];
  }
  std::uint32_t place(std::size_t k) const { return static_cast<std::uint32_t>(n_ + 2 + k); }
  double duration(std::uint32_t u, std::uint32_t w) const { return distance(at(u), at(w)) / v_; }
  double h(std::uint32_t v) const { return distance(at(v), p_.goal) / v_; }
  static std::uint64_t key(std::uint32_t a, std::uint32_t b) { return (std::uint64_t{a} << 32) | b; }

  // Every mover's unsafe departures along u -> w (u == w: standing), noting the movers met.
  TimeSet unsafe_along(std::uint32_t u, std::uint32_t w) {
    TimeSet unsafe;
    for (std::size_t i = 0; i < p_.moving->size(); ++i) {
      TimeSet e = unsafe_departures((*p_.moving)[i], r_, at(u), at(w), u == w ? 0 : duration(u, w), &poll_, &indexes_[i],
                                    &pieces_searched_);
      if (!e.empty()) met_[i] = true;
      unsafe.insert(unsafe.end(), e.begin(), e.end());
    }
    return unsafe;
  }

  const std::vector<TimeInterval>& safe(std::uint32_t v) {
    if (!safe_[v]) safe_[v] = safe_times(unsafe_along(v, v));
    return *safe_[v];
  }

  const TimeSet& unsafe_edge(std::uint32_t u, std::uint32_t w) {
    auto [it, fresh] = edges_.try_emplace(key(u, w));
    if (fresh && pieces_searched_ > work_budget_) {  // (lazy_astar ends the search: run keeps the plan it had)
      edges_.erase(it);
      over_budget_ = true;
      throw Stopped();
    }
    if (fresh) {
      it->second = merged(unsafe_along(u, w));
      if (!it->second.empty() && u < first_added_ && !blocked_[u]) blocked_[u] = true, blocked_order_.push_back(u);
    }
    return it->second;
  }

  // Places to step aside to round a node where the plan found waits for a mover, and one whose way
  // a mover blocked (in the order the search met them): step_aside_places, for kStepAsideNodes
  // nodes of each kind a round at most, each once.
  // True when any was added.
  static constexpr std::size_t kStepAsideNodes = 4;
  bool add_step_aside_places() {
    std::vector<std::uint32_t> waits;
    for (std::uint32_t k = goal_state_; k != kNone && states_[k].parent != kNone; k = states_[k].parent)
      if (states_[k].departure > states_[states_[k].parent].arrival) waits.push_back(states_[states_[k].parent].place);
    const std::size_t before = places_.size();
    for (const std::vector<std::uint32_t>* nodes : {&waits, &blocked_order_}) {
      std::size_t given = 0;
      for (std::uint32_t u : *nodes)
        if (given < kStepAsideNodes && stepped_.insert(u).second) ++given, add_places(step_aside_places(cs_, at(u)));
    }
    return places_.size() > before;
  }

  // The corners of the movers met and not yet given theirs, as places; false when none is new.
  bool add_met_corners() {
    bool added = false;
    for (std::size_t i = 0; i < met_.size(); ++i) {
      if (!met_[i] || given_corners_[i]) continue;
      given_corners_[i] = added = true;
      add_places(mover_corner_places(cs_, (*p_.moving)[i]));
    }
    return added;
  }

  std::uint32_t new_place(Point q) {
    places_.push_back(q);
    safe_.emplace_back(), links_.emplace_back();
    return place(places_.size() - 1);
  }

  void link(std::uint32_t u, std::uint32_t w) {
    if (std::find(links_[u].begin(), links_[u].end(), w) != links_[u].end()) return;
    links_[u].push_back(w), links_[w].push_back(u);
  }

  // Node u linked (both ways) to the nearest nodes it sees, kLinks of them, among the 4 kLinks
  // nearest: a place is a detour's end or a wait beside the way, near the places it joins (a
  // search that tried every pair would test every place against every node it expands).
  static constexpr std::size_t kLinks = 12;
  void link_nearest(std::uint32_t u) {
    std::vector<std::pair<double, std::uint32_t>> near;
    const std::uint32_t all = n_ + 2 + static_cast<std::uint32_t>(places_.size());
    for (std::uint32_t w = 0; w < all; ++w)
      if (w != u) near.push_back({distance(at(u), at(w)), w});
    const std::size_t tried = std::min(near.size(), 4 * kLinks);
    std::partial_sort(near.begin(), near.begin() + static_cast<std::ptrdiff_t>(tried), near.end());
    std::size_t linked = 0;
    for (std::size_t k = 0; k < tried && linked < kLinks; ++k) {
      poll_.tick();
      if (free_edge(u, near[k].second)) link(u, near[k].second), ++linked;
    }
  }

  void add_places(const std::vector<Point>& points) {
    for (Point q : points) link_nearest(new_place(q));
  }

  // The static optimum's route (exactly valid, through doors exactly 2r wide that the corners
  // cannot pass) as places linked in its order, its bends and points every 2r along it (at most
  // kRoutePlaces in all): the robot may follow it and wait on the way, not only at corners.
  static constexpr std::size_t kRoutePlaces = 64;
  void add_route(const std::vector<Point>& route) {
    if (route.size() < 2) return;
    const double step = std::max(2 * r_, path_length(route) / kRoutePlaces);
    std::uint32_t previous = start_;
    auto follow = [&](Point q) {
      const std::uint32_t here = q == p_.goal ? goal_ : new_place(q);
      if (here != goal_) link_nearest(here);
      if (free_edge(previous, here)) link(previous, here);
      previous = here;
    };
    for (std::size_t i = 0; i + 1 < route.size(); ++i) {
      const Point a = route[i], b = route[i + 1];
      const int pieces = static_cast<int>(std::min(1e6, std::ceil(distance(a, b) / step)));
      for (int k = 1; k < pieces; ++k) follow({a.x + (b.x - a.x) * k / pieces, a.y + (b.y - a.y) * k / pieces});
      follow(b);
    }
    if (previous != goal_ && free_edge(previous, goal_)) link(previous, goal_);
  }

  // A fresh search on the grown graph (the unsafe times and segment tests found are kept).
  void reset() {
    states_.clear(), best_.clear(), heap_.clear();
    goal_state_ = kNone;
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

  void expand(std::uint32_t s) {
    const std::uint32_t u = states_[s].place;
    for (std::size_t k = 0; k < links_[u].size(); ++k)  // (by index: a move may not add links, but keep it safe)
      if (links_[u][k] != start_) move(s, links_[u][k]);
    if (u >= n_ + 1) return;  // a place, or the goal passed through: its links are its edges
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
    return straightened(std::move(path));
  }

  // Is the straight move a -> b (its times kept) within the speed and clear of every obstacle,
  // static and moving, exactly? (A mover farther than r by a clear band, in doubles over the
  // pieces of [a.t, b.t] only, clearance_beyond_band, needs no exact test.)
  bool clear_move(TimedPoint a, TimedPoint b) {
    if (!within_speed(a, b, v_) || !cs_.segment_free(a.p(), b.p())) return false;
    for (const MovingObstacle& m : *p_.moving) {
      const std::optional<bool> rounded = clearance_beyond_band(m, r_, a, b, &poll_);
      if (rounded && *rounded) continue;  // (only the filter's "clear" is taken; else exactly)
      if (!timed_segment_clears(m, r_, a, b, &poll_)) return false;
    }
    return true;
  }

  // The path with the bends it does not need taken out: from each kept point, the farthest later
  // point of the same move (no wait between) reached straight with the times kept, decided
  // exactly. The arrival is the same; a route through many places becomes a few segments. (The
  // stop, striking on the way, leaves the path as it was: valid.)
  TimedPath straightened(TimedPath path) {
    if (p_.moving->empty() || path.size() < 3) return path;
    TimedPath out{path.front()};
    try {
      for (std::size_t i = 0; i + 1 < path.size();) {
        std::size_t j = i + 1;
        while (j + 1 < path.size() && path[j].p() != path[j + 1].p() && path[i].p() != path[i + 1].p() &&
               clear_move(path[i], path[j + 1]))
          ++j;
        out.push_back(path[j]);
        i = j;
      }
    } catch (const Stopped&) {
      return path;
    }
    return out;
  }

  const PlanProblem& p_;
  const ConfigurationSpace& cs_;
  const CornerGraph& graph_;
  const std::uint32_t n_, start_, goal_;
  const double r_, v_;
  StopPoll poll_;  // the problem's stop, along the motions' pieces
  // the static route's points, static_waiting_places, then met movers' corners and step-aside
  // places: ids n_ + 2 ...
  std::vector<Point> places_;
  std::vector<std::vector<std::uint32_t>> links_;  // per node: the places' edges at it (link_nearest, add_route)
  std::vector<MotionIndex> indexes_;  // per mover: its pieces by place
  std::vector<bool> met_, given_corners_;  // per mover: came closer than r to a tested edge; has its corners
  std::vector<bool> blocked_;  // per node: an edge from it was unsafe at some departure
  std::vector<std::uint32_t> blocked_order_;  // those nodes as met (of the first graph and the route)
  std::set<std::uint32_t> stepped_;  // the nodes given their step-aside places
  double best_arrival_ = kInf;  // the last round's arrival
  std::size_t pieces_searched_ = 0;  // the motion pieces near an edge, whose unsafe times were searched
  std::size_t work_budget_ = std::numeric_limits<std::size_t>::max();  // (run: after the first search)
  bool over_budget_ = false, grow_stopped_ = false;
  bool set_up_stopped_ = false;  // the stop struck while the first places were linked
  std::uint32_t first_added_ = 0;  // the first id of a place added by a search (corners, step-aside)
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
       "earliest arrival among moving obstacles: safe-interval A* over the static corner graph and the corners of the "
       "movers it meets, waits at its places",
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
    result.status = timed_out ? PlanStatus::timeout : PlanStatus::ok;
    if (timed_out)
      result.reason = "the time limit was reached while sipp's graph grew (the plan is the earliest of the searches "
                      "before, exactly valid)";
  } else if (timed_out) {
    result.status = PlanStatus::timeout;
    result.reason = "the time limit was reached during the safe-interval search, before it had a path";
  } else {
    result.reason = "no route on sipp's graph (the corners, its places and the corners of the movers it met), with waits "
                    "at its places, reaches the goal clear of the moving obstacles";
  }
  return result;
}

}  // namespace psoplan
