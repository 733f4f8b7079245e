#include "psoplan/planner/paper_planner.h"

#include "line_feasibility.h"

#include <algorithm>
#include <cstdint>
#include <functional>
#include <cmath>
#include <limits>
#include <optional>

namespace psoplan {
namespace {

PlanResult no_path(PlanResult r, std::string reason) {
  r.status = PlanStatus::not_found;
  r.reason = std::move(reason);
  r.path.clear();
  return r;
}

// What the planner had at the time limit: the waypoints of the `done` lines of `n`.
PlanResult timed_out(PlanResult result, const std::vector<Point>& path, std::size_t done, std::size_t n) {
  result.path = path;
  result.status = PlanStatus::timeout;
  result.reason = "the time limit was reached after " + std::to_string(done) + " of " + std::to_string(n) +
                  " grid lines (the path ends at the last waypoint found)";
  return result;
}

// The convergence series of a plan: after iteration t, the sum over the lines searched of each
// line's best fitness delta_i (a line that stopped early keeps its last value); NaN while some
// line has no valid point yet.
std::vector<double> summed_convergence(const std::vector<std::vector<Score>>& histories) {
  std::size_t iterations = 0;
  for (const auto& h : histories) iterations = std::max(iterations, h.size());
  std::vector<double> series(iterations, 0.0);
  for (const auto& h : histories)
    for (std::size_t t = 0; t < iterations && !h.empty(); ++t) {
      const Score& s = h[std::min(t, h.size() - 1)];
      series[t] += s.feasible() ? s.cost : std::numeric_limits<double>::quiet_NaN();
    }
  return series;
}

// Every parameter of the paper's planner, declared once: the registry's specs, make() and
// parameters(r) come from it.
const BoundParameters<PaperParameters>& paper_parameters() {
  static const BoundParameters<PaperParameters> all = [] {
    const PaperParameters d;
    const ParameterBinder<PaperParameters> bind{d};
    using P = PaperParameters;
    return joined<P>({within(&P::swarm, swarm_run_parameters(d.swarm)),
                      {bind.integer("waypoints", &P::waypoints, 0, 100000, "grid lines n (0: the straight segment only)")},
                      within(&P::swarm, swarm_motion_parameters(d.swarm, "world units")),
                      {bind.seed(&P::seed)}});
  }();
  return all;
}

}  // namespace

PlannerRegistration paper_registration() {
  PlannerCapabilities can;
  can.runs_swarm = can.has_convergence = can.honours_time_limit = true;
  can.convergence_note = "sum over grid lines";
  return bound_registration<PaperPlanner>(
      {"paper", "the paper's planner (Alam, Rafique, Khan): one PSO per grid line, greedy, Algorithm 2", can, {}},
      paper_parameters());
}

ParameterList PaperPlanner::parameters(double robot_radius) const {
  return parameters_as_used(paper_parameters(), p_, robot_radius);
}

namespace {

// A candidate's exact score on grid line i: the line's proven verdicts (what wp_{i-1} sees of
// the line, and on the last line what the goal sees), and exact tests where they leave it open.
// The paper's "worst fitness" for invalid points: every invalid candidate scores the same.
struct CandidateScore {
  const ConfigurationSpace& cs;
  const GridLine& line;
  Point previous, goal;
  bool last;
  const LineFeasibility& seen_from_previous;
  const LineFeasibility& seen_from_goal;
  std::optional<Box> free_box;

  bool feasible(double s, Point p) const {
    using Verdict = LineFeasibility::Verdict;
    const Verdict from_previous = seen_from_previous.segment_to(s, true);
    if (from_previous == Verdict::blocked) return false;
    auto inside_free_box = [&] { return !free_box || inside_closed(*free_box, p); };
    if (from_previous == Verdict::unsure ? !cs.point_free(p) || !cs.segment_free(previous, p) : !inside_free_box())
      return false;
    if (!last) return true;
    const Verdict to_goal = seen_from_goal.segment_to(s, true);
    return to_goal == Verdict::unsure ? cs.segment_free(p, goal) : to_goal == Verdict::free;
  }
  Score operator()(double s) const {
    const Point p = line.at(s);
    return feasible(s, p) ? Score{0, distance(previous, p) + distance(p, goal)} : Score{1, 0};
  }
};

// Beside a feasible pbest, a candidate that would cost no less is not tested: whether it is
// valid or not, the swarm keeps pbest (and gbest), exactly as with its true score. Which
// candidates those are is found first, for the whole iteration, in a loop without branches
// that the compiler vectorises: a certified filter, the plain square-root formula being
// within 8 ulps of hypot's (relative), so a rough cost 2^-48 above pbest's proves the exact
// one not below it. `beaten` is scratch (not char, which may alias the doubles read).
auto scores_with_pbest_filter(const CandidateScore& exact, std::vector<std::int32_t>& beaten) {
  return [&exact, &beaten](const double* s, std::size_t count, std::size_t, const Score* pbest, Score* scores) {
    beaten.resize(count);
    std::int32_t* const out = beaten.data();
    const GridLine& line = exact.line;
    const double ox = line.origin.x, oy = line.origin.y, ux = line.direction.x, uy = line.direction.y;
    const double fx = exact.previous.x, fy = exact.previous.y, gx = exact.goal.x, gy = exact.goal.y;
    for (std::size_t j = 0; j < count; ++j) {
      const double px = ox + s[j] * ux, py = oy + s[j] * uy;
      const double ax = px - fx, ay = py - fy, bx = gx - px, by = gy - py;
      const double rough = std::sqrt(ax * ax + ay * ay) + std::sqrt(bx * bx + by * by);
      out[j] = (pbest[j].violation == 0) & (rough > pbest[j].cost * (1 + 0x1p-48)) & (rough > 1e-130);
    }
    for (std::size_t j = 0; j < count; ++j) scores[j] = out[j] ? pbest[j] : exact(s[j]);
  };
}

// For figures: the first particles on line i, and the path to gbest (none unless the trace asks
// for them).
SwarmObserver line_recorder(PlanTrace* plan_trace, std::size_t i, const GridLine& line, const std::vector<Point>& path) {
  if (!plan_trace || !plan_trace->record_swarm) return {};
  SwarmTrace* trace = &plan_trace->swarm;
  trace->per_line = true;
  return [trace, i, &line, &path](int iteration, const double* s, std::size_t count, std::size_t,
                                  const std::vector<double>& gbest) {
    SwarmSnapshot shot{static_cast<int>(i), iteration, {}, path};
    for (std::size_t j = 0; j < count && j < static_cast<std::size_t>(trace->keep); ++j)
      shot.particles.push_back({line.at(s[j])});
    shot.best.push_back(line.at(gbest[0]));
    trace->snapshots.push_back(std::move(shot));
  };
}

// Algorithm 2, step i: the swarm on grid line i from wp_{i-1} = path.back(); nullopt when the
// time limit is reached while the line's visibility is set up.
std::optional<SwarmResult> search_line(const SwarmParameters& swarm, const PlanProblem& problem, std::size_t i,
                                       bool last, const GridLine& line, const std::vector<Point>& path,
                                       Random& random) {
  const ConfigurationSpace& cs = *problem.cspace;
  // a time limit is asked within a line too (its set-up and every swarm iteration): on a large
  // map one line takes milliseconds
  const LineFeasibility seen_from_previous(cs, path.back(), line, problem.stop);
  const GridLine none{{}, {}, 1, 0};  // (an empty line: no verdicts to prove)
  const LineFeasibility seen_from_goal(cs, problem.goal, last ? line : none, problem.stop);
  if (seen_from_previous.stopped() || seen_from_goal.stopped()) return std::nullopt;
  const CandidateScore exact{cs, line, path.back(), problem.goal, last, seen_from_previous, seen_from_goal,
                             cs.free_box()};
  std::vector<std::int32_t> beaten;
  return SwarmOptimizer(swarm).minimise_batched({line.lo}, {line.hi}, scores_with_pbest_filter(exact, beaten),
                                              random, {}, problem.stop, line_recorder(problem.trace, i, line, path));
}

}  // namespace

// Algorithm 2: for i = 1..n, PSO picks the point on grid line i that minimises eq. 12 for
// that waypoint, delta = beta + d(wp_i, GP) with beta = d(wp_{i-1}, wp_i) (eqs. 9 and 11 read
// per waypoint). Invalid candidates (inside the C-space, or seen from wp_{i-1} through it)
// score +infinity; on the last line the candidate must also see the goal.
PlanResult PaperPlanner::plan(const PlanProblem& problem) const {
  const ConfigurationSpace& cs = *problem.cspace;
  PlanResult result;
  const Box clip = grid_clip_box(problem.start, problem.goal, cs.free_box(), cs.extent());
  const std::vector<GridLine> lines = make_grid_lines(problem.start, problem.goal, p_.waypoints, clip);
  if (problem.trace) problem.trace->grid_lines = lines;
  std::vector<std::vector<Score>> histories;  // per line searched, for the trace's convergence series
  auto finish = [&](PlanResult r) {
    if (problem.trace) problem.trace->convergence = summed_convergence(histories);
    return r;
  };
  Random random(p_.seed);
  std::vector<Point> path{problem.start};
  const std::size_t n = lines.size();
  for (std::size_t i = 0; i < n; ++i) {
    if (problem.stop.reached()) return finish(timed_out(result, path, i, n));
    const GridLine& line = lines[i];
    if (!(line.lo <= line.hi))
      return finish(no_path(result, "grid line " + std::to_string(i + 1) + " lies outside the bounds"));
    std::optional<SwarmResult> best = search_line(p_.swarm, problem, i, i + 1 == n, line, path, random);
    if (!best) return finish(timed_out(result, path, i, n));
    result.evaluations += best->evaluations;
    if (problem.trace) histories.push_back(std::move(best->history));
    if (best->stopped) return finish(timed_out(result, path, i, n));
    if (!best->score.feasible())
      return finish(no_path(result, "no valid waypoint on grid line " + std::to_string(i + 1) + " of " +
                                        std::to_string(n)));
    path.push_back(line.at(best->best[0]));
  }
  if (n == 0 && !cs.segment_free(problem.start, problem.goal))
    return finish(no_path(result, "the straight segment is blocked and there are no grid lines"));
  path.push_back(problem.goal);
  result.path = path;
  result.status = PlanStatus::ok;
  return finish(result);
}

}  // namespace psoplan
