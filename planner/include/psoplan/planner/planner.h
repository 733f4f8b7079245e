#pragma once
// The planner interface: a planner turns a start, a goal and a configuration space into a path.
#include <cstdint>
#include <memory>
#include <string>
#include <utility>
#include <variant>
#include <vector>

#include "psoplan/geometry/configuration_space.h"
#include "psoplan/planner/grid_lines.h"

namespace psoplan {

struct PlanProblem {
  Point start, goal;
  const ConfigurationSpace* cspace = nullptr;
};

// A planner parameter's value: integers stay integers (the seed an unsigned 64-bit one) and
// switches booleans in reports.
using ParameterValue = std::variant<bool, std::int64_t, std::uint64_t, double>;
using ParameterList = std::vector<std::pair<std::string, ParameterValue>>;
using CostTerms = std::vector<std::pair<std::string, double>>;

enum class PlanStatus { ok, no_path };

struct PlanResult {
  PlanStatus status = PlanStatus::no_path;
  std::vector<Point> path;  // start ... goal when ok
  std::string reason;       // why, when no_path
  long long evaluations = 0;  // fitness evaluations
  double time_ms = 0;
  std::vector<GridLine> grid_lines;  // the lines the planner sampled on, for figures
  std::vector<double> convergence;   // best feasible cost after each PSO iteration (NaN: none yet)
  CostTerms cost_terms;              // the objective's terms for the returned path
};

class Planner {
 public:
  virtual ~Planner() = default;
  virtual std::string name() const = 0;
  // Every parameter as used on a robot of radius r (defaults that depend on r resolved).
  virtual ParameterList parameters(double robot_radius) const = 0;
  virtual PlanResult plan(const PlanProblem& problem) const = 0;
};

}  // namespace psoplan
