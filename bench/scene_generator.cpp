#include "scene_generator.h"

#include <algorithm>
#include <cmath>

#include "psoplan/geometry.h"
#include "psoplan/geometry/polygon_validity.h"
#include "psoplan/geometry/predicates.h"
#include "psoplan/planner/random.h"

namespace psoplan::bench {
namespace {

// Andrew's monotone chain on a handful of random points (doubles; collinear points dropped by
// the exact orientation test).
Ring convex_hull(std::vector<Point> p) {
  std::sort(p.begin(), p.end(), [](Point a, Point b) { return a.x < b.x || (a.x == b.x && a.y < b.y); });
  Ring h(2 * p.size());
  std::size_t k = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    while (k >= 2 && orientation(h[k - 2], h[k - 1], p[i]) <= 0) --k;
    h[k++] = p[i];
  }
  for (std::size_t i = p.size() - 1, t = k + 1; i-- > 0;) {
    while (k >= t && orientation(h[k - 2], h[k - 1], p[i]) <= 0) --k;
    h[k++] = p[i];
  }
  h.resize(k - 1);
  return h;
}

Obstacle polygon(Ring ring) {
  Obstacle o;
  Polygon p{std::move(ring), {}};
  if (!normalise_polygon(p).empty()) return o;
  o.polygons.push_back(p);
  return o;
}

Ring transformed(const Ring& shape, Point at, double scale, double angle) {
  Ring out;
  const double c = std::cos(angle), s = std::sin(angle);
  for (Point q : shape) out.push_back({at.x + scale * (c * q.x - s * q.y), at.y + scale * (s * q.x + c * q.y)});
  return out;
}

const Ring kL{{0, 0}, {1, 0}, {1, 0.3}, {0.3, 0.3}, {0.3, 1}, {0, 1}};
const Ring kU{{0, 0}, {1, 0}, {1, 1}, {0.75, 1}, {0.75, 0.25}, {0.25, 0.25}, {0.25, 1}, {0, 1}};

Obstacle random_obstacle(Random& rnd, Point at) {
  const double kind = rnd.uniform();
  if (kind < 0.35) {
    std::vector<Point> pts;
    double size = rnd.uniform(0.4, 1.2);
    for (int i = 0; i < 7; ++i) pts.push_back({at.x + rnd.uniform(-size, size), at.y + rnd.uniform(-size, size)});
    return polygon(convex_hull(pts));
  }
  if (kind < 0.65) {
    Obstacle c;
    c.kind = Obstacle::Kind::circle;
    c.circle = {at, rnd.uniform(0.3, 0.9)};
    return c;
  }
  const Ring& shape = kind < 0.85 ? kL : kU;
  return polygon(transformed(shape, at, rnd.uniform(1.0, 2.2), rnd.uniform(0, 2 * std::acos(-1.0))));
}

}  // namespace

std::vector<Problem> random_scenes(int count, std::uint64_t seed) {
  Random rnd(seed);
  std::vector<Problem> scenes;
  while (static_cast<int>(scenes.size()) < count) {
    std::string name = "random" + std::to_string(scenes.size() + 1);
    WorldOptions options;
    options.robot_radius = rnd.uniform(0.05, 0.25);
    options.bounds = Box{0, 0, 12, 12};
    const Point start{rnd.uniform(1.5, 2.5), rnd.uniform(0.5, 11.5)};
    const Point goal{rnd.uniform(9.5, 11.5), rnd.uniform(0.5, 11.5)};
    std::vector<Obstacle> obstacles;
    const int n = 8 + static_cast<int>(rnd.uniform() * 8);
    for (int i = 0; i < n; ++i) {
      Obstacle o = random_obstacle(rnd, {rnd.uniform(2.5, 9.5), rnd.uniform(1, 11)});
      if (o.kind == Obstacle::Kind::circle || !o.polygons.empty()) obstacles.push_back(o);
    }
    if (scenes.size() % 4 == 3) {  // a cup around the start, open away from the goal
      obstacles.push_back(polygon(transformed(kU, {start.x + 0.9, start.y - 0.9}, 1.8, std::acos(-1.0) / 2)));
      name += "-cup";
    }
    Problem s(World(std::move(obstacles), options, {}, "bench seed " + std::to_string(seed)), name, start, goal);
    // start or goal too close to an obstacle: draw again
    if (!s.world.endpoint_fault(start).empty() || !s.world.endpoint_fault(goal).empty()) continue;
    scenes.push_back(std::move(s));
  }
  return scenes;
}

std::vector<Problem> paper_scenes(const std::string& dir) {
  std::vector<Problem> out;
  for (int e = 1; e <= 4; ++e) out.push_back(load_problem(dir + "/env" + std::to_string(e) + ".json"));
  return out;
}

}  // namespace psoplan::bench
