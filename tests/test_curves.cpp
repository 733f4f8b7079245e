// Exact validation of curves (straight pieces and circular arcs): distance exactly r is valid,
// one ulp closer is not, as for polylines. Arcs are chosen on Pythagorean circles so that their
// points are doubles exactly on the circle.
#include <catch2/catch.hpp>
#include <algorithm>
#include <cmath>
#include <cstdlib>

#include "arc.h"
#include "psoplan/figures/svg.h"
#include "psoplan/geometry.h"
#include "psoplan/geometry/path_validator.h"
#include "psoplan/io/errors.h"
#include "psoplan/io/wkt.h"
#include "psoplan/planner/random.h"
#include "scene_helpers.h"
#include "temp_files.h"

using namespace psoplan;
using namespace psoplan::test;

namespace {

// "a", then the arc's middle "m" and its end "b": {{a}, {m, true}, {b}}.
CurvedPath arc_path(Point a, Point m, Point b) { return {{a}, {m, true}, {b}}; }

ValidationResult check(const std::vector<Obstacle>& obs, double r, const CurvedPath& path,
                       std::optional<Box> bounds = std::nullopt) {
  return validate_curve({&obs, r, bounds, path.front().p, path.back().p}, path);
}

double up(double v) { return std::nextafter(v, INFINITY); }
double down(double v) { return std::nextafter(v, -INFINITY); }

}  // namespace

TEST_CASE("surds: exact signs of a + b*sqrt(d)", "[curves]") {
  using arc::Q;
  using arc::Surd;
  REQUIRE(Surd(Q(3), Q(-1), Q(9)).sign() == 0);
  REQUIRE(Surd(Q(-3), Q(1), Q(9)).sign() == 0);
  // sqrt(2) lies between the doubles below and above it
  const double s = std::sqrt(2.0);
  REQUIRE(Surd(Q(-std::nextafter(s, 0.0)), Q(1), Q(2)).sign() == 1);
  REQUIRE(Surd(Q(-std::nextafter(s, 2.0)), Q(1), Q(2)).sign() == -1);
  REQUIRE(arc::compare(Surd(Q(0), Q(1), Q(2)), Surd(Q(0), Q(1), Q(3))) < 0);
  REQUIRE(arc::compare(Surd(Q(1), Q(1), Q(2)), Surd(Q(0), Q(1), Q(8))) < 0);  // 1 + 1.414 < 2.828
  REQUIRE(arc::compare(Surd(Q(0), Q(2), Q(2)), Surd(Q(0), Q(1), Q(8))) == 0);
  REQUIRE(Surd(Q(1), Q(2), Q(25)).exact() == "11/1");  // a perfect square folds away
}

TEST_CASE("an arc of radius exactly r around a corner is valid, one ulp closer is not", "[curves]") {
  // the square's corner (0, 0) is exposed to the quadrant x, y >= 0; the arc stays in it
  const std::vector<Obstacle> obs{square_obstacle(-10, -10, 0, 0)};
  const CurvedPath path{{{5, -2}}, {{5, 0}}, {{3, 4}, true}, {{0, 5}}, {{-2, 5}}};
  ValidationResult v = check(obs, 5, path);
  REQUIRE(v.valid);
  REQUIRE(v.clearance == Approx(5));
  REQUIRE(v.length == Approx(2 + 5 * M_PI / 2 + 2));
  ValidationResult closer = check(obs, up(5), path);
  REQUIRE_FALSE(closer.valid);
  REQUIRE(closer.violation->kind == Violation::Kind::obstacle);
  REQUIRE(closer.violation->curve);
  REQUIRE(closer.violation->segment == 0);  // the first straight piece, along the edge
  REQUIRE(closer.violation->message().rfind("piece 0 (segment) comes closer than r", 0) == 0);
  // the arc alone, its radius one step below r: shrunk by the factor 1 - 2^-50 (exact doubles)
  const double k = 1 - 0x1p-50;
  ValidationResult shrunk = check(obs, 5, arc_path({5 * k, 0}, {3 * k, 4 * k}, {0, 5 * k}));
  REQUIRE_FALSE(shrunk.valid);
  REQUIRE(shrunk.violation->arc);
  REQUIRE(std::stod(shrunk.violation->shortfall) > 0);
  REQUIRE(std::stod(shrunk.violation->shortfall) < 1e-13);
}

TEST_CASE("an arc's interior decides, not only its ends", "[curves]") {
  // the circle (10, -3) radius 5 reaches x = 5 at (5, -3), inside its span: exactly r = 5 from
  // the square's right edge x = 0, while its ends are 6 and more away
  const std::vector<Obstacle> obs{square_obstacle(-10, -10, 0, 0)};
  const CurvedPath path = arc_path({6, 0}, {6, -6}, {7, -7});
  REQUIRE(check(obs, 5, path).valid);
  ValidationResult v = check(obs, up(5), path);
  REQUIRE_FALSE(v.valid);
  REQUIRE(v.violation->arc);
  REQUIRE(v.violation->message().rfind("piece 0 (arc) comes closer than r to obstacle 0", 0) == 0);
  // around the corner, (24, 7) to (7, 24): the corner moved by d towards the arc's middle is
  // 25 - d sqrt(2) from it, the arc's ends only about 25 - 1.24 d
  const double d = 0x1p-20;
  const std::vector<Obstacle> moved{square_obstacle(-10, -10, d, d)};
  const CurvedPath corner = arc_path({24, 7}, {20, 15}, {7, 24});
  REQUIRE(check(moved, 25 - 1.3 * d, CurvedPath{{{24, 7}}, {{7, 24}}}).valid == false);  // the chord cuts in
  REQUIRE_FALSE(check(moved, 25 - 1.3 * d, corner).valid);
  REQUIRE(check(moved, 25 - 1.5 * d, corner).valid);
}

TEST_CASE("an arc sweeping into an edge's strip is invalid", "[curves]") {
  const std::vector<Obstacle> obs{square_obstacle(-10, -10, 0, 0)};
  // from (0, 5) clockwise past (5, 0) to (4, -3): 4 from the right edge
  ValidationResult v = check(obs, 5, arc_path({0, 5}, {5, 0}, {4, -3}));
  REQUIRE_FALSE(v.valid);
  REQUIRE(v.violation->arc);
  REQUIRE(v.violation->shortfall_exact == "9/1");
}

TEST_CASE("an arc crossing an obstacle's edge is invalid", "[curves]") {
  // the arc passes (3, 4) inside a thin bar; no end of either is near the other
  const std::vector<Obstacle> obs{square_obstacle(2.875, 3.5, 3.125, 20)};
  const CurvedPath path = arc_path({5, 0}, {4, 3}, {0, 5});
  ValidationResult v = check(obs, 0.125, path);
  REQUIRE_FALSE(v.valid);
  REQUIRE(v.violation->shortfall_exact == "1/64");  // the distance is 0
  REQUIRE(v.clearance == 0);
  // the same bar beside the arc, where the arc does not reach: valid
  REQUIRE(check({square_obstacle(2.875, 5.5, 3.125, 20)}, 0.125, path).valid);
  // an arc wholly inside a polygon touches no edge but is invalid
  REQUIRE_FALSE(check({square_obstacle(-10, -10, 10, 10)}, 0.125, path).valid);
}

TEST_CASE("circle obstacles: an arc at exactly R + r is valid", "[curves]") {
  const CurvedPath path = arc_path({5, 0}, {3, 4}, {0, 5});
  // inside the arc's circle: 5 - 3 = 2
  REQUIRE(check({circle_obstacle(0, 0, 3)}, 2, path).valid);
  REQUIRE_FALSE(check({circle_obstacle(0, 0, 3)}, up(2), path).valid);
  // outside, towards (4, 3) (inside the span, not a vertex): |(8, 6)| - 5 = 5 = 3 + 2
  ValidationResult out = check({circle_obstacle(8, 6, 3)}, 2, path);
  REQUIRE(out.valid);
  REQUIRE(out.clearance == Approx(2));
  REQUIRE_FALSE(check({circle_obstacle(8, 6, 3)}, up(2), path).valid);
}

TEST_CASE("curves and the bounds: an arc's extreme points count", "[curves]") {
  const std::vector<Obstacle> none;
  // from (4, 3) through (3, 4) to (-3, 4): the top (0, 5) is inside the span, not a vertex
  const CurvedPath path = arc_path({4, 3}, {3, 4}, {-3, 4});
  REQUIRE(check(none, 1, path, Box{-10, -10, 10, 6}).valid);
  ValidationResult v = check(none, 1, path, Box{-10, -10, 10, down(6)});
  REQUIRE_FALSE(v.valid);
  REQUIRE(v.violation->kind == Violation::Kind::out_of_bounds);
  REQUIRE(v.violation->message().rfind("piece 0 (arc) puts the disk outside the bounds", 0) == 0);
  // the arc's other extremes are outside its span: -x would be (-5, 0)
  REQUIRE(check(none, 1, path, Box{-4.5, 2, 6, 6}).valid);
  // a vertex of a later piece: its own index
  const CurvedPath two{{{4, 3}}, {{3, 4}, true}, {{-3, 4}}, {{-3, 0}}};
  ValidationResult w = check(none, 1, two, Box{-10, 0.5, 10, 6});
  REQUIRE(w.violation->segment == 1);
  REQUIRE_FALSE(w.violation->arc);
}

TEST_CASE("degenerate arcs and misplaced middles are faults of the input", "[curves]") {
  const std::vector<Obstacle> none;
  auto fault = [&](const CurvedPath& p) {
    ValidationResult v = check(none, 1, p);
    REQUIRE_FALSE(v.valid);
    REQUIRE(v.violation->kind == Violation::Kind::bad_arc);
    return v.violation->message();
  };
  REQUIRE(fault(arc_path({0, 0}, {1, 1}, {2, 2})) == "piece 0: the arc's three points are collinear");
  REQUIRE(fault({{{-1, 0}}, {{0, 0}}, {{0, 0}, true}, {{2, 2}}}) == "piece 1: the arc repeats a point");
  REQUIRE(fault(arc_path({0, 0}, {1, 1}, {0, 0})).rfind("piece 0: the arc ends where it starts", 0) == 0);
  REQUIRE(fault({{{0, 0}}, {{1, 1}, true}}) == "piece 0: the curve ends at an arc's middle point");
  REQUIRE(fault({{{0, 0}}, {{1, 1}, true}, {{2, 0}, true}, {{3, 3}}}) == "piece 0: two arc middles in a row");
  REQUIRE(check(none, 0, arc_path({5, 0}, {3, 4}, {0, 5})).violation->kind == Violation::Kind::bad_arc);
}

TEST_CASE("a curve without arcs gets validate_path's verdict", "[curves][properties]") {
  Random rnd(7);
  for (int trial = 0; trial < 200; ++trial) {
    const std::vector<Obstacle> obs = random_obstacles(rnd, 6, 0, 10, 0.3, 1.5);
    const double r = rnd.uniform(0, 0.6);
    std::vector<Point> line;
    CurvedPath curve;
    for (int k = 0, n = 2 + trial % 4; k < n; ++k) {
      line.push_back({rnd.uniform(-1, 11), rnd.uniform(-1, 11)});
      curve.push_back({line.back()});
    }
    const Box bounds{-1, -1, 11, 11};
    ValidationResult a = validate_path({&obs, r, bounds, line.front(), line.back()}, line);
    ValidationResult b = validate_curve({&obs, r, bounds, line.front(), line.back()}, curve);
    REQUIRE(a.valid == b.valid);
    REQUIRE(a.length == b.length);
    REQUIRE(a.has_clearance == b.has_clearance);
    REQUIRE(a.clearance == b.clearance);
    if (a.valid) continue;
    REQUIRE(a.violation->kind == b.violation->kind);
    REQUIRE(a.violation->shortfall_exact == b.violation->shortfall_exact);
    if (a.violation->kind == Violation::Kind::obstacle) {
      REQUIRE(a.violation->segment == b.violation->segment);
      REQUIRE(a.violation->obstacle == b.violation->obstacle);
    }
  }
}

TEST_CASE("random arcs: a sampled point too close means the arc is invalid", "[curves][properties]") {
  Random rnd(11);
  int invalid = 0, valid = 0, sampled = 0;
  for (int trial = 0; trial < 150; ++trial) {
    const std::vector<Obstacle> obs = random_obstacles(rnd, 5, 0, 10, 0.3, 1.5);
    const double r = rnd.uniform(0.05, 0.5);
    // three points on a random circle, in counter-clockwise or clockwise order
    const Point c{rnd.uniform(2, 8), rnd.uniform(2, 8)};
    const double R = rnd.uniform(0.5, 4), t0 = rnd.uniform(0, 6.3), span = rnd.uniform(0.2, 6) * (trial % 2 ? 1 : -1);
    auto at = [&](double t) { return Point{c.x + R * std::cos(t), c.y + R * std::sin(t)}; };
    const CurvedPath path = arc_path(at(t0), at(t0 + span / 2), at(t0 + span));
    const ValidationResult v = check(obs, r, path);
    v.valid ? ++valid : ++invalid;
    // the samples lie within rounding of the arc: judged with a slightly smaller radius, one
    // that is still too close proves the arc comes closer than r
    bool sample_too_close = false;
    for (int k = 0; k <= 400 && !sample_too_close; ++k)
      sample_too_close = obstacle_too_close(obs, r * (1 - 1e-9), at(t0 + span * k / 400)).has_value();
    if (sample_too_close) {
      REQUIRE_FALSE(v.valid);
      ++sampled;
    }
    // the other way, where it is certain: an arc point d < r - h closer than r has a sample
    // (h apart along the arc) within h / 2 of it, closer than r - h / 2
    if (v.valid) continue;
    const double d = std::sqrt(std::max(0.0, r * r - std::stod(v.violation->shortfall)));
    if (r - d > R * std::abs(span) / 400) REQUIRE(sample_too_close);
  }
  REQUIRE(valid > 10);
  REQUIRE(invalid > 10);
  REQUIRE(sampled > 10);
}

namespace {
// Distance from p to an obstacle's surface, in doubles (p outside it).
double surface_distance(const Obstacle& o, Point p) {
  if (o.kind == Obstacle::Kind::circle) return distance(p, o.circle.center) - o.circle.radius;
  double best = INFINITY;
  auto edge = [&](Point a, Point b) {
    const double ex = b.x - a.x, ey = b.y - a.y;
    const double t = std::clamp(((p.x - a.x) * ex + (p.y - a.y) * ey) / (ex * ex + ey * ey), 0.0, 1.0);
    best = std::min(best, distance(p, Point{a.x + t * ex, a.y + t * ey}));
  };
  for (const Polygon& polygon : o.polygons)
    for (std::size_t i = 0; i < polygon.outer.size(); ++i) edge(polygon.outer[i], polygon.outer[(i + 1) % polygon.outer.size()]);
  return best;
}
}  // namespace

TEST_CASE("random arcs: the clearance is the sampled one, within the sample spacing", "[curves][properties]") {
  Random rnd(5);
  int compared = 0;
  for (int trial = 0; trial < 150; ++trial) {
    const std::vector<Obstacle> obs = random_obstacles(rnd, 5, 0, 10, 0.3, 1.5);
    const Point c{rnd.uniform(2, 8), rnd.uniform(2, 8)};
    const double R = rnd.uniform(0.5, 4), t0 = rnd.uniform(0, 6.3), span = rnd.uniform(0.2, 6) * (trial % 2 ? 1 : -1);
    auto at = [&](double t) { return Point{c.x + R * std::cos(t), c.y + R * std::sin(t)}; };
    const ValidationResult v = check(obs, 0.01, arc_path(at(t0), at(t0 + span / 2), at(t0 + span)));
    if (!v.valid) continue;
    ++compared;
    constexpr int n = 2000;
    double sampled = INFINITY;
    for (int k = 0; k <= n; ++k)
      for (const Obstacle& o : obs) sampled = std::min(sampled, surface_distance(o, at(t0 + span * k / n)));
    // every sample is on the arc (to rounding); the arc's nearest point is within h / 2 of one
    const double h = R * std::abs(span) / n;
    REQUIRE(v.clearance <= sampled + 1e-9);
    REQUIRE(v.clearance >= sampled - h / 2 - 1e-9);
  }
  REQUIRE(compared > 30);
}

TEST_CASE("curves in WKT: COMPOUNDCURVE round trip, LINESTRING without arcs", "[curves][io]") {
  const CurvedPath curve{{{5, -2}},        {{5, 0}},       {{3, 4}, true}, {{0, 5}},  {{-0.1, 5.25}, true},
                         {{-1.0 / 3, 5}}, {{-2, 1e-300}}, {{-3, 7}}};
  const std::string text = format_curve(curve);
  REQUIRE(text.rfind("COMPOUNDCURVE((5 -2, 5 0), CIRCULARSTRING(5 0, 3 4, 0 5, -0.10000000000000001 5.25, "
                     "-0.33333333333333331 5), (-0.33333333333333331 5, -2 1e-300, -3 7))",
                     0) == 0);
  const CurvedPath back = parse_curve_file("c.wkt", text);
  REQUIRE(back.size() == curve.size());
  for (std::size_t i = 0; i < curve.size(); ++i) {
    REQUIRE(back[i].p == curve[i].p);
    REQUIRE(back[i].arc_middle == curve[i].arc_middle);
  }
  REQUIRE(format_curve({{{0, 0}}, {{1, 2}}}) == "LINESTRING(0 0, 1 2)\n");
  const CurvedPath bare = parse_curve_file("c.wkt", "CIRCULARSTRING(5 0, 3 4, 0 5)");
  REQUIRE(bare.size() == 3);
  REQUIRE(bare[1].arc_middle);
  REQUIRE(format_curve(bare) == "COMPOUNDCURVE(CIRCULARSTRING(5 0, 3 4, 0 5))\n");
  REQUIRE_FALSE(has_arc(parse_curve_file("c.wkt", "LINESTRING(0 0, 1 1)")));
  // z values are dropped with a warning, as for LINESTRING Z
  std::vector<std::string> warnings;
  REQUIRE(parse_curve_file("c.wkt", "COMPOUNDCURVE Z ((0 0 1, 5 0 1), CIRCULARSTRING Z (5 0 1, 3 4 1, 0 5 1))",
                           &warnings).size() == 4);
  REQUIRE(warnings.size() == 1);
}

TEST_CASE("malformed curves give one-line errors naming the file", "[curves][io]") {
  auto error = [](const std::string& text) {
    try {
      parse_curve_file("c.wkt", text);
    } catch (const InputError& e) {
      const std::string m = e.what();
      REQUIRE(m.find('\n') == std::string::npos);
      REQUIRE(m.rfind("c.wkt: ", 0) == 0);
      return m;
    }
    FAIL("no error for " << text);
    return std::string();
  };
  REQUIRE_THAT(error("CIRCULARSTRING(0 0, 1 1)"), Catch::Contains("odd number of points, at least 3 (found 2)"));
  REQUIRE_THAT(error("CIRCULARSTRING(0 0, 1 1, 2 0, 3 1)"), Catch::Contains("(found 4)"));
  REQUIRE_THAT(error("COMPOUNDCURVE((0 0, 5 0), CIRCULARSTRING(5 1, 3 4, 0 5))"),
               Catch::Contains("member 1 does not start where member 0 ends"));
  REQUIRE_THAT(error("COMPOUNDCURVE((0 0, 5 0), LINESTRING(5 0, 6 0))"),
               Catch::Contains("expected '(' or CIRCULARSTRING in a COMPOUNDCURVE, found LINESTRING"));
  REQUIRE_THAT(error("COMPOUNDCURVE((0 0))"), Catch::Contains("at least 2 points"));
  REQUIRE_THAT(error("COMPOUNDCURVE((0 0, 1 1), CIRCULARSTRING(1 1, 2 2, 3 3))"),
               Catch::Contains("c.wkt: piece 1: the arc's three points are collinear"));
  REQUIRE_THAT(error("COMPOUNDCURVE((0 0, 1 1)"), Catch::Contains("expected ')'"));
  REQUIRE_THAT(error("COMPOUNDCURVE EMPTY"), Catch::Contains("empty curve"));
  REQUIRE_THAT(error("POLYGON((0 0, 1 0, 1 1, 0 0))"), Catch::Contains("expected LINESTRING, CIRCULARSTRING or COMPOUNDCURVE"));
  REQUIRE_THAT(error("CIRCULARSTRING(0 0, 1 1, 2 0) x"), Catch::Contains("unexpected text"));
}

TEST_CASE("figures draw a curve's arcs as SVG arc commands", "[curves][io]") {
  WorldOptions options;
  options.robot_radius = 5;
  const World world({square_obstacle(-10, -10, 0, 0)}, options, {}, "corner");
  const CurvedPath curve{{{5, -2}}, {{5, 0}}, {{3, 4}, true}, {{0, 5}}, {{-2, 5}}};
  const std::vector<Point> polyline = curve_points(curve);
  Figure plain{&world, Point{5, -2}, Point{-2, 5}, nullptr, nullptr, "t", {}, {}};
  plain.style.palette = Palette::classic;
  plain.paths.push_back({"path", polyline, {}, {}, false});
  Figure curved = plain;
  auto draw = [&](const CurvedPath& c) {
    curved.paths[0].curve = c;
    return render_svg(curved);
  };
  const std::string with_curve = draw(curve), without = render_svg(plain);
  REQUIRE(without.find("<polyline") != std::string::npos);
  REQUIRE(with_curve.find("<polyline") == std::string::npos);
  // the quarter circle: small arc, counter-clockwise as seen (y up), so SVG's sweep flag 0
  const std::size_t d = with_curve.find("<path fill=\"none\" stroke=\"#d7191c\"");
  REQUIRE(d != std::string::npos);
  const std::string element = with_curve.substr(d, with_curve.find('\n', d) - d);
  INFO(element);
  REQUIRE(element.find(" L") != std::string::npos);
  REQUIRE(element.find(" 0 0 0 ") != std::string::npos);
  REQUIRE(element.find(" A") != std::string::npos);
  // the other way round: the same arc clockwise, flag 1
  const CurvedPath back{{{-2, 5}}, {{0, 5}}, {{3, 4}, true}, {{5, 0}}, {{5, -2}}};
  REQUIRE(draw(back).find(" 0 0 1 ") != std::string::npos);
  // more than half a circle: the large-arc flag (from (5, 0) the long way round to (4, -3))
  const CurvedPath large{{{5, 0}}, {{-5, 0}, true}, {{4, -3}}};
  REQUIRE(draw(large).find(" 0 1 0 ") != std::string::npos);
  if (std::system("command -v xmllint >/dev/null 2>&1") == 0) {
    const std::string file = temp_file("curve.svg", with_curve);
    REQUIRE(std::system(("xmllint --noout " + file).c_str()) == 0);
  }
}
