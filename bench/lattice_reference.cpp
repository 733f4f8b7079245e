// An independent best-known arrival among moving obstacles (issue 34): a brute-force search over
// a space-time lattice, every edge decided by the library's exact judges, the path found checked
// again by the exact timed validate(). Its arrival is an UPPER BOUND on the optimum (a plan that
// exists and is exactly valid), not the optimum: the lattice has 16 headings and time buckets.
//
// Lattice: grid points start + h (i, j) inside the bounds (or a box round start, goal and the
// obstacles), the goal joined from every grid point within sqrt(5) h of it; moves to the 16
// neighbours (the 8 and the knight moves: headings every ~22.5 degrees) at full speed v, and waits
// of dt = h / v. Times are continuous (each move's arrival rounded up until the exact speed test
// holds); states at one point are merged per time bucket of width dt (the earliest kept).
// Best-first by arrival + straight-line time to the goal.
//
// Convention (main's coming default): after arriving the robot STAYS at the goal, so a goal state
// ends the search only if the hold (goal, T) -> (goal, T_end) clears every mover, T_end the last
// motion key of all (movers stand still afterwards). The path written includes that hold point.
//
// Usage: lattice_reference SCENARIO [--h H] [--max-nodes N] [--time-limit S] [--no-shortcut]
//                          [--wkt FILE]
// --time-limit is in seconds (default 20), --h the spacing (default 0.5). Prints one JSON line.
// Exit 0 with a path or none found, 1 if a path failed the exact judge (a bug: the last path
// that passed is reported, or none), 2 for bad input.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <queue>
#include <string>
#include <unordered_map>
#include <vector>

#include "psoplan/psoplan.h"
#include "psoplan/geometry/box_grid.h"  // boxes_meet
#include "psoplan/geometry/timed_validator.h"
#include "psoplan/io/world_io.h"
#include "psoplan/io/wkt.h"

using namespace psoplan;

namespace {

using Clock = std::chrono::steady_clock;

struct Options {
  std::string scenario, wkt;
  double h = 0.5;
  long max_nodes = 3'000'000;
  double time_limit_s = 20;  // seconds
  bool shortcut = true;
};

// ---- the movers' float prefilter ----

// A mover's shape box as written (a circle's: centre +- R).
Box shape_box(const Obstacle& o) {
  Box b{INFINITY, INFINITY, -INFINITY, -INFINITY};
  extend(b, o);
  return b;
}

// A box holding the mover over [t0, t1]: its shape box moved by the offsets at t0 and t1 and by
// every key strictly between (between keys the offset is a convex combination of theirs), grown
// by `margin`. Doubles (the interpolation rounds by a few ulps, far inside the margin's slack):
// used only to skip movers whose box is beyond the margin, never to accept a close one.
Box swept_box(const MovingObstacle& m, const Box& shape, double t0, double t1, double margin) {
  const Motion& k = m.motion;
  const Point a = offset_at(k, t0), b = offset_at(k, t1);
  Box d{std::min(a.x, b.x), std::min(a.y, b.y), std::max(a.x, b.x), std::max(a.y, b.y)};
  auto it = std::upper_bound(k.begin(), k.end(), t0, [](double t, const MotionKey& key) { return t < key.t; });
  for (; it != k.end() && it->t < t1; ++it) extend(d, Point{it->dx, it->dy});
  return {shape.xmin + d.xmin - margin, shape.ymin + d.ymin - margin, shape.xmax + d.xmax + margin,
          shape.ymax + d.ymax + margin};
}

// Does the segment pq meet the closed box? Liang-Barsky clipping in doubles: a crossing missed by
// rounding passes within rounding of a corner or an endpoint, which the distances below see.
bool segment_meets_box(Point p, Point q, const Box& b) {
  double lo = 0, hi = 1;
  const double d[2] = {q.x - p.x, q.y - p.y}, from[2] = {p.x, p.y}, min[2] = {b.xmin, b.ymin}, max[2] = {b.xmax, b.ymax};
  for (int k = 0; k < 2; ++k) {
    if (d[k] == 0) {
      if (from[k] < min[k] || from[k] > max[k]) return false;
      continue;
    }
    double t0 = (min[k] - from[k]) / d[k], t1 = (max[k] - from[k]) / d[k];
    if (t0 > t1) std::swap(t0, t1);
    lo = std::max(lo, t0), hi = std::min(hi, t1);
    if (lo > hi) return false;
  }
  return true;
}

// Distance in doubles from the segment pq to the closed box (0 when they meet).
double segment_box_distance(Point p, Point q, const Box& b) {
  auto to_box = [&](Point x) {
    const double dx = std::max({b.xmin - x.x, 0.0, x.x - b.xmax}), dy = std::max({b.ymin - x.y, 0.0, x.y - b.ymax});
    return std::hypot(dx, dy);
  };
  auto to_segment = [&](Point x) {
    const double ux = q.x - p.x, uy = q.y - p.y, L2 = ux * ux + uy * uy;
    const double u = L2 > 0 ? std::clamp(((x.x - p.x) * ux + (x.y - p.y) * uy) / L2, 0.0, 1.0) : 0;
    return std::hypot(x.x - p.x - u * ux, x.y - p.y - u * uy);
  };
  if (segment_meets_box(p, q, b)) return 0;
  // apart: the nearest pair has an endpoint of the segment or a corner of the box
  return std::min({to_box(p), to_box(q), to_segment({b.xmin, b.ymin}), to_segment({b.xmax, b.ymin}),
                   to_segment({b.xmin, b.ymax}), to_segment({b.xmax, b.ymax})});
}

// Is the robot moving a -> b certainly beyond r of the mover, by a slack far above the doubles'
// rounding? Per piece between the mover's keys the robot seen from the mover moves straight: its
// distance to the shape's box (a circle: to the centre, less R) decides. A filter: false only
// sends the edge to the exact test.
bool surely_clear(const MovingObstacle& m, const Box& shape, TimedPoint a, TimedPoint b, double margin) {
  std::vector<double> times{a.t};
  auto it = std::upper_bound(m.motion.begin(), m.motion.end(), a.t, [](double t, const MotionKey& k) { return t < k.t; });
  for (; it != m.motion.end() && it->t < b.t; ++it) times.push_back(it->t);
  times.push_back(b.t);
  auto relative = [&](double t) {  // the robot at t, seen from the mover
    const double u = b.t > a.t ? (t - a.t) / (b.t - a.t) : 0;
    const Point o = offset_at(m.motion, t);
    return Point{a.x + u * (b.x - a.x) - o.x, a.y + u * (b.y - a.y) - o.y};
  };
  const bool circle = m.shape.kind == Obstacle::Kind::circle;
  for (std::size_t k = 0; k + 1 < times.size(); ++k) {
    const Point p = relative(times[k]), q = relative(times[k + 1]);
    const double d = circle ? segment_box_distance(p, q, Box{m.shape.circle.center.x, m.shape.circle.center.y,
                                                             m.shape.circle.center.x, m.shape.circle.center.y}) -
                                  m.shape.circle.radius
                            : segment_box_distance(p, q, shape);
    if (!(d > margin)) return false;
  }
  return true;
}

// ---- the exact edge test ----

struct Judge {
  const World& world;
  double r, v;
  double margin;  // r plus a slack far above the doubles' rounding of the boxes (never a verdict)
  std::vector<Box> shapes;
  long exact_tests = 0;

  explicit Judge(const World& w) : world(w), r(w.robot_radius()), v(*w.options().robot_speed) {
    double scale = 1;
    for (const MovingObstacle& m : w.moving_obstacles()) {
      shapes.push_back(shape_box(m.shape));
      const Box& s = shapes.back();
      for (const MotionKey& k : m.motion)
        scale = std::max({scale, std::abs(s.xmin) + std::abs(k.dx), std::abs(s.xmax) + std::abs(k.dx),
                          std::abs(s.ymin) + std::abs(k.dy), std::abs(s.ymax) + std::abs(k.dy)});
    }
    margin = r + 1e-9 * scale;
  }

  // The movers whose swept box over [t0, t1] meets `area` (grown by the margin): the only ones an
  // edge inside `area` during [t0, t1] can come within r of.
  std::vector<int> near(const Box& area, double t0, double t1) const {
    std::vector<int> out;
    const auto& movers = world.moving_obstacles();
    for (std::size_t i = 0; i < movers.size(); ++i)
      if (boxes_meet(area, swept_box(movers[i], shapes[i], t0, t1, margin))) out.push_back(static_cast<int>(i));
    return out;
  }

  // Does the timed segment a -> b clear every mover of `candidates`? Exact (the judge's own test);
  // the swept box and the float distance only skip movers beyond r by the slack.
  bool movers_clear(TimedPoint a, TimedPoint b, const std::vector<int>& candidates) {
    const Box seg{std::min(a.x, b.x), std::min(a.y, b.y), std::max(a.x, b.x), std::max(a.y, b.y)};
    const auto& movers = world.moving_obstacles();
    for (int i : candidates) {
      if (!boxes_meet(seg, swept_box(movers[i], shapes[i], a.t, b.t, margin))) continue;
      if (surely_clear(movers[i], shapes[i], a, b, margin)) continue;
      ++exact_tests;
      if (!timed_segment_clears(movers[i], r, a, b)) return false;
    }
    return true;
  }

  // The static obstacles and bounds (the C-space's exact test for the true disk), and the movers.
  bool segment_clear(TimedPoint a, TimedPoint b) {
    if (!world.cspace().segment_free(a.p(), b.p())) return false;
    const Box seg{std::min(a.x, b.x), std::min(a.y, b.y), std::max(a.x, b.x), std::max(a.y, b.y)};
    return movers_clear(a, b, near(seg, a.t, b.t));
  }
};

// ---- the lattice ----

constexpr int kMoves = 16;
constexpr int kDi[kMoves] = {1, 1, 0, -1, -1, -1, 0, 1, 2, 1, -1, -2, -2, -1, 1, 2};
constexpr int kDj[kMoves] = {0, 1, 1, 1, 0, -1, -1, -1, 1, 2, 2, 1, -1, -2, -2, -1};

struct Lattice {
  Point start, goal;
  double h;
  int i0, i1, j0, j1;  // grid index ranges (inclusive); grid point (i, j) = start + h (i, j)
  int goal_id;         // after the grid's ids

  int width() const { return i1 - i0 + 1; }
  int id(int i, int j) const { return (j - j0) * width() + (i - i0); }
  bool inside(int i, int j) const { return i >= i0 && i <= i1 && j >= j0 && j <= j1; }
  int gi(int id) const { return id % width() + i0; }
  int gj(int id) const { return id / width() + j0; }
  Point at(int id) const {
    if (id == goal_id) return goal;
    return {start.x + h * gi(id), start.y + h * gj(id)};  // (0, 0) is the start exactly
  }
};

// The region the grid covers: the C-space's free box (the bounds shrunk by r), else a box round
// start, goal and every obstacle (at every key) grown by 2 h.
Box grid_region(const World& w, const Query& q, double h) {
  if (auto fb = w.cspace().free_box()) return *fb;
  Box b{q.start.x, q.start.y, q.start.x, q.start.y};
  extend(b, q.goal);
  for (const Obstacle& o : w.obstacles()) extend(b, o);
  for (const MovingObstacle& m : w.moving_obstacles()) {
    const Box s = shape_box(m.shape);
    for (const MotionKey& k : m.motion) extend(b, Box{s.xmin + k.dx, s.ymin + k.dy, s.xmax + k.dx, s.ymax + k.dy});
  }
  const double g = 2 * h + w.robot_radius();
  return {b.xmin - g, b.ymin - g, b.xmax + g, b.ymax + g};
}

Lattice make_lattice(const World& w, const Query& q, double h) {
  const Box b = grid_region(w, q, h);
  Lattice L{q.start, q.goal, h, 0, 0, 0, 0, 0};
  L.i0 = static_cast<int>(std::ceil((b.xmin - q.start.x) / h));
  L.i1 = static_cast<int>(std::floor((b.xmax - q.start.x) / h));
  L.j0 = static_cast<int>(std::ceil((b.ymin - q.start.y) / h));
  L.j1 = static_cast<int>(std::floor((b.ymax - q.start.y) / h));
  L.i0 = std::min(L.i0, 0), L.i1 = std::max(L.i1, 0), L.j0 = std::min(L.j0, 0), L.j1 = std::max(L.j1, 0);
  L.goal_id = L.width() * (L.j1 - L.j0 + 1);
  return L;
}

// ---- the search ----

struct State {
  int node;
  double t;
  int parent;  // index in the states, -1 at the start
};

struct Search {
  const Query& q;
  Judge& judge;
  const Lattice& L;
  const Options& opt;
  double dt, t_end;
  std::vector<State> states;
  std::unordered_map<long long, double> best;    // (node, bucket) -> earliest time pushed
  std::unordered_map<long long, char> statics;   // (node, move) -> static segment free (cached)
  std::vector<char> goal_near;                   // grid ids within sqrt(5) h of the goal
  long expanded = 0;
  std::string end = "exhausted";

  using Entry = std::pair<double, int>;  // (arrival + heuristic, state)
  std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> open;

  Search(const Query& query, Judge& j, const Lattice& lat, const Options& o)
      : q(query), judge(j), L(lat), opt(o), dt(lat.h / j.v), t_end(0) {
    for (const MovingObstacle& m : j.world.moving_obstacles()) t_end = std::max(t_end, motion_end(m.motion));
    goal_near.assign(L.goal_id, 0);
    const int reach = 3;
    const int gi = static_cast<int>(std::lround((q.goal.x - q.start.x) / L.h));
    const int gj = static_cast<int>(std::lround((q.goal.y - q.start.y) / L.h));
    for (int i = gi - reach; i <= gi + reach; ++i)
      for (int jj = gj - reach; jj <= gj + reach; ++jj)
        if (L.inside(i, jj) && distance(L.at(L.id(i, jj)), q.goal) <= std::sqrt(5.0) * L.h) goal_near[L.id(i, jj)] = 1;
  }

  double heuristic(int node) const { return distance(L.at(node), q.goal) / judge.v; }
  long long key(int node, double t) const { return static_cast<long long>(node) * 4'000'000'000LL + static_cast<long long>(t / dt); }

  void push(int node, double t, int parent) {
    auto [it, fresh] = best.try_emplace(key(node, t), t);
    if (!fresh && it->second <= t) return;  // this bucket has an earlier arrival
    it->second = t;
    states.push_back({node, t, parent});
    open.push({t + heuristic(node), static_cast<int>(states.size()) - 1});
  }

  // Is the grid move (from, move) free of the static obstacles and bounds? Cached: it never changes.
  bool static_free(int from, int move, int to) {
    auto [it, fresh] = statics.try_emplace(static_cast<long long>(from) * kMoves + move, 0);
    if (fresh) it->second = judge.world.cspace().segment_free(L.at(from), L.at(to));
    return it->second;
  }

  // The successors of one state: a wait, the 16 moves, the goal when near; each edge exact.
  void expand(int s) {
    const State st = states[s];
    const Point p = L.at(st.node);
    const TimedPoint a{p.x, p.y, st.t};
    const double reach = 2.3 * L.h;  // every move (and the goal) lies within sqrt(5) h
    const Box area{p.x - reach, p.y - reach, p.x + reach, p.y + reach};
    const std::vector<int> near = judge.near(area, st.t, st.t + 3 * dt);  // every edge from here ends by then
    if (judge.movers_clear(a, {p.x, p.y, st.t + dt}, near)) push(st.node, st.t + dt, s);
    if (st.node == L.goal_id) return;  // from the goal only waits (arriving later is searched from the grid)
    const int i = L.gi(st.node), j = L.gj(st.node);
    for (int m = 0; m < kMoves; ++m) {
      const int ni = i + kDi[m], nj = j + kDj[m];
      if (!L.inside(ni, nj)) continue;
      const int to = L.id(ni, nj);
      if (!static_free(st.node, m, to)) continue;
      const TimedPoint b = arrival_at(a, L.at(to), judge.v, judge.v);
      if (judge.movers_clear(a, b, near)) push(to, b.t, s);
    }
    if (goal_near[st.node] && judge.world.cspace().segment_free(p, q.goal)) {
      const TimedPoint b = arrival_at(a, q.goal, judge.v, judge.v);
      if (judge.movers_clear(a, b, near)) push(L.goal_id, b.t, s);
    }
  }

  // Can the robot stay at the goal from t until every mover has stopped?
  bool hold_clear(double t) {
    if (t >= t_end) return true;  // nothing moves any more, and it was clear on arriving
    return judge.segment_clear({q.goal.x, q.goal.y, t}, {q.goal.x, q.goal.y, t_end});
  }

  // The state that reached the goal and can hold it, or -1.
  int run(Clock::time_point deadline) {
    if (!judge.world.cspace().point_free(q.start)) return end = "start blocked", -1;
    push(L.id(0, 0), 0, -1);
    while (!open.empty()) {
      const auto [f, s] = open.top();
      open.pop();
      if (best[key(states[s].node, states[s].t)] < states[s].t) continue;  // superseded in its bucket
      if (states[s].node == L.goal_id && hold_clear(states[s].t)) return end = "found", s;
      if (++expanded > opt.max_nodes) return end = "node cap", -1;
      if (expanded % 256 == 0 && Clock::now() > deadline) return end = "time limit", -1;
      expand(s);
    }
    return -1;
  }

  TimedPath path_to(int s) const {
    TimedPath p;
    for (; s >= 0; s = states[s].parent) {
      const Point x = L.at(states[s].node);
      p.push_back({x.x, x.y, states[s].t});
    }
    std::reverse(p.begin(), p.end());
    return p;
  }
};

// ---- tightening: shortcuts at full speed ----

// Is it safe to wait at p from t0 to t1 (t0 <= t1)? A wait of no length is.
bool wait_clear(Judge& judge, Point p, double t0, double t1) {
  return t0 >= t1 || judge.segment_clear({p.x, p.y, t0}, {p.x, p.y, t1});
}

// From a valid path (holding its goal), one no later. Invariant: the current point a is the old
// path's point i, reached at a.t <= path[i].t, and waiting there until path[i].t is clear, so the
// rest of the old path always completes it. Each step goes at full speed straight to the farthest
// later point j it reaches clear, no later than the old path did, where it can wait until
// path[j].t (which keeps the invariant); failing that it waits and follows the old segment.
// Every segment kept is one the exact tests passed; the caller judges the whole path again.
TimedPath shortcut(Judge& judge, const TimedPath& path) {
  TimedPath out{path.front()};
  std::size_t i = 0;
  while (i + 1 < path.size()) {
    const TimedPoint a = out.back();
    std::size_t j = path.size() - 1;
    for (; j > i; --j) {
      if (path[j].x == a.x && path[j].y == a.y) continue;  // the same place: a wait, not a shortcut
      const TimedPoint b = arrival_at(a, path[j].p(), judge.v, judge.v);
      if (b.t <= path[j].t && judge.segment_clear(a, b) && wait_clear(judge, b.p(), b.t, path[j].t)) {
        out.push_back(b);
        break;
      }
    }
    if (j == i) {  // no shortcut from here: the old path's wait and segment
      if (a.t < path[i].t) out.push_back(path[i]);
      out.push_back(path[i + 1]);
      j = i + 1;
    }
    i = j;
  }
  return out;
}

// ---- output ----

// The path with the hold at the goal until every mover has stopped (what the judge sees).
TimedPath with_hold(TimedPath p, double t_end) {
  if (p.back().t < t_end) p.push_back({p.back().x, p.back().y, t_end});
  return p;
}

std::string verdict(const World& w, const Query& q, const TimedPath& p) {
  const ValidationResult v = validate(w, q, p);
  return v.valid ? "valid" : "invalid: " + violation_message(w, *v.violation);
}

Options parse(int argc, char** argv) {
  Options o;
  for (int k = 1; k < argc; ++k) {
    const std::string a = argv[k];
    auto value = [&]() -> std::string {
      if (k + 1 >= argc) throw std::invalid_argument(a + ": needs a value");
      return argv[++k];
    };
    if (a == "--h") o.h = std::stod(value());
    else if (a == "--max-nodes") o.max_nodes = std::stol(value());
    else if (a == "--time-limit") o.time_limit_s = std::stod(value());
    else if (a == "--wkt") o.wkt = value();
    else if (a == "--no-shortcut") o.shortcut = false;
    else if (!a.empty() && a[0] == '-') throw std::invalid_argument("unknown option " + a);
    else o.scenario = a;
  }
  if (o.scenario.empty()) throw std::invalid_argument("usage: lattice_reference SCENARIO [--h H] [--max-nodes N] [--time-limit S] [--no-shortcut] [--wkt FILE]");
  if (!(o.h > 0)) throw std::invalid_argument("--h must be > 0");
  return o;
}

// What the search found, judged: the path reported (empty when none passes), and any path the
// exact judge rejected (a bug: the edges were decided by the same exact tests).
struct Outcome {
  TimedPath lattice, path;
  std::string verdict = "none";
  std::vector<std::string> bugs;
};

// The lattice path judged again by the exact timed validate() with its hold; then tightened, each
// pass judged again, the last one that passes kept.
Outcome judged(Judge& judge, const World& w, const Query& q, TimedPath lattice, double t_end, bool tighten) {
  Outcome o;
  o.lattice = std::move(lattice);
  o.verdict = verdict(w, q, with_hold(o.lattice, t_end));
  if (o.verdict != "valid") return o.bugs.push_back("the lattice path fails the exact judge: " + o.verdict), o;
  o.path = o.lattice;
  for (int pass = 0; tighten && pass < 3; ++pass) {
    TimedPath s = shortcut(judge, o.path);
    if (arrival_time(s) >= arrival_time(o.path)) break;
    const std::string v = verdict(w, q, with_hold(s, t_end));
    if (v != "valid") return o.bugs.push_back("a tightened path fails the exact judge: " + v), o;
    o.path = std::move(s);
  }
  return o;
}

std::string json_string(const std::string& s) {
  std::string o = "\"";
  for (char c : s) o += c == '"' || c == '\\' ? std::string("\\") + c : std::string(1, c);
  return o + "\"";
}

std::string json_time(const TimedPath& p) {
  if (p.empty()) return "null";
  char text[32];
  std::snprintf(text, sizeof text, "%.17g", arrival_time(p));
  return text;
}

void print_json(const Options& opt, const Search& search, const Judge& judge, const Outcome& o, double search_ms,
                double ms) {
  const char* status = !o.path.empty() ? "ok" : o.lattice.empty() ? "not_found" : "judge_rejected";
  std::printf("{\"scenario\": %s, \"status\": \"%s\", \"end\": %s, \"arrival\": %s, \"lattice_arrival\": %s, "
              "\"hold_until\": %.17g, \"h\": %g, \"nodes\": %ld, \"states\": %zu, \"exact_tests\": %ld, "
              "\"search_ms\": %.1f, \"ms\": %.1f, \"points\": %zu, \"verdict\": %s}\n",
              json_string(opt.scenario).c_str(), status, json_string(search.end).c_str(), json_time(o.path).c_str(),
              json_time(o.lattice).c_str(), search.t_end, opt.h, search.expanded, search.states.size(),
              judge.exact_tests, search_ms, ms, o.path.size(), json_string(o.verdict).c_str());
}

double ms_since(Clock::time_point t0) { return std::chrono::duration<double, std::milli>(Clock::now() - t0).count(); }

}  // namespace

int main(int argc, char** argv) {
  Options opt;
  std::unique_ptr<Problem> problem;
  try {
    opt = parse(argc, argv);
    problem = std::make_unique<Problem>(load_problem(opt.scenario));
  } catch (const std::exception& e) {
    std::fprintf(stderr, "lattice_reference: %s\n", e.what());
    return 2;
  }
  const World& world = problem->world;
  const Query q = problem->query();
  if (!world.has_motion()) {
    std::fprintf(stderr, "lattice_reference: %s has no moving obstacle\n", opt.scenario.c_str());
    return 2;
  }
  const auto t0 = Clock::now();
  world.cspace();  // built inside the clock, as a planner's C-space is counted in its time_ms
  Judge judge(world);
  const Lattice L = make_lattice(world, q, opt.h);
  Search search(q, judge, L, opt);
  const auto limit = std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(opt.time_limit_s));
  const int found = search.run(t0 + limit);
  const double search_ms = ms_since(t0);
  Outcome o;
  if (found >= 0) o = judged(judge, world, q, search.path_to(found), search.t_end, opt.shortcut);
  if (!o.path.empty() && !opt.wkt.empty())
    std::ofstream(opt.wkt) << format_timed_linestring(with_hold(o.path, search.t_end)) << "\n";
  print_json(opt, search, judge, o, search_ms, ms_since(t0));
  for (const std::string& bug : o.bugs) std::fprintf(stderr, "BUG: %s\n", bug.c_str());
  return o.bugs.empty() ? 0 : 1;
}
