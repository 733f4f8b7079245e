// Judge a path made by another planner (OMPL, a navigation mesh, a hand-drawn route) exactly
// against the true disk: distance >= r from every obstacle, in rational arithmetic.
//   validate_path SCENARIO PATH.wkt
#include <psoplan/psoplan.h>

#include <iostream>

int main(int argc, char** argv) {
  if (argc != 3) {
    std::cerr << "usage: validate_path SCENARIO PATH.wkt\n";
    return 2;
  }
  try {
    psoplan::Scenario scenario = psoplan::load_scenario(argv[1]);
    psoplan::complete_scenario(scenario, {});
    const psoplan::World world = psoplan::make_world(scenario);
    const std::vector<psoplan::Point> path = psoplan::read_path_file(argv[2]);
    const psoplan::ValidationResult verdict = psoplan::validate(world, psoplan::make_query(scenario), path);
    if (verdict.valid) {
      std::cout << "valid, length " << verdict.length << ", clearance " << verdict.clearance << "\n";
      return 0;
    }
    const psoplan::Violation& v = *verdict.violation;
    std::cout << "invalid: " << v.message(world.describe_obstacle(v.obstacle)) << "\n";
    return 1;
  } catch (const psoplan::InputError& e) {
    std::cerr << "validate_path: " << e.what() << "\n";
    return 2;
  }
}
