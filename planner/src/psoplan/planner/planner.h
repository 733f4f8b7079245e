#pragma once
// The planner interface: a planner turns a start, a goal and a configuration space into a path.
// Internal (not installed): programs call solve() (solve.h); a new planner implements this
// interface in one file and registers itself in registry.cpp.
#include <chrono>
#include <cstdint>
#include <functional>
#include <initializer_list>
#include <optional>
#include <memory>
#include <string>
#include <utility>
#include <variant>
#include <vector>

#include "psoplan/geometry/configuration_space.h"
#include "psoplan/geometry/stop.h"
#include "psoplan/planner/parameters.h"
#include "psoplan/planner/plan_trace.h"
#include "psoplan/planner/solve.h"

namespace psoplan {

struct PlanProblem {
  Point start, goal;
  const ConfigurationSpace* cspace = nullptr;
  // When to end (solve: the time limit; tests: a rule of their own): a planner that is told to
  // stop ends with status timeout and what it had. Every loop of a plan asks this one.
  Stop stop = Stop();
  // When set (SolveOptions::trace), pso and paper record their grid lines and convergence series
  // into it, and their swarms when it asks (record_swarm); null: they do no work for it.
  PlanTrace* trace = nullptr;
  // The caller uses a route's coarse polyline (PlanResult::coarse_path: pso's guide); without a
  // deadline or this, visibility makes only the fine one.
  bool wants_coarse_path = false;
  // A world with moving obstacles (only for planners that take them): the obstacles, the robot's
  // top speed (given whenever `moving` is: the World requires it), and the static lower bound's
  // length (the visibility optimum) when known.
  const std::vector<MovingObstacle>* moving = nullptr;
  std::optional<double> robot_speed = std::nullopt;
  // stay: a plan must hold the goal, once there, until every mover's last key (motion.h)
  AfterArrival after_arrival = AfterArrival::stay;
  // The static shortest path's time at top speed, its certified upper bound (solve: the proven
  // visibility optimum's upper length bound over v; no plan arrives before the lower one,
  // Solution::static_lower_bound): a plan that arrives by then is the earliest within the
  // bounds' width (pso then runs no swarm).
  std::optional<double> static_time_upper = std::nullopt;
  // The static optimum's route, exactly valid (its coarse polyline), when solve found one: sipp
  // takes its bends as places, pso its fallback guide.
  std::vector<Point> static_route = {};
  bool has_motion() const { return moving && !moving->empty(); }
};

// not_found: the planner ended without a path; whether one exists it does not say (solve()
// then looks for a proof that none does: SolveStatus::no_path)
enum class PlanStatus { ok, not_found, timeout };

struct PlanResult {
  PlanStatus status = PlanStatus::not_found;
  std::vector<Point> path;  // start ... goal when ok; when timeout what the planner had
  TimedPath timed_path;     // on a moving world (PlanProblem::moving): the plan with its times
  std::string reason;       // why, when not ok
  long long evaluations = 0;  // fitness evaluations
  CostTerms cost_terms;       // the objective's terms for the returned path
  // The true-disk route (visibility on model disk): its arcs, and bounds on its exact length.
  CurvedPath curve;
  std::optional<LengthBounds> route_length;
  // The same route with its arcs circumscribed coarsely (a few pieces per arc), exactly valid:
  // what pso lays its grid lines across (the fine path has a vertex every few milliradians).
  std::vector<Point> coarse_path;
  // visibility: the path is a shortest valid path (on the true disk, within the arc tolerance
  // of the certified lower bound on the route's length); pso skips its length-only swarm then
  bool optimal = false;
  // visibility: the path is not known to be the shortest (a passage exactly 2r wide may be near,
  // which its search can miss, docs/exactness.md, Known limits; or the true disk's route search
  // found nothing and the path is the corners' fallback), so it stands for no optimum or gap;
  // unproven_reason says which
  bool optimum_unproven = false;
  std::string unproven_reason;
};

class Planner {
 public:
  virtual ~Planner() = default;
  virtual std::string name() const = 0;
  // Every parameter as used on a robot of radius r (defaults that depend on r resolved).
  virtual ParameterList parameters(double robot_radius) const = 0;
  virtual PlanResult plan(const PlanProblem& problem) const = 0;
  // Builds what plan() reads that a world makes once for all its queries (the tangent or
  // corner graph): solve calls it before the time limit's clock starts, so that the limit
  // counts the query's planning, not the world's one-time set-up.
  virtual void prepare(const ConfigurationSpace& cspace) const {}
};

// A planner's entry in the registry: what it declares, and how to make it from values that
// parameter_fault accepted (the seed comes from SolveOptions).
struct PlannerRegistration {
  PlannerInfo info;
  std::function<std::unique_ptr<Planner>(const ParameterValues& values, std::uint64_t seed)> make;
};

// A checked value (parameter_fault accepted it) as the field's type.
template <class T>
T value_as(const ParameterValue& v) {
  if (const auto* i = std::get_if<std::int64_t>(&v)) return static_cast<T>(*i);
  if (const auto* u = std::get_if<std::uint64_t>(&v)) return static_cast<T>(*u);
  if (const auto* d = std::get_if<double>(&v)) return static_cast<T>(*d);
  return static_cast<T>(std::get<bool>(v));
}

// A planner parameter declared once: its spec (name, type, default, range, help) and the field
// of the planner's settings struct P that it sets. A planner's list of these makes its
// PlannerInfo::parameters, its make-function and its parameters(r) (bound_registration,
// parameters_as_used): nothing else names the parameter.
template <class P>
struct BoundParameter {
  ParameterSpec spec;
  std::function<void(P&, const ParameterValue&)> assign;               // a checked value into the field
  std::function<ParameterValue(const P&, double robot_radius)> as_used;  // the value a plan on radius r uses
  bool is_seed = false;  // the seed: set from SolveOptions::seed, reported, not a declared parameter
};
template <class P>
using BoundParameters = std::vector<BoundParameter<P>>;

// Makes a settings struct's bound parameters, their defaults read from `defaults`
// (ranges inclusive; kMaxCoordinate is "any finite number").
template <class P>
struct ParameterBinder {
  P defaults;

  BoundParameter<P> integer(std::string name, int P::*field, double min, double max, std::string help) const {
    return {{std::move(name), ParameterType::integer, std::int64_t{defaults.*field}, min, max, false, std::move(help)},
            [field](P& p, const ParameterValue& v) { p.*field = value_as<int>(v); },
            [field](const P& p, double) -> ParameterValue { return std::int64_t{p.*field}; }};
  }
  BoundParameter<P> real(std::string name, double P::*field, double min, double max, std::string help,
                         bool min_exclusive = false) const {
    return {{std::move(name), ParameterType::real, defaults.*field, min, max, min_exclusive, std::move(help)},
            [field](P& p, const ParameterValue& v) { p.*field = value_as<double>(v); },
            [field](const P& p, double) -> ParameterValue { return p.*field; }};
  }
  BoundParameter<P> boolean(std::string name, bool P::*field, std::string help) const {
    return {{std::move(name), ParameterType::boolean, defaults.*field, 0, 1, false, std::move(help)},
            [field](P& p, const ParameterValue& v) { p.*field = value_as<bool>(v); },
            [field](const P& p, double) -> ParameterValue { return p.*field; }};
  }
  BoundParameter<P> seed(std::uint64_t P::*field) const {
    return {{"seed", ParameterType::integer, defaults.*field, 0, 0, false, ""},
            [field](P& p, const ParameterValue& v) { p.*field = value_as<std::uint64_t>(v); },
            [field](const P& p, double) -> ParameterValue { return p.*field; },
            true};
  }
};

// A parameter whose value as used depends on the robot's radius (a default of 0 meaning "r"):
// `as_used` replaces the field's plain value in parameters(r).
template <class P>
BoundParameter<P> reported_as(BoundParameter<P> parameter, std::function<ParameterValue(const P&, double)> as_used) {
  parameter.as_used = std::move(as_used);
  return parameter;
}

// A parameter that acts only among moving obstacles (ParameterSpec::moving_only).
template <class P>
BoundParameter<P> moving_only(BoundParameter<P> parameter) {
  parameter.spec.moving_only = true;
  return parameter;
}

// The bound parameters of a struct Q held in P's `member` (the swarm's inside a planner's).
template <class P, class Q>
BoundParameters<P> within(Q P::*member, const BoundParameters<Q>& inner) {
  BoundParameters<P> out;
  for (const BoundParameter<Q>& b : inner)
    out.push_back({b.spec, [member, assign = b.assign](P& p, const ParameterValue& v) { assign(p.*member, v); },
                   [member, as_used = b.as_used](const P& p, double r) { return as_used(p.*member, r); }, b.is_seed});
  return out;
}

// Lists of bound parameters, one after the other.
template <class P>
BoundParameters<P> joined(std::initializer_list<BoundParameters<P>> lists) {
  BoundParameters<P> out;
  for (const BoundParameters<P>& l : lists) out.insert(out.end(), l.begin(), l.end());
  return out;
}

// The settings P made from checked values (the ones left out keep P's defaults) and the seed.
template <class P>
P read_parameters(const BoundParameters<P>& bindings, const ParameterValues& values, std::uint64_t seed) {
  P p;
  for (const BoundParameter<P>& b : bindings) {
    if (b.is_seed) {
      b.assign(p, seed);
    } else if (auto it = values.find(b.spec.name); it != values.end()) {
      b.assign(p, it->second);
    }
  }
  return p;
}

// Every parameter (the seed last) as a plan on a robot of radius r uses it: Planner::parameters.
template <class P>
ParameterList parameters_as_used(const BoundParameters<P>& bindings, const P& p, double robot_radius) {
  ParameterList out;
  for (const BoundParameter<P>& b : bindings) out.emplace_back(b.spec.name, b.as_used(p, robot_radius));
  return out;
}

// A planner's registry entry from its info (name, summary, capabilities) and its bound
// parameters: PlannerT is made from the settings P that read_parameters gives.
template <class PlannerT, class P>
PlannerRegistration bound_registration(PlannerInfo info, const BoundParameters<P>& bindings) {
  for (const BoundParameter<P>& b : bindings)
    if (!b.is_seed) info.parameters.push_back(b.spec);
  return {std::move(info), [bindings](const ParameterValues& values, std::uint64_t seed) -> std::unique_ptr<Planner> {
            return std::make_unique<PlannerT>(read_parameters(bindings, values, seed));
          }};
}

// Every registered planner (registry.cpp), and the one of that name (nullptr if none).
const std::vector<PlannerRegistration>& planner_registrations();
const PlannerRegistration* find_planner_registration(const std::string& name);
// The planner whose path is the certified optimum (the one compare_optimal runs), or nullptr.
const PlannerRegistration* optimum_planner_registration();

}  // namespace psoplan
