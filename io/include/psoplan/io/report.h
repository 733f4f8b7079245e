#pragma once
// JSON reports of plan and validate.
#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "psoplan/geometry/validation.h"
#include "psoplan/geometry/world.h"
#include "psoplan/planner/solve.h"

namespace psoplan {

// What a plan report says: the solution of one query on one world.
struct PlanReport {
  const Solution* solution = nullptr;
  const World* world = nullptr;  // its C-space is reported (cells, build time)
  std::string name;              // the scenario's name
  Query query;
  std::string source = "";       // the file the query came from; "" for the world's source
  // batch only: the item's id, its position in the input, and carried CSV columns
  std::string id = "";
  std::optional<std::size_t> index = std::nullopt;
  std::vector<std::pair<std::string, std::string>> columns = {};
  // The plan's trace (SolveOptions::trace), when it had one: its convergence series is reported
  // ("convergence"); without it the report has none.
  const PlanTrace* trace = nullptr;
};

// The solution's path as WKT (wkt.h): on a world with moving obstacles the timed path as
// LINESTRING M (x y t, ...); else its curve when it kept one (SolveOptions::curves), or the
// polyline as LINESTRING.
std::string solution_path_wkt(const Solution& solution, const World& world);

// Pretty-printed, or one line (for results.jsonl).
std::string plan_report_json(const PlanReport& report, bool one_line = false);
// A batch item that could not be planned because its input was bad.
std::string bad_input_json(const std::string& id, std::size_t index, const std::string& message,
                           const std::vector<std::pair<std::string, std::string>>& columns);
// `endpoints_from_path` names the endpoints ("start", "goal") the input did not give and the
// path's own ends stood in for: reported as "endpoints_from_path" when there are any.
std::string validation_report_json(const std::string& name, const World& world, const std::string& path_file,
                                   const ValidationResult& result,
                                   const std::vector<std::string>& endpoints_from_path = {});

}  // namespace psoplan
