#include "psoplan/planner/visibility_planner.h"

#include <cmath>
#include <algorithm>
#include <cstdint>
#include <functional>
#include <limits>
#include <optional>
#include <vector>

#include "psoplan/search/corner_graph.h"
#include "psoplan/search/graphs.h"
#include "psoplan/search/tangent_graph.h"
#include "psoplan/search/lazy_astar.h"
#include "disk_route.h"

namespace psoplan {
namespace {

// sqrt, not hypot: this runs for every edge relaxed (coordinates stay <= 1e150, so no
// overflow); hypot only where the squares may have underflowed
double fast_distance(Point a, Point b) {
  const double dx = b.x - a.x, dy = b.y - a.y, d2 = dx * dx + dy * dy;
  return d2 > 1e-280 ? std::sqrt(d2) : std::hypot(dx, dy);
}

constexpr std::uint32_t kNone = std::numeric_limits<std::uint32_t>::max();
// An A* has no path until it ends: at the deadline it stops with none.
constexpr const char* kSearchTimedOut = "the time limit was reached during the visibility search, before it had a path";

// A* over the bitangent visibility graph (corner_graph.h) plus start and goal, testing edges
// lazily. Expanding u gives each partner w a tentative cost g(u) + |uw| when that improves it,
// with no segment test yet; only when w is taken from the queue is that edge tested (exactly,
// and kept in the graph for later queries). If it is blocked, w takes its best expanded
// partner whose edge is free. The Euclidean heuristic is consistent, so a node's cost is final
// when it is taken with a free edge, and the goal's is the optimum.
class CornerSearch {
 public:
  CornerSearch(const ConfigurationSpace& cs, Point start, Point goal)
      : cs_(cs), graph_(corner_graph_of(cs)), n_(graph_.size()), start_(n_), goal_(n_ + 1),
        g_(n_ + 2, kInf), parent_(n_ + 2, kNone), slot_(n_ + 2, kNone), closed_(n_ + 2, 0),
        from_start_(n_ + 2, 0), known_free_(n_ + 2, 0) {
    at_[0] = start;
    at_[1] = goal;
    graph_.tangent_towards(start, start_partners_);
    for (std::uint32_t w : start_partners_) from_start_[w] = 1;
  }

  long long tests() const { return tests_; }

  // The path, or nullopt when the goal is unreachable or `stop` ended the search (`stopped`).
  std::optional<std::vector<Point>> run(const Stop& stop, bool& stopped) {
    const SearchEnd end = lazy_astar(*this, stop);
    stopped = end == SearchEnd::stopped;
    if (end != SearchEnd::goal) return std::nullopt;
    std::vector<Point> reversed;
    for (std::uint32_t v = goal_;; v = parent_[v]) {
      reversed.push_back(at(v));
      if (v == start_) break;
    }
    return std::vector<Point>(reversed.rbegin(), reversed.rend());
  }

  // (lazy_astar's environment)
  using Entry = std::pair<double, std::uint32_t>;  // (f, node)
  OpenQueue<Entry>& open() { return open_; }
  void begin() {
    g_[start_] = 0;
    open_.push({h(start_), start_});
  }
  Taken take(const Entry& e) {
    const auto [f, u] = e;
    if (closed_[u] || f != g_[u] + h(u)) return Taken::skip;  // stale
    if (u != start_ && u != goal_ && !known_free_[u] && !edge_free(parent_[u], u, slot_[u])) {
      reparent(u);
      return Taken::skip;
    }
    closed_[u] = 1;
    return u == goal_ ? Taken::goal : Taken::expand;
  }
  void expand(const Entry& e) { expand(e.second); }

 private:
  static constexpr double kInf = std::numeric_limits<double>::infinity();
  using Option = std::pair<double, std::pair<std::uint32_t, std::uint32_t>>;  // (g, (node, slot))

  Point at(std::uint32_t v) const { return v < n_ ? graph_.point(v) : at_[v - n_]; }
  double h(std::uint32_t v) const { return fast_distance(at(v), at_[1]); }

  // slot: the edge's index in the corner u's partner list (both corners), else kNone
  bool edge_free(std::uint32_t u, std::uint32_t w, std::uint32_t slot) {
    ++tests_;
    return slot != kNone ? graph_.visible(u, slot) : cs_.segment_free(at(u), at(w));
  }

  void relax(std::uint32_t u, std::uint32_t w, std::uint32_t slot) {
    if (closed_[w]) return;
    const double ng = g_[u] + fast_distance(at(u), at(w));
    if (!(ng < g_[w])) return;  // (the goal's cost is tentative too: it cannot prune)
    g_[w] = ng;
    parent_[w] = u;
    slot_[w] = slot;
    known_free_[w] = 0;
    open_.push({ng + h(w), w});
  }

  void expand(std::uint32_t u) {
    if (u == start_) {
      for (std::uint32_t w : start_partners_) relax(u, w, kNone);
    } else {
      const auto& partners = graph_.partners(u);
      for (std::uint32_t k = 0; k < partners.size(); ++k) relax(u, partners[k], k);
      if (!graph_.tangent_at(u, at_[1])) return;
    }
    // tested now, not when popped: otherwise the goal is popped again and again with blocked
    // edges, each time searching every expanded corner for a better one
    ++tests_;
    if (cs_.segment_free(at(u), at_[1])) relax(u, goal_, kNone);
  }

  // w's tentative edge is blocked: its cheapest expanded neighbour with a free edge, if any.
  // Partnership is symmetric, so w's own partner list holds every corner that could reach it.
  // (The goal is never here: its edges are tested before they are offered.)
  void reparent(std::uint32_t w) {
    std::vector<Option>& options = options_;  // reused: no allocation per blocked edge
    options.clear();
    auto offer = [&](std::uint32_t c, std::uint32_t slot) {
      if (c != parent_[w] && closed_[c]) options.push_back({g_[c] + fast_distance(at(c), at(w)), {c, slot}});
    };
    if (from_start_[w]) offer(start_, kNone);
    const auto& partners = graph_.partners(w);
    for (std::uint32_t k = 0; k < partners.size(); ++k) offer(partners[k], k);
    std::sort(options.begin(), options.end());
    g_[w] = kInf;
    for (const auto& [cost, edge] : options) {
      const auto [c, slot] = edge;
      // a corner-to-corner edge is looked up from w's side: the same segment
      if (slot != kNone ? (++tests_, graph_.visible(w, slot)) : edge_free(c, w, kNone)) {
        g_[w] = cost;
        parent_[w] = c;
        known_free_[w] = 1;
        open_.push({g_[w] + h(w), w});
        return;
      }
    }
  }

  const ConfigurationSpace& cs_;
  const CornerGraph& graph_;
  const std::uint32_t n_, start_, goal_;
  Point at_[2];
  std::vector<double> g_;
  std::vector<std::uint32_t> parent_, slot_;
  std::vector<char> closed_, from_start_, known_free_;  // known_free_: parent edge tested free
  std::vector<std::uint32_t> start_partners_;
  std::vector<Option> options_;
  std::vector<Entry> heap_;
  OpenQueue<Entry> open_{heap_};
  long long tests_ = 0;
};


// The route as an exactly valid polyline: arcs circumscribed within the tolerance, each piece
// tested exactly; finer pieces if the first try is blocked (they hug the arcs the search tested).
// `stop`, asked every 64 pieces, may end it: nullopt with `stopped` set.
std::optional<std::vector<Point>> valid_polyline(const ConfigurationSpace& cs, const TangentGraph& graph,
                                                 const DiskRoute& route, Point start, Point goal,
                                                 double h, long long& tests,
                                                 const Stop& stop, bool& stopped) {
  std::vector<std::uint32_t> round_of;
  auto arc_piece_free = [&](std::size_t k, Point a, Point b) {
    if (graph.circle(k).isolated && h <= kIsolationHalfAngle) return true;  // inside its ring
    return ++tests, graph.arc_piece_free(k, a, b);
  };
  auto piece_free = [&](std::size_t i, Point a, Point b) {
    if (!round_of[i]) return ++tests, cs.segment_free(a, b);
    if (round_of[i] == kArcPieceTested) return true;
    return arc_piece_free(round_of[i] - 1, a, b);
  };
  const ArcPieceTest refine = arc_piece_free;
  // each try as it is, then with its arcs cut finer where a piece is blocked (beside a door a
  // hair wider than 2r: there only pieces that hug the arc are free)
  for (int tries = 0; tries < 6; ++tries) {
    const bool refined = tries & 1;
    const std::optional<std::vector<Point>> made =
        route_polyline(graph, route, start, goal, h, &round_of, refined ? &refine : nullptr);
    if (made) {
      const std::vector<Point>& path = *made;
      bool free = true;
      for (std::size_t i = 0; free && i + 1 < path.size(); ++i) {
        if (stop.active() && (i & 63) == 0 && stop.reached()) return stopped = true, std::nullopt;
        free = piece_free(i, path[i], path[i + 1]);
      }
      if (free) return path;
    } else if (!refined) {
      return std::nullopt;  // a contact's line holds no double where a vertex must go
    }
    if (refined) h /= 4;
  }
  return std::nullopt;
}

// Model disk: the grown circles first; where they leave no room (a passage exactly 2r wide),
// the true ones. nullopt: neither found a valid route (the caller falls back to the corners).
std::optional<PlanResult> plan_disk(const PlanProblem& problem, double tolerance) {
  const ConfigurationSpace& cs = *problem.cspace;
  PlanResult result;
  for (bool exact_radius : {false, true}) {
    const TangentGraph& graph = tangent_graph_of(cs, exact_radius);
    bool timed_out = false;
    std::optional<DiskRoute> route =
        shortest_disk_route(cs, graph, problem.start, problem.goal, result.evaluations, problem.stop, timed_out);
    if (timed_out) {
      result.status = PlanStatus::timeout;
      result.reason = kSearchTimedOut;
      return result;
    }
    if (!route) continue;
    const LengthBounds length = true_route_length(graph, *route, problem.start, problem.goal);
    // The coarse polyline first: a few pieces per arc, and what a time limit reached while the
    // fine one is cut leaves (valid, up to 2 % longer round each arc).
    constexpr double kCoarseHalfAngle = 0.2;  // a quarter turn in four pieces, 2 % beyond r at worst
    bool stopped = false;
    std::optional<std::vector<Point>> coarse;
    // (stopped too: a route of 250,000 arcs round a polygon of a million vertices takes 0.5 s)
    if (problem.stop.active() || problem.wants_coarse_path)
      coarse = valid_polyline(cs, graph, *route, problem.start, problem.goal, kCoarseHalfAngle, result.evaluations,
                              problem.stop, stopped);
    std::optional<std::vector<Point>> path;
    // the tolerance's half-angle is first order (tan h - h ~ h^3 / 3): halve it until it holds
    for (double h = half_angle_for(graph, *route, tolerance), tries = 0; tries < 8; h /= 2, ++tries) {
      std::optional<std::vector<Point>> finer = valid_polyline(cs, graph, *route, problem.start, problem.goal, h,
                                                               result.evaluations, problem.stop, stopped);
      if (stopped) break;  // keeping the finest valid one so far, or the coarse one
      path = std::move(finer);
      if (!path || path_length(*path) <= length.lower * (1 + tolerance)) break;
    }
    if (stopped && !path) path = coarse;
    if (!path) {
      if (!stopped) continue;
      result.status = PlanStatus::timeout;
      result.reason = kSearchTimedOut;
      return result;
    }
    result.path = std::move(*path);
    result.coarse_path = coarse ? std::move(*coarse) : result.path;
    result.curve = route_curve(graph, *route, problem.start, problem.goal);
    result.route_length = length;
    result.optimal = path_length(result.path) <= length.lower * (1 + tolerance);
    result.status = stopped ? PlanStatus::timeout : PlanStatus::ok;
    if (stopped)
      result.reason = "the time limit was reached while the route's arcs were cut to the arc tolerance: the path "
                      "is the route with coarser arcs (exactly valid, a little longer)";
    return result;
  }
  return std::nullopt;
}

// A door a hair wider than 2r (below 2^-46 of the scale), or exactly 2r on a line with no double
// near it, is closed by the grown circles and not made exact by a contact: beside it a route is
// not proven the shortest.
PlanResult unproven_beside_unresolved_door(PlanResult r, const ConfigurationSpace& cs) {
  if (tangent_graph_of(cs).unresolved()) {
    r.optimal = false, r.optimum_unproven = true;
    r.unproven_reason = "a passage within 2^-46 of the scale of 2r wide is near, which the search can go round";
  }
  return r;
}

// The visibility planner's one parameter, declared once.
const BoundParameters<VisibilityParameters>& visibility_parameters() {
  static const BoundParameters<VisibilityParameters> all{ParameterBinder<VisibilityParameters>{{}}.real(
      "arc_tolerance", &VisibilityParameters::arc_tolerance, 1e-12, 1,
      "the returned polyline is at most this much longer (relative) than the curved route "
      "it stands for: arcs circumscribed by tangent pieces")};
  return all;
}

}  // namespace

PlannerRegistration visibility_registration() {
  PlannerCapabilities can;
  can.returns_optimum = can.honours_time_limit = true;
  return bound_registration<VisibilityPlanner>(
      {"visibility",
       "the exact optimum: lazy A* over the true disk's tangent graph (--cspace kgon: the K-gon's corner graph)", can,
       {}},
      visibility_parameters());
}

ParameterList VisibilityPlanner::parameters(double robot_radius) const {
  return parameters_as_used(visibility_parameters(), p_, robot_radius);
}

void VisibilityPlanner::prepare(const ConfigurationSpace& cspace) const {
  if (searches_tangents(cspace)) tangent_graph_of(cspace);
  else corner_graph_of(cspace);
}

PlanResult VisibilityPlanner::plan(const PlanProblem& problem) const {
  const bool disk = searches_tangents(*problem.cspace);
  if (disk)
    if (std::optional<PlanResult> r = plan_disk(problem, p_.arc_tolerance))
      return unproven_beside_unresolved_door(std::move(*r), *problem.cspace);
  PlanResult result;
  CornerSearch search(*problem.cspace, problem.start, problem.goal);
  bool timed_out = false;
  if (std::optional<std::vector<Point>> path = search.run(problem.stop, timed_out)) {
    result.path = std::move(*path);
    result.status = PlanStatus::ok;
    // the corner graph's optimum is the true one without arcs (where obstacles touch too: its
    // touching corners pair with every corner, corner_graph.h)
    result.optimal = !disk;
    if (disk) {
      result.optimum_unproven = true;
      result.unproven_reason = "the true disk's route search found no route: the path is the corners' fallback "
                               "polyline, not proven the shortest";
    }
  } else if (timed_out) {
    result.status = PlanStatus::timeout;
    result.reason = kSearchTimedOut;
  } else {
    result.reason = "the goal is not reachable from the start in the C-space";
  }
  result.evaluations = search.tests();
  return result;
}

}  // namespace psoplan
