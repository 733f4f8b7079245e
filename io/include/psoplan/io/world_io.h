#pragma once
// Worlds from files: a scenario, a polygon or GeoJSON file, WKT strings; and the cache that
// shares one World (and so one C-space and corner graph) between the queries that use it.
#include <cstddef>
#include <list>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "psoplan/geometry/world.h"
#include "psoplan/io/scenario.h"
#include "psoplan/planner/solve.h"

namespace psoplan {

// The world of a completed scenario (complete_scenario), and its query.
World make_world(const Scenario& scenario, int disk_sides = 32, CSpaceModel cspace = CSpaceModel::disk);
Query make_query(const Scenario& scenario);
// The other way: what a figure (svg.h) draws of a world, with the endpoints when given.
Scenario figure_scenario(const World& world, std::optional<Point> start = std::nullopt,
                         std::optional<Point> goal = std::nullopt);

// The world of a polygon file or GeoJSON file (see obstacle_file.h); throws InputError.
// `warnings` (optional) receives what was read but ignored.
World load_world(const std::string& path, const WorldOptions& options,
                 std::vector<std::string>* warnings = nullptr);

// A world from WKT POLYGON / MULTIPOLYGON strings (one obstacle each) and circles; throws
// InputError naming the string ("wkt[2]: ...").
World world_from_wkt(const std::vector<std::string>& polygons, const std::vector<Circle>& circles,
                     const WorldOptions& options);

// Worlds of obstacle files shared by the queries that name the same (file, radius, bounds,
// disk sides): each read and built once, by the first query that needs it, while others wait.
// Only the `capacity` most recently used are kept; one needed again later is rebuilt, with the
// same results (queries keep theirs alive through the shared_ptr). Thread-safe.
class WorldCache {
 public:
  explicit WorldCache(std::size_t capacity);
  // The world, or throws InputError (the file's fault, also for every later query of it).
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

 private:
  struct Entry;
  std::size_t capacity_;
  std::map<std::uint64_t, std::string> prepared_;  // by fingerprint
  mutable std::mutex used_mutex_;
  std::set<std::string> used_;
  std::mutex mutex_;
  std::map<std::string, std::shared_ptr<Entry>> cache_;
  std::list<std::string> recent_;  // most recently used first
};

}  // namespace psoplan
