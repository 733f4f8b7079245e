// Planning among moving obstacles (issue 24): sipp (the earliest-arrival reference) and pso on
// scenes built here, every returned timed path judged again by the exact timed validator; the
// grazing cases (a mover passing at exactly r, and 1e-10 closer) and a discrete-time baseline
// that samples a plan every dt, beside the exact judge.
// Usage: moving_bench [pso_seeds=5] [instances=5]
// Exit status 1 when a returned path fails the exact judge (a bug), else 0.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <iterator>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "psoplan/geometry.h"
#include "psoplan/planner.h"
#include "psoplan/planner/random.h"

using namespace psoplan;

namespace {

Obstacle box(double x0, double y0, double x1, double y1) {
  return make_polygon({{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}});
}
MovingObstacle mover(Obstacle shape, Motion motion) { return {std::move(shape), std::move(motion), ""}; }

struct Scene {
  std::string name;
  std::unique_ptr<World> world;
  Query query;
};

Scene scene(std::string name, std::vector<Obstacle> statics, std::vector<MovingObstacle> movers, Query q, double r,
            double v, std::optional<Box> bounds = std::nullopt) {
  WorldOptions o;
  o.robot_radius = r;
  o.robot_speed = v;
  o.bounds = bounds;
  return {std::move(name), std::make_unique<World>(std::move(statics), o, std::vector<std::string>{}, "moving_bench",
                                                    std::move(movers)),
          q};
}

double median(std::vector<double> v) {
  if (v.empty()) return NAN;
  std::sort(v.begin(), v.end());
  return v.size() % 2 ? v[v.size() / 2] : (v[v.size() / 2 - 1] + v[v.size() / 2]) / 2;
}
double maximum(const std::vector<double>& v) { return v.empty() ? NAN : *std::max_element(v.begin(), v.end()); }

// ---- the scenes ----

// Four lanes across the straight route (0,0) -> (24,0), alternating up and down, each a train of
// boxes and circles 4 apart at speed 1.5, with a random phase per lane.
Scene crossing_traffic(std::uint64_t seed) {
  Random rnd(seed);
  std::vector<MovingObstacle> movers;
  for (int lane = 0; lane < 4; ++lane) {
    const double x = 4.5 + 5 * lane, dir = lane % 2 ? -1 : 1, phase = rnd.uniform(0, 4);
    for (int k = 0; k < 8; ++k) {
      const double y0 = -dir * (4 + phase + 4 * k);  // starts off the route, moves across it
      Obstacle shape = k % 2 ? box(x - 0.5, y0 - 0.5, x + 0.5, y0 + 0.5) : make_circle({x, y0}, 0.6);
      movers.push_back(mover(std::move(shape), {{0, 0, 0}, {60, 0, dir * 90}}));
    }
  }
  return scene("crossing traffic " + std::to_string(seed), {box(10, 3, 12, 5)}, std::move(movers), {{0, 0}, {24, 0}}, 0.4, 1);
}

// A wall x in [4, 5] with a gap y in [-1, 1], shut by a box that slides up out of it between
// t = 6 and t = 8; the way round the wall is 2 * 10 long. Waiting in front of it is optimal.
Scene sliding_door() {
  std::vector<Obstacle> walls{box(4, 1, 5, 10), box(4, -10, 5, -1)};
  return scene("sliding door", std::move(walls), {mover(box(4, -1, 5, 1), {{6, 0, 0}, {8, 0, 3}})},
               {{0, 0}, {9, 0}}, 0.4, 1);
}

// A corridor y in [-1, 1] from x = 0 to 20 between walls that reach the bounds, a niche
// [9, 11] x [1, 2.2] in its upper wall, and a box as wide as the corridor coming the other way
// at 0.8, stopping in the open area left of the corridor. The robot either waits in
// the niche or turns back (or waits at the left end until the box is out).
Scene corridor_niche() {
  std::vector<Obstacle> walls{box(0, 1, 9, 3), box(11, 1, 20, 3), box(9, 2.2, 11, 3), box(0, -3, 20, -1)};
  std::vector<MovingObstacle> movers{mover(box(24, -0.9, 25, 0.9), {{0, 0, 0}, {36.25, -29, 0}})};
  return scene("corridor with a niche", std::move(walls), std::move(movers), {{-2, -2}, {22, -2}}, 0.4, 1,
               Box{-6, -3, 26, 3});
}

// Is the circle mover (centre c at t = 0, radius R, last offset d) clear of start and goal?
bool clear_of_endpoints(Point c, double R, Point d, const Query& q, double r) {
  const double keep = R + r + 0.5;
  return distance(c, q.start) > keep && distance({c.x + d.x, c.y + d.y}, q.goal) > keep;
}

// n moving circles (R in [0.3, 0.6], each on two straight legs at speed <= 1.7) among 12 static
// boxes and quadrilaterals in [-20, 20]^2; route (-18, 0) -> (18, 0), r = 0.3, v = 1.
Scene random_movers(int n, std::uint64_t seed) {
  Random rnd(seed);
  const Query q{{-18, 0}, {18, 0}};
  std::vector<Obstacle> statics;
  while (statics.size() < 12) {
    const double x = rnd.uniform(-14, 14), y = rnd.uniform(-12, 12), h = rnd.uniform(0.8, 2);
    if (std::abs(y) < h + 1 && statics.size() % 2) continue;  // leave some of the route open
    statics.push_back(statics.size() % 3 ? box(x - h, y - h, x + h, y + h)
                                          : make_polygon({{x - h, y - h / 2}, {x + h, y - h}, {x + h / 2, y + h}, {x - h, y + h / 3}}));
  }
  std::vector<MovingObstacle> movers;
  while (static_cast<int>(movers.size()) < n) {
    const Point c{rnd.uniform(-20, 20), rnd.uniform(-20, 20)};
    const double R = rnd.uniform(0.3, 0.6), t1 = rnd.uniform(10, 25), t2 = t1 + rnd.uniform(10, 25);
    const Point a{rnd.uniform(-12, 12), rnd.uniform(-12, 12)};
    const Point b{a.x + rnd.uniform(-12, 12), a.y + rnd.uniform(-12, 12)};
    if (!clear_of_endpoints(c, R, b, q, 0.3)) continue;
    movers.push_back(mover(make_circle(c, R), {{0, 0, 0}, {t1, a.x, a.y}, {t2, b.x, b.y}}));
  }
  return scene("random " + std::to_string(n) + " movers, seed " + std::to_string(seed), std::move(statics), std::move(movers), q, 0.3, 1);
}

// (0,0) -> (10,0), r = 0.5, v = 1. A circle of radius 0.5 moving at (1, 1) whose course seen from
// the robot at full speed is the vertical line x = gap: at gap = 1 (= R + r) the straight path
// touches it at t = 5, exactly r from its surface; at 1 - 1e-10 it comes 1e-10 too close.
Scene grazing(double gap, std::string name) {
  return scene(std::move(name), {}, {mover(make_circle({gap, -5}, 0.5), {{0, 0, 0}, {10, 10, 10}})},
               {{0, 0}, {10, 0}}, 0.5, 1);
}

// (0,0) -> (10,0), r = 0.5, v = 1; a circle of radius 0.3 crossing the route upwards at x = 5.05,
// speed 20, at t = 5.05: between the samples 5.0 and 5.1 of a dt = 0.1 check.
Scene fast_crosser() {
  return scene("fast crosser", {}, {mover(make_circle({5.05, -101}, 0.3), {{0, 0, 0}, {10, 0, 200}})},
               {{0, 0}, {10, 0}}, 0.5, 1);
}

// ---- planning, judged again ----

int g_bugs = 0;    // returned paths the exact judge rejects: each is printed and makes the exit status 1
int g_judged = 0;  // returned paths judged again

struct Tally {
  int runs = 0, ok = 0, valid = 0;
  std::vector<double> arrivals, ratios, times;
  std::map<std::string, int> failures;  // "planner on scene: status: reason", and how many runs
};

std::map<std::string, int> g_failures;  // every group's, printed after the table

// The exact judge's verdict on a timed path, and its first violation's message.
std::string verdict(const Scene& sc, const TimedPath& path) {
  const ValidationResult v = validate(*sc.world, sc.query, path);
  if (v.valid) return "valid";
  return "invalid: " + violation_message(*sc.world, *v.violation);
}

// Plans once; an ok plan is judged again by validate(), and one it rejects is a bug.
Solution plan_and_judge(const Scene& sc, const char* planner, std::uint64_t seed, Tally& t) {
  SolveOptions o;
  o.planner = planner;
  o.seed = seed;
  Solution s = solve(*sc.world, sc.query, o);
  ++t.runs;
  t.times.push_back(s.plan_ms);
  if (s.status == SolveStatus::internal_error) {
    ++g_bugs;
    std::fprintf(stderr, "BUG: %s seed %llu on %s: internal error: %s\n", planner, (unsigned long long)seed,
                 sc.name.c_str(), s.reason.c_str());
  }
  if (!s.ok()) {
    ++t.failures[std::string(planner) + " on " + sc.name + ": " + to_string(s.status) + ": " + s.reason];
    return s;
  }
  ++t.ok;
  ++g_judged;
  const std::string judged = verdict(sc, s.timed_path);
  if (judged == "valid") {
    ++t.valid;
  } else {
    ++g_bugs;
    std::fprintf(stderr, "BUG: %s seed %llu on %s returned a path the exact judge rejects: %s\n", planner,
                 (unsigned long long)seed, sc.name.c_str(), judged.c_str());
  }
  t.arrivals.push_back(*s.arrival_time);
  t.ratios.push_back(*s.arrival_time / *s.static_lower_bound);
  return s;
}

void print_header() {
  std::printf("| scene | instances | planner | runs | ok | success | median arrival | median arrival/LB | "
              "max arrival/LB | median plan ms | max plan ms | re-judged valid/total |\n");
  std::printf("|---|---|---|---|---|---|---|---|---|---|---|---|\n");
}

void print_row(const std::string& scene, std::size_t instances, const char* planner, const Tally& t) {
  std::printf("| %s | %zu | %s | %d | %d | %.0f %% | %.3f | %.4f | %.4f | %.1f | %.1f | %d/%d |\n", scene.c_str(),
              instances, planner, t.runs, t.ok, 100.0 * t.ok / t.runs, median(t.arrivals), median(t.ratios),
              maximum(t.ratios), median(t.times), maximum(t.times), t.valid, t.ok);
}

// sipp once and pso with seeds 1 ... seeds on each scene of a group: one row per planner.
void bench_group(const std::string& name, const std::vector<Scene>& scenes, int seeds) {
  Tally sipp, pso;
  for (const Scene& sc : scenes) {
    plan_and_judge(sc, "sipp", 1, sipp);
    for (int seed = 1; seed <= seeds; ++seed) plan_and_judge(sc, "pso", seed, pso);
  }
  print_row(name, scenes.size(), "sipp", sipp);
  print_row(name, scenes.size(), "pso", pso);
  for (const Tally* t : {&sipp, &pso})
    for (const auto& [what, runs] : t->failures) g_failures[what] += runs;
  std::fflush(stdout);
}

// How a plan in the corridor got past the oncoming box: into the niche (a point above the
// corridor, y > 1), back (a segment moving left), waiting (a segment that stays in place).
std::string corridor_manoeuvre(const TimedPath& p) {
  bool niche = false, back = false, wait = false;
  for (std::size_t i = 0; i < p.size(); ++i) {
    niche |= p[i].y > 1;
    if (i == 0) continue;
    back |= p[i].x < p[i - 1].x;
    wait |= p[i].x == p[i - 1].x && p[i].y == p[i - 1].y && p[i].t > p[i - 1].t;
  }
  std::string how = niche ? "niche" : "";
  if (back) how += how.empty() ? "turns back" : ", turns back";
  if (wait) how += how.empty() ? "waits" : ", waits";
  return how.empty() ? "straight through" : how;
}

// Into the niche before the box comes, out once it has passed, at top speed in between (each
// time the previous one plus the distance, rounded up until the exact speed test holds).
TimedPath niche_plan(const Scene& sc) {
  const Point stops[] = {{-0.3, -0.3}, {9.4, 0.55}, {10, 1.6}, {10, 1.6}, {10.6, 0.55}, {20.3, -0.3}, {22, -2}};
  TimedPath p{{sc.query.start.x, sc.query.start.y, 0}};
  for (std::size_t i = 0; i < std::size(stops); ++i) {
    const double t = i == 3 ? 20 : p.back().t + distance(p.back().p(), stops[i]);  // wait until t = 20
    p.push_back({stops[i].x, stops[i].y, std::nextafter(t, INFINITY)});
  }
  return p;
}

void corridor_details(const Scene& sc, int seeds) {
  Tally ignored;
  const TimedPath by_hand = niche_plan(sc);
  std::printf("\ncorridor with a niche: a plan made by hand through the niche (wait there until t = 20) arrives at "
              "%.3f, exact judge: %s\nhow each planner's plan passes the box:\n",
              arrival_time(by_hand), verdict(sc, by_hand).c_str());
  for (int seed = 0; seed <= seeds; ++seed) {
    const char* planner = seed == 0 ? "sipp" : "pso";
    const Solution s = plan_and_judge(sc, planner, seed == 0 ? 1 : seed, ignored);
    if (s.ok())
      std::printf("- %s%s: arrival %.3f, %s\n", planner, seed ? (" seed " + std::to_string(seed)).c_str() : "",
                  *s.arrival_time, corridor_manoeuvre(s.timed_path).c_str());
    else
      std::printf("- %s%s: %s: %s\n", planner, seed ? (" seed " + std::to_string(seed)).c_str() : "",
                  to_string(s.status), s.reason.c_str());
  }
}

// ---- the discrete-time baseline ----

double segment_distance(Point p, Point a, Point b) {
  const double dx = b.x - a.x, dy = b.y - a.y, len2 = dx * dx + dy * dy;
  const double u = len2 > 0 ? std::clamp(((p.x - a.x) * dx + (p.y - a.y) * dy) / len2, 0.0, 1.0) : 0;
  return distance(p, {a.x + u * dx, a.y + u * dy});
}

// Distance in doubles from p to an obstacle (0 inside it).
double obstacle_distance(const Obstacle& o, Point p) {
  if (o.kind == Obstacle::Kind::circle) return std::max(0.0, distance(p, o.circle.center) - o.circle.radius);
  double best = INFINITY;
  for (const Polygon& poly : o.polygons) {
    bool inside = false;  // crossing parity over the outer ring and the holes
    std::vector<const Ring*> rings{&poly.outer};
    for (const Ring& h : poly.holes) rings.push_back(&h);
    for (const Ring* ring : rings)
      for (std::size_t i = 0, n = ring->size(); i < n; ++i) {
        const Point a = (*ring)[i], b = (*ring)[(i + 1) % n];
        best = std::min(best, segment_distance(p, a, b));
        if ((a.y > p.y) != (b.y > p.y) && p.x < a.x + (p.y - a.y) * (b.x - a.x) / (b.y - a.y)) inside = !inside;
      }
    if (inside) return 0;
  }
  return best;
}

// What a sampling checker decides (AA-SIPP(m) checks its plans every 0.1, samplers check states):
// the disk at distance >= r from every obstacle at t = 0, dt, 2 dt, ... up to the arrival, in
// doubles, and nothing in between.
bool sampled_valid(const World& w, const TimedPath& path, double dt) {
  const double r = w.robot_radius();
  for (long k = 0; k * dt <= arrival_time(path); ++k) {
    const double t = k * dt;
    const Point p = position_at(path, t);
    for (const Obstacle& o : w.obstacles())
      if (obstacle_distance(o, p) < r) return false;
    for (const MovingObstacle& m : w.moving_obstacles()) {
      const Point d = offset_at(m.motion, t);
      if (obstacle_distance(m.shape, {p.x - d.x, p.y - d.y}) < r) return false;
    }
  }
  return true;
}

// The straight path at top speed from start to goal.
TimedPath straight_at_top_speed(const Scene& sc) {
  const Query& q = sc.query;
  return {{q.start.x, q.start.y, 0}, {q.goal.x, q.goal.y, distance(q.start, q.goal) / *sc.world->options().robot_speed}};
}

// The grazing cases and the fast crosser.
std::vector<Scene> verdict_scenes() {
  std::vector<Scene> cases;
  cases.push_back(grazing(1, "grazing at exactly r"));
  cases.push_back(grazing(1 - 1e-10, "grazing at r - 1e-10"));
  cases.push_back(fast_crosser());
  return cases;
}

// The straight path at top speed on each case: the exact judge's verdict and the sampler's.
void print_verdicts(const std::vector<Scene>& cases) {
  std::printf("\nthe straight path at top speed, (0,0,0) -> (10,0,10):\n\n| case | exact judge | sampled every 0.1 "
              "(doubles) |\n|---|---|---|\n");
  for (const Scene& sc : cases) {
    const TimedPath straight = straight_at_top_speed(sc);
    std::printf("| %s | %s | %s |\n", sc.name.c_str(), verdict(sc, straight).c_str(),
                sampled_valid(*sc.world, straight, 0.1) ? "valid" : "invalid");
  }
}

// What the planners return on each case (pso over seeds 1 ... seeds).
void print_case_plans(const std::vector<Scene>& cases, int seeds) {
  std::printf("\nwhat the planners return there (LB = 10):\n\n| case | planner | runs | ok | arrival (median) | "
              "arrival - LB (max) | re-judged valid/total |\n|---|---|---|---|---|---|---|\n");
  for (const Scene& sc : cases) {
    Tally sipp, pso;
    plan_and_judge(sc, "sipp", 1, sipp);
    for (int seed = 1; seed <= seeds; ++seed) plan_and_judge(sc, "pso", seed, pso);
    for (const auto& [name, t] : {std::pair<const char*, const Tally*>{"sipp", &sipp}, {"pso", &pso}}) {
      std::vector<double> late;
      for (double a : t->arrivals) late.push_back(a - 10);
      std::printf("| %s | %s | %d | %d | %.17g | %.3g | %d/%d |\n", sc.name.c_str(), name, t->runs, t->ok,
                  median(t->arrivals), maximum(late), t->valid, t->ok);
    }
  }
}

}  // namespace

int main(int argc, char** argv) {
  const int seeds = argc > 1 ? std::max(1, std::atoi(argv[1])) : 5;
  const int instances = argc > 2 ? std::max(1, std::atoi(argv[2])) : 5;
  std::printf("sipp once and pso with seeds 1..%d per instance; LB = static_lower_bound (the static optimum / v)\n\n",
              seeds);
  print_header();
  std::vector<Scene> traffic;
  for (int i = 0; i < instances; ++i) traffic.push_back(crossing_traffic(100 + i));
  bench_group("crossing traffic", traffic, seeds);
  std::vector<Scene> door;
  door.push_back(sliding_door());
  bench_group("sliding door", door, seeds);
  std::vector<Scene> corridor;
  corridor.push_back(corridor_niche());
  bench_group("corridor with a niche", corridor, seeds);
  for (int n : {10, 50, 200}) {
    std::vector<Scene> field;
    for (int i = 0; i < instances; ++i) field.push_back(random_movers(n, 1000 * n + i));
    bench_group("random " + std::to_string(n) + " movers", field, seeds);
  }
  std::printf("\nsliding door: the door lets the disk through at y = 0 at t = 6 + 1.6/3; from its face (x = 3.6) to "
              "the goal is 5.4 more: through the door's middle, %.4f (a diagonal under the rising box can be earlier)\n",
              6 + 1.6 / 3 + 5.4);
  for (const auto& [what, runs] : g_failures) std::printf("- not ok (%d run%s): %s\n", runs, runs > 1 ? "s" : "", what.c_str());
  corridor_details(corridor.front(), seeds);
  const std::vector<Scene> cases = verdict_scenes();
  print_verdicts(cases);
  print_case_plans(cases, seeds);
  std::printf("\n%d returned paths judged again by the exact timed validate(): %d valid\n", g_judged, g_judged - g_bugs);
  if (g_bugs) std::fprintf(stderr, "\nBUG: %d returned paths failed the exact judge\n", g_bugs);
  return g_bugs ? 1 : 0;
}
