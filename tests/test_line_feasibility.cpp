// The paper planner's per-line filter against the C-space's exact test: every verdict it
// proves must be the exact one, and deciding the open ones must give the exact answer always.
#include <catch2/catch.hpp>
#include <algorithm>
#include <cmath>

#include "line_feasibility.h"
#include "psoplan/geometry.h"
#include "psoplan/planner.h"
#include "psoplan/planner/random.h"
#include "scene_helpers.h"

using namespace psoplan;
using namespace psoplan::test;

TEST_CASE("line feasibility: proven verdicts and decided ones equal the exact segment test", "[paper][property]") {
  Random rnd(404);
  long long proven = 0, decided = 0, blocked = 0, free = 0, checked = 0;
  for (int scene = 0; scene < 16; ++scene) {
    const std::vector<Obstacle> obs = random_obstacles(rnd, 10, 1.5, 8.5, 0.3, 1.2);
    CSpaceOptions o;
    o.robot_radius = rnd.uniform(0.02, 0.4);
    if (scene % 2) o.bounds = Box{0, 0, 10, 10};
    const ConfigurationSpace cs(obs, o);
    for (int trial = 0; trial < 12; ++trial) {
      Point apex{rnd.uniform(0.5, 9.5), rnd.uniform(0.5, 9.5)};
      if (!cs.point_free(apex)) continue;
      const double angle = rnd.uniform(0, 6.283185307179586);
      GridLine line{{rnd.uniform(1, 9), rnd.uniform(1, 9)}, {std::cos(angle), std::sin(angle)}, -rnd.uniform(1, 6),
                    rnd.uniform(1, 6)};
      const LineFeasibility seen(cs, apex, line);
      // random positions, and positions crowding the ends of every interval (the hard ones):
      // the filter's own breakpoints are not visible, so sample finely near where the exact
      // answer changes
      std::vector<double> samples;
      for (int k = 0; k < 300; ++k) samples.push_back(rnd.uniform(line.lo, line.hi));
      samples.push_back(line.lo);
      samples.push_back(line.hi);
      std::sort(samples.begin(), samples.end());
      const std::size_t uniform = samples.size();
      for (std::size_t k = 0; k + 1 < uniform; ++k) {
        double a = samples[k], b = samples[k + 1];
        if (cs.segment_free(apex, line.at(a)) == cs.segment_free(apex, line.at(b))) continue;
        for (int i = 0; i < 60; ++i) {  // bisect to the change: the exact boundary, to the ulp
          const double m = (a + b) / 2;
          if (m == a || m == b) break;
          (cs.segment_free(apex, line.at(m)) == cs.segment_free(apex, line.at(a)) ? a : b) = m;
        }
        for (double s : {a, b, std::nextafter(a, -INFINITY), std::nextafter(b, INFINITY)})
          if (line.lo <= s && s <= line.hi) samples.push_back(s);
      }
      for (std::size_t k = 0; k < samples.size(); ++k) {
        const double s = samples[k];
        const Point p = line.at(s);
        const bool exact = cs.segment_free(apex, p);
        const LineFeasibility::Verdict v = seen.segment_to(s), d = seen.segment_to(s, true);
        INFO("scene " << scene << " trial " << trial << " s " << s);
        REQUIRE(d != LineFeasibility::Verdict::unsure);
        if (v != LineFeasibility::Verdict::unsure) REQUIRE(v == d);
        if (k < uniform) (v != LineFeasibility::Verdict::unsure ? proven : decided) += 1;
        const bool in_box = !cs.free_box() || inside_closed(*cs.free_box(), p);
        REQUIRE((d == LineFeasibility::Verdict::free && in_box) == exact);
        ++checked;
        (exact ? free : blocked) += 1;
      }
    }
  }
  REQUIRE(checked > 10000);
  REQUIRE(free > 1000);
  REQUIRE(blocked > 1000);
  REQUIRE(proven > 50 * decided);  // on random positions the filter decides nearly all itself
}

TEST_CASE("line feasibility is not used where it cannot be exact: the K-gon, a point robot", "[paper]") {
  const std::vector<Obstacle> obs{square_obstacle(4, 4, 6, 6)};
  const GridLine line{{8, 0}, {0, 1}, 0, 10};
  CSpaceOptions kgon;
  kgon.robot_radius = 0.3;
  kgon.cspace = CSpaceModel::kgon;
  CSpaceOptions point;
  for (const CSpaceOptions& o : {kgon, point}) {
    const ConfigurationSpace cs(obs, o);
    const LineFeasibility seen(cs, {0, 5}, line);
    for (double s : {0.0, 5.0, 10.0}) REQUIRE(seen.segment_to(s, true) == LineFeasibility::Verdict::unsure);
  }
}
