// The paper's planner on the paper's four environments with the paper's parameters.
// Usage: paper_bench [runs=5] [data_dir] [random_scenes=0]
// Prints, per environment: median planning time over `runs` seeds, C-space build time,
// evaluations, median path length and its ratio to the straight start-goal distance (the
// trivial lower bound measured in the same run), and how many paths the exact validator passed.
// Then, per seeded random scene of optimal_bench (seed 1): time, evaluations and a fingerprint
// of the path's exact bits, and one over everything: two binaries that print the same
// fingerprints planned byte-identical paths.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

#include "psoplan/geometry.h"
#include "psoplan/io.h"
#include "psoplan/planner.h"
#include "psoplan/io/world_io.h"
#include "scene_generator.h"

using namespace psoplan;

namespace {
double median(std::vector<double> v) {
  if (v.empty()) return NAN;
  std::sort(v.begin(), v.end());
  std::size_t n = v.size();
  return n % 2 ? v[n / 2] : (v[n / 2 - 1] + v[n / 2]) / 2;
}

// FNV-1a over the bits of the status, the evaluations and every coordinate.
std::uint64_t fingerprint(const Solution& r, std::uint64_t h = 1469598103934665603ull) {
  auto mix = [&h](std::uint64_t v) {
    for (int b = 0; b < 8; ++b) h = (h ^ ((v >> (8 * b)) & 0xff)) * 1099511628211ull;
  };
  auto bits = [](double d) {
    std::uint64_t u;
    std::memcpy(&u, &d, sizeof u);
    return u;
  };
  mix(static_cast<std::uint64_t>(r.status));
  mix(static_cast<std::uint64_t>(r.evaluations));
  for (const Point& p : r.path) mix(bits(p.x)), mix(bits(p.y));
  return h;
}
}  // namespace

int main(int argc, char** argv) {
  const int runs = argc > 1 ? std::max(1, std::atoi(argv[1])) : 5;
  const std::string dir = argc > 2 ? argv[2] : PSOPLAN_DATA_DIR;
  const int random_count = argc > 3 ? std::max(0, std::atoi(argv[3])) : 0;
  std::uint64_t all = 1469598103934665603ull;
  std::printf("paper planner, paper parameters (N=500, 100 iterations, n=100, w 0.9->0.4, c1=c2=2, "
              "Vmax=200), seeds 1..%d, r and bounds from each scenario\n\n", runs);
  std::printf("| env  | obstacles | cells | C-space ms | median plan ms | min..max ms | evaluations "
              "| ok/valid | median length | straight | length/straight |\n");
  std::printf("|------|-----------|-------|------------|----------------|-------------|-------------"
              "|----------|---------------|----------|-----------------|\n");
  for (int e = 1; e <= 4; ++e) {
    const Problem s = load_problem(dir + "/env" + std::to_string(e) + ".json");
    const World& world = s.world;
    const ConfigurationSpace& cs = world.cspace();
    std::vector<double> times, lengths;
    long long evaluations = 0;
    int ok = 0, valid = 0;
    for (int seed = 1; seed <= runs; ++seed) {
      SolveOptions paper;  // the paper's parameters are the planner's defaults
      paper.planner = "paper";
      paper.seed = seed;
      const Solution r = solve(world, s.query(), paper);
      all = fingerprint(r, all);
      times.push_back(r.plan_ms);
      evaluations = r.evaluations;
      if (!r.ok()) continue;
      ++ok;
      valid += r.validation->valid;
      lengths.push_back(r.validation->length);
    }
    double straight = std::hypot(s.goal->x - s.start->x, s.goal->y - s.start->y);
    std::printf("| %-4s | %9zu | %5zu | %10.2f | %14.1f | %5.0f..%-5.0f | %11lld | %3d/%-4d | %13.4f | %8.4f | %15.4f |\n",
                s.name.c_str(), s.world.obstacles().size(), cs.cells().size(), cs.build_ms(), median(times),
                *std::min_element(times.begin(), times.end()), *std::max_element(times.begin(), times.end()),
                evaluations, ok, valid, median(lengths), straight, median(lengths) / straight);
  }
  if (random_count > 0) {
    std::printf("\n| scene | status | plan ms | evaluations | path fingerprint |\n|---|---|---|---|---|\n");
    std::vector<double> times;
    for (const Problem& s : bench::random_scenes(random_count, 2026)) {
      const World& world = s.world;
      SolveOptions paper;
      paper.planner = "paper";
      const Solution r = solve(world, s.query(), paper);
      all = fingerprint(r, all);
      times.push_back(r.plan_ms);
      std::printf("| %s | %s | %.1f | %lld | %016llx |\n", s.name.c_str(), to_string(r.status), r.plan_ms,
                  r.evaluations, static_cast<unsigned long long>(fingerprint(r)));
    }
    std::printf("\nrandom scenes: median plan ms %.1f\n", median(times));
  }
  std::printf("fingerprint of every path: %016llx\n", static_cast<unsigned long long>(all));
  return 0;
}
