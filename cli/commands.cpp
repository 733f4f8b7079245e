#include "commands.h"

#include "psoplan/io/prepared_world.h"

#include <cmath>
#include <limits>
#include <cstdio>
#include <memory>
#include <iostream>
#include <vector>

#include "psoplan/geometry.h"
#include "psoplan/io.h"
#include "psoplan/io/world_io.h"
#include "psoplan/planner/grid_lines.h"

namespace psoplan::cli {
namespace {

Scenario read(const CommonOptions& o) {
  Scenario s = load_scenario(o.scenario);
  for (const std::string& w : s.warnings) std::cerr << "psoplan: warning: " << w << "\n";
  return s;
}

Scenario load(const CommonOptions& o) {
  Scenario s = read(o);
  complete_scenario(s, o.overrides);
  return s;
}


// Every requested file's content is computed first, then each is written whole.
struct Outputs {
  std::vector<std::pair<std::string, std::string>> files;
  void add(const std::string& path, std::string content) {
    if (!path.empty()) files.emplace_back(path, std::move(content));
  }
  void write() const { write_files_atomically(files); }
  bool uses_stdout() const {
    for (const auto& f : files)
      if (f.first == "-") return true;
    return false;
  }
};

// The obstacles' bounding box (for grid lines drawn without a radius, so without a C-space).
std::optional<Box> obstacles_extent(const std::vector<Obstacle>& obstacles) {
  if (obstacles.empty()) return std::nullopt;
  const double inf = std::numeric_limits<double>::infinity();
  Box b{inf, inf, -inf, -inf};
  for (const Obstacle& o : obstacles) extend(b, o);
  return b;
}

std::string fixed(double v, int digits = 6) {
  char b[64];
  std::snprintf(b, sizeof b, "%.*f", digits, v);
  return b;
}

}  // namespace

int exit_code(SolveStatus status) {
  switch (status) {
    case SolveStatus::ok: return kOk;
    case SolveStatus::no_path: return kNoPath;
    case SolveStatus::bad_input: return kBadInput;
    case SolveStatus::timeout: return kTimeout;
    case SolveStatus::internal_error: return kInternal;
  }
  return kInternal;
}

int run_plan(const PlanOptions& o) {
  if (!o.convergence_svg.empty() && o.solve.planner == "visibility")
    throw InputError("--convergence-svg: the visibility planner runs no swarm to plot (use --planner pso or paper)");
  Scenario s = load(o.common);
  check_output_paths({{"--svg", o.svg}, {"--wkt", o.wkt}, {"--json", o.json}, {"--cspace-wkt", o.cspace_wkt},
                      {"--kgon-cspace-wkt", o.kgon_cspace_wkt}, {"--convergence-svg", o.convergence_svg}},
                     {o.common.scenario, s.obstacles_file});
  World world = make_world(s, o.common.disk_sides, o.common.cspace);
  if (!o.world_file.empty()) load_prepared_world(world, o.world_file);
  const Solution sol = solve(world, make_query(s), o.solve);
  if (sol.status == SolveStatus::bad_input) throw InputError(s.source + ": " + sol.message);
  const ConfigurationSpace& cs = world.cspace();
  // a path is written when it runs from start to goal and is exactly valid (ok, or a timeout's)
  const bool valid = sol.validation && sol.validation->valid;

  Outputs out;
  const bool curved = !sol.curve.empty();
  if (o.solve.curves && !curved && !o.wkt.empty() && valid)
    std::cerr << "psoplan: warning: --curves: " << sol.curve_note << "; " << o.wkt << " holds the polyline\n";
  if (valid) out.add(o.wkt, curved ? format_curve(sol.curve) : format_linestring(sol.path));
  if (!o.convergence_svg.empty())
    out.add(o.convergence_svg, render_convergence_svg(sol.convergence, s.name + " \xE2\x80\x94 " + sol.planner +
                                                      " convergence" +
                                                      (sol.planner == "paper" ? " (sum over grid lines)" : ""),
                                                      o.convergence_log));
  // the C-space the world's model decides with: the true disk's curves, or the k-gon's polygons
  if (!o.cspace_wkt.empty())
    out.add(o.cspace_wkt, cs.options().model == CSpaceModel::disk ? format_curve_polygons(cs.disk_union())
                                                                  : format_multipolygon(cs.exact_union()));
  if (!o.kgon_cspace_wkt.empty()) out.add(o.kgon_cspace_wkt, format_multipolygon(cs.exact_union()));
  if (!o.svg.empty()) {
    std::string title = s.name + " \xE2\x80\x94 " + sol.planner + " planner, " +
                        (valid ? "length " + fixed(sol.validation->length, 4) : "no path");
    Figure f{&s, &cs, valid ? &sol.path : nullptr, o.show_grid ? &sol.grid_lines : nullptr, title,
             valid && curved ? &sol.curve : nullptr};
    out.add(o.svg, render_svg(f));
  }
  PlanReport report{&sol, &world, s.name, make_query(s), s.source};
  out.add(o.json, plan_report_json(report));  // last: it reports the lazily built C-space too
  out.write();
  if (sol.status == SolveStatus::internal_error) {
    std::cerr << "psoplan: internal error (please report it): " << s.source << ": " << sol.message << "\n";
    return kInternal;
  }
  if (!sol.ok()) {
    std::cerr << "psoplan: " << (sol.status == SolveStatus::timeout ? "time limit" : "no path") << ": "
              << s.source << ": " << sol.message << "\n";
    if (!o.wkt.empty() && !valid) std::cerr << "psoplan: " << o.wkt << " not written (no path)\n";
    if (sol.status == SolveStatus::no_path || !valid) return exit_code(sol.status);
  }
  if (!out.uses_stdout())
    std::cout << s.name << ": " << to_string(sol.status) << ", length " << fixed(sol.validation->length)
              << ", clearance "
              << (sol.validation->has_clearance ? fixed(sol.validation->clearance) : std::string("n/a"))
              << ", valid (exact), " << sol.path.size() << " points, " << fixed(sol.plan_ms, 1)
              << " ms planning + " << fixed(cs.build_ms(), 1) << " ms C-space, " << sol.evaluations
              << " evaluations, planner " << sol.planner << ", seed " << sol.seed
              << (sol.gap() ? ", gap " + fixed(100 * *sol.gap(), 4) + " %" : "") << "\n";
  return exit_code(sol.status);
}

int run_validate(const ValidateOptions& o) {
  Scenario s = load(o.common);
  check_output_paths({{"--json", o.json}}, {o.common.scenario, s.obstacles_file, o.path_file});
  std::vector<std::string> warnings;
  const CurvedPath path = read_curve_file(o.path_file, &warnings);
  for (const std::string& w : warnings) std::cerr << "psoplan: warning: " << w << "\n";
  const World world = make_world(s);
  // without arcs, the polyline's own verdict (its messages count segments and vertices)
  ValidationResult v = has_arc(path) ? validate(world, make_query(s), path)
                                     : validate(world, make_query(s), curve_points(path));
  // a curve the judge cannot take (arcs with radius 0) is bad input, as a bad arc is
  if (v.violation && v.violation->kind == Violation::Kind::bad_arc)
    throw InputError(o.path_file + ": " + v.violation->message());
  Outputs out;
  out.add(o.json, validation_report_json(s.name, world, o.path_file, v));
  out.write();
  if (!out.uses_stdout()) {  // the verdict here, its detail once, on stderr
    std::cout << (v.valid ? "valid" : "invalid") << "\n";
    std::cout << "length: " << fixed(v.length, 12) << "\n";
    std::cout << "clearance: " << (v.has_clearance ? fixed(v.clearance, 12) : std::string("n/a"))
              << " (robot radius " << *s.robot_radius << ")\n";
  }
  if (!v.valid)
    std::cerr << "psoplan: invalid: " << o.path_file << ": "
              << v.violation->message(s.describe_obstacle(v.violation->obstacle)) << "\n";
  return v.valid ? kOk : kNoPath;
}

int run_prepare(const PrepareOptions& o) {
  // start and goal are not needed (a scenario's are ignored); the radius is
  Scenario s = read(o.common);
  s.start.reset();
  s.goal.reset();
  ScenarioOverrides radius_only;
  radius_only.robot_radius = o.common.overrides.robot_radius;
  complete_scenario_for_figure(s, radius_only);
  if (!s.robot_radius) throw InputError(s.source + ": robot_radius: missing (give it in the scenario or with --radius R)");
  check_output_paths({{"-o", o.out}}, {o.common.scenario, s.obstacles_file});
  const World world = make_world(s, o.common.disk_sides, o.common.cspace);
  write_prepared_world(world, o.out);
  std::cout << o.out << ": " << world.cspace().cells().size() << " cells of " << world.obstacles().size()
            << " obstacles, radius " << world.robot_radius() << ", " << world.options().disk_sides << " disk sides, --cspace "
            << to_string(world.options().cspace) << "; built in " << world.cspace().build_ms() << " ms\n";
  return kOk;
}

int run_render(const RenderOptions& o) {
  // A figure needs no start, goal or radius: it draws what is given (the C-space with a radius).
  Scenario s = read(o.common);
  complete_scenario_for_figure(s, o.common.overrides);
  check_output_paths({{"--svg", o.svg}}, {o.common.scenario, s.obstacles_file, o.path_file});
  if (o.show_grid && !(s.start && s.goal))
    throw InputError(s.source + ": --show-grid: the grid lines need the start and the goal (give --start and --goal)");
  CurvedPath curve;  // a path with arcs is drawn as a curve, one without as before
  if (!o.path_file.empty()) curve = read_curve_file(o.path_file);
  const std::vector<Point> path = has_arc(curve) ? std::vector<Point>{} : curve_points(curve);
  std::optional<World> world;
  if (s.robot_radius) world.emplace(make_world(s, o.common.disk_sides, o.common.cspace));
  const ConfigurationSpace* cs = world ? &world->cspace() : nullptr;
  std::vector<GridLine> grid;
  if (o.show_grid) {
    std::optional<Box> free_box = cs ? cs->free_box() : s.bounds;
    std::optional<Box> extent = cs ? cs->extent() : obstacles_extent(s.obstacles);
    grid = make_grid_lines(*s.start, *s.goal, o.waypoints, grid_clip_box(*s.start, *s.goal, free_box, extent));
  }
  Figure f{&s, cs, path.empty() ? nullptr : &path, o.show_grid ? &grid : nullptr, s.name,
           has_arc(curve) ? &curve : nullptr};
  Outputs out;
  out.add(o.svg, render_svg(f));
  out.write();
  return kOk;
}

}  // namespace psoplan::cli
