#pragma once
// Internal: what a scenario or obstacle file says, as read (load_problem in world_io.h turns it
// into a World and its query; nothing outside io/src sees this).
#include <optional>
#include <string>
#include <vector>

#include "psoplan/geometry/motion.h"
#include "psoplan/geometry/primitives.h"

namespace psoplan {

struct ScenarioFile {
  std::string name;
  std::string source;  // the file it was read from
  std::optional<Point> start, goal;
  std::optional<double> robot_radius;
  std::optional<double> robot_speed;
  std::optional<AfterArrival> after_arrival;  // "after_arrival": "stay" | "leave"
  std::optional<Box> bounds;
  std::vector<Obstacle> obstacles;  // normalised
  std::vector<std::string> obstacle_names;  // "obstacles[3]" or "file.wkt:4", one per obstacle
  std::vector<MovingObstacle> moving;  // the obstacles with a "motion", named "obstacles[3]" or their "name"
  std::vector<std::string> moving_elements;  // where each moving one is: "obstacles[3]"
  std::string obstacles_file;  // the polygon file all the obstacles came from ("obstacles": "map.wkt")
  std::vector<std::string> named_files;  // every polygon / GeoJSON file the scenario names
  std::vector<std::string> warnings;  // e.g. unknown JSON fields (ignored)
};

// A JSON scenario, or a WKT / GeoJSON obstacle file (anything not starting with '{', or named
// so). Throws InputError.
ScenarioFile parse_scenario_file(const std::string& path, const std::string& text);

// True when a string of a scenario's obstacles list names a polygon or GeoJSON file rather
// than holding WKT: it has no "(" and does not begin with a WKT keyword as a word
// ("POLYGON EMPTY" is WKT, "polygon.wkt" a file).
bool names_a_file(const std::string& text);

}  // namespace psoplan
