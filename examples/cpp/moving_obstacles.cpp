// A world with a moving obstacle: plan a timed path with sipp, and judge another path exactly.
//   moving_obstacles
#include <iostream>
#include <psoplan/psoplan.h>

int main() {
  psoplan::WorldOptions options;
  options.robot_radius = 0.5;
  options.robot_speed = 1;
  // a disk of radius 1 crossing the straight route upwards at speed 1
  std::vector<psoplan::MovingObstacle> moving{
      {psoplan::make_circle({5, -6}, 1), {{0, 0, 0}, {12, 0, 12}}, "cart"}};
  const psoplan::World world({}, options, {}, "in memory", moving);
  psoplan::SolveOptions solve_options;
  solve_options.planner = "sipp";  // or "pso"; visibility and paper are refused here
  const psoplan::Solution s = psoplan::solve(world, {{0, 0}, {10, 0}}, solve_options);
  if (!s.ok()) {
    std::cerr << psoplan::to_string(s.status) << ": " << s.reason << "\n";
    return 1;
  }
  for (const psoplan::TimedPoint& p : s.timed_path) std::cout << p.x << " " << p.y << " " << p.t << "\n";
  std::cout << "arrives at " << *s.arrival_time << " (no plan before " << *s.static_lower_bound << ")\n";
  // another planner's timed path, judged exactly: too early through the cart's course
  const psoplan::TimedPath straight{{0, 0, 0}, {10, 0, 10}};
  const psoplan::ValidationResult v = psoplan::validate(world, {{0, 0}, {10, 0}}, straight);
  std::cout << psoplan::violation_message(world, *v.violation) << "\n";
}
