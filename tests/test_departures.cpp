// The exact departure facts that certify sipp's unsafe sets (geometry/src/departures.cpp): a
// range of departures is "clear" only when every departure in it is, decided exactly.
#include <catch2/catch.hpp>

#include <cmath>
#include <limits>

#include "psoplan/geometry/departures.h"
#include "psoplan/geometry/timed_validator.h"
#include "psoplan/geometry/world.h"
#include "psoplan/planner/random.h"

namespace psoplan {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

TEST_CASE("a robot standing at exactly r from a feature is clear, one ulp closer is not", "[timed][departures]") {
  const ObstacleFeature origin{{0, 0}, {0, 0}, 0};
  const MotionSpan still{-kInf, kInf, {0, 0}, {0, 0}};  // a motion of one key: it never moves
  REQUIRE(departures_clear(origin, still, {{1, 0}, {1, 0}, 0}, 1, 0, 0));
  REQUIRE(departure_clears(origin, still, {{1, 0}, {1, 0}, 0}, 1, 0));
  const double closer = std::nextafter(1.0, 0.0);
  REQUIRE_FALSE(departures_clear(origin, still, {{closer, 0}, {closer, 0}, 0}, 1, 0, 0));
  REQUIRE_FALSE(departure_clears(origin, still, {{closer, 0}, {closer, 0}, 0}, 1, 0));
  // a circle of radius 2 at (5, 0) and a robot of radius 1 passing (0, 3) -> (10, 3) at speed 1:
  // closest at t = 5, exactly 3 = R + r away
  const ObstacleFeature circle{{5, 0}, {5, 0}, 2};
  REQUIRE(departures_clear(circle, still, {{0, 3}, {10, 3}, 10}, 1, 0, 100));
  REQUIRE_FALSE(departures_clear(circle, still, {{0, std::nextafter(3.0, 0.0)}, {10, 3}, 10}, 1, 0, 100));
}

TEST_CASE("a mover crossing an edge's route: the departures that meet it are exactly the unclear ones",
          "[timed][departures]") {
  // a point moving up x = 5 from y = -10 at t = 0 to y = 10 at t = 20; the robot (r = 0.5)
  // goes (0, 0) -> (10, 0) in 10 s: departing at tau it is at x = 5 at tau + 5, the point at
  // y = tau + 5 - 10, so departures with |tau - 5| small meet it
  const ObstacleFeature point{{5, -10}, {5, -10}, 0};
  const MotionSpan up{0, 20, {0, 0}, {0, 20}};
  const Departure go{{0, 0}, {10, 0}, 10};
  REQUIRE_FALSE(departure_clears(point, up, go, 0.5, 5));
  REQUIRE(departure_clears(point, up, go, 0.5, 0));
  REQUIRE(departures_clear(point, up, go, 0.5, 0, 4));
  REQUIRE_FALSE(departures_clear(point, up, go, 0.5, 0, 6));
  REQUIRE(departures_clear(point, up, go, 0.5, 7, 30));
}

TEST_CASE("a range of departures called clear holds no departure that is not, on random cases",
          "[timed][departures][property]") {
  Random rnd(2024);
  int clear_ranges = 0, unclear_ranges = 0;
  for (int k = 0; k < 400; ++k) {
    const double ka = rnd.uniform(0, 5), kb = ka + rnd.uniform(0.5, 5);
    const MotionSpan span{ka, kb, {rnd.uniform(-3, 3), rnd.uniform(-3, 3)}, {rnd.uniform(-3, 3), rnd.uniform(-3, 3)}};
    const Point u{rnd.uniform(-4, 4), rnd.uniform(-4, 4)};
    const Point w = k % 2 ? u : Point{u.x + rnd.uniform(-2, 2), u.y + rnd.uniform(-2, 2)};
    const ObstacleFeature f{u, w, k % 2 ? rnd.uniform(0, 1) : 0};
    const Point a{rnd.uniform(-4, 4), rnd.uniform(-4, 4)};
    const Departure d{a, k % 5 ? Point{rnd.uniform(-4, 4), rnd.uniform(-4, 4)} : a, k % 5 ? rnd.uniform(0.1, 4) : 0};
    const double r = rnd.uniform(0.1, 1), lo = rnd.uniform(0, 6), hi = lo + rnd.uniform(0, 3);
    bool all = true;
    for (int i = 0; i <= 40; ++i) all = all && departure_clears(f, span, d, r, lo + (hi - lo) * i / 40);
    const bool range = departures_clear(f, span, d, r, lo, hi);
    INFO("case " << k);
    if (range) REQUIRE(all);  // sound: a clear range has no unclear departure
    clear_ranges += range, unclear_ranges += !all;
  }
  REQUIRE(clear_ranges > 50);
  REQUIRE(unclear_ranges > 20);
}

// Issue 32, item 8: an infinite duration (10 / 1e-308) reached mpq_set_d here, and GMP killed the
// process with SIGFPE. The guard throws std::domain_error instead (solve: internal_error).
TEST_CASE("a number that is not finite is refused before the timed code's rationals, not a signal") {
  const double inf = std::numeric_limits<double>::infinity(), nan = std::nan("");
  const ObstacleFeature f{{5, 5}, {5, 5}, 1};
  const MotionSpan span{0, 1, {0, 0}, {0, 1}};
  REQUIRE_THROWS_AS(departures_clear(f, span, Departure{{0, 0}, {10, 0}, inf}, 0.25, 0, 1), std::domain_error);
  REQUIRE_THROWS_AS(departures_clear(f, span, Departure{{0, 0}, {10, 0}, 10}, 0.25, 0, nan), std::domain_error);
  REQUIRE_THROWS_AS(departure_clears(f, span, Departure{{nan, 0}, {10, 0}, 10}, 0.25, 0), std::domain_error);
  REQUIRE_THROWS_AS(departure_clears(f, MotionSpan{nan, 1, {0, 0}, {0, 1}}, Departure{{0, 0}, {10, 0}, 10}, 0.25, 0),
                    std::domain_error);
  // a span's infinite ends (before the first key, after the last) are fine
  REQUIRE(departure_clears(f, MotionSpan{1, inf, {0, 1}, {0, 1}}, Departure{{0, 0}, {10, 0}, 10}, 0.25, 2));
  const MovingObstacle post{make_circle({5, 5}, 1), {{0, 0, 0}}, "post"};
  REQUIRE_THROWS_AS(timed_segment_clears(post, 0.25, {0, 0, 0}, {10, 0, inf}), std::domain_error);
  REQUIRE_THROWS_AS(arrival_at({0, 0, 0}, {10, 0}, 1e-308, 1e-308), std::domain_error);  // 10 / 1e-308 = inf
  try {
    arrival_at({0, 0, 0}, {10, 0}, 1e-308, 1e-308);
  } catch (const std::domain_error& e) {
    REQUIRE(std::string(e.what()) == "a number that is not finite reached the exact timed test: arrival time inf");
  }
}

}  // namespace
}  // namespace psoplan
