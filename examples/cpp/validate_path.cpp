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
    const psoplan::Problem problem = psoplan::load_problem(argv[1]);
    const psoplan::World& world = problem.world;
    const std::vector<psoplan::Point> path = psoplan::read_path_file(argv[2]);
    const psoplan::ValidationResult verdict = psoplan::validate(world, problem.query(), path);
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
