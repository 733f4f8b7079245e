// Planners against the exact optimum (visibility) on the paper's four environments and seeded
// random scenes; with OMPL available, RRT* and BIT* on the same scenes.
// Usage: optimal_bench [random_scenes=20] [pso_seeds=5] [ompl=1] [data_dir] [with_paper=1]
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "psoplan/geometry.h"
#include "psoplan/planner.h"
#include "psoplan/io/world_io.h"
#include "scene_generator.h"
#ifdef PSOPLAN_WITH_OMPL
#include "ompl_runner.h"
#endif

using namespace psoplan;

namespace {

double median(std::vector<double> v) {
  if (v.empty()) return NAN;
  std::sort(v.begin(), v.end());
  return v.size() % 2 ? v[v.size() / 2] : (v[v.size() / 2 - 1] + v[v.size() / 2]) / 2;
}
double maximum(const std::vector<double>& v) { return v.empty() ? NAN : *std::max_element(v.begin(), v.end()); }

struct Tally {
  std::vector<double> gaps, times;
  int runs = 0, found = 0, valid = 0, invalid = 0;
};

// Validates a planner's path exactly and returns its gap (NaN without a valid path).
double record(Tally& t, const World& world, const Problem& s, const std::vector<Point>* path, double ms,
              double optimal) {
  ++t.runs;
  t.times.push_back(ms);
  if (!path) return NAN;
  ++t.found;
  const ValidationResult v = validate(world, s.query(), *path);
  if (!v.valid) {
    ++t.invalid;
    return NAN;
  }
  ++t.valid;
  t.gaps.push_back(v.length / optimal - 1);
  return t.gaps.back();
}

void row(const char* name, const Tally& t, double baseline_time) {
  std::printf("| %-14s | %5d | %5d | %5d | %7d | %11.4f | %9.4f | %11.3f | %8.3f | %9.1f |\n", name, t.runs,
              t.found, t.valid, t.invalid, 100 * median(t.gaps), 100 * maximum(t.gaps), median(t.times),
              maximum(t.times), median(t.times) / baseline_time);
}

// The paper's planner on one scene: into the tally; its gap (NaN without a valid path).
double run_paper(Tally& paper, const Problem& s, double optimal) {
  SolveOptions options;
  options.planner = "paper";
  const Solution r = solve(s.world, s.query(), options);
  return record(paper, s.world, s, r.ok() ? &r.path : nullptr, r.plan_ms, optimal);
}

// pso on one scene with seeds 1 ... seeds: into the tally, and the scene's own gaps and times.
void run_pso_seeds(Tally& pso, const Problem& s, int seeds, double optimal, std::vector<double>& gaps,
                   std::vector<double>& times) {
  for (int seed = 1; seed <= seeds; ++seed) {
    SolveOptions p;
    p.seed = seed;
    const Solution r = solve(s.world, s.query(), p);
    const double g = record(pso, s.world, s, r.ok() ? &r.path : nullptr, r.plan_ms, optimal);
    if (!std::isnan(g)) gaps.push_back(g);
    times.push_back(r.plan_ms);
  }
}

void print_totals_header(std::size_t scenes, int solvable, int seeds) {
  std::printf("\n%zu scenes (%d solvable), pso over %d seeds each; gaps against the visibility optimum; "
              "time ratio = median time / pso median time\n\n", scenes, solvable, seeds);
  std::printf("| planner        |  runs | found | valid | invalid | median gap%% |  max gap%% | median ms   |   max ms | time/pso  |\n");
  std::printf("|----------------|-------|-------|-------|---------|-------------|-----------|-------------|----------|-----------|\n");
}

}  // namespace

int main(int argc, char** argv) {
  const int random_count = argc > 1 ? std::atoi(argv[1]) : 20;
  const int seeds = argc > 2 ? std::max(1, std::atoi(argv[2])) : 5;
  [[maybe_unused]] const bool with_ompl = argc > 3 ? std::atoi(argv[3]) != 0 : true;
  const std::string dir = argc > 4 ? argv[4] : PSOPLAN_DATA_DIR;
  const bool with_paper = argc > 5 ? std::atoi(argv[5]) != 0 : true;  // 0: profile visibility and pso alone
  std::vector<Problem> scenes = bench::paper_scenes(dir);
  for (Problem& s : bench::random_scenes(random_count, 2026)) scenes.push_back(std::move(s));

  Tally paper, pso, visibility;
#ifdef PSOPLAN_WITH_OMPL
  std::vector<bench::OmplSetting> ompl_settings = bench::ompl_settings();
  std::vector<Tally> ompl(ompl_settings.size());
#endif
  int solvable = 0;
  std::printf("| scene | obstacles | cells | optimum | paper gap %% | pso median gap %% | pso ms |\n|---|---|---|---|---|---|---|\n");
  for (const Problem& s : scenes) {
    const World& world = s.world;
    const ConfigurationSpace& cs = world.cspace();
    const Query query = s.query();
    SolveOptions exact;
    exact.planner = "visibility";
    const Solution best = solve(world, query, exact);
    const bool ok = best.ok();
    const double optimal = ok ? path_length(best.path) : NAN;
    record(visibility, world, s, ok ? &best.path : nullptr, best.plan_ms, optimal);
    if (!ok) {
      std::printf("| %s | %zu | %zu | unsolvable | | | |\n", s.name.c_str(), s.world.obstacles().size(), cs.cells().size());
      continue;
    }
    ++solvable;

    const double pg = with_paper ? run_paper(paper, s, optimal) : NAN;
    std::vector<double> scene_gaps, scene_times;
    run_pso_seeds(pso, s, seeds, optimal, scene_gaps, scene_times);
    char paper_gap[32] = "no path";
    if (!std::isnan(pg)) std::snprintf(paper_gap, sizeof paper_gap, "%.3f", 100 * pg);
    std::printf("| %s | %zu | %zu | %.4f | %s | %.5f | %.2f |\n", s.name.c_str(), s.world.obstacles().size(),
                cs.cells().size(), optimal, paper_gap, 100 * median(scene_gaps), median(scene_times));
#ifdef PSOPLAN_WITH_OMPL
    if (with_ompl)
      for (std::size_t k = 0; k < ompl_settings.size(); ++k) {
        bench::OmplRun run = bench::run_ompl(s, ompl_settings[k], 1);
        record(ompl[k], world, s, run.solved ? &run.path : nullptr, run.ms, optimal);
      }
#endif
  }
  const double base = median(pso.times);
  print_totals_header(scenes.size(), solvable, seeds);
  row("visibility", visibility, base);
  row("pso", pso, base);
  row("paper", paper, base);
#ifdef PSOPLAN_WITH_OMPL
  if (with_ompl)
    for (std::size_t k = 0; k < ompl_settings.size(); ++k) row(ompl_settings[k].label.c_str(), ompl[k], base);
#endif
  return 0;
}
