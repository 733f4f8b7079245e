#pragma once
// Worlds from files: one load function for a scenario JSON, a WKT polygon file or a GeoJSON
// file (a World, and the query the file poses); WKT strings; and the cache that shares one
// World (and so one C-space and corner graph) between the queries that use it.
#include <cstddef>
#include <functional>
#include <list>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "psoplan/geometry/world.h"
#include "psoplan/planner/solve.h"

namespace psoplan {

// Values the caller gives beside a file (the CLI's --start, --goal, --radius, --speed; a
// queries CSV row's radius and bounds): each one given replaces the file's own.
struct FileOverrides {
  std::optional<Point> start, goal;
  std::optional<double> robot_radius;
  std::optional<Box> bounds;
  std::optional<double> robot_speed;  // the robot's top speed (> 0): WorldOptions::robot_speed
  std::optional<AfterArrival> after_arrival;  // WorldOptions::after_arrival
};

// What a caller needs of a file beyond its obstacles: a missing one is bad input.
enum class FileNeeds {
  nothing,  // a figure: the endpoints and radius the file (or the overrides) give, if any
  world,    // a world alone (to prepare): the robot radius; any endpoints are ignored
  radius,   // a world to judge paths in: the robot radius; the endpoints given are checked
  query,    // a world to plan in: start, goal and radius
};

// How the caller's user gives a value the file lacks: the text after "missing (give it in the
// scenario" (the CLI's " or with --start X,Y", Python's keyword).
struct MissingHints {
  std::string start = " or in LoadOptions::overrides.start";
  std::string goal = " or in LoadOptions::overrides.goal";
  std::string robot_radius = " or in LoadOptions::overrides.robot_radius";
  std::string robot_speed = " or in LoadOptions::overrides.robot_speed";
  // " or with --start X,Y", ...: for a caller whose user gives the values under these names.
  static MissingHints given_as(const std::string& start, const std::string& goal, const std::string& robot_radius,
                               const std::string& robot_speed) {
    return {" or with " + start + " X,Y", " or with " + goal + " X,Y", " or with " + robot_radius + " R",
            " or with " + robot_speed + " V"};
  }
};

struct LoadOptions {
  FileOverrides overrides;
  int disk_sides = 32;                     // as WorldOptions
  CSpaceModel cspace = CSpaceModel::disk;  // as WorldOptions
  FileNeeds needs = FileNeeds::query;
  MissingHints hints;
  // Called with each warning as soon as it is read (so a caller shows them also when a later
  // check throws); when unset they are kept in Problem::warnings.
  std::function<void(const std::string&)> on_warning;
};

// A file read: the world, and what the file says of the query on it.
struct Problem {
  explicit Problem(World w, std::string n = "", std::optional<Point> s = std::nullopt,
                   std::optional<Point> g = std::nullopt)
      : world(std::move(w)), name(std::move(n)), start(s), goal(g) {}

  World world;
  std::string name;                  // the scenario's "name", else the file's stem
  std::optional<Point> start, goal;  // the file's or the overrides' (both present for FileNeeds::query)
  bool radius_given = true;          // false: neither gave one (FileNeeds::nothing), the world's radius is 0
  std::string obstacles_file;        // the polygon / GeoJSON file all the obstacles came from (maybe the file itself)
  std::vector<std::string> map_files;  // every polygon / GeoJSON file a scenario names (in its obstacles list too)
  std::vector<std::string> warnings;  // read but ignored (unknown fields, z coordinates): the caller shows them
  bool from_scenario = false;        // the file was a scenario JSON (not an obstacle file)

  // start and goal; InputError "<source>: start: missing" when one is not known.
  Query query() const;
};

// Reads a scenario JSON, or an obstacle file (WKT polygon file or GeoJSON, told apart by name
// and content, see obstacle_file.h) whose start, goal and radius come from the overrides, and
// checks once what `needs` asks: the values present and needed, the radius finite and >= 0, and
// each endpoint given (when the radius is known) against the world (World::endpoint_fault).
// A scenario's obstacles with a "motion" become the world's moving obstacles (named
// "obstacles[3]" as the static ones are); they need robot_speed and a radius > 0 whatever
// `needs` says, except FileNeeds::world, which leaves them out (a prepared world is the static
// C-space). Throws InputError "file: element: fault".
Problem load_problem(const std::string& path, const LoadOptions& options = {});
// The same on text already read; `path` names it in messages and anchors relative file names.
Problem parse_problem(const std::string& path, const std::string& text, const LoadOptions& options = {});

// The polygon / GeoJSON files a scenario's text names as obstacles, resolved against its
// folder (`path`); none when the text is no scenario. What a batch hashes besides the file.
std::vector<std::string> files_named_in(const std::string& path, const std::string& text);

// Moving obstacles given once for many worlds: a batch's movers file, added to the world of
// every queries-CSV row.
struct MoversFile {
  std::string file;
  std::vector<MovingObstacle> moving;  // named by their "name", else "movers.json:obstacles[2]"
  std::optional<double> robot_speed;   // the file's "robot_speed", if it gives one
};

// Reads a movers file: the scenario format with "obstacles" (each one moving) and optionally
// "robot_speed" and "name". A static obstacle, a map file named, or "start", "goal",
// "robot_radius" or "bounds" (which belong to the queries and their map) is bad input, as is a
// file with no obstacle. Throws InputError "file: element: fault".
MoversFile read_movers_file(const std::string& path, std::vector<std::string>* warnings = nullptr);

// A world from WKT POLYGON / MULTIPOLYGON strings (one obstacle each) and circles; throws
// InputError naming the string ("wkt[2]: ...").
World world_from_wkt(const std::vector<std::string>& polygons, const std::vector<Circle>& circles,
                     const WorldOptions& options);

// Worlds of map files shared by the queries that name the same (file, radius, bounds, disk
// sides, speed): each read and built once, by the first query that needs it, while others wait.
// A map file is a polygon or GeoJSON file, or a scenario JSON: its obstacles, static and
// moving, its "robot_speed" where the options give none and its "bounds" where they give
// none; its start, goal and robot_radius are the query's business and not read. The movers
// (use_movers) join every world.
// Only the `capacity` most recently used are kept; one needed again later is rebuilt, with the
// same results (queries keep theirs alive through the shared_ptr). Thread-safe.
class WorldCache {
 public:
  // `speed_option` is what the caller's user calls the speed given for all (in messages).
  explicit WorldCache(std::size_t capacity, std::string speed_option = "robot_speed");
  // The world, or throws InputError (the file's fault, also for every later query of it; a
  // moving world without a speed or with radius 0).
  // What the file held but was ignored goes to `warnings` (when given) of the call that built
  // the world: once per build.
  std::shared_ptr<const World> get(const std::string& file, const WorldOptions& options,
                                   std::vector<std::string>* warnings = nullptr);

  // Prepared worlds (prepared_world.h) for the worlds it builds: a world whose fingerprint is
  // one of theirs takes its C-space from that file. Throws InputError for a file that is not
  // a prepared world. Call before the first get().
  void use_prepared(const std::vector<std::string>& files);
  // The same for a world made elsewhere (a scenario's own obstacles).
  void adopt_prepared(World& world);
  // The prepared files no world matched so far.
  std::vector<std::string> unused_prepared() const;
  // Moving obstacles for every world it builds (their file's speed where neither the options
  // nor the map give one). Call before the first get().
  void use_movers(MoversFile movers);

 private:
  struct Entry;
  std::size_t capacity_;
  std::map<std::uint64_t, std::string> prepared_;  // by fingerprint
  std::optional<MoversFile> movers_;
  std::string speed_option_;
  mutable std::mutex used_mutex_;
  std::set<std::string> used_;
  std::mutex mutex_;
  std::map<std::string, std::shared_ptr<Entry>> cache_;
  std::list<std::string> recent_;  // most recently used first
};

}  // namespace psoplan
