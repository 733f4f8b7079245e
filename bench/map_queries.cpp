// Map queries as a library user runs them: a prepared world loaded once, then every STEP-th
// query of a CSV (start_x,start_y,goal_x,goal_y,...) solved in turn on one thread, each solve()
// timed whole (endpoint checks, planning, exact validation). Prints one line of key=value
// figures and writes each query's path (%.17g) to PATHS, so two builds' paths can be compared.
// It uses the installed API alone: bench/map_queries.sh builds it against an older commit's
// package too, to measure both in one run.
//   map_queries OBSTACLES.wkt QUERIES.csv WORLD_FILE RADIUS PLANNER PATHS [STEP=1]
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "psoplan/psoplan.h"

using namespace psoplan;
using Clock = std::chrono::steady_clock;

namespace {

double quantile(std::vector<double> v, double q) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  return v[static_cast<std::size_t>(q * (v.size() - 1))];
}

std::vector<Query> read_queries(const std::string& path, int step) {
  std::ifstream in(path);
  std::string line;
  std::getline(in, line);  // header
  std::vector<Query> out;
  for (int row = 0; std::getline(in, line); ++row) {
    if (row % step) continue;
    std::replace(line.begin(), line.end(), ',', ' ');
    std::istringstream fields(line);
    Query q;
    fields >> q.start.x >> q.start.y >> q.goal.x >> q.goal.y;
    out.push_back(q);
  }
  return out;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 7) {
    std::fprintf(stderr, "usage: map_queries OBSTACLES.wkt QUERIES.csv WORLD_FILE RADIUS PLANNER PATHS [STEP=1]\n");
    return 2;
  }
  LoadOptions options;
  options.overrides.robot_radius = std::atof(argv[4]);
  options.needs = FileNeeds::world;
  World world = load_problem(argv[1], options).world;
  const auto t_load = Clock::now();
  load_prepared_world(world, argv[3]);
  const double load_ms = std::chrono::duration<double, std::milli>(Clock::now() - t_load).count();
  SolveOptions how;
  how.planner = argv[5];
  std::FILE* paths = std::fopen(argv[6], "w");
  if (!paths) return 2;
  std::vector<double> ms, plan_ms;
  int ok = 0, valid = 0, refused = 0;
  for (const Query& q : read_queries(argv[2], argc > 7 ? std::atoi(argv[7]) : 1)) {
    const auto t = Clock::now();
    const Solution s = solve(world, q, how);
    const double elapsed = std::chrono::duration<double, std::milli>(Clock::now() - t).count();
    if (s.status == SolveStatus::bad_input) {  // an endpoint in an obstacle: not a query
      ++refused;
      std::fprintf(paths, "refused\n");
      continue;
    }
    ms.push_back(elapsed);
    plan_ms.push_back(s.plan_ms);
    ok += s.ok();
    valid += s.validation && s.validation->valid;
    for (Point p : s.path) std::fprintf(paths, "%.17g %.17g ", p.x, p.y);
    std::fprintf(paths, "\n");
  }
  std::fclose(paths);
  std::printf("queries=%zu refused=%d ok=%d valid=%d solve_median_ms=%.3f solve_p99_ms=%.3f solve_max_ms=%.3f "
              "plan_median_ms=%.3f load_ms=%.1f\n",
              ms.size(), refused, ok, valid, quantile(ms, 0.5), quantile(ms, 0.99), quantile(ms, 1),
              quantile(plan_ms, 0.5), load_ms);
}
