#pragma once
// A scenario: start, goal, robot radius, optional bounds and the obstacles.
#include <optional>
#include <string>
#include <vector>

#include "psoplan/geometry/primitives.h"
#include "psoplan/geometry/world.h"

namespace psoplan {

struct Scenario {
  std::string name;
  std::string source;  // the file it was read from
  std::optional<Point> start, goal;
  std::optional<double> robot_radius;
  std::optional<Box> bounds;
  std::vector<Obstacle> obstacles;  // normalised
  std::vector<std::string> obstacle_names;  // "obstacles[3]" or "file.wkt:4", one per obstacle
  std::string obstacles_file;  // the polygon file the obstacles came from, if any
  std::vector<std::string> warnings;  // e.g. unknown JSON fields (ignored); the caller shows them

  // "obstacle 3 (file.wkt:4)": how messages name an obstacle.
  std::string describe_obstacle(std::size_t i) const;
};


// Values given on the command line; each replaces the scenario's own.
struct ScenarioOverrides {
  std::optional<Point> start, goal;
  std::optional<double> robot_radius;
};

// Reads a JSON scenario, or a WKT polygon file (anything not starting with '{'), whose
// start, goal and radius must then come from overrides. Throws InputError.
Scenario load_scenario(const std::string& path);
// The same on text already read; `path` names it in messages and anchors relative file names.
Scenario parse_scenario(const std::string& path, const std::string& text);

// Applies overrides, then checks what planning needs: start, goal and radius present and
// finite, radius >= 0, start and goal inside the bounds and at distance >= r from every
// obstacle (exact). Throws InputError naming the file and the fault.
void complete_scenario(Scenario& scenario, const ScenarioOverrides& overrides);

// For a figure, where start, goal and radius are optional: applies overrides and checks the
// values that are present as complete_scenario does (endpoints only when the radius is known).
void complete_scenario_for_figure(Scenario& scenario, const ScenarioOverrides& overrides);

}  // namespace psoplan
