#pragma once
// What the world is: the obstacles (with their names and where they came from), the robot's
// radius, the bounds and the polygon that stands in for the disk. A World owns its C-space
// (cells, corners, corner graph), built once on first use and shared by every query and thread,
// and the true obstacles the exact validator judges paths against.
#include <cstddef>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "psoplan/geometry/configuration_space.h"
#include "psoplan/geometry/motion.h"
#include "psoplan/geometry/primitives.h"

namespace psoplan {

class JudgeIndex;  // internal: the exact judge's spatial index of the obstacles

struct WorldOptions {
  double robot_radius = 0;    // r >= 0, finite, at most 1e150
  std::optional<Box> bounds;  // the whole robot disk must stay inside
  int disk_sides = 32;        // the K-gon that contains the disk in the C-space (3 ... 4096)
  // disk: decisions with the true disk (the K-gon cells a certified filter); kgon: the K-gon
  // cells decide alone (see configuration_space.h)
  CSpaceModel cspace = CSpaceModel::disk;
  // The robot's top speed v, in [kMinSpeed, kMaxSpeed] = [1e-100, 1e150] (motion.h: why): needed
  // when the world has moving obstacles, where paths are timed; nullopt when not given (an
  // explicit 0 does not mean "none": it is a speed out of range, refused).
  std::optional<double> robot_speed = std::nullopt;
  // Among moving obstacles: does the robot stay at its goal after arriving (motion.h)?
  AfterArrival after_arrival = AfterArrival::stay;
};

class World {
 public:
  // `obstacles` must be normalised: make them with make_polygon / make_circle below or read
  // them with psoplan/io. `names` (optional, one per obstacle) name them in messages, e.g.
  // "obs.wkt:4"; `source` names where the world came from (a file). `moving` are the
  // obstacles on known courses (motion.h): they are not in the C-space, which holds the static
  // ones; a world with any needs options.robot_speed given. Throws std::invalid_argument for
  // options out of range, a name list of the wrong length or a bad motion (naming the obstacle).
  World(std::vector<Obstacle> obstacles, const WorldOptions& options,
        std::vector<std::string> names = {}, std::string source = "",
        std::vector<MovingObstacle> moving = {});
  ~World();
  World(World&&) noexcept;
  World& operator=(World&&) noexcept;
  World(const World&) = delete;  // a World owns its C-space: share it (std::shared_ptr)
  World& operator=(const World&) = delete;

  const std::vector<Obstacle>& obstacles() const;
  const std::vector<std::string>& obstacle_names() const;
  const std::vector<MovingObstacle>& moving_obstacles() const;
  bool has_motion() const { return !moving_obstacles().empty(); }
  // "moving obstacle 1 (obstacles[4])"
  std::string describe_moving(std::size_t i) const;
  // "obstacle 3 (obs.wkt:4)": how messages name an obstacle.
  std::string describe_obstacle(std::size_t i) const;
  const std::string& source() const;
  const WorldOptions& options() const;
  double robot_radius() const { return options().robot_radius; }

  // The C-space, built on first use (thread-safe: concurrent callers wait for one build).
  const ConfigurationSpace& cspace() const;
  // What cspace() builds with: the world's radius, disk sides, model and bounds.
  CSpaceOptions cspace_options() const;
  // A hash of everything the C-space is made from: the static obstacles bit for bit, the
  // radius, the bounds, the disk sides and the model (not the moving obstacles or the speed). A prepared world carries it (psoplan/io/prepared_world.h).
  std::uint64_t fingerprint() const;
  // Takes `cspace` (made for this world's obstacles and cspace_options(), e.g. read from a
  // prepared world) as the C-space, unless one was built already (then false).
  bool adopt_cspace(ConfigurationSpace cspace);

  // What is wrong with p as a start or goal, decided exactly: a coordinate is not finite or
  // beyond 1e150 (coordinate_fault), the disk leaves the bounds, or p is closer than r to an
  // obstacle. "" when p is fine.
  std::string endpoint_fault(Point p) const;

 private:
  friend const JudgeIndex& judge_index_of(const World& world);
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// A polygon obstacle from point lists (either orientation, closing point optional), cleaned and
// checked as file input is; throws std::invalid_argument naming the fault.
Obstacle make_polygon(std::vector<Point> outer, std::vector<std::vector<Point>> holes = {});
// A circle obstacle; throws std::invalid_argument unless R > 0 and everything is finite.
Obstacle make_circle(Point center, double radius);

// FNV-1a 64 of one obstacle's kind and coordinates, bit for bit: the bytes World::fingerprint
// hashes for each obstacle in turn (a prepared world keeps one per obstacle, to name the first
// that differs).
std::uint64_t obstacle_fingerprint(const Obstacle& obstacle);

// "(nan, 0) is not a point of finite coordinates of magnitude at most 1e150", or "" when both
// coordinates are finite and at most 1e150 in magnitude (psoplan's one limit on every number).
std::string coordinate_fault(Point p);

// "moving obstacle 1 (obstacles[4])"; without the name when it is empty.
std::string describe_moving(std::size_t i, const std::string& name);
// "obstacle 3 (obs.wkt:4)" from a list of names (which may be empty).
std::string describe_obstacle(std::size_t i, const std::vector<std::string>& names);
// World::endpoint_fault on loose parts. `names` may be empty.
std::string endpoint_fault(const std::vector<Obstacle>& obstacles, const std::vector<std::string>& names,
                           double r, const std::optional<Box>& bounds, Point p);

}  // namespace psoplan
