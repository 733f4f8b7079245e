#pragma once
// The planner interface: a planner turns a start, a goal and a configuration space into a path.
// Internal (not installed): programs call solve() (solve.h); a new planner implements this
// interface in one file and registers itself in registry.cpp.
#include <chrono>
#include <cstdint>
#include <functional>
#include <optional>
#include <memory>
#include <string>
#include <utility>
#include <variant>
#include <vector>

#include "psoplan/geometry/configuration_space.h"
#include "psoplan/planner/grid_lines.h"
#include "psoplan/planner/swarm_trace.h"
#include "psoplan/planner/parameters.h"
#include "psoplan/planner/solve.h"

namespace psoplan {

struct PlanProblem {
  Point start, goal;
  const ConfigurationSpace* cspace = nullptr;
  // A wall-clock limit: a planner that reaches it stops with status timeout and what it had.
  std::optional<std::chrono::steady_clock::time_point> deadline = std::nullopt;
  bool past_deadline() const { return deadline && std::chrono::steady_clock::now() >= *deadline; }
  // past_deadline for the loops that take a stop rule (swarms, line set-up, arc cutting): empty
  // without a deadline, so that they do not ask at all
  std::function<bool()> stop_rule() const {
    if (!deadline) return {};
    return [this] { return past_deadline(); };
  }
  SwarmTrace* trace = nullptr;  // when set, pso and paper record their swarms into it
};

enum class PlanStatus { ok, no_path, timeout };

struct PlanResult {
  PlanStatus status = PlanStatus::no_path;
  std::vector<Point> path;  // start ... goal when ok; when timeout what the planner had
  std::string reason;       // why, when not ok
  long long evaluations = 0;  // fitness evaluations
  double time_ms = 0;
  std::vector<GridLine> grid_lines;  // the lines the planner sampled on, for figures
  std::vector<double> convergence;   // best feasible cost after each PSO iteration (NaN: none yet)
  CostTerms cost_terms;              // the objective's terms for the returned path
  // The true-disk route (visibility on model disk): its arcs, and bounds on its exact length.
  CurvedPath curve;
  std::optional<LengthBounds> route_length;
  // The same route with its arcs circumscribed coarsely (a few pieces per arc), exactly valid:
  // what pso lays its grid lines across (the fine path has a vertex every few milliradians).
  std::vector<Point> coarse_path;
  // visibility: the path is a shortest valid path (on the true disk, within the arc tolerance
  // of the certified lower bound on the route's length); pso skips its length-only swarm then
  bool optimal = false;
  // visibility: a passage exactly 2r wide may be near, which its search can miss (README, Known
  // limits): the route is not known to be the shortest, so it stands for no optimum or gap
  bool optimum_unproven = false;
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

// Declarations for a planner's list (ranges inclusive; kMaxCoordinate is "any finite number").
inline ParameterSpec integer_parameter(std::string name, std::int64_t fallback, double min, double max,
                                       std::string help) {
  return {std::move(name), ParameterType::integer, fallback, min, max, false, std::move(help)};
}
inline ParameterSpec real_parameter(std::string name, double fallback, double min, double max, std::string help,
                                    bool min_exclusive = false) {
  return {std::move(name), ParameterType::real, fallback, min, max, min_exclusive, std::move(help)};
}
inline ParameterSpec boolean_parameter(std::string name, bool fallback, std::string help) {
  return {std::move(name), ParameterType::boolean, fallback, 0, 1, false, std::move(help)};
}

// Reads a checked value, or the spec's default.
template <class T>
T parameter(const PlannerInfo& info, const ParameterValues& values, const std::string& name) {
  auto it = values.find(name);
  const ParameterValue& v = it != values.end() ? it->second : info.find(name)->default_value;
  if (const auto* i = std::get_if<std::int64_t>(&v)) return static_cast<T>(*i);
  if (const auto* u = std::get_if<std::uint64_t>(&v)) return static_cast<T>(*u);
  if (const auto* d = std::get_if<double>(&v)) return static_cast<T>(*d);
  return static_cast<T>(std::get<bool>(v));
}

// Every registered planner (registry.cpp), and the one of that name (nullptr if none).
const std::vector<PlannerRegistration>& planner_registrations();
const PlannerRegistration* find_planner_registration(const std::string& name);

}  // namespace psoplan
