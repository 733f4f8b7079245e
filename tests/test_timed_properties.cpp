// The exact timed judge against an independent rational judge (timed_reference_judge.h) on
// seeded random cases: random timed paths (waits, speeds at or below v, some exactly at v, a
// few one ulp too fast) among random movers (circles, convex and non-convex polygons, a polygon
// with a hole, 1-4 keys), and constructed near-touching cases (closest approach exactly r on
// dyadic coordinates, then moved one ulp closer or farther).
#include <catch2/catch.hpp>
#include <chrono>
#include <cmath>

#include "psoplan/planner/random.h"
#include "psoplan/psoplan.h"
#include "scene_helpers.h"
#include "timed_reference_judge.h"

using namespace psoplan;
using namespace psoplan::test;

namespace {

struct TimedCase {
  std::vector<Obstacle> statics;
  std::vector<MovingObstacle> moving;
  double r = 0.5, v = 1;
  TimedPath path;
  std::optional<bool> expect_valid;  // what a constructed case was built to be
};

// A multiple of 1/den in [lo, hi]: dyadic, so that sums and products of a few stay exact.
double dyadic(Random& rnd, double lo, double hi, double den = 8) {
  return std::floor(rnd.uniform(lo * den, hi * den + 1)) / den;
}
int pick(Random& rnd, int n) { return std::min(n - 1, static_cast<int>(rnd.uniform() * n)); }

bool within_speed(TimedPoint a, TimedPoint b, double v) {
  const mpq_class dx = mpq_class(b.x) - mpq_class(a.x), dy = mpq_class(b.y) - mpq_class(a.y);
  const mpq_class dt = mpq_class(b.t) - mpq_class(a.t);
  return dx * dx + dy * dy <= mpq_class(v) * mpq_class(v) * dt * dt;
}

// A random shape around (x, y): a circle, a convex quadrilateral, an L (concave), a box with a hole.
Obstacle random_shape(Random& rnd, double x, double y) {
  const double h = rnd.uniform(0.3, 1.5);
  switch (pick(rnd, 4)) {
    case 0: return make_circle({x, y}, h);
    case 1: return make_polygon({{x - h, y - h / 2}, {x + h, y - h}, {x + h / 2, y + h}, {x - h, y + h / 3}});
    case 2: return make_polygon({{x - h, y - h}, {x + h, y - h}, {x + h, y + h}, {x, y + h}, {x, y}, {x - h, y}});
    default:
      return make_polygon({{x - 2 * h, y - 2 * h}, {x + 2 * h, y - 2 * h}, {x + 2 * h, y + 2 * h}, {x - 2 * h, y + 2 * h}},
                          {{{x - h, y - h}, {x + h, y - h}, {x + h, y + h}, {x - h, y + h}}});
  }
}

// 1-4 keys at distinct dyadic times around [0, horizon], offsets within +-4.
Motion random_motion(Random& rnd, double horizon) {
  std::vector<double> times;
  const int keys = 1 + pick(rnd, 4);
  while (static_cast<int>(times.size()) < keys) {
    const double t = dyadic(rnd, -1, horizon + 1);
    if (std::find(times.begin(), times.end(), t) == times.end()) times.push_back(t);
  }
  std::sort(times.begin(), times.end());
  Motion m;
  for (double t : times) m.push_back({t, rnd.uniform(-4, 4), rnd.uniform(-4, 4)});
  return m;
}

// A random timed path: waits, moves slower than v, moves at exactly v (3-4-5 on dyadic numbers),
// and now and then one ulp too fast.
TimedPath random_path(Random& rnd, double v) {
  TimedPath path{{dyadic(rnd, 0, 10), dyadic(rnd, 0, 10), 0}};
  const int segments = 1 + pick(rnd, 5);
  for (int s = 0; s < segments; ++s) {
    TimedPoint a = path.back(), b = a;
    const int kind = pick(rnd, 20);
    if (kind < 5) {
      b.t = a.t + dyadic(rnd, 0, 3, 16);  // a wait
    } else if (kind < 9 || kind == 19) {
      const double k = dyadic(rnd, 0.25, 2, 4), sx = rnd.uniform() < 0.5 ? -1 : 1, sy = rnd.uniform() < 0.5 ? -1 : 1;
      const bool wide = rnd.uniform() < 0.5;
      b.x = a.x + sx * (wide ? 4 : 3) * k, b.y = a.y + sy * (wide ? 3 : 4) * k;
      b.t = a.t + 5 * k / v;  // exactly at v
      if (kind == 19) b.t = std::nextafter(b.t, a.t);
    } else {
      b.x = a.x + rnd.uniform(-4, 4), b.y = a.y + rnd.uniform(-4, 4);
      b.t = a.t + std::ceil(distance(a.p(), b.p()) / v * rnd.uniform(1, 2) * 16) / 16;
      while (!within_speed(a, b, v)) b.t += 1.0 / 16;
    }
    path.push_back(b);
  }
  return path;
}

TimedCase random_case(Random& rnd) {
  TimedCase c;
  c.r = dyadic(rnd, 0.125, 0.75);
  c.v = std::ldexp(1.0, pick(rnd, 3) - 1);  // 0.5, 1 or 2
  c.path = random_path(rnd, c.v);
  const double horizon = arrival_time(c.path);
  const int movers = 1 + pick(rnd, 4);
  for (int j = 0; j < movers; ++j) {
    const TimedPoint near = c.path[pick(rnd, static_cast<int>(c.path.size()))];
    c.moving.push_back({random_shape(rnd, near.x + rnd.uniform(-3, 3), near.y + rnd.uniform(-3, 3)),
                        random_motion(rnd, horizon), "m" + std::to_string(j)});
  }
  if (rnd.uniform() < 0.3) c.statics.push_back(random_shape(rnd, rnd.uniform(0, 10), rnd.uniform(0, 10)));
  return c;
}

// The robot runs along y = Y from x = -8 to 8 (at v = 1 or slower, with a wait on the way) over
// a mover whose motion keeps dy = D: its top at `top` + D, Y = top + D + r, so the closest
// approach is exactly r. Then Y one ulp lower (closer: invalid), one ulp higher, or one key's
// dy one ulp up or down.
TimedCase grazing_from_above(Random& rnd) {
  TimedCase c;
  c.r = dyadic(rnd, 0.125, 1), c.v = 1;
  const double bx = dyadic(rnd, -2, 2), h = dyadic(rnd, 0.25, 1.5), top = dyadic(rnd, -2, 2);
  const double D = dyadic(rnd, -2, 2);
  Obstacle shape;
  switch (pick(rnd, 3)) {
    case 0: shape = make_circle({bx, top - h}, h); break;
    case 1: shape = make_polygon({{bx - h, top - 2 * h}, {bx + h, top - 2 * h}, {bx + h, top}, {bx - h, top}}); break;
    default:  // an L whose top edge runs from bx - h / 2 to bx + h / 2
      shape = make_polygon({{bx - 1.5 * h, top - 2 * h}, {bx + h / 2, top - 2 * h}, {bx + h / 2, top},
                            {bx - h / 2, top}, {bx - h / 2, top - h}, {bx - 1.5 * h, top - h}});
  }
  const double xw = dyadic(rnd, -6, 6, 4), t1 = xw + 8 + dyadic(rnd, 0, 1, 16);
  const double t2 = t1 + dyadic(rnd, 0, 2, 16), t3 = t2 + 8 - xw + dyadic(rnd, 0, 1, 16);
  Motion m = random_motion(rnd, t3);
  for (MotionKey& k : m) k.dx = dyadic(rnd, -3, 3), k.dy = D;
  double Y = top + D + c.r;
  const int change = pick(rnd, 5);
  if (change == 1) Y = std::nextafter(Y, -INFINITY), c.expect_valid = false;
  if (change == 2) Y = std::nextafter(Y, INFINITY), c.expect_valid = true;
  if (change == 0) c.expect_valid = true;
  MotionKey& k = m[pick(rnd, static_cast<int>(m.size()))];
  if (change == 3) k.dy = std::nextafter(k.dy, INFINITY);  // closer near that key's time, if over it then
  if (change == 4) k.dy = std::nextafter(k.dy, -INFINITY), c.expect_valid = true;
  c.path = {{-8, Y, 0}, {xw, Y, t1}, {xw, Y, t2}, {8, Y, t3}};
  c.moving = {{make_circle({100, 100}, 1), {{0, 0, 0}}, "decoy"}, {shape, m, "grazer"}};
  return c;
}

// The robot and a mover both move at constant velocity; seen from the mover the robot moves
// along (4, -3) and passes the mover's top-right corner (a box's or an L's convex corner, or a
// circle) at exactly r = 5k (or R + r = 5k) at t = T / 2. Then the robot's start or the
// mover's last key one ulp closer or farther.
TimedCase grazing_a_corner(Random& rnd) {
  TimedCase c;
  c.v = 4;
  const double k = dyadic(rnd, 0.125, 0.5), cx = dyadic(rnd, -2, 2), cy = dyadic(rnd, -2, 2);
  const double h = dyadic(rnd, 0.5, 1.5), T = dyadic(rnd, 2, 8, 2), speed = dyadic(rnd, 0.25, 0.5, 4);
  const double wx = dyadic(rnd, -0.5, 0.5), wy = dyadic(rnd, -0.5, 0.5);
  Obstacle shape;
  const int kind = pick(rnd, 3);
  c.r = 5 * k;
  if (kind == 0) {
    c.r = dyadic(rnd, 0.125, 5 * k - 0.125);
    shape = make_circle({cx, cy}, 5 * k - c.r);
  } else if (kind == 1) {
    shape = make_polygon({{cx - 2 * h, cy - h}, {cx, cy - h}, {cx, cy}, {cx - 2 * h, cy}});
  } else {
    shape = make_polygon({{cx - 2 * h, cy - 2 * h}, {cx, cy - 2 * h}, {cx, cy}, {cx - h, cy}, {cx - h, cy - h},
                          {cx - 2 * h, cy - h}});
  }
  const double vx = wx + 4 * speed, vy = wy - 3 * speed;  // the robot's velocity
  TimedPoint a{cx + 3 * k - 4 * speed * T / 2, cy + 4 * k + 3 * speed * T / 2, 0};
  Motion m{{0, 0, 0}, {T, wx * T, wy * T}};
  switch (pick(rnd, 5)) {
    case 0: c.expect_valid = true; break;
    case 1: a.x = std::nextafter(a.x, -INFINITY), c.expect_valid = false; break;
    case 2: a.y = std::nextafter(a.y, INFINITY), c.expect_valid = true; break;
    case 3: m[1].dx = std::nextafter(m[1].dx, INFINITY), c.expect_valid = false; break;
    default: m[1].dy = std::nextafter(m[1].dy, -INFINITY), c.expect_valid = true;
  }
  c.path = {a, {a.x + vx * T, a.y + vy * T, T}};
  if (rnd.uniform() < 0.5) c.path.push_back({c.path.back().x, c.path.back().y, T + 1});  // and wait
  c.moving = {{shape, m, "corner"}};
  return c;
}

struct Tally {
  int valid = 0, too_fast = 0, statics = 0, moving = 0, several_met = 0, constructed = 0, held_hits = 0;
};

// A time the validator writes exactly ("p/q", or "p/q - sqrt(p/q)", "p/q + sqrt(p/q)"), to 256
// bits and rounded to double.
double exact_time_value(const std::string& text) {
  const std::size_t op = text.find(" sqrt(") == std::string::npos ? std::string::npos : text.find(' ');
  mpf_class a(mpq_class(text.substr(0, op)), 256);
  if (op == std::string::npos) return a.get_d();
  const std::size_t open = text.find('('), close = text.find(')');
  mpf_class root = sqrt(mpf_class(mpq_class(text.substr(open + 1, close - open - 1)), 256));
  return (text[op + 1] == '-' ? mpf_class(a - root) : mpf_class(a + root)).get_d();
}

// Under either convention: a robot that stays at its goal is judged by the reference on the path
// held there until past the last key (held_at_goal), one that leaves on the path as it is.
void compare(const TimedCase& c, AfterArrival after, Tally& tally) {
  WorldOptions o;
  o.robot_radius = c.r, o.robot_speed = c.v, o.after_arrival = after;
  const World world(c.statics, o, {}, "random", c.moving);
  const ValidationResult got = validate(world, {c.path.front().p(), c.path.back().p()}, c.path);
  const bool stays = after == AfterArrival::stay;
  const TimedReferenceVerdict want = stays ? timed_reference_check_staying(c.statics, c.moving, c.r, c.v, c.path)
                                           : timed_reference_check(c.statics, c.moving, c.r, c.v, c.path);
  using Kind = TimedReferenceVerdict::Kind;
  REQUIRE(got.valid == (want.kind == Kind::valid));
  if (want.kind == Kind::moving_obstacle && stays) tally.held_hits += want.segment + 1 == c.path.size();
  if (c.expect_valid && !stays) {
    REQUIRE(got.valid == *c.expect_valid);
    ++tally.constructed;
  }
  if (want.kind == Kind::valid) return void(++tally.valid);
  REQUIRE(got.violation->segment == want.segment);
  if (want.kind == Kind::too_fast) {
    REQUIRE(got.violation->kind == Violation::Kind::too_fast);
    return void(++tally.too_fast);
  }
  if (want.kind == Kind::static_obstacle) {
    REQUIRE(got.violation->kind == Violation::Kind::obstacle);
    return void(++tally.statics);
  }
  REQUIRE(got.violation->kind == Violation::Kind::moving_obstacle);
  ++tally.moving;
  tally.several_met += want.met.size() > 1;
  // the obstacle named is one met first (to within the test's rounding of the contact times),
  // and the reported interval begins at its first contact
  double earliest = INFINITY, mine = NAN;
  for (auto [j, t] : want.met) {
    earliest = std::min(earliest, t);
    if (j == got.violation->obstacle) mine = t;
  }
  REQUIRE(std::isfinite(mine));
  const double tol = 1e-9 * (1 + std::abs(mine));
  REQUIRE(mine <= earliest + tol);
  REQUIRE(got.violation->time_from == Approx(mine).margin(tol));
  REQUIRE(got.violation->time_from <= got.violation->time_to);
  // the exact times, evaluated to 256 bits, are the bisection's to within its rounding
  const auto& [exact_from, exact_to] = got.violation->time_exact;
  INFO(exact_from << " .. " << exact_to);
  const double from = got.violation->time_from, to = got.violation->time_to;
  REQUIRE(exact_time_value(exact_from) == Approx(from).epsilon(0).margin(1e-12 * (1 + std::abs(from))));
  REQUIRE(exact_time_value(exact_to) == Approx(to).epsilon(0).margin(1e-12 * (1 + std::abs(to))));
}

}  // namespace

TEST_CASE("the timed judge agrees with an independent rational judge on seeded random cases", "[timed][property]") {
  const auto begin = std::chrono::steady_clock::now();
  Tally tally;
  for (std::uint64_t seed = 1; seed <= 300; ++seed) {
    Random rnd(seed);
    INFO("random case, seed " << seed);
    TimedCase c = random_case(rnd);
    if (seed % 2 == 0 && rnd.uniform() < 0.5) {  // one that stays: a mover near its goal after it arrives
      const TimedPoint goal = c.path.back();
      Motion later = random_motion(rnd, goal.t);
      for (MotionKey& k : later) k.t += goal.t;
      c.moving.push_back({random_shape(rnd, goal.x + rnd.uniform(-3, 3), goal.y + rnd.uniform(-3, 3)), later, "late"});
    }
    compare(c, seed % 2 ? AfterArrival::leave : AfterArrival::stay, tally);
  }
  INFO("valid " << tally.valid << ", too_fast " << tally.too_fast << ", static " << tally.statics << ", moving "
                << tally.moving << " (" << tally.several_met << " meeting several)");
  REQUIRE(tally.valid >= 45);  // (half the cases hold their goal after arriving: fewer are valid)
  REQUIRE(tally.moving >= 60);
  REQUIRE(tally.too_fast >= 5);
  REQUIRE(tally.statics >= 5);
  REQUIRE(tally.several_met >= 10);
  REQUIRE(tally.held_hits >= 5);  // cases hit while they hold the goal, after arriving
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count();
  WARN("300 random timed cases in " << seconds << " s: valid " << tally.valid << ", too_fast " << tally.too_fast
                                      << ", static " << tally.statics << ", moving " << tally.moving << " ("
                                      << tally.several_met << " meeting several)");
}

TEST_CASE("the timed judge agrees with the rational judge where a mover passes at exactly r or one ulp off",
          "[timed][property]") {
  const auto begin = std::chrono::steady_clock::now();
  Tally tally;
  for (std::uint64_t seed = 1; seed <= 150; ++seed) {
    Random rnd(1000 + seed);
    INFO("grazing from above, seed " << seed);
    compare(grazing_from_above(rnd), AfterArrival::leave, tally);
    INFO("grazing a corner, seed " << seed);
    compare(grazing_a_corner(rnd), AfterArrival::leave, tally);
  }
  INFO("valid " << tally.valid << ", moving " << tally.moving << ", built to a verdict " << tally.constructed);
  REQUIRE(tally.valid >= 100);
  REQUIRE(tally.moving >= 60);
  REQUIRE(tally.constructed >= 200);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count();
  WARN("300 near-touching timed cases in " << seconds << " s: valid " << tally.valid << ", moving " << tally.moving
                                             << ", built to a verdict " << tally.constructed);
}
