#include "psoplan/geometry/world.h"

#include "psoplan/geometry/fnv1a.h"

#include <mutex>
#include <sstream>
#include <stdexcept>

#include "psoplan/geometry/path_validator.h"
#include "psoplan/geometry/polygon_validity.h"
#include "psoplan/geometry/world_index.h"

namespace psoplan {
namespace {

std::string describe(Point p) {
  std::ostringstream o;
  o.precision(17);
  o << '(' << p.x << ", " << p.y << ')';
  return o.str();
}

}  // namespace

std::string describe_obstacle(std::size_t i, const std::vector<std::string>& names) {
  std::string d = "obstacle " + std::to_string(i);
  if (i < names.size()) d += " (" + names[i] + ")";
  return d;
}

std::string describe_moving(std::size_t i, const std::string& name) {
  return "moving obstacle " + std::to_string(i) + (name.empty() ? "" : " (" + name + ")");
}

std::string coordinate_fault(Point p) {
  if (acceptable_magnitude(p.x) && acceptable_magnitude(p.y)) return "";
  return describe(p) + " is not a point of finite coordinates of magnitude at most 1e150";
}

namespace {

std::string endpoint_fault_with(const std::vector<Obstacle>& obstacles, const std::vector<std::string>& names,
                                double r, const std::optional<Box>& bounds, Point p, const JudgeIndex* index) {
  // first: the exact tests below need finite coordinates whose squares do not overflow
  if (std::string f = coordinate_fault(p); !f.empty()) return f;
  if (bounds) {
    static const std::vector<Obstacle> none;
    ValidationResult v = validate_path({&none, r, bounds, p, p}, {p});
    if (v.violation && v.violation->kind == Violation::Kind::out_of_bounds)
      return describe(p) + " puts the robot disk outside the bounds";
  }
  if (auto i = obstacle_too_close(obstacles, r, p, index))
    return describe(p) + " is closer than the robot radius to " + describe_obstacle(*i, names);
  return "";
}

}  // namespace

std::string endpoint_fault(const std::vector<Obstacle>& obstacles, const std::vector<std::string>& names,
                           double r, const std::optional<Box>& bounds, Point p) {
  return endpoint_fault_with(obstacles, names, r, bounds, p, nullptr);
}

struct World::Impl {
  std::vector<Obstacle> obstacles;
  std::vector<std::string> names;
  std::vector<MovingObstacle> moving;
  std::string source;
  WorldOptions options;
  mutable std::once_flag built;
  mutable std::optional<ConfigurationSpace> cspace;
  mutable std::once_flag indexed;
  mutable std::unique_ptr<JudgeIndex> judge_index;  // of `obstacles`, on the first validation
};

const JudgeIndex& judge_index_of(const World& world) {
  const World::Impl& w = *world.impl_;
  std::call_once(w.indexed, [&] { w.judge_index = std::make_unique<JudgeIndex>(w.obstacles); });
  return *w.judge_index;
}

World::World(std::vector<Obstacle> obstacles, const WorldOptions& options, std::vector<std::string> names,
             std::string source, std::vector<MovingObstacle> moving)
    : impl_(std::make_unique<Impl>()) {
  if (!(options.robot_radius >= 0) || !acceptable_magnitude(options.robot_radius))
    throw std::invalid_argument("robot radius must be a finite number >= 0 (at most 1e150)");
  if (options.disk_sides < 3 || options.disk_sides > 4096)
    throw std::invalid_argument("disk sides must be 3 ... 4096");
  if (options.bounds) {
    const Box& b = *options.bounds;
    for (double v : {b.xmin, b.ymin, b.xmax, b.ymax})
      if (!acceptable_magnitude(v)) throw std::invalid_argument("bounds must be finite numbers (at most 1e150)");
    if (!(b.xmin < b.xmax && b.ymin < b.ymax)) throw std::invalid_argument("bounds need xmin < xmax and ymin < ymax");
  }
  if (!names.empty() && names.size() != obstacles.size())
    throw std::invalid_argument("one obstacle name per obstacle, or none");
  if (options.after_arrival != AfterArrival::stay && options.after_arrival != AfterArrival::leave)
    throw std::invalid_argument("after_arrival must be AfterArrival::stay or AfterArrival::leave");
  // a speed given (also 0) must be one the timed code can compute with
  if (options.robot_speed)
    if (std::string f = speed_fault(*options.robot_speed); !f.empty()) throw std::invalid_argument("robot speed " + f);
  for (std::size_t i = 0; i < moving.size(); ++i)
    if (std::string f = motion_fault(moving[i].motion); !f.empty())
      throw std::invalid_argument(psoplan::describe_moving(i, moving[i].name) + ": " + f);
  if (!moving.empty() && !options.robot_speed)
    throw std::invalid_argument("a world with moving obstacles needs the robot's speed (robot_speed > 0)");
  // touching at distance 0 is not decided along a moving obstacle (as along arcs)
  if (!moving.empty() && !(options.robot_radius > 0))
    throw std::invalid_argument("a world with moving obstacles needs a robot radius > 0");
  impl_->obstacles = std::move(obstacles);
  impl_->names = std::move(names);
  impl_->moving = std::move(moving);
  impl_->source = std::move(source);
  impl_->options = options;
}

World::~World() = default;
World::World(World&&) noexcept = default;
World& World::operator=(World&&) noexcept = default;

const std::vector<Obstacle>& World::obstacles() const { return impl_->obstacles; }
const std::vector<std::string>& World::obstacle_names() const { return impl_->names; }
std::string World::describe_obstacle(std::size_t i) const { return psoplan::describe_obstacle(i, impl_->names); }
const std::vector<MovingObstacle>& World::moving_obstacles() const { return impl_->moving; }
std::string World::describe_moving(std::size_t i) const {
  return psoplan::describe_moving(i, i < impl_->moving.size() ? impl_->moving[i].name : "");
}
const std::string& World::source() const { return impl_->source; }
const WorldOptions& World::options() const { return impl_->options; }

CSpaceOptions World::cspace_options() const {
  CSpaceOptions co;
  co.robot_radius = impl_->options.robot_radius;
  co.disk_sides = impl_->options.disk_sides;
  co.cspace = impl_->options.cspace;
  co.bounds = impl_->options.bounds;
  return co;
}

const ConfigurationSpace& World::cspace() const {
  std::call_once(impl_->built, [this] { impl_->cspace.emplace(impl_->obstacles, cspace_options()); });
  return *impl_->cspace;
}

bool World::adopt_cspace(ConfigurationSpace cspace) {
  bool adopted = false;
  std::call_once(impl_->built, [&] {
    impl_->cspace.emplace(std::move(cspace));
    adopted = true;
  });
  return adopted;
}

namespace {

// FNV-1a over the values' bytes, in a fixed order.
class Fingerprint {
 public:
  template <class T>
  void add(T v) {
    hash_.add_value(v);
  }
  void add(const Ring& ring) {
    add(static_cast<std::uint64_t>(ring.size()));
    for (Point p : ring) add(p.x), add(p.y);
  }
  // an obstacle's kind and coordinates, bit for bit
  void add(const Obstacle& ob) {
    add(static_cast<std::int32_t>(ob.kind));
    if (ob.kind == Obstacle::Kind::circle) {
      add(ob.circle.center.x), add(ob.circle.center.y), add(ob.circle.radius);
      return;
    }
    add(static_cast<std::uint64_t>(ob.polygons.size()));
    for (const Polygon& p : ob.polygons) {
      add(p.outer);
      add(static_cast<std::uint64_t>(p.holes.size()));
      for (const Ring& h : p.holes) add(h);
    }
  }
  std::uint64_t value() const { return hash_.value(); }

 private:
  Fnv1a64 hash_;
};

}  // namespace

std::uint64_t World::fingerprint() const {
  Fingerprint f;
  const WorldOptions& o = impl_->options;
  f.add(o.robot_radius);
  f.add(static_cast<std::int64_t>(o.disk_sides));
  f.add(static_cast<std::int32_t>(o.cspace));
  f.add(static_cast<std::int32_t>(o.bounds.has_value()));
  if (o.bounds) f.add(o.bounds->xmin), f.add(o.bounds->ymin), f.add(o.bounds->xmax), f.add(o.bounds->ymax);
  f.add(static_cast<std::uint64_t>(impl_->obstacles.size()));
  for (const Obstacle& ob : impl_->obstacles) f.add(ob);
  return f.value();
}

std::uint64_t obstacle_fingerprint(const Obstacle& obstacle) {
  Fingerprint f;
  f.add(obstacle);
  return f.value();
}

std::string World::endpoint_fault(Point p) const {
  return endpoint_fault_with(impl_->obstacles, impl_->names, impl_->options.robot_radius, impl_->options.bounds, p,
                             &judge_index_of(*this));
}

Obstacle make_polygon(std::vector<Point> outer, std::vector<std::vector<Point>> holes) {
  auto open = [](std::vector<Point>& ring) {
    if (ring.size() > 1 && ring.front() == ring.back()) ring.pop_back();
    for (Point p : ring)
      if (!acceptable_magnitude(p.x) || !acceptable_magnitude(p.y))
        throw std::invalid_argument("polygon: coordinates must be finite numbers (at most 1e150)");
  };
  Polygon polygon{std::move(outer), std::move(holes)};
  open(polygon.outer);
  for (Ring& h : polygon.holes) open(h);
  const std::string fault = normalise_polygon(polygon);
  if (!fault.empty()) throw std::invalid_argument("polygon: " + fault);
  Obstacle o;
  o.kind = Obstacle::Kind::polygons;
  o.polygons.push_back(std::move(polygon));
  return o;
}

Obstacle make_circle(Point center, double radius) {
  if (!acceptable_magnitude(center.x) || !acceptable_magnitude(center.y) || !acceptable_magnitude(radius) ||
      !(radius > 0))
    throw std::invalid_argument("circle: needs a finite centre and a radius R > 0 (at most 1e150)");
  Obstacle o;
  o.kind = Obstacle::Kind::circle;
  o.circle = {center, radius};
  return o;
}

}  // namespace psoplan
