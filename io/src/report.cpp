#include "psoplan/io/report.h"

#include <nlohmann/json.hpp>
#include <variant>

namespace psoplan {
namespace {
using nlohmann::json;

json points(const std::vector<Point>& path) {
  json a = json::array();
  for (Point p : path) a.push_back({p.x, p.y});
  return a;
}

json violation_json(const Violation& v, const Scenario& s) {
  static const char* kinds[] = {"start_mismatch", "goal_mismatch", "out_of_bounds", "obstacle"};
  json j{{"kind", kinds[static_cast<int>(v.kind)]}, {"message", v.message(s.describe_obstacle(v.obstacle))}};
  if (v.kind == Violation::Kind::obstacle) {
    j["segment"] = v.segment;
    j["obstacle"] = v.obstacle;
    if (v.obstacle < s.obstacle_names.size()) j["obstacle_name"] = s.obstacle_names[v.obstacle];
  }
  if (v.kind == Violation::Kind::out_of_bounds) j["vertex"] = v.segment;
  if (!v.shortfall.empty()) {
    j["shortfall"] = v.shortfall;
    j["shortfall_exact"] = v.shortfall_exact;
  }
  return j;
}

json clearance(const ValidationResult& v) { return v.has_clearance ? json(v.clearance) : json(nullptr); }

std::string dump(const json& j, bool one_line) {
  return j.dump(one_line ? -1 : 2, ' ', false, json::error_handler_t::replace) + "\n";
}

json columns_json(const std::vector<std::pair<std::string, std::string>>& columns) {
  json c = json::object();
  for (const auto& [k, v] : columns) c[k] = v;
  return c;
}

}  // namespace

std::string bad_input_json(const std::string& id, std::size_t index, const std::string& message,
                           const std::vector<std::pair<std::string, std::string>>& columns) {
  json j{{"id", id}, {"index", index}, {"status", "bad_input"}, {"message", message}};
  if (!columns.empty()) j["columns"] = columns_json(columns);
  return dump(j, true);
}

std::string plan_report_json(const PlanReport& r, bool one_line) {
  const PlanResult& res = *r.result;
  const bool ok = res.status == PlanStatus::ok;
  json params = json::object();
  for (const auto& [k, v] : r.planner->parameters(*r.scenario->robot_radius))
    std::visit([&, key = k](const auto& value) { params[key] = value; }, v);
  params["disk_sides"] = r.disk_sides;
  json j{{"scenario", r.scenario->name},
         {"source", r.scenario->source},
         {"planner", r.planner->name()},
         {"status", ok ? "ok" : "no_path"},
         {"seed", r.seed},
         {"start", {r.scenario->start->x, r.scenario->start->y}},
         {"goal", {r.scenario->goal->x, r.scenario->goal->y}},
         {"robot_radius", *r.scenario->robot_radius},
         {"time_ms", res.time_ms},
         {"cspace_ms", r.cspace_ms},
         {"cspace_cells", r.cspace_cells},
         {"evaluations", res.evaluations},
         {"parameters", params}};
  if (!res.cost_terms.empty()) {
    json terms = json::object();
    for (const auto& [k, v] : res.cost_terms) terms[k] = v;
    j["cost_terms"] = terms;
  }
  if (!res.convergence.empty()) j["convergence"] = res.convergence;  // NaN (no feasible yet) -> null
  if (r.optimal_length) j["optimal_length"] = *r.optimal_length;
  if (ok && r.validation) {
    j["length"] = r.validation->length;
    if (r.optimal_length) j["gap"] = r.validation->length / *r.optimal_length - 1;
    j["valid"] = r.validation->valid;
    j["clearance"] = clearance(*r.validation);
    j["waypoints"] = points(res.path);
  } else {
    j["length"] = nullptr;
    j["valid"] = false;
    j["clearance"] = nullptr;
    j["waypoints"] = json::array();
    j["reason"] = res.reason;
  }
  if (!r.id.empty()) j["id"] = r.id;
  if (r.index) j["index"] = *r.index;
  if (!r.columns.empty()) j["columns"] = columns_json(r.columns);
  return dump(j, one_line);
}

std::string validation_report_json(const Scenario& scenario, const std::string& path_file,
                                   const ValidationResult& v) {
  json j{{"scenario", scenario.name}, {"path", path_file}, {"valid", v.valid},
         {"length", v.length}, {"clearance", clearance(v)}};
  if (v.violation) j["violation"] = violation_json(*v.violation, scenario);
  return dump(j, false);
}

}  // namespace psoplan
