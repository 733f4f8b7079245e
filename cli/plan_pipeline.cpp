#include "plan_pipeline.h"

#include <cmath>

#include "psoplan/planner/margin_escape_plan.h"
#include "psoplan/planner/paper_planner.h"
#include "psoplan/planner/pso_planner.h"
#include "psoplan/planner/visibility_planner.h"

namespace psoplan::cli {

namespace {
template <class P>
void apply(const SwarmFlags& f, SwarmParameters& s, P& p) {
  if (f.particles) s.particles = *f.particles;
  if (f.iterations) s.iterations = *f.iterations;
  if (f.waypoints) p.waypoints = *f.waypoints;
  if (f.w_max) s.w_max = *f.w_max;
  if (f.w_min) s.w_min = *f.w_min;
  if (f.c1) s.c1 = *f.c1;
  if (f.c2) s.c2 = *f.c2;
  if (f.v_max) s.v_max = *f.v_max;
  if (f.v_min) s.v_min = *f.v_min;
  if (f.stall_iterations) s.stall_iterations = *f.stall_iterations;
}

}  // namespace

std::unique_ptr<Planner> make_planner(const PlanOptions& o) {
  if (o.planner == "visibility") return std::make_unique<VisibilityPlanner>();
  if (o.planner == "paper") {
    PaperParameters p;
    p.seed = o.seed;
    apply(o.swarm, p.swarm, p);
    return std::make_unique<PaperPlanner>(p);
  }
  PsoParameters p = o.pso;
  p.seed = o.seed;
  apply(o.swarm, p.swarm, p);
  return std::make_unique<PsoPlanner>(p);
}


ConfigurationSpace build_cspace(const Scenario& s, int disk_sides) {
  CSpaceOptions co;
  co.robot_radius = *s.robot_radius;
  co.disk_sides = disk_sides;
  co.bounds = s.bounds;
  return ConfigurationSpace(s.obstacles, co);
}

PlanReport make_report(const Scenario& s, const Planner& planner, const PlanOutcome& outcome,
                       std::uint64_t seed, const ConfigurationSpace& cs, int disk_sides) {
  PlanReport r;
  r.scenario = &s;
  r.planner = &planner;
  r.result = &outcome.result;
  if (outcome.ok()) r.validation = outcome.validation;
  r.seed = seed;
  r.cspace_ms = cs.build_ms();
  r.cspace_cells = cs.cells().size();
  r.disk_sides = disk_sides;
  r.optimal_length = outcome.optimal_length;
  return r;
}

PlanOutcome plan_and_validate(const Scenario& s, const ConfigurationSpace& cs,
                              const Planner& planner, bool compare_optimal) {
  PlanOutcome out;
  PlanResult& result = out.result;
  const ValidationProblem truth{&s.obstacles, *s.robot_radius, s.bounds, *s.start, *s.goal};
  const PlanProblem problem{*s.start, *s.goal, &cs};
  result = plan_with_margin_escape(planner, problem, truth);
  if (planner.name() == "visibility" && out.ok()) out.optimal_length = path_length(result.path);
  else if (compare_optimal) {
    PlanResult best = plan_with_margin_escape(VisibilityPlanner(), problem, truth);
    if (best.status == PlanStatus::ok) out.optimal_length = path_length(best.path);
  }
  if (!out.ok()) return out;
  out.validation = validate_path(truth, result.path);
  if (!out.validation->valid) {
    result.status = PlanStatus::no_path;
    result.reason = "internal error: the planned path failed exact validation: " +
                    out.validation->violation->message(s.describe_obstacle(out.validation->violation->obstacle));
  }
  return out;
}

}  // namespace psoplan::cli
