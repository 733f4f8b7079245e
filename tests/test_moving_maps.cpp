// Moving scenes on shared maps (issue 32, items 15 and 16): a scenario names its map file(s)
// beside its movers, obstacles carry a "name" that messages use, and a batch takes a scenario
// as a CSV row's map or a movers file for every row, each world built once.
#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "psoplan/batch/batch.h"
#include "psoplan/io/world_io.h"
#include "psoplan/planner/solve.h"
#include "temp_files.h"

using namespace psoplan;
using psoplan::test::temp_file;
namespace fs = std::filesystem;
using nlohmann::json;

namespace {

// A folder of its own per test (the cases run in parallel processes).
std::string fresh_dir(const std::string& name) {
  const std::string dir = std::string(PSOPLAN_TEST_TMP) + "/" + name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

void write(const std::string& path, const std::string& text) { std::ofstream(path) << text; }

// A wall file and a cart crossing the line y = 5 at x = 5 at t = 5 (radius 0.5).
const char* const kWalls = "POLYGON((4 7, 5 7, 5 8, 4 8, 4 7))\nPOLYGON((4 1, 5 1, 5 2, 4 2, 4 1))\n";
const char* const kCart = R"({"circle": [5, 5, 0.5], "motion": [[0, 0, -5], [10, 0, 5]], "name": "cart"})";

std::string fault_of(const std::string& path) {
  try {
    load_problem(path);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

std::vector<json> lines_of(const std::string& file) {
  std::vector<json> lines;
  std::ifstream in(file);
  for (std::string text; std::getline(in, text);) lines.push_back(json::parse(text));
  return lines;
}

}  // namespace

TEST_CASE("A scenario names its map files beside WKT and movers, relative to its folder", "[moving_maps]") {
  const std::string dir = fresh_dir("moving_maps_named");
  fs::create_directories(dir + "/maps");
  write(dir + "/maps/walls.wkt", kWalls);
  const std::string scene = dir + "/scene.json";
  write(scene, std::string(R"J({"start": [0, 5], "goal": [10, 5], "robot_radius": 0.25, "robot_speed": 1,
    "obstacles": ["maps/walls.wkt", "POLYGON((8 8, 9 8, 9 9, 8 8))", )J") + kCart + "]}");
  const Problem p = load_problem(scene);
  REQUIRE(p.world.obstacles().size() == 3);
  REQUIRE(p.world.obstacle_names() ==
          std::vector<std::string>{fs::path(dir + "/maps/walls.wkt").lexically_normal().string() + ":1",
                                   fs::path(dir + "/maps/walls.wkt").lexically_normal().string() + ":2", "obstacles[1]"});
  REQUIRE(p.world.moving_obstacles().size() == 1);
  REQUIRE(p.world.describe_moving(0) == "moving obstacle 0 (cart)");
  REQUIRE(p.map_files == std::vector<std::string>{fs::path(dir + "/maps/walls.wkt").lexically_normal().string()});
  REQUIRE(p.obstacles_file.empty());  // not one file's world: the scenario's own
  // a file name that looks like a WKT keyword is still a file ("polygon.wkt" is no POLYGON)
  write(dir + "/polygon.wkt", "POLYGON((20 20, 21 20, 21 21, 20 20))\n");
  write(dir + "/s2.json", R"({"robot_radius": 0.1, "start": [0, 0], "goal": [1, 1], "obstacles": ["polygon.wkt"]})");
  REQUIRE(load_problem(dir + "/s2.json").world.obstacles().size() == 1);
  // a WKT keyword as a word is WKT, said as such, whatever the geometry ("TIN.wkt" is a file)
  write(dir + "/s3.json", R"({"robot_radius": 0.1, "obstacles": ["LINESTRING EMPTY"]})");
  REQUIRE_THAT(fault_of(dir + "/s3.json"), Catch::StartsWith(dir + "/s3.json: obstacles[0]: expected POLYGON or MULTIPOLYGON"));
  write(dir + "/s4.json", R"({"robot_radius": 0.1, "obstacles": ["TIN.wkt"]})");
  REQUIRE_THAT(fault_of(dir + "/s4.json"), Catch::StartsWith(dir + "/s4.json: obstacles[0]: " + dir + "/TIN.wkt: cannot read file"));
}

TEST_CASE("A bad map file in a scenario's list is one line per fault naming the scenario, the entry and the file", "[moving_maps]") {
  const std::string dir = fresh_dir("moving_maps_bad");
  write(dir + "/broken.wkt", "POLYGON((0 0, 1 0, 0 0))\n");
  write(dir + "/a.json", R"J({"robot_radius": 0.1, "obstacles": ["POLYGON((8 8, 9 8, 9 9, 8 8))", "broken.wkt"]})J");
  REQUIRE(fault_of(dir + "/a.json") == dir + "/a.json: obstacles[1]: " + dir +
                                           "/broken.wkt:1: obstacle 0: outer ring has fewer than 3 distinct vertices");
  write(dir + "/b.json", R"({"robot_radius": 0.1, "obstacles": ["missing.wkt"]})");
  REQUIRE_THAT(fault_of(dir + "/b.json"), Catch::StartsWith(dir + "/b.json: obstacles[0]: " + dir + "/missing.wkt: "));
  write(dir + "/c.json", R"({"robot_radius": 0.1, "obstacles": ["a.json"]})");  // a scenario is no map
  REQUIRE_THAT(fault_of(dir + "/c.json"), Catch::StartsWith(dir + "/c.json: obstacles[0]: " + dir + "/a.json: not an obstacle file"));
}

TEST_CASE("An obstacle's name is read from JSON and used in messages and a bad one is named", "[moving_maps]") {
  const std::string dir = fresh_dir("moving_maps_names");
  write(dir + "/s.json", std::string(R"J({"start": [0, 5], "goal": [10, 5], "robot_radius": 0.25, "robot_speed": 1,
    "obstacles": [{"wkt": "POLYGON((4 7, 5 7, 5 8, 4 8, 4 7))", "name": "shelf"}, )J") + kCart + "]}");
  const Problem p = load_problem(dir + "/s.json");
  REQUIRE(p.world.describe_obstacle(0) == "obstacle 0 (shelf)");
  const ValidationResult v = validate(p.world, p.query(), TimedPath{{0, 5, 0}, {10, 5, 10}});
  REQUIRE_FALSE(v.valid);
  REQUIRE_THAT(violation_message(p.world, *v.violation), Catch::Contains("moving obstacle 0 (cart)"));
  for (const auto& [name, fault] : std::vector<std::pair<std::string, std::string>>{
           {"3", "expected a non-empty string, found number"}, {"\"\"", "expected a non-empty string, found \"\""}}) {
    write(dir + "/bad.json", R"({"robot_radius": 0.25, "robot_speed": 1, "obstacles": [{"circle": [5, 5, 0.5], "name": )" +
                                 name + R"(, "motion": [[0, 0, 0]]}]})");
    REQUIRE(fault_of(dir + "/bad.json") == dir + "/bad.json: obstacles[0].name: " + fault);
  }
}

TEST_CASE("A queries CSV's map may be a moving scenario and --movers joins every row's world, built once", "[moving_maps]") {
  const std::string dir = fresh_dir("moving_maps_batch");
  write(dir + "/walls.wkt", kWalls);
  write(dir + "/scene.json", std::string(R"({"robot_speed": 1, "obstacles": ["walls.wkt", )") + kCart + "]}");
  write(dir + "/movers.json", std::string(R"({"robot_speed": 1, "obstacles": [)") + kCart + "]}");
  write(dir + "/rows.csv", "obstacles,start_x,start_y,goal_x,goal_y,radius\nscene.json,0,5,10,5,0.25\nscene.json,0,4.5,10,4.5,0.25\n");
  write(dir + "/plain.csv", "start_x,start_y,goal_x,goal_y,radius\n0,5,10,5,0.25\n0,4.5,10,4.5,0.25\n");
  BatchOptions o;
  o.jobs = 1;
  o.solve.planner = "sipp";
  o.inputs = {dir + "/rows.csv"};
  o.out_dir = dir + "/out_scene";
  const BatchSummary scene = run_batch(o);
  o.inputs = {dir + "/plain.csv"};
  o.obstacles_file = dir + "/walls.wkt";
  o.movers_file = dir + "/movers.json";
  o.out_dir = dir + "/out_movers";
  const BatchSummary movers = run_batch(o);
  for (const BatchSummary& s : {scene, movers}) {
    REQUIRE(s.ok == 2);
    const std::vector<json> lines = lines_of(s.results_file);
    REQUIRE(lines.size() == 2);
    for (const json& line : lines) {
      REQUIRE(line["arrival_time"].get<double>() > 10);  // the cart is in the way: the robot waits
      REQUIRE(line["cspace_ms"] == lines[0]["cspace_ms"]);  // one world for both rows
    }
  }
}

// 0.4: WorldOptions::robot_speed is optional; 0.3 read a 0 in the options as "none" and took the
// map's speed, where 0 is now a speed out of range like -1.
TEST_CASE("A WorldCache takes the map's speed when the options give none, and refuses a speed of 0", "[moving_maps]") {
  const std::string dir = fresh_dir("moving_maps_speed");
  write(dir + "/walls.wkt", kWalls);
  write(dir + "/scene.json", std::string(R"({"robot_speed": 1.5, "obstacles": ["walls.wkt", )") + kCart + "]}");
  WorldCache cache(4, "--speed");
  WorldOptions o;
  o.robot_radius = 0.25;
  REQUIRE(cache.get(dir + "/scene.json", o)->options().robot_speed == 1.5);
  REQUIRE_FALSE(cache.get(dir + "/walls.wkt", o)->options().robot_speed);  // a static map: none
  o.robot_speed = 2;
  REQUIRE(cache.get(dir + "/scene.json", o)->options().robot_speed == 2);  // the options' in place of the map's
  o.robot_speed = 0;
  REQUIRE_THROWS_WITH(cache.get(dir + "/scene.json", o), "--speed 0: must be a finite number > 0 (at most 1e150)");
  o.robot_speed = -1;
  REQUIRE_THROWS_WITH(cache.get(dir + "/scene.json", o), "--speed -1: must be a finite number > 0 (at most 1e150)");
}

TEST_CASE("A movers file holds moving obstacles only, and needs CSV rows to join", "[moving_maps]") {
  const std::string dir = fresh_dir("moving_maps_movers_bad");
  auto fault = [&](const std::string& text) {
    write(dir + "/m.json", text);
    try {
      read_movers_file(dir + "/m.json");
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  const std::string m = dir + "/m.json: ";
  REQUIRE(fault(R"J({"obstacles": ["POLYGON((0 0, 1 0, 1 1, 0 0))"]})J") ==
          m + "obstacles[0]: does not move (a movers file holds moving obstacles; static ones belong to the map)");
  REQUIRE(fault(R"({"obstacles": []})") == m + "obstacles: no moving obstacle");
  REQUIRE(fault(std::string(R"({"start": [0, 0], "obstacles": [)") + kCart + "]}") ==
          m + "start: not read from a movers file (the queries give it)");
  REQUIRE(fault(std::string(R"({"robot_speed": -1, "obstacles": [)") + kCart + "]}") ==
          m + "robot_speed: must be a finite number > 0 (at most 1e150)");
  const MoversFile ok = read_movers_file((write(dir + "/n.json", R"({"obstacles": [{"circle": [1, 1, 1], "motion": [[0, 0, 0]]}]})"),
                                          dir + "/n.json"));
  REQUIRE(ok.moving.at(0).name == "n.json:obstacles[0]");  // told from a map's own obstacles[0]
  REQUIRE_FALSE(ok.robot_speed);
  write(dir + "/s.json", R"({"start": [0, 0], "goal": [1, 1], "robot_radius": 0.1, "obstacles": []})");
  write(dir + "/w.wkt", kWalls);
  write(dir + "/q.csv", "obstacles,start_x,start_y,goal_x,goal_y,radius\nw.wkt,0,5,10,5,0.25\n");
  BatchOptions o;
  o.inputs = {dir + "/q.csv", dir + "/s.json"};
  o.movers_file = dir + "/n.json";
  o.out_dir = dir + "/out";
  REQUIRE_THROWS_WITH(run_batch(o), "movers_file " + dir + "/n.json: adds moving obstacles to queries CSV rows, and " +
                                        dir + "/s.json is not one (list movers in the scenario's obstacles)");
  REQUIRE_FALSE(fs::exists(dir + "/out"));
}
