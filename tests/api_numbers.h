#pragma once
// Drives the library's API as a program calls it in memory (World, make_circle, make_polygon,
// solve, validate; no file reader in between) with whatever numbers it is fed: NaN, ±inf,
// 1e300, subnormals, -0.0 and ordinary values. The properties:
//   - a number that is not finite, beyond 1e150 in magnitude (a time: 1e300) or out of its range
//     (a speed: [1e-100, 1e150]) is bad input:
//     std::invalid_argument from World / make_*, status bad_input from solve, InputError from
//     validate; never a signal, never another exception, never an answer as if it were fine;
//   - a number that is fine gets an answer: World and make_circle accept it, solve never says
//     internal_error and an ok path is exactly valid from start to goal, validate gives a
//     verdict and does not throw.
// drive_api returns the first broken property ("" when all hold). Used by the seeded property
// test (test_api_numbers.cpp) and the fuzz target fuzz_api (every bit pattern of a double).
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "psoplan/geometry/errors.h"
#include "psoplan/planner/solve.h"

namespace psoplan::test {

// The numbers to use, in order; past the end, zeros.
class NumberFeed {
 public:
  NumberFeed(const double* values, std::size_t n) : values_(values), n_(n) {}
  double next() { return i_ < n_ ? values_[i_++] : 0.0; }
  bool flag() { return std::signbit(next()); }  // any double decides a yes/no
  std::size_t pick(std::size_t n) {             // 0 ... n-1 from any double, NaN included
    const double v = next();
    return v == v ? static_cast<std::size_t>(std::fmod(std::fabs(v) < 1e18 ? std::fabs(v) : 7.0, double(n))) % n : 0;
  }

 private:
  const double* values_;
  std::size_t n_, i_ = 0;
};

inline bool fine(double v) { return acceptable_magnitude(v); }
inline bool fine(Point p) { return fine(p.x) && fine(p.y); }

inline std::string show(double v) {
  std::ostringstream o;
  o.precision(17);
  o << v;
  return o.str();
}

// "none" for a value not given.
inline std::string show(const std::optional<double>& v) { return v ? show(*v) : "none"; }

// The World's options from the feed; `expect_ok` says whether they are all in range.
inline WorldOptions world_options(NumberFeed& f, bool& expect_ok) {
  WorldOptions o;
  o.robot_radius = f.next();
  expect_ok = o.robot_radius >= 0 && fine(o.robot_radius);
  if (f.flag()) {
    const Box b{f.next(), f.next(), f.next(), f.next()};
    o.bounds = b;
    expect_ok = expect_ok && fine(b.xmin) && fine(b.ymin) && fine(b.xmax) && fine(b.ymax) && b.xmin < b.xmax &&
                b.ymin < b.ymax;
  }
  if (f.flag()) {  // a speed given (0 too) must lie in [1e-100, 1e150] (motion.h)
    const double v = f.next();
    o.robot_speed = v;
    expect_ok = expect_ok && v >= 1e-100 && v <= 1e150;
  }
  return o;
}

// The obstacles: a fixed square (so that there is something to plan round) and, fed, a circle
// and a triangle, each checked for the same rule.
inline std::string obstacles(NumberFeed& f, std::vector<Obstacle>& out) {
  out.push_back(make_polygon({{1, 1}, {2, 1}, {2, 2}, {1, 2}}));
  const Point c{f.next(), f.next()};
  const double R = f.next();
  const bool circle_ok = fine(c) && fine(R) && R > 0;
  try {
    Obstacle o = make_circle(c, R);
    if (!circle_ok) return "make_circle accepted centre (" + show(c.x) + ", " + show(c.y) + "), R " + show(R);
    if (R < 1e3 && std::fabs(c.x) < 1e6 && std::fabs(c.y) < 1e6) out.push_back(std::move(o));  // keep plans short
  } catch (const std::invalid_argument&) {
    if (circle_ok) return "make_circle refused centre (" + show(c.x) + ", " + show(c.y) + "), R " + show(R);
  }
  std::vector<Point> triangle{{f.next(), f.next()}, {f.next(), f.next()}, {f.next(), f.next()}};
  bool triangle_fine = true;
  for (Point p : triangle) triangle_fine = triangle_fine && fine(p);
  try {
    Obstacle o = make_polygon(triangle);
    if (!triangle_fine) return "make_polygon accepted a coordinate beyond 1e150 or not finite";
    // (a finite triangle may still be degenerate: then refusing it is right)
  } catch (const std::invalid_argument&) {
  }
  return "";
}

// One parameter of the planner set from the feed: a real one, with its spec's range.
inline ParameterValues fed_parameters(NumberFeed& f, const std::string& planner, bool& expect_ok) {
  ParameterValues v;
  expect_ok = true;
  if (planner == "paper") v = {{"particles", std::int64_t{6}}, {"iterations", std::int64_t{4}}, {"waypoints", std::int64_t{6}}};
  if (planner == "pso") v = {{"particles", std::int64_t{6}}, {"iterations", std::int64_t{4}}};
  if (!f.flag()) return v;
  const PlannerInfo& info = *find_planner_info(planner);
  std::vector<const ParameterSpec*> reals;
  for (const ParameterSpec& s : info.parameters)
    if (s.type == ParameterType::real) reals.push_back(&s);
  const ParameterSpec& s = *reals[f.pick(reals.size())];
  const double x = f.next();
  v[s.name] = x;
  const bool low = s.min_exclusive ? !(x > s.min) : !(x >= s.min);
  expect_ok = !low && x <= s.max;
  return v;
}

inline std::string check_solve(const World& world, NumberFeed& f, const std::string& planner) {
  const Query q{{f.next(), f.next()}, {f.next(), f.next()}};
  SolveOptions o;
  o.planner = planner;
  o.seed = static_cast<std::uint64_t>(f.pick(1000));
  bool parameters_ok = true;
  o.parameters = fed_parameters(f, planner, parameters_ok);
  bool limit_ok = true;
  if (f.flag()) {
    o.time_limit_ms = f.next();
    limit_ok = *o.time_limit_ms > 0 && *o.time_limit_ms <= kMaxTimeLimitMs;
  }
  const std::string what = planner + " from (" + show(q.start.x) + ", " + show(q.start.y) + ") to (" +
                           show(q.goal.x) + ", " + show(q.goal.y) + ")";
  const Solution s = solve(world, q, o);
  const bool input_ok = fine(q.start) && fine(q.goal) && parameters_ok && limit_ok;
  if (!input_ok) return s.status == SolveStatus::bad_input ? "" : what + ": bad input answered " + to_string(s.status);
  if (s.status == SolveStatus::internal_error) return what + ": internal_error: " + s.reason;
  if (s.status == SolveStatus::bad_input && s.reason.rfind("start: ", 0) != 0 && s.reason.rfind("goal: ", 0) != 0)
    return what + ": fine input refused: " + s.reason;
  if (s.status == SolveStatus::ok &&
      !(s.validation && s.validation->valid && s.path.front() == q.start && s.path.back() == q.goal))
    return what + ": ok without an exactly valid path from start to goal";
  return "";
}

inline std::string check_validate(const World& world, NumberFeed& f) {
  const Query q{{f.next(), f.next()}, {f.next(), f.next()}};
  std::vector<Point> path(2 + f.pick(3));
  bool ok = fine(q.start) && fine(q.goal);
  for (Point& p : path) {
    p = f.flag() ? Point{f.next(), f.next()} : (f.flag() ? q.start : q.goal);
    ok = ok && fine(p);
  }
  CurvedPath curve;
  for (Point p : path) curve.push_back({p});
  if (path.size() == 3) curve[1].arc_middle = true;  // an arc, or no arc (bad_arc): a verdict either way
  for (bool as_curve : {false, true}) {
    try {
      as_curve ? validate(world, q, curve) : validate(world, q, path);
      if (!ok) return std::string(as_curve ? "curve " : "") + "validate judged a path or query with a bad number";
    } catch (const InputError& e) {
      if (ok) return std::string("validate refused fine input: ") + e.what();
    }
  }
  return "";
}

// A timed path (judged on any world: its timing, its points, and its speed when the world has
// one) with fed coordinates and times: a verdict exactly when every coordinate is within 1e150
// and every time within 1e300 (kMaxTime), else InputError; never a signal (a time or a speed
// that overflows d / v once reached GMP).
inline std::string check_timed_validate(const World& world, NumberFeed& f) {
  TimedPath path(2 + f.pick(3));
  bool ok = true;
  for (std::size_t i = 0; i < path.size(); ++i) {
    path[i] = f.flag() ? TimedPoint{f.next(), f.next(), f.next()} : TimedPoint{double(i), 0, double(i)};
    ok = ok && fine(path[i].p()) && path[i].t >= -1e300 && path[i].t <= 1e300;
  }
  try {
    validate(world, {path.front().p(), path.back().p()}, path);
    if (!ok) return "validate judged a timed path with a bad number";
  } catch (const InputError& e) {
    if (ok) return std::string("validate refused a fine timed path: ") + e.what();
  }
  return "";
}

// Every property above on one feed; "" when all hold. Exceptions other than the documented
// ones escape, and the caller reports them as broken properties too.
inline std::string drive_api(NumberFeed& f) {
  bool options_ok = false;
  const WorldOptions options = world_options(f, options_ok);
  std::vector<Obstacle> obs;
  if (std::string fault = obstacles(f, obs); !fault.empty()) return fault;
  std::optional<World> world;
  try {
    world.emplace(std::move(obs), options);
    if (!options_ok) return "World accepted radius " + show(options.robot_radius) + ", speed " +
                            show(options.robot_speed) + " or its bounds";
  } catch (const std::invalid_argument&) {
    if (options_ok) return "World refused radius " + show(options.robot_radius) + ", speed " +
                           show(options.robot_speed) + " or its bounds";
    return "";
  }
  static const char* const planners[] = {"pso", "visibility", "paper"};
  if (std::string fault = check_solve(*world, f, planners[f.pick(3)]); !fault.empty()) return fault;
  if (std::string fault = check_validate(*world, f); !fault.empty()) return fault;
  return check_timed_validate(*world, f);
}

}  // namespace psoplan::test
