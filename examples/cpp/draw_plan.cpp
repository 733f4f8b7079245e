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
    psoplan::Scenario scenario = psoplan::load_scenario(argv[1]);
    psoplan::complete_scenario(scenario, {});
    const psoplan::World world = psoplan::make_world(scenario);
    const psoplan::Solution solution = psoplan::solve(world, psoplan::make_query(scenario));
    if (!solution.ok()) return 1;
    psoplan::Figure figure;
    figure.scenario = &scenario;
    figure.title = scenario.name + " (psoplan " PSOPLAN_VERSION ")";
    figure.paths.push_back({"path", solution.path, {}, {}, false});
    psoplan::write_files_atomically({{argv[2], psoplan::render_svg(figure)}});
    return 0;
  } catch (const psoplan::InputError& e) {
    std::cerr << "draw_plan: " << e.what() << "\n";
    return 2;
  }
}
