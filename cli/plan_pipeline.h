#pragma once
// Plan, then judge: what `plan` and every `batch` item do between the C-space and the report.
#include <memory>
#include <optional>
#include <string>

#include "commands.h"
#include "psoplan/geometry/configuration_space.h"
#include "psoplan/geometry/path_validator.h"
#include "psoplan/io/report.h"
#include "psoplan/io/scenario.h"
#include "psoplan/planner/planner.h"

namespace psoplan::cli {

struct PlanOutcome {
  PlanResult result;
  std::optional<ValidationResult> validation;  // present when status is ok
  std::optional<double> optimal_length;        // visibility optimum (compare_optimal, or itself)
  bool ok() const { return result.status == PlanStatus::ok; }
};

// `scenario` must be complete (start, goal, radius checked). A start or goal inside the
// C-space's k-gon margin is first left along a short exactly validated segment
// (margin_escape.h), else reported as no_path; a planned path that fails exact validation
// (a bug: the C-space is conservative) as no_path with an internal-error reason.
PlanOutcome plan_and_validate(const Scenario& scenario, const ConfigurationSpace& cspace,
                              const Planner& planner, bool compare_optimal);

// The scenario's C-space (radius and bounds from the scenario).
ConfigurationSpace build_cspace(const Scenario& scenario, int disk_sides);

// The report of one outcome (plan's --json, a batch result line).
PlanReport make_report(const Scenario& scenario, const Planner& planner, const PlanOutcome& outcome,
                       std::uint64_t seed, const ConfigurationSpace& cspace, int disk_sides);

// The planner the options name, with the options' seed and swarm flags applied.
std::unique_ptr<Planner> make_planner(const PlanOptions& options);

}  // namespace psoplan::cli
