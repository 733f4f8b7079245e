// Plan a scenario file and print its JSON report: what `psoplan plan SCENARIO --json -` does,
// in a few lines of library calls.
//   plan_scenario SCENARIO [SEED] [PATH.wkt]
#include <psoplan/psoplan.h>

#include <cstdlib>
#include <iostream>

int main(int argc, char** argv) {
  if (argc < 2) {
    std::cerr << "usage: plan_scenario SCENARIO [SEED] [PATH.wkt]\n";
    return 2;
  }
  try {
    // the world and the query: start, goal and radius present, the endpoints free (checked here)
    const psoplan::Problem problem = psoplan::load_problem(argv[1]);
    const psoplan::World& world = problem.world;
    psoplan::SolveOptions options;  // pso with its defaults
    if (argc > 2) options.seed = std::strtoull(argv[2], nullptr, 10);
    psoplan::PlanTrace trace;  // the report's "convergence" series is recorded only into a trace
    options.trace = &trace;
    const psoplan::Query query = problem.query();
    const psoplan::Solution solution = psoplan::solve(world, query, options);
    psoplan::PlanReport report{&solution, &world, problem.name, query};
    report.trace = &trace;
    std::cout << psoplan::plan_report_json(report);
    if (argc > 3 && solution.ok())
      psoplan::write_files_atomically({{argv[3], psoplan::format_linestring(solution.path)}});
    return solution.ok() ? 0 : 1;
  } catch (const psoplan::InputError& e) {  // bad files are exceptions; planning outcomes are statuses
    std::cerr << "plan_scenario: " << e.what() << "\n";
    return 2;
  }
}
