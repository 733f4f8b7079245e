// Fuzz target: the scenario reader (JSON or polygon file), then, for small scenes, the whole
// pipeline: C-space, the margin escape, visibility and a small pso, and the exact validator on
// what they return. Bad
// input must come back as InputError; a planned path the validator rejects is a bug (trap).
#include <cstddef>
#include <cstdint>
#include <string>

#include "psoplan/geometry.h"
#include "psoplan/io.h"
#include "psoplan/planner.h"

using namespace psoplan;

namespace {

std::size_t vertex_count(const Scenario& s) {
  std::size_t n = 0;
  for (const Obstacle& o : s.obstacles) {
    n += o.kind == Obstacle::Kind::circle ? 32 : 0;
    for (const Polygon& p : o.polygons) {
      n += p.outer.size();
      for (const Ring& h : p.holes) n += h.size();
    }
  }
  return n;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  // no extension: JSON when it starts with '{' or '[', else a polygon file
  const std::string name = "fuzz-scenario";
  Scenario s;
  try {
    s = parse_scenario(name, text);
    ScenarioOverrides o;
    if (!s.start) o.start = Point{0, 0};
    if (!s.goal) o.goal = Point{3, 2};
    if (!s.robot_radius) o.robot_radius = 0.1;
    complete_scenario(s, o);
  } catch (const InputError&) {
    return 0;
  }
  if (s.obstacles.size() > 8 || vertex_count(s) > 96 || *s.robot_radius > 1e6) return 0;
  CSpaceOptions options;
  options.robot_radius = *s.robot_radius;
  options.bounds = s.bounds;
  options.disk_sides = 8;
  const ConfigurationSpace cs(s.obstacles, options);
  PsoParameters small;  // a small swarm: the code paths, not the optimisation, are under test
  small.swarm.particles = 5;
  small.swarm.iterations = 5;
  small.clearance_weight = size % 2;
  const PsoPlanner pso(small);
  const VisibilityPlanner visibility;
  // as `plan` does: an endpoint in the K-gon's margin is left along an exactly valid segment
  const ValidationProblem truth{&s.obstacles, *s.robot_radius, s.bounds, *s.start, *s.goal};
  for (const Planner* planner : {static_cast<const Planner*>(&visibility), static_cast<const Planner*>(&pso)}) {
    const PlanResult r = plan_with_margin_escape(*planner, {*s.start, *s.goal, &cs}, truth);
    if (r.status == PlanStatus::ok && !validate_path(truth, r.path).valid) __builtin_trap();  // a path the judge rejects
  }
  return 0;
}
