// Moving scenarios in and out (issue 24): obstacle objects with a "motion" and robot_speed in
// scenario JSON (and every bad motion named by file, obstacle and key), timed paths as WKT
// LINESTRING M (bit for bit), and the reports of timed plans and verdicts.
#include <catch2/catch.hpp>
#include <cmath>
#include <cstring>
#include <limits>
#include <nlohmann/json.hpp>
#include <random>
#include <string>

#include "psoplan/io.h"
#include "psoplan/io/world_io.h"

using namespace psoplan;

namespace {

// A scenario whose obstacles are `obstacles` (a JSON list's body), with the speed line `speed`.
std::string scenario(const std::string& obstacles, const std::string& speed = R"("robot_speed": 1,)") {
  return R"({"start": [0, 5], "goal": [10, 5], "robot_radius": 0.25, )" + speed + R"( "obstacles": [)" + obstacles + "]}";
}

const char* const kSquare = R"J("POLYGON((4 7, 5 7, 5 8, 4 8, 4 7))")J";
const char* const kMover = R"({"circle": [3, 9, 0.5], "motion": [[0, 0, 0], [8, 0, -8]]})";

// What parse_problem says of the text (named scene.json), or "" when it reads.
std::string fault_of(const std::string& text, const LoadOptions& options = {}) {
  try {
    parse_problem("scene.json", text, options);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

}  // namespace

TEST_CASE("A scenario's obstacles with a motion become the world's moving obstacles, the others stay static and keep their place names", "[motion_io]") {
  const std::string text = scenario(std::string(kSquare) + R"J(, {"wkt": "POLYGON((6 -1, 7 -1, 7 0, 6 0, 6 -1))"}, )J" + kMover +
                                    R"J(, {"wkt": "POLYGON((6 -1, 7 -1, 7 0, 6 0, 6 -1))", "motion": [[1, 0, 0], [11, 0.5, 10]]},
                                        {"circle": [8, 8, 0.5]})J");
  const Problem p = parse_problem("scene.json", text);
  const World& w = p.world;
  REQUIRE(w.obstacles().size() == 3);  // the square, the static {"wkt"} box and the static circle
  REQUIRE(w.obstacle_names() == std::vector<std::string>{"obstacles[0]", "obstacles[1]", "obstacles[4]"});
  REQUIRE(w.obstacles()[1].kind == Obstacle::Kind::polygons);
  REQUIRE(w.obstacles()[2].kind == Obstacle::Kind::circle);
  REQUIRE(w.has_motion());
  REQUIRE(w.moving_obstacles().size() == 2);
  const MovingObstacle& circle = w.moving_obstacles()[0];
  REQUIRE(circle.name == "obstacles[2]");
  REQUIRE(circle.shape.kind == Obstacle::Kind::circle);
  REQUIRE(circle.shape.circle.radius == 0.5);
  REQUIRE(circle.motion.size() == 2);
  REQUIRE(circle.motion[1].t == 8);
  REQUIRE(circle.motion[1].dy == -8);
  const MovingObstacle& box = w.moving_obstacles()[1];
  REQUIRE(box.name == "obstacles[3]");
  REQUIRE(box.shape.kind == Obstacle::Kind::polygons);
  REQUIRE(box.motion[0].t == 1);
  REQUIRE(box.motion[1].dx == 0.5);
  REQUIRE(w.options().robot_speed == 1);
  REQUIRE(w.describe_moving(1) == "moving obstacle 1 (obstacles[3])");
  REQUIRE(p.warnings.empty());  // robot_speed is a known field
}

TEST_CASE("robot_speed comes from the scenario or the overrides, and a static scenario may give one", "[motion_io]") {
  REQUIRE(parse_problem("scene.json", scenario(kSquare, R"("robot_speed": 2.5,)")).world.options().robot_speed == 2.5);
  REQUIRE_FALSE(parse_problem("scene.json", scenario(kSquare, R"("robot_speed": 2.5,)")).world.has_motion());
  REQUIRE_FALSE(parse_problem("scene.json", scenario(kSquare, "")).world.options().robot_speed);
  LoadOptions faster;
  faster.overrides.robot_speed = 4;
  REQUIRE(parse_problem("scene.json", scenario(kMover), faster).world.options().robot_speed == 4);
  REQUIRE(parse_problem("scene.json", scenario(kMover, ""), faster).world.options().robot_speed == 4);
  // the hint names how the caller's user gives the speed
  LoadOptions cli;
  cli.hints = MissingHints::given_as("--start", "--goal", "--radius", "--speed");
  REQUIRE(fault_of(scenario(kMover, ""), cli) ==
          "scene.json: robot_speed: missing (obstacles[0] moves: give the robot's top speed in the scenario or with --speed V)");
  faster.overrides.robot_speed = std::numeric_limits<double>::quiet_NaN();
  REQUIRE(fault_of(scenario(kMover), faster) == "scene.json: robot_speed: must be a finite number in [1e-100, 1e150], not nan (see docs/formats.md, Speeds and times)");
}

TEST_CASE("A prepared world is the static C-space: FileNeeds::world leaves the moving obstacles out and needs no speed", "[motion_io]") {
  LoadOptions world;
  world.needs = FileNeeds::world;
  const Problem p = parse_problem("scene.json", scenario(std::string(kSquare) + ", " + kMover, ""), world);
  REQUIRE_FALSE(p.world.has_motion());
  REQUIRE(p.world.obstacles().size() == 1);
  // the same static obstacles as the moving world's: one fingerprint, one C-space
  REQUIRE(p.world.fingerprint() == parse_problem("scene.json", scenario(std::string(kSquare) + ", " + kMover)).world.fingerprint());
}

TEST_CASE("Each bad motion, speed or obstacle object is one line naming the file, the obstacle and the entry", "[motion_io]") {
  const std::vector<std::pair<std::string, std::string>> cases{
      {scenario(R"({"circle": [3, 9, 0.5], "motion": [[0, 0, 0], [3, 1, 1], [1, 2, 2]]})"),
       "scene.json: obstacles[0].motion[2]: time 1 is not after 3 (times must increase strictly)"},
      {scenario(R"({"circle": [3, 9, 0.5], "motion": [[0, 0, 0], [0, 1, 1]]})"),
       "scene.json: obstacles[0].motion[1]: time 0 is not after 0 (times must increase strictly)"},
      {scenario(R"({"circle": [3, 9, 0.5], "motion": []})"), "scene.json: obstacles[0].motion: needs at least one [t, dx, dy]"},
      {scenario(R"({"circle": [3, 9, 0.5], "motion": {"t": 0}})"),
       "scene.json: obstacles[0].motion: expected a list of [t, dx, dy], found object"},
      {scenario(R"({"circle": [3, 9, 0.5], "motion": [[0, 0]]})"),
       "scene.json: obstacles[0].motion[0]: expected [t, dx, dy] (an array of 3 numbers)"},
      {scenario(R"({"circle": [3, 9, 0.5], "motion": [0, 0, 0]})"),
       "scene.json: obstacles[0].motion[0]: expected [t, dx, dy] (an array of 3 numbers)"},
      {scenario(R"({"circle": [3, 9, 0.5], "motion": [[0, 0, 0], [1, "1", 0]]})"),
       "scene.json: obstacles[0].motion[1][1]: expected a number, found string"},
      {scenario(R"({"circle": [3, 9, 0.5], "motion": [[0, 0, 0], [1, 1e200, 0]]})"),
       "scene.json: obstacles[0].motion[1][1]: number is larger in magnitude than 1e150"},
      {scenario(R"({"circle": [3, 9, 0.5], "motoin": [[0, 0, 0]]})"),
       "scene.json: obstacles[0]: unknown key \"motoin\" (did you mean \"motion\"?) (an obstacle object has \"wkt\" or "
       "\"circle\", \"motion\" if it moves, and optionally \"name\")"},
      {scenario(R"({"motion": [[0, 0, 0]]})"), "scene.json: obstacles[0]: expected a WKT string or {\"circle\": [x, y, R]}"},
      {scenario(R"J({"circle": [3, 9, 0.5], "wkt": "POLYGON((0 0, 1 0, 1 1, 0 0))"})J"),
       "scene.json: obstacles[0]: has both \"wkt\" and \"circle\" (give one)"},
      {scenario(R"({"wkt": 3, "motion": [[0, 0, 0]]})"), "scene.json: obstacles[0].wkt: expected a WKT string, found number"},
      {scenario(R"J({"wkt": "POLYGON((0 0, 1 0, 1 1))", "motion": [[0, 0, 0]]})J"),
       "scene.json: obstacles[0].wkt: ring is not closed (first point differs from last) (at character 9)"},
      {scenario(R"({"circle": [3, 9, 0], "motion": [[0, 0, 0]]})"), "scene.json: obstacles[0].circle: radius must be > 0"},
      {scenario(std::string(kSquare) + ", " + kMover, ""),
       "scene.json: robot_speed: missing (obstacles[1] moves: give the robot's top speed in the scenario or in "
       "LoadOptions::overrides.robot_speed)"},
      {scenario(kMover, R"("robot_speed": 0,)"), "scene.json: robot_speed: must be a finite number in [1e-100, 1e150], not 0 (see docs/formats.md, Speeds and times)"},
      {scenario(kMover, R"("robot_speed": -1,)"), "scene.json: robot_speed: must be a finite number in [1e-100, 1e150], not -1 (see docs/formats.md, Speeds and times)"},
      {scenario(kMover, R"("robot_speed": 1e-308,)"), "scene.json: robot_speed: must be a finite number in [1e-100, 1e150], not 1e-308 (see docs/formats.md, Speeds and times)"},
      {scenario(kMover, R"("robot_speed": 5e-324,)"), "scene.json: robot_speed: must be a finite number in [1e-100, 1e150], not 5e-324 (see docs/formats.md, Speeds and times)"},
      {scenario(kMover, R"("robot_speed": "fast",)"), "scene.json: robot_speed: expected a number, found string"},
      {R"({"start": [0, 5], "goal": [10, 5], "robot_radius": 0, "robot_speed": 1, "obstacles": [)" + std::string(kMover) + "]}",
       "scene.json: robot_radius: must be > 0 in a scenario with moving obstacles (obstacles[0] moves)"},
  };
  for (const auto& [text, message] : cases) {
    INFO(text);
    REQUIRE(fault_of(text) == message);
  }
  // a figure needs no radius, but a moving world does
  LoadOptions figure;
  figure.needs = FileNeeds::nothing;
  REQUIRE(fault_of(R"({"robot_speed": 1, "obstacles": [)" + std::string(kMover) + "]}", figure) ==
          "scene.json: robot_radius: missing (obstacles[0] moves: give it in the scenario or in LoadOptions::overrides.robot_radius)");
}

TEST_CASE("A timed path reads back from LINESTRING M bit for bit", "[motion_io]") {
  std::mt19937_64 random(24);
  std::uniform_real_distribution<double> coordinate(-1e6, 1e6);
  for (int round = 0; round < 200; ++round) {
    TimedPath path;
    double t = 0;
    for (int i = 0; i < 2 + round % 7; ++i) {
      path.push_back({coordinate(random), coordinate(random), t});
      t += std::ldexp(coordinate(random) + 1e6, -static_cast<int>(round % 40));  // every scale, never < 0
    }
    path[1].x = std::nextafter(path[1].x, 1e300);  // (not a round decimal)
    const std::string wkt = format_timed_linestring(path);
    REQUIRE(wkt.rfind("LINESTRING M (", 0) == 0);
    REQUIRE(is_timed_path_text(wkt));
    const TimedPath back = parse_timed_linestring(wkt);
    REQUIRE(back.size() == path.size());
    for (std::size_t i = 0; i < path.size(); ++i) {
      INFO(wkt << " point " << i);
      REQUIRE(same_bits(back[i].x, path[i].x));
      REQUIRE(same_bits(back[i].y, path[i].y));
      REQUIRE(same_bits(back[i].t, path[i].t));
    }
  }
  REQUIRE(format_timed_linestring({{0, 5, 0}, {0, 5, 2.5}, {10, 5, 12.5}}) == "LINESTRING M (0 5 0, 0 5 2.5, 10 5 12.5)\n");
}

TEST_CASE("The timed path reader takes LINESTRING M and LINESTRINGM and names what else it finds", "[motion_io]") {
  const TimedPath glued = parse_timed_linestring("linestringm(0 0 0, 1 0 1.5)");
  REQUIRE(glued.size() == 2);
  REQUIRE(glued[1].t == 1.5);
  REQUIRE(is_timed_path_text("  LINESTRINGM(0 0 0, 1 0 1)"));
  REQUIRE_FALSE(is_timed_path_text("LINESTRING(0 0, 1 0)"));
  REQUIRE_FALSE(is_timed_path_text("LINESTRING Z (0 0 0, 1 0 1)"));
  REQUIRE_FALSE(is_timed_path_text("LINESTRING(0 0 0, 1 0 1)"));  // untagged: a third value is z
  REQUIRE_FALSE(is_timed_path_text("not wkt"));
  const std::vector<std::pair<std::string, std::string>> bad{
      {"LINESTRING(0 0, 1 0)", "expected LINESTRING M (x y t, ...), found LINESTRING (at character 1)"},
      {"LINESTRING Z (0 0 0, 1 0 1)", "expected LINESTRING M (x y t, ...), found LINESTRING Z (at character 1)"},
      {"LINESTRING M (0 0 0)", "a path needs at least 2 points (at character 1)"},
      {"LINESTRING M (0 0 0, 1 0 nan)", "time 'nan' is not a finite number (at character 26)"},
      {"LINESTRING M (0 0 0, 1 0 1e301)", "time 1e301 is larger in magnitude than 1e300 (at character 31)"},
      {"LINESTRING M (0 0 0, 1 0)", "point has 2 values, expected 3 (x y m) for LINESTRING M (at character 22)"},
      {"LINESTRING M (0 0 0, 1 0 1, 2 2 2 2)", "point has 4 values, expected 3 (x y m) for LINESTRING M (at character 29)"},
      {"LINESTRING M EMPTY", "empty linestring (at character 19)"},
  };
  for (const auto& [text, message] : bad) {
    INFO(text);
    REQUIRE_THROWS_WITH(parse_timed_linestring(text), message);
  }
  REQUIRE_THROWS_WITH(parse_timed_path_file("p.wkt", "LINESTRING(0 0, 1 0)"),
                      "p.wkt: expected LINESTRING M (x y t, ...), found LINESTRING (at character 1)");
  REQUIRE_THROWS_WITH(parse_timed_path_file("p.wkt", " \n"), "p.wkt: file is empty");
}

TEST_CASE("A moving world's plan report gives timed waypoints, arrival_time and static_lower_bound, a static one has none of them", "[motion_io]") {
  const Problem moving = parse_problem("scene.json", scenario(std::string(kSquare) + ", " + kMover));
  Solution sol;
  sol.status = SolveStatus::ok;
  sol.planner = "hand";
  sol.timed_path = {{0, 5, 0}, {0, 5, 2.5}, {10, 5, 12.5}};
  sol.path = timed_points(sol.timed_path);
  sol.arrival_time = 12.5;
  sol.static_lower_bound = 10;
  sol.validation = validate(moving.world, moving.query(), sol.timed_path);
  REQUIRE(sol.validation->valid);
  const nlohmann::json j = nlohmann::json::parse(plan_report_json({&sol, &moving.world, "scene", moving.query()}));
  REQUIRE(j["waypoints"] == nlohmann::json::parse("[[0, 5, 0], [0, 5, 2.5], [10, 5, 12.5]]"));
  REQUIRE(j["arrival_time"] == 12.5);
  REQUIRE(j["static_lower_bound"] == 10);
  REQUIRE(j["robot_speed"] == 1);
  REQUIRE(j["valid"] == true);
  REQUIRE(j["length"] == 10);
  REQUIRE(solution_path_wkt(sol, moving.world) == "LINESTRING M (0 5 0, 0 5 2.5, 10 5 12.5)\n");
  // no path: no waypoints, no arrival, the bound still
  Solution none = sol;
  none.status = SolveStatus::no_path;
  none.reason = "none";
  const nlohmann::json n = nlohmann::json::parse(plan_report_json({&none, &moving.world, "scene", moving.query()}));
  REQUIRE(n["waypoints"].empty());
  REQUIRE(n["arrival_time"].is_null());
  REQUIRE(n["static_lower_bound"] == 10);
  // a static world's report: pairs, and no timed fields
  const Problem still = parse_problem("scene.json", scenario(kSquare, ""));
  Solution flat;
  flat.status = SolveStatus::ok;
  flat.path = {{0, 5}, {10, 5}};
  flat.validation = validate(still.world, still.query(), flat.path);
  const nlohmann::json s = nlohmann::json::parse(plan_report_json({&flat, &still.world, "scene", still.query()}));
  REQUIRE(s["waypoints"] == nlohmann::json::parse("[[0, 5], [10, 5]]"));
  for (const char* key : {"arrival_time", "static_lower_bound", "robot_speed"}) REQUIRE_FALSE(s.contains(key));
  REQUIRE(solution_path_wkt(flat, still.world) == "LINESTRING(0 5, 10 5)\n");
}

TEST_CASE("A verdict on a timed path reports timed and arrival_time, one on an untimed path neither", "[motion_io]") {
  const Problem moving = parse_problem("scene.json", scenario(kMover));
  const ValidationResult hit = validate(moving.world, moving.query(), TimedPath{{0, 5, 0}, {10, 5, 10}});
  REQUIRE_FALSE(hit.valid);
  const nlohmann::json j = nlohmann::json::parse(validation_report_json("scene", moving.world, "hit.wkt", hit));
  REQUIRE(j["timed"] == true);
  REQUIRE(j["arrival_time"] == 10);
  REQUIRE(j["violation"]["kind"] == "moving_obstacle");
  REQUIRE(j["violation"]["obstacle_name"] == "obstacles[0]");
  const Problem still = parse_problem("scene.json", scenario(kSquare, ""));
  const ValidationResult flat = validate(still.world, still.query(), std::vector<Point>{{0, 5}, {10, 5}});
  const nlohmann::json s = nlohmann::json::parse(validation_report_json("scene", still.world, "p.wkt", flat));
  REQUIRE_FALSE(s.contains("timed"));
  REQUIRE_FALSE(s.contains("arrival_time"));
}
