#include "psoplan/io/world_io.h"

#include "psoplan/io/prepared_world.h"

#include <filesystem>
#include <future>
#include <sstream>

#include "psoplan/io/errors.h"
#include "psoplan/io/obstacle_file.h"
#include "psoplan/io/files.h"
#include "psoplan/io/geojson.h"
#include "psoplan/io/json_text.h"
#include "psoplan/io/wkt.h"
#include "scenario_file.h"

namespace psoplan {

namespace {

[[noreturn]] void bad(const std::string& file, const std::string& element, const std::string& fault) {
  throw InputError(file + ": " + element + ": " + fault);
}

void apply(const FileOverrides& o, ScenarioFile& s) {
  if (o.start) s.start = o.start;
  if (o.goal) s.goal = o.goal;
  if (o.robot_radius) s.robot_radius = o.robot_radius;
  if (o.bounds) s.bounds = o.bounds;
  if (o.robot_speed) s.robot_speed = o.robot_speed;
  if (o.after_arrival) s.after_arrival = o.after_arrival;
}

// A scenario with moving obstacles: the speed its timed paths are judged by, and a radius > 0
// (the World's own conditions, here in the file's words).
void check_motion_values(const ScenarioFile& s, const LoadOptions& o) {
  if (s.moving.empty()) return;
  const std::string moves = s.moving.front().name + " moves";
  if (!s.robot_speed) bad(s.source, "robot_speed", "missing (" + moves + ": give the robot's top speed in the scenario" + o.hints.robot_speed + ")");
  if (!s.robot_radius) bad(s.source, "robot_radius", "missing (" + moves + ": give it in the scenario" + o.hints.robot_radius + ")");
  if (!(*s.robot_radius > 0)) bad(s.source, "robot_radius", "must be > 0 in a scenario with moving obstacles (" + moves + ")");
}

// The values `needs` asks for are present, and those present are in range (before the World,
// whose own checks would not name the file).
void check_values(const ScenarioFile& s, const LoadOptions& o) {
  const std::string hint = "missing (give it in the scenario";
  if (o.needs == FileNeeds::query && !s.start) bad(s.source, "start", hint + o.hints.start + ")");
  if (o.needs == FileNeeds::query && !s.goal) bad(s.source, "goal", hint + o.hints.goal + ")");
  if (o.needs != FileNeeds::nothing && !s.robot_radius) bad(s.source, "robot_radius", hint + o.hints.robot_radius + ")");
  auto ok = [](Point p) { return acceptable_magnitude(p.x) && acceptable_magnitude(p.y); };
  if (s.start && !ok(*s.start)) bad(s.source, "start", "not a finite point within 1e150 of the origin");
  if (s.goal && !ok(*s.goal)) bad(s.source, "goal", "not a finite point within 1e150 of the origin");
  if (s.robot_radius && (!(*s.robot_radius >= 0) || !acceptable_magnitude(*s.robot_radius)))
    bad(s.source, "robot_radius", "must be a finite number >= 0 (at most 1e150)");
  if (s.robot_speed)
    if (std::string f = speed_fault(*s.robot_speed); !f.empty()) bad(s.source, "robot_speed", f);
  check_motion_values(s, o);
}

}  // namespace

Problem parse_problem(const std::string& path, const std::string& text, const LoadOptions& o) {
  ScenarioFile s = parse_scenario_file(path, text);
  if (o.on_warning) {
    for (const std::string& w : s.warnings) o.on_warning(w);
    s.warnings.clear();
  }
  apply(o.overrides, s);
  if (o.needs == FileNeeds::world) s.start.reset(), s.goal.reset(), s.moving.clear();
  check_values(s, o);
  WorldOptions w;
  w.robot_radius = s.robot_radius.value_or(0);
  w.robot_speed = s.robot_speed;
  w.after_arrival = s.after_arrival.value_or(AfterArrival::stay);
  w.bounds = s.bounds;
  w.disk_sides = o.disk_sides;
  w.cspace = o.cspace;
  Problem p(World(std::move(s.obstacles), w, std::move(s.obstacle_names), s.source, std::move(s.moving)), s.name,
            s.start, s.goal);
  p.radius_given = s.robot_radius.has_value();
  p.obstacles_file = s.obstacles_file;
  p.map_files = s.named_files;
  p.warnings = std::move(s.warnings);
  p.from_scenario = s.obstacles_file != path;
  // the endpoints once, here: exactly, against the world they will be planned or drawn in
  for (const auto& [what, point] : {std::pair{"start", p.start}, std::pair{"goal", p.goal}}) {
    if (!point || !p.radius_given) continue;
    const std::string fault = p.world.endpoint_fault(*point);
    if (!fault.empty()) bad(path, what, fault);
  }
  return p;
}

Problem load_problem(const std::string& path, const LoadOptions& options) {
  return parse_problem(path, read_text_file(path), options);
}

Query Problem::query() const {
  if (!start) bad(world.source(), "start", "missing");
  if (!goal) bad(world.source(), "goal", "missing");
  return {*start, *goal};
}

MoversFile read_movers_file(const std::string& path, std::vector<std::string>* warnings) {
  const std::string text = read_text_file(path);
  if (!starts_like_json(text) || is_geojson_text(text))
    bad(path, "top level", "not a movers file (expected a JSON object with \"obstacles\": [{..., \"motion\": ...}])");
  ScenarioFile s = parse_scenario_file(path, text);
  if (warnings) warnings->insert(warnings->end(), s.warnings.begin(), s.warnings.end());
  const std::string not_here = "not read from a movers file (the queries give it)";
  if (s.start) bad(path, "start", not_here);
  if (s.goal) bad(path, "goal", not_here);
  if (s.robot_radius) bad(path, "robot_radius", not_here);
  if (s.bounds) bad(path, "bounds", "not read from a movers file (the queries or their map give them)");
  if (!s.named_files.empty())
    bad(path, "obstacles", "names the map file " + s.named_files.front() +
                               " (a movers file holds moving obstacles; the map is the queries' obstacles)");
  if (!s.obstacles.empty())
    bad(path, s.obstacle_names.front(), "does not move (a movers file holds moving obstacles; static ones belong to the map)");
  if (s.moving.empty()) bad(path, "obstacles", "no moving obstacle");
  if (s.robot_speed && (!(*s.robot_speed > 0) || !acceptable_magnitude(*s.robot_speed)))
    bad(path, "robot_speed", "must be a finite number > 0 (at most 1e150)");
  // unnamed movers by file and place, so that they are told from the map's own "obstacles[2]"
  const std::string file = std::filesystem::path(path).filename().string();
  for (std::size_t i = 0; i < s.moving.size(); ++i)
    if (s.moving[i].name == s.moving_elements[i]) s.moving[i].name = file + ":" + s.moving[i].name;
  return {path, std::move(s.moving), s.robot_speed};
}

World world_from_wkt(const std::vector<std::string>& polygons, const std::vector<Circle>& circles,
                     const WorldOptions& options) {
  std::vector<Obstacle> obstacles;
  std::vector<std::string> names;
  for (std::size_t i = 0; i < polygons.size(); ++i) {
    names.push_back("wkt[" + std::to_string(i) + "]");
    try {
      obstacles.push_back(polygon_obstacle(parse_polygonal(polygons[i]), names.back()));
    } catch (const WktError& e) {
      throw InputError(names.back() + ": " + e.what());
    }
  }
  for (std::size_t i = 0; i < circles.size(); ++i) {
    names.push_back("circles[" + std::to_string(i) + "]");
    try {
      obstacles.push_back(make_circle(circles[i].center, circles[i].radius));
    } catch (const std::invalid_argument& e) {
      throw InputError(names.back() + ": " + e.what());
    }
  }
  return World(std::move(obstacles), options, std::move(names), "in memory");
}

struct WorldCache::Entry {
  std::shared_future<std::shared_ptr<const World>> world;
  std::string error;  // set before the future is ready, when the file was bad
  std::list<std::string>::iterator position;  // in recent_
};

WorldCache::WorldCache(std::size_t capacity, std::string speed_option)
    : capacity_(capacity), speed_option_(std::move(speed_option)) {}

namespace {

// Worlds are keyed by absolute path (two relative spellings are one file); messages name the
// file as the first query gave it.
std::string world_key(const std::string& file, const WorldOptions& o) {
  std::ostringstream text;
  text.precision(17);
  text << std::filesystem::absolute(file).lexically_normal().string() << '|' << o.robot_radius << '|'
       << o.disk_sides << '|' << to_string(o.cspace) << '|';
  if (o.robot_speed) text << *o.robot_speed;
  text << '|' << after_arrival_name(o.after_arrival);
  if (o.bounds) text << '|' << o.bounds->xmin << ',' << o.bounds->ymin << ',' << o.bounds->xmax << ',' << o.bounds->ymax;
  return text.str();
}

// The speed of a moving world: the options' (the caller's), else the one its map or movers
// file gives (two that differ are an error); nullopt when none does.
std::optional<double> speed_of(const WorldOptions& o, const ScenarioFile& map, const std::optional<MoversFile>& movers) {
  if (o.robot_speed) return o.robot_speed;
  if (map.robot_speed && (!(*map.robot_speed > 0) || !acceptable_magnitude(*map.robot_speed)))
    bad(map.source, "robot_speed", "must be a finite number > 0 (at most 1e150)");
  const std::optional<double> own = map.robot_speed, theirs = movers ? movers->robot_speed : std::nullopt;
  if (own && theirs && *own != *theirs)
    bad(movers->file, "robot_speed", "differs from the map " + map.source + "'s robot_speed (give one, or the speed for all)");
  return own ? own : theirs;
}

// The world of a map file (see WorldCache): its obstacles and the movers.
World map_world(const std::string& file, WorldOptions options, const std::optional<MoversFile>& movers,
                const std::string& speed_option, std::vector<std::string>* warnings) {
  if (options.robot_speed && !(*options.robot_speed > 0 && acceptable_magnitude(*options.robot_speed))) {
    std::ostringstream speed;
    speed << *options.robot_speed;
    throw InputError(speed_option + " " + speed.str() + ": must be a finite number > 0 (at most 1e150)");
  }
  if (kind_from_extension(file) == FileKind::csv)
    throw InputError(file + ": a queries CSV is not an obstacle file (give it to psoplan batch)");
  ScenarioFile map = parse_scenario_file(file, read_text_file(file));
  if (warnings) warnings->insert(warnings->end(), map.warnings.begin(), map.warnings.end());
  if (!options.bounds) options.bounds = map.bounds;
  if (map.after_arrival && *map.after_arrival != options.after_arrival)
    bad(file, "after_arrival", std::string("\"") + after_arrival_name(*map.after_arrival) + "\" here, but the queries run with \"" +
                                   after_arrival_name(options.after_arrival) + "\" (give --after-arrival " +
                                   after_arrival_name(*map.after_arrival) + ")");
  if (movers) map.moving.insert(map.moving.end(), movers->moving.begin(), movers->moving.end());
  if (!map.moving.empty()) {
    const std::string moves = map.moving.front().name + " moves";
    options.robot_speed = speed_of(options, map, movers);
    if (!options.robot_speed)
      bad(file, "robot_speed", "missing (" + moves + ": give the robot's top speed in the map" +
                                   (movers ? " or in " + movers->file : std::string()) + ", or with " + speed_option + ")");
    if (!(options.robot_radius > 0))
      bad(file, "robot_radius", "must be > 0 in a world with moving obstacles (" + moves + ")");
  }
  return World(std::move(map.obstacles), options, std::move(map.obstacle_names), file, std::move(map.moving));
}

}  // namespace

void WorldCache::use_movers(MoversFile movers) { movers_ = std::move(movers); }

std::shared_ptr<const World> WorldCache::get(const std::string& file, const WorldOptions& options,
                                             std::vector<std::string>* warnings) {
  const std::string key = world_key(file, options);
  std::promise<std::shared_ptr<const World>> promise;
  std::shared_ptr<Entry> entry;
  bool builder = false;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    auto it = cache_.find(key);
    if (it == cache_.end()) {
      entry = std::make_shared<Entry>();
      entry->world = promise.get_future().share();
      recent_.push_front(key);
      entry->position = recent_.begin();
      cache_.emplace(key, entry);
      builder = true;
      if (cache_.size() > capacity_) {  // drop the least recently used
        cache_.erase(recent_.back());
        recent_.pop_back();
      }
    } else {
      entry = it->second;
      recent_.splice(recent_.begin(), recent_, entry->position);
    }
  }
  if (builder) {
    std::shared_ptr<const World> world;
    try {
      World w = map_world(file, options, movers_, speed_option_, warnings);
      adopt_prepared(w);
      world = std::make_shared<const World>(std::move(w));
    } catch (const InputError& e) {
      entry->error = e.what();
    } catch (const std::invalid_argument& e) {  // the World's own checks (a bad motion): the file's
      entry->error = file + ": " + e.what();
    } catch (const std::exception& e) {
      entry->error = e.what();
    }
    promise.set_value(world);
  }
  std::shared_ptr<const World> world = entry->world.get();
  if (!world) throw InputError(entry->error);
  return world;
}

void WorldCache::use_prepared(const std::vector<std::string>& files) {
  for (const std::string& f : files) prepared_[prepared_world_fingerprint(f)] = f;
}

void WorldCache::adopt_prepared(World& world) {
  if (prepared_.empty()) return;
  const auto it = prepared_.find(world.fingerprint());
  if (it == prepared_.end()) return;
  load_prepared_world(world, it->second);
  std::lock_guard<std::mutex> lock(used_mutex_);
  used_.insert(it->second);
}

std::vector<std::string> WorldCache::unused_prepared() const {
  std::lock_guard<std::mutex> lock(used_mutex_);
  std::vector<std::string> out;
  for (const auto& [fingerprint, file] : prepared_)
    if (!used_.count(file)) out.push_back(file);
  return out;
}

}  // namespace psoplan
