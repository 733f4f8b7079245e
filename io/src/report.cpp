#include "psoplan/io/report.h"

#include <nlohmann/json.hpp>
#include <variant>

#include "psoplan/io/report_json.h"
#include "psoplan/io/wkt.h"

namespace psoplan {
namespace {
using nlohmann::json;

json points(const std::vector<Point>& path) {
  json a = json::array();
  for (Point p : path) a.push_back({p.x, p.y});
  return a;
}

json timed_points_json(const TimedPath& path) {
  json a = json::array();
  for (const TimedPoint& p : path) a.push_back({p.x, p.y, p.t});
  return a;
}

json optional_number(const std::optional<double>& v) { return v ? json(*v) : json(nullptr); }

json violation_json(const Violation& v, const World& w) {
  static const char* kinds[] = {"start_mismatch", "goal_mismatch", "out_of_bounds", "obstacle",
                                "bad_arc",        "bad_timing",    "too_fast",      "moving_obstacle"};
  json j{{"kind", kinds[static_cast<int>(v.kind)]}, {"message", violation_message(w, v)}};
  if (v.kind == Violation::Kind::moving_obstacle) {
    j["segment"] = v.segment;
    j["obstacle"] = v.obstacle;
    j["obstacle_name"] = w.moving_obstacles()[v.obstacle].name;
    j["time_interval"] = {v.time_from, v.time_to};
    j["piece_exact"] = v.piece_exact;
    j["time_interval_exact"] = {v.time_exact.first, v.time_exact.second};
    if (v.at_goal) j["at_goal"] = true;  // hit while staying at the goal after arriving
  }
  if (v.kind == Violation::Kind::too_fast) {
    j["segment"] = v.segment;
    j["time_interval"] = {v.time_from, v.time_to};
    if (!v.also.empty()) {  // the same segment is in a mover's way too
      j["also"] = json::array();
      for (const Violation& a : v.also) j["also"].push_back(violation_json(a, w));
    }
  }
  if (v.kind == Violation::Kind::bad_timing) j["point"] = v.segment;
  if (v.kind == Violation::Kind::obstacle) {
    j["segment"] = v.segment;
    j["obstacle"] = v.obstacle;
    if (v.obstacle < w.obstacle_names().size()) j["obstacle_name"] = w.obstacle_names()[v.obstacle];
    if (!v.arc) j["crosses"] = v.crosses;  // (arcs are not tested for crossing)
    if (v.crosses) j["entry"] = {v.entry.x, v.entry.y};
  }
  if (v.kind == Violation::Kind::out_of_bounds) j["vertex"] = v.segment;
  // a curve's index counts pieces (segments and arcs), not segments or vertices
  if (v.curve && (v.kind == Violation::Kind::obstacle || v.kind == Violation::Kind::out_of_bounds ||
                  v.kind == Violation::Kind::bad_arc)) {
    j.erase("segment");
    j.erase("vertex");
    j["piece"] = v.segment;
    j["piece_kind"] = v.arc ? "arc" : "segment";
  }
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

std::string solution_path_wkt(const Solution& sol, const World& world) {
  if (world.has_motion()) return format_timed_linestring(sol.timed_path);
  return sol.curve.empty() ? format_linestring(sol.path) : format_curve(sol.curve);
}

std::string plan_report_json(const PlanReport& r, bool one_line) { return dump(plan_report_object(r), one_line); }

json plan_report_object(const PlanReport& r) {
  const Solution& sol = *r.solution;
  const ConfigurationSpace& cs = r.world->cspace();
  json params = json::object();
  for (const auto& [k, v] : sol.parameters)
    std::visit([&, key = k](const auto& value) { params[key] = value; }, v);
  params["disk_sides"] = r.world->options().disk_sides;
  params["cspace"] = to_string(r.world->options().cspace);
  json j{{"scenario", r.name},
         {"source", r.source.empty() ? r.world->source() : r.source},
         {"planner", sol.planner},
         {"status", to_string(sol.status)},
         {"seed", sol.seed},
         {"start", {r.query.start.x, r.query.start.y}},
         {"goal", {r.query.goal.x, r.query.goal.y}},
         {"robot_radius", r.world->robot_radius()},
         {"time_ms", sol.plan_ms},
         {"cspace_ms", cs.build_ms()},
         {"cspace_cells", cs.cells().size()},
         {"evaluations", sol.evaluations},
         {"parameters", params}};
  if (!sol.cost_terms.empty()) {
    json terms = json::object();
    for (const auto& [k, v] : sol.cost_terms) terms[k] = v;
    j["cost_terms"] = terms;
  }
  if (r.trace && !r.trace->convergence.empty()) j["convergence"] = r.trace->convergence;  // NaN (no feasible yet) -> null
  if (sol.optimal_length) j["optimal_length"] = *sol.optimal_length;
  if (sol.optimal_bounds) j["optimal_bounds"] = {sol.optimal_bounds->lower, sol.optimal_bounds->upper};
  if (sol.optimal_length && !sol.optimal_proven) {  // (only then)
    j["optimal_proven"] = false;
    j["optimal_unproven_reason"] = sol.optimal_unproven_reason;
  }
  const bool has_path = sol.ok() || sol.status == SolveStatus::timeout;
  if (sol.validation && has_path) {
    j["length"] = sol.validation->length;
    if (sol.gap()) j["gap"] = *sol.gap();
    j["valid"] = sol.validation->valid;
    j["clearance"] = clearance(*sol.validation);
  } else {
    j["length"] = nullptr;
    j["valid"] = false;
    j["clearance"] = nullptr;
  }
  j["waypoints"] = has_path ? points(sol.path) : json::array();
  if (r.world->has_motion()) {  // (a static world's report keeps its fields as before)
    j["waypoints"] = has_path ? timed_points_json(sol.timed_path) : json::array();
    j["arrival_time"] = has_path ? optional_number(sol.arrival_time) : json(nullptr);
    j["static_lower_bound"] = optional_number(sol.static_lower_bound);
    j["robot_speed"] = *r.world->options().robot_speed;  // (a world with motion has one)
    j["after_arrival"] = after_arrival_name(r.world->options().after_arrival);
  }
  if (!sol.ok()) j["reason"] = sol.reason;
  if (sol.no_path_proof) {
    json curve = json::array();
    for (Point p : sol.no_path_proof->curve) curve.push_back({p.x, p.y});
    j["no_path_proof"] = {{"obstacles", sol.no_path_proof->obstacles}, {"bounds", sol.no_path_proof->bounds},
                          {"curve", curve}};
  }
  if (!r.id.empty()) j["id"] = r.id;
  if (r.index) j["index"] = *r.index;
  if (!r.columns.empty()) j["columns"] = columns_json(r.columns);
  return j;
}

std::string validation_report_json(const std::string& name, const World& world, const std::string& path_file,
                                   const ValidationResult& v, const std::vector<std::string>& endpoints_from_path) {
  json j{{"scenario", name}, {"path", path_file}, {"valid", v.valid},
         {"length", v.length}, {"clearance", clearance(v)}};
  if (!endpoints_from_path.empty()) j["endpoints_from_path"] = endpoints_from_path;
  if (v.timed) j["timed"] = true, j["arrival_time"] = v.arrival_time;
  if (v.timed && world.has_motion()) j["after_arrival"] = after_arrival_name(world.options().after_arrival);
  if (v.violation) j["violation"] = violation_json(*v.violation, world);
  return dump(j, false);
}

}  // namespace psoplan
