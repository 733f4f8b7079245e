// Per-query planning time on one map: the C-space is built once, then every STEP-th query of a
// queries CSV (start_x,start_y,goal_x,goal_y[,point_robot_optimum]) is planned by the visibility
// and pso planners in this process, in that order: pso first (what a batch runs), then
// visibility on the same query twice (its edges now known). Prints medians and percentiles, and
// the gap to the CSV's optimum when it has one.
// Usage: map_bench OBSTACLES.wkt QUERIES.csv [step=7] [radius=0.03]
#include <sys/resource.h>

#include <algorithm>
#include <chrono>
#include <cmath>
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

double ms_since(Clock::time_point t) { return std::chrono::duration<double, std::milli>(Clock::now() - t).count(); }

double quantile(std::vector<double> v, double q) {
  if (v.empty()) return NAN;
  std::sort(v.begin(), v.end());
  return v[static_cast<std::size_t>(q * (v.size() - 1))];
}

struct BenchQuery {
  Point start, goal;
  double optimum = NAN;
};

std::vector<BenchQuery> read_queries(const std::string& path, int step) {
  std::ifstream in(path);
  std::string line;
  std::getline(in, line);  // header
  std::vector<BenchQuery> out;
  for (int row = 0; std::getline(in, line); ++row) {
    if (row % step) continue;
    std::replace(line.begin(), line.end(), ',', ' ');
    std::istringstream fields(line);
    BenchQuery q;
    fields >> q.start.x >> q.start.y >> q.goal.x >> q.goal.y;
    if (!(fields >> q.optimum)) q.optimum = NAN;
    out.push_back(q);
  }
  return out;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 3) {
    std::fprintf(stderr, "usage: map_bench OBSTACLES.wkt QUERIES.csv [step=7] [radius=0.03]\n");
    return 2;
  }
  const int step = argc > 3 ? std::atoi(argv[3]) : 7;
  const double radius = argc > 4 ? std::atof(argv[4]) : 0.03;
  LoadOptions options;
  options.overrides.robot_radius = radius;
  options.needs = FileNeeds::world;
  const World world = load_problem(argv[1], options).world;
  auto t = Clock::now();
  const ConfigurationSpace& cs = world.cspace();
  const double build = ms_since(t);
  t = Clock::now();
  const std::size_t corners = cs.corners().size();
  const double corner_ms = ms_since(t);
  std::printf("%zu obstacles, %zu cells, %zu corners; C-space %.0f ms, corners %.0f ms\n\n",
              world.obstacles().size(), cs.cells().size(), corners, build, corner_ms);

  SolveOptions pso, visibility;  // pso with its defaults, as a batch runs it
  visibility.planner = "visibility";
  struct Row { std::vector<double> ms, solve_ms, gap; int ok = 0, skipped = 0, below = 0; long long tests = 0; };
  Row vis_row, warm_row, pso_row;
  for (const BenchQuery& q : read_queries(argv[2], step)) {
    if (!cs.point_free(q.start) || !cs.point_free(q.goal)) {
      ++vis_row.skipped;
      ++pso_row.skipped;
      ++warm_row.skipped;
      continue;
    }
    for (auto [how, row] : {std::pair<const SolveOptions*, Row*>{&pso, &pso_row}, {&visibility, &vis_row}, {&visibility, &warm_row}}) {
      t = Clock::now();
      const Solution r = solve(world, {q.start, q.goal}, *how);
      row->solve_ms.push_back(ms_since(t));  // with the endpoint checks and the exact validation
      row->ms.push_back(r.plan_ms);  // planning alone, as the batch's median reports it
      row->tests += r.evaluations;
      if (!r.ok()) continue;
      ++row->ok;
      const double len = r.validation->length;
      if (std::isfinite(q.optimum)) {
        row->gap.push_back(100 * (len / q.optimum - 1));
        // the CSV prints optima to 13-14 significant digits: below means beyond that rounding
        if (len < q.optimum * (1 - 1e-12)) ++row->below;
      }
    }
  }
  std::printf("first query on the fresh C-space (corner graph empty): pso %.1f ms\n"
              "later queries find the corner lists and edge tests of earlier ones in the shared graph\n\n",
              pso_row.ms.empty() ? NAN : pso_row.ms.front());
  std::printf("| planner | queries | ok | skipped (endpoint in C-space) | median ms | p90 ms | max ms | median solve ms | median gap %% | max gap %% | below optimum |\n|---|---|---|---|---|---|---|---|---|---|---|\n");
  for (auto [name, row] : {std::pair<const char*, Row*>{"pso (default)", &pso_row}, {"visibility, after pso", &vis_row}, {"visibility, again", &warm_row}})
    std::printf("| %s | %zu | %d | %d | %.2f | %.2f | %.2f | %.2f | %.4f | %.4f | %d |\n", name, row->ms.size(), row->ok,
                row->skipped, quantile(row->ms, 0.5), quantile(row->ms, 0.9), quantile(row->ms, 1), quantile(row->solve_ms, 0.5),
                quantile(row->gap, 0.5), quantile(row->gap, 1), row->below);
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  std::printf("\npeak RSS %ld MB\n", u.ru_maxrss / 1024);
}
