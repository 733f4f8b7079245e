#pragma once
// JSON reports of plan and validate.
#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "psoplan/geometry/path_validator.h"
#include "psoplan/io/scenario.h"
#include "psoplan/planner/planner.h"

namespace psoplan {

struct PlanReport {
  const Scenario* scenario = nullptr;
  const Planner* planner = nullptr;
  const PlanResult* result = nullptr;
  std::optional<ValidationResult> validation;  // present when a path was found
  std::uint64_t seed = 0;
  double cspace_ms = 0;
  std::size_t cspace_cells = 0;
  int disk_sides = 0;
  std::optional<double> optimal_length;  // the visibility optimum, with --compare-optimal
  // batch only: the item's id, its position in the input, and carried CSV columns
  std::string id;
  std::optional<std::size_t> index;
  std::vector<std::pair<std::string, std::string>> columns;
};

// Pretty-printed, or one line (for results.jsonl).
std::string plan_report_json(const PlanReport& report, bool one_line = false);
// A batch item that could not be planned because its input was bad.
std::string bad_input_json(const std::string& id, std::size_t index, const std::string& message,
                           const std::vector<std::pair<std::string, std::string>>& columns);
std::string validation_report_json(const Scenario& scenario, const std::string& path_file,
                                   const ValidationResult& result);

}  // namespace psoplan
