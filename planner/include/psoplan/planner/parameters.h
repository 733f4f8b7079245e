#pragma once
// Planner parameters: values that keep their type (an integer stays an integer, a switch a
// boolean, the seed an unsigned 64-bit integer) and the declarations each planner makes of
// them, from which the command line, the reports and docs/planners.md's table are made.
#include <cstdint>
#include <map>
#include <string>
#include <utility>
#include <variant>
#include <vector>

namespace psoplan {

using ParameterValue = std::variant<bool, std::int64_t, std::uint64_t, double>;
// Parameters in a planner's own order (reports).
using ParameterList = std::vector<std::pair<std::string, ParameterValue>>;
// Parameters given by name (SolveOptions); the ones left out take the planner's defaults.
using ParameterValues = std::map<std::string, ParameterValue>;

enum class ParameterType { boolean, integer, real };

struct ParameterSpec {
  std::string name;  // snake_case: the report's key; the command line's flag is --name-with-dashes
  ParameterType type = ParameterType::real;
  ParameterValue default_value;
  double min = 0, max = 0;     // inclusive range of a number
  bool min_exclusive = false;  // (min, max] instead
  std::string help;            // one line
  // It acts only on a world with moving obstacles: a static plan's Solution::parameters (and
  // so its report) leaves it out.
  bool moving_only = false;
};

// What a planner does, as data (like OMPL's PlannerSpecs): the CLI, solve and Python ask these
// instead of comparing planner names.
struct PlannerCapabilities {
  bool runs_swarm = false;       // records its swarms into a SwarmTrace (the swarm figures)
  bool has_convergence = false;  // returns a convergence series, one value per swarm iteration
  // the series is the returned path's cost, so the optimum's length can be drawn beside it;
  // else it is what convergence_note says
  bool convergence_is_path_cost = false;
  std::string convergence_note;     // what a convergence figure's title adds ("sum over grid lines")
  bool returns_optimum = false;     // its path is the certified optimum: what compare_optimal runs
  bool honours_time_limit = false;  // stops at SolveOptions::time_limit_ms with status timeout
  bool takes_moving_obstacles = false;  // plans timed paths on a world with moving obstacles
};

struct PlannerInfo {
  std::string name;     // "pso", "visibility", "paper"
  std::string summary;  // one line
  PlannerCapabilities capabilities;
  std::vector<ParameterSpec> parameters;
  const ParameterSpec* find(const std::string& parameter) const;
  // "particles, iterations, ...", or "" for a planner without parameters.
  std::string parameter_names() const;
};

// Every registered planner, in registration order.
const std::vector<PlannerInfo>& planner_infos();
// The planner of that name, or nullptr.
const PlannerInfo* find_planner_info(const std::string& name);
// "pso or paper": the planners with a capability, as a hint names them.
std::string planners_that(bool PlannerCapabilities::*capability);
// "unknown planner rrt (known: pso, visibility, paper)".
std::string unknown_planner_fault(const std::string& name);

// What is wrong with `values` for this planner ("" when nothing): a name it does not take
// (with the closest it does), a value of the wrong type, or one out of range.
std::string parameter_fault(const PlannerInfo& planner, const ParameterValues& values);

// "30", "0.05", "true": a value as the command line and docs/planners.md write it.
std::string format_parameter(const ParameterValue& value);
// "[1, 1000000]", "(0, 1e150]", "true/false": a spec's range as docs/planners.md writes it.
std::string format_range(const ParameterSpec& spec);

}  // namespace psoplan
