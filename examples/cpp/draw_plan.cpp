// Plan a scenario and draw it: the world, its obstacles and the path, as an SVG figure, from
// the one umbrella header (what `psoplan plan SCENARIO --svg FIGURE` draws, less its labels).
//   draw_plan SCENARIO FIGURE.svg
#include <psoplan/psoplan.h>

#include <iostream>

int main(int argc, char** argv) {
  if (argc != 3) {
    std::cerr << "usage: draw_plan SCENARIO FIGURE.svg\n";
    return 2;
  }
  try {
    const psoplan::Problem problem = psoplan::load_problem(argv[1]);  // the world and its query
    const psoplan::Query query = problem.query();
    const psoplan::Solution solution = psoplan::solve(problem.world, query);
    if (!solution.ok()) return 1;
    psoplan::Figure figure;
    figure.world = &problem.world;
    figure.start = query.start;
    figure.goal = query.goal;
    figure.title = problem.name + " (psoplan " PSOPLAN_VERSION ")";
    figure.paths.push_back({"path", solution.path, {}, {}, false});
    psoplan::write_files_atomically({{argv[2], psoplan::render_svg(figure)}});
    return 0;
  } catch (const psoplan::InputError& e) {
    std::cerr << "draw_plan: " << e.what() << "\n";
    return 2;
  }
}
