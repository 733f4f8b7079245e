// How cost grows with the number of obstacles (10 -> 10,000), with the R-tree and, as the
// baseline in the same run, with a scan over every cell.
// Usage: scale_bench [max_obstacles=10000] [queries=5]
#include <sys/resource.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <vector>

#include "psoplan/geometry.h"
#include "psoplan/geometry/polygon_validity.h"
#include "psoplan/planner.h"
#include "psoplan/planner/random.h"

using namespace psoplan;
using Clock = std::chrono::steady_clock;

namespace {

double ms_since(Clock::time_point t) { return std::chrono::duration<double, std::milli>(Clock::now() - t).count(); }

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v.empty() ? NAN : v[v.size() / 2];
}

long peak_rss_mb() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return u.ru_maxrss / 1024;
}

// n obstacles (squares and circles) on a jittered lattice, about one per 4 square units.
std::vector<Obstacle> scene(int n, double& side, Random& rnd) {
  const int per_row = static_cast<int>(std::ceil(std::sqrt(n)));
  side = 2.0 * per_row;
  std::vector<Obstacle> obs;
  for (int i = 0; i < n; ++i) {
    double cx = 2.0 * (i % per_row) + 1 + rnd.uniform(-0.3, 0.3), cy = 2.0 * (i / per_row) + 1 + rnd.uniform(-0.3, 0.3);
    Obstacle o;
    if (i % 2) {
      o.kind = Obstacle::Kind::circle;
      o.circle = {{cx, cy}, rnd.uniform(0.2, 0.5)};
    } else {
      double h = rnd.uniform(0.2, 0.5);
      Polygon p{{{cx - h, cy - h}, {cx + h, cy - h}, {cx + h, cy + h}, {cx - h, cy + h}}, {}};
      normalise_polygon(p);
      o.polygons.push_back(p);
    }
    obs.push_back(o);
  }
  return obs;
}

}  // namespace

int main(int argc, char** argv) {
  const int max_n = argc > 1 ? std::atoi(argv[1]) : 10000;
  const int queries = argc > 2 ? std::atoi(argv[2]) : 5;
  std::printf("robot radius 0.1, 32-gon; segment tests: 20,000 random segments of length <= 4; "
              "queries: start-goal distance min(12, side / 2), pso planner (default), median of %d\n\n", queries);
  std::printf("| obstacles | cells | C-space ms | corners ms | segment test us (R-tree) | segment test us (scan) | scan / R-tree | pso query ms | visibility query ms | peak RSS MB |\n");
  std::printf("|---|---|---|---|---|---|---|---|---|---|\n");
  for (int n = 10; n <= max_n; n *= 10) {
    Random rnd(n);
    double side = 0;
    std::vector<Obstacle> obs = scene(n, side, rnd);
    WorldOptions wo;
    wo.robot_radius = 0.1;
    wo.bounds = Box{0, 0, side, side};
    const World world(obs, wo);
    auto t = Clock::now();
    const ConfigurationSpace& cs = world.cspace();
    const double build = ms_since(t);
    t = Clock::now();
    cs.corners();
    const double corners = ms_since(t);
    CSpaceOptions scan_options = cs.options();  // the baseline: the same cells, scanned
    scan_options.spatial_index = false;
    ConfigurationSpace scan(obs, scan_options);
    std::vector<std::pair<Point, Point>> segments;
    for (int i = 0; i < 20000; ++i) {
      Point a{rnd.uniform(0.5, side - 0.5), rnd.uniform(0.5, side - 0.5)};
      double ang = rnd.uniform(0, 6.283185307179586), len = rnd.uniform(0, 4);
      segments.push_back({a, {std::clamp(a.x + len * std::cos(ang), 0.5, side - 0.5), std::clamp(a.y + len * std::sin(ang), 0.5, side - 0.5)}});
    }
    int agree = 0;
    t = Clock::now();
    std::vector<bool> fast;
    for (auto& [a, b] : segments) fast.push_back(cs.segment_free(a, b));
    const double indexed = ms_since(t) * 1000 / segments.size();
    t = Clock::now();
    for (std::size_t i = 0; i < segments.size(); ++i) agree += scan.segment_free(segments[i].first, segments[i].second) == fast[i];
    const double scanned = ms_since(t) * 1000 / segments.size();
    std::vector<double> pso_ms, vis_ms;
    const double reach = std::min(12.0, side / 2);
    for (int q = 0; q < queries; ++q) {
      Point s, g;
      do {
        s = {rnd.uniform(1, side - 1), rnd.uniform(1, side - 1)};
        double ang = rnd.uniform(0, 6.283185307179586);
        g = {s.x + reach * std::cos(ang), s.y + reach * std::sin(ang)};
      } while (g.x < 1 || g.y < 1 || g.x > side - 1 || g.y > side - 1 || !cs.point_free(s) || !cs.point_free(g));
      SolveOptions pso, visibility;
      visibility.planner = "visibility";
      pso_ms.push_back(solve(world, {s, g}, pso).plan_ms);
      vis_ms.push_back(solve(world, {s, g}, visibility).plan_ms);
    }
    if (agree != static_cast<int>(segments.size())) std::printf("DISAGREEMENT between R-tree and scan: %d of %zu\n", agree, segments.size());
    std::printf("| %d | %zu | %.1f | %.1f | %.3f | %.3f | %.1f | %.1f | %.1f | %ld |\n", n, cs.cells().size(), build, corners,
                indexed, scanned, scanned / indexed, median(pso_ms), median(vis_ms), peak_rss_mb());
    std::fflush(stdout);
  }
  return 0;
}
