#include "psoplan/io/world_io.h"

#include "psoplan/io/prepared_world.h"

#include <filesystem>
#include <future>
#include <sstream>

#include "psoplan/io/errors.h"
#include "psoplan/io/obstacle_file.h"
#include "psoplan/io/wkt.h"

namespace psoplan {

World make_world(const Scenario& s, int disk_sides, CSpaceModel cspace) {
  WorldOptions o;
  o.cspace = cspace;
  o.robot_radius = s.robot_radius.value_or(0);
  o.bounds = s.bounds;
  o.disk_sides = disk_sides;
  return World(s.obstacles, o, s.obstacle_names, s.source);
}

Query make_query(const Scenario& s) { return {*s.start, *s.goal}; }

Scenario figure_scenario(const World& w, std::optional<Point> start, std::optional<Point> goal) {
  Scenario s;
  s.name = s.source = w.source();
  s.obstacles = w.obstacles();
  s.obstacle_names = w.obstacle_names();
  s.robot_radius = w.robot_radius();
  s.bounds = w.options().bounds;
  s.start = start;
  s.goal = goal;
  return s;
}

World load_world(const std::string& path, const WorldOptions& options, std::vector<std::string>* warnings) {
  std::vector<std::string> names;
  std::vector<Obstacle> obstacles = read_obstacle_file(path, &names, warnings);
  return World(std::move(obstacles), options, std::move(names), path);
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

WorldCache::WorldCache(std::size_t capacity) : capacity_(capacity) {}

namespace {

// Worlds are keyed by absolute path (two relative spellings are one file); messages name the
// file as the first query gave it.
std::string world_key(const std::string& file, const WorldOptions& o) {
  std::ostringstream text;
  text.precision(17);
  text << std::filesystem::absolute(file).lexically_normal().string() << '|' << o.robot_radius << '|'
       << o.disk_sides << '|' << to_string(o.cspace);
  if (o.bounds) text << '|' << o.bounds->xmin << ',' << o.bounds->ymin << ',' << o.bounds->xmax << ',' << o.bounds->ymax;
  return text.str();
}

}  // namespace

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
      World w = load_world(file, options, warnings);
      adopt_prepared(w);
      world = std::make_shared<const World>(std::move(w));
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
