// _psoplan: the C++ side of the Python module (python/psoplan/__init__.py wraps it). Thin: every
// call goes to the library's World / solve / validate; planning and validation release the GIL.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <algorithm>
#include <cstdio>
#include <memory>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "psoplan/batch/batch.h"
#include "psoplan/psoplan.h"

namespace py = pybind11;
using namespace psoplan;

namespace {

// An obstacle given from Python: WKT text, or a circle (x, y, R).
using ObstacleItem = std::variant<std::string, std::tuple<double, double, double>>;

std::optional<Box> to_box(const std::optional<std::tuple<double, double, double, double>>& b) {
  if (!b) return std::nullopt;
  return Box{std::get<0>(*b), std::get<1>(*b), std::get<2>(*b), std::get<3>(*b)};
}

// "disk" or "kgon" (the CLI's --cspace); anything else is bad input.
CSpaceModel cspace_model(const std::string& name) {
  if (name == "disk") return CSpaceModel::disk;
  if (name == "kgon") return CSpaceModel::kgon;
  throw InputError("cspace: \"" + name + "\" is not a C-space model (expected \"disk\" or \"kgon\")");
}

// disk_sides as the World checks it: a Python int of any size, held out of range when it is
// (World then says "disk sides must be 3 ... 4096"), never a failed conversion.
int disk_sides(std::int64_t sides) { return static_cast<int>(std::clamp<std::int64_t>(sides, 0, 1 << 20)); }

WorldOptions options(double r, const std::optional<std::tuple<double, double, double, double>>& bounds, std::int64_t sides,
                     const std::string& cspace) {
  WorldOptions o;
  o.robot_radius = r;
  o.bounds = to_box(bounds);
  o.disk_sides = disk_sides(sides);
  o.cspace = cspace_model(cspace);
  return o;
}

// std::invalid_argument from World's checks is bad input too, with the CLI's kind of message.
template <class F>
auto as_input_error(const std::string& where, F&& f) {
  try {
    return f();
  } catch (const std::invalid_argument& e) {
    throw InputError(where + ": " + e.what());
  }
}

// One obstacle from Python, named `name` in messages; what its WKT held but was ignored (z) goes
// to `warnings`.
Obstacle obstacle_from_item(const ObstacleItem& item, const std::string& name, std::vector<std::string>& warnings) {
  if (const auto* wkt = std::get_if<std::string>(&item)) {
    try {
      std::vector<std::string> ignored;
      Obstacle o = polygon_obstacle(parse_polygonal(*wkt, &ignored), name);
      for (const std::string& w : ignored) warnings.push_back(name + ": " + w);
      return o;
    } catch (const WktError& e) {
      throw InputError(name + ": " + e.what());
    }
  }
  const auto& [x, y, radius] = std::get<1>(item);
  return as_input_error(name, [&] { return make_circle({x, y}, radius); });
}

// A moving obstacle from Python (psoplan/__init__.py has checked the types): its shape, its
// motion as (t, dx, dy) keys and its name ("" for the default, moving[i]).
using MotionItem = std::vector<std::tuple<double, double, double>>;
using MovingItem = std::tuple<ObstacleItem, MotionItem, std::string>;

// The moving obstacles, each motion checked by the library's motion_fault and named by its
// place in `moving` ("moving[2].motion[1]: time 1 is not after 3").
std::vector<MovingObstacle> moving_obstacles(const std::vector<MovingItem>& items, std::vector<std::string>& warnings) {
  std::vector<MovingObstacle> moving;
  for (std::size_t i = 0; i < items.size(); ++i) {
    const auto& [shape, keys, name] = items[i];
    const std::string where = "moving[" + std::to_string(i) + "]";
    MovingObstacle m;
    m.name = name.empty() ? where : name;
    m.shape = obstacle_from_item(shape, where, warnings);
    for (const auto& [t, dx, dy] : keys) m.motion.push_back({t, dx, dy});
    if (std::string f = motion_fault(m.motion); !f.empty()) throw InputError(where + "." + f);
    moving.push_back(std::move(m));
  }
  return moving;
}

// The world, and what was read but ignored (z coordinates): Python warns with it.
py::tuple world_from_items(const std::vector<ObstacleItem>& items, double r,
                           const std::optional<std::tuple<double, double, double, double>>& bounds, std::int64_t sides,
                           const std::string& cspace, const std::vector<MovingItem>& moving_items,
                           std::optional<double> robot_speed, const std::string& after_arrival) {
  std::vector<Obstacle> obstacles;
  std::vector<std::string> names, warnings;
  for (std::size_t i = 0; i < items.size(); ++i) {
    names.push_back("obstacles[" + std::to_string(i) + "]");
    obstacles.push_back(obstacle_from_item(items[i], names.back(), warnings));
  }
  std::vector<MovingObstacle> moving = moving_obstacles(moving_items, warnings);
  WorldOptions o = options(r, bounds, sides, cspace);
  o.robot_speed = robot_speed;  // None: not given (0 is a speed out of range, the World says)
  const std::optional<AfterArrival> after = after_arrival_from(after_arrival);
  if (!after) throw InputError("World: after_arrival must be \"stay\" or \"leave\", not \"" + after_arrival + "\"");
  o.after_arrival = *after;
  auto world = as_input_error("World", [&] {
    return std::make_shared<World>(std::move(obstacles), o, std::move(names), "python", std::move(moving));
  });
  return py::make_tuple(world, warnings);
}

// How a Python user gives what a scenario file lacks (the library's messages say the rest).
MissingHints python_hints() {
  const std::string obstacle_file = "; an obstacle file has none: use psoplan.World.from_file(path, robot_radius=R)"
                                    ".plan(start, goal)";
  return {obstacle_file, obstacle_file, obstacle_file, " or with psoplan.load_scenario(path, robot_speed=V)"};
}

LoadOptions load_options(std::int64_t sides, const std::string& cspace, FileNeeds needs) {
  LoadOptions o;
  o.disk_sides = disk_sides(sides);
  o.cspace = cspace_model(cspace);
  o.needs = needs;
  o.hints = python_hints();
  return o;
}

// World.from_file: an obstacle file's world. A scenario file is named as one, with the call that reads it.
py::tuple world_from_file(const std::string& path, double r, const std::optional<std::tuple<double, double, double, double>>& bounds,
                          std::int64_t sides, const std::string& cspace) {
  LoadOptions o = load_options(sides, cspace, FileNeeds::world);
  o.overrides.robot_radius = r;
  o.overrides.bounds = to_box(bounds);
  Problem p = as_input_error(path, [&] { return load_problem(path, o); });
  if (p.from_scenario)
    throw InputError(path + ": a scenario file, not an obstacle file: read it with psoplan.load_scenario(\"" + path + "\")");
  return py::make_tuple(std::make_shared<World>(std::move(p.world)), p.warnings);
}

using DoubleArray = py::array_t<double, py::array::c_style | py::array::forcecast>;

py::array_t<double> points_array(const std::vector<Point>& path) {
  py::array_t<double> a({static_cast<py::ssize_t>(path.size()), py::ssize_t{2}});
  auto m = a.mutable_unchecked<2>();
  for (std::size_t i = 0; i < path.size(); ++i) m(i, 0) = path[i].x, m(i, 1) = path[i].y;
  return a;
}

// A point that is not finite (or beyond 1e150), before the path's ends stand in for a start or
// goal (whose fault would name them instead); worded as the library's validate words it.
void refuse_bad_points(const std::vector<Point>& path) {
  for (std::size_t i = 0; i < path.size(); ++i)
    if (std::string f = coordinate_fault(path[i]); !f.empty())
      throw InputError("path: point " + std::to_string(i) + ": " + f);
}

py::array_t<double> timed_array(const TimedPath& path) {
  py::array_t<double> a({static_cast<py::ssize_t>(path.size()), py::ssize_t{3}});
  auto m = a.mutable_unchecked<2>();
  for (std::size_t i = 0; i < path.size(); ++i) m(i, 0) = path[i].x, m(i, 1) = path[i].y, m(i, 2) = path[i].t;
  return a;
}

// A (k, 3) array of (x, y, t); the library's validate checks the times.
TimedPath to_timed(const DoubleArray& a) {
  TimedPath path;
  auto r = a.unchecked<2>();
  for (py::ssize_t i = 0; i < r.shape(0); ++i) path.push_back({r(i, 0), r(i, 1), r(i, 2)});
  refuse_bad_points(timed_points(path));
  return path;
}

std::vector<Point> to_points(const DoubleArray& a) {
  if (a.ndim() != 2 || a.shape(1) != 2) throw InputError("path: expected an array of shape (k, 2)");
  std::vector<Point> path;
  auto r = a.unchecked<2>();
  for (py::ssize_t i = 0; i < r.shape(0); ++i) path.push_back({r(i, 0), r(i, 1)});
  refuse_bad_points(path);
  return path;
}

// A path from Python: a (k, 2) array, or WKT text (LINESTRING, CIRCULARSTRING or COMPOUNDCURVE,
// read as `psoplan validate` reads a path file). What the text held but was ignored goes to
// `warnings`.
CurvedPath to_curve(const py::object& path, std::vector<std::string>& warnings) {
  if (py::isinstance<py::str>(path)) return parse_curve_file("path", py::cast<std::string>(path), &warnings);
  CurvedPath curve;
  for (Point p : to_points(py::cast<DoubleArray>(path)))
    curve.push_back({p, false});
  return curve;
}

Point to_point(const std::tuple<double, double>& p) { return {std::get<0>(p), std::get<1>(p)}; }

// Python values as the registry's: bool before int (a Python bool is an int).
// One keyword's value as its spec's type: the wrong type is a TypeError (bool before int: a
// Python bool is an int), a number the type cannot hold an InputError naming its range.
ParameterValue parameter_value(const ParameterSpec& spec, const py::handle& value) {
  const std::string& name = spec.name;
  const char* wanted = spec.type == ParameterType::boolean ? "True or False"
                       : spec.type == ParameterType::integer ? "an integer" : "a number";
  auto wrong_type = [&] {
    return py::type_error(name + ": expected " + wanted + ", found " +
                          py::cast<std::string>(py::str(py::type::of(value).attr("__name__"))) + " " +
                          py::cast<std::string>(py::repr(value)));
  };
  const bool is_bool = py::isinstance<py::bool_>(value);
  if (spec.type == ParameterType::boolean) {
    if (!is_bool) throw wrong_type();
    return py::cast<bool>(value);
  }
  const bool is_int = py::isinstance<py::int_>(value) && !is_bool, is_float = py::isinstance<py::float_>(value);
  if (!is_int && !(is_float && spec.type == ParameterType::real)) {
    // a float with an integer value where an integer goes is still an integer's type fault
    throw wrong_type();
  }
  try {
    if (spec.type == ParameterType::integer) return py::cast<std::int64_t>(value);
    return py::cast<double>(py::float_(py::reinterpret_borrow<py::object>(value)));
  } catch (const py::error_already_set&) {  // an int beyond what a double holds
  } catch (const py::cast_error&) {         // an int beyond 64 bits
  }
  throw InputError(name + ": " + py::cast<std::string>(py::str(value)) + " is outside " + format_range(spec));
}

ParameterValues parameter_values(const PlannerInfo& planner, const py::dict& kwargs, const char* call = "plan") {
  ParameterValues values;
  for (const auto& [key, value] : kwargs) {
    const std::string name = py::cast<std::string>(key);
    if (!planner.find(name)) {
      const std::string known = planner.parameter_names();
      throw py::type_error(std::string(call) + "() got an unexpected keyword argument '" + name + "': the " + planner.name +
                           " planner takes " + (known.empty() ? "no parameters" : known));
    }
    values[name] = parameter_value(*planner.find(name), value);
  }
  const std::string fault = parameter_fault(planner, values);
  if (!fault.empty()) throw InputError(fault);
  return values;
}

py::dict plan(const std::shared_ptr<World>& world, std::tuple<double, double> start,
              std::tuple<double, double> goal, const std::string& planner, std::uint64_t seed,
              std::optional<double> time_limit_ms, bool compare_optimal, bool curves, const py::dict& kwargs) {
  const PlannerInfo* info = find_planner_info(planner);
  if (!info) throw InputError("planner: " + unknown_planner_fault(planner));
  SolveOptions o;
  o.planner = planner;
  o.parameters = parameter_values(*info, kwargs);
  o.seed = seed;
  o.time_limit_ms = time_limit_ms;
  o.compare_optimal = compare_optimal;
  o.curves = curves;
  // Plan.convergence and the report's "convergence", as in 0.3: the trace's series costs next to
  // nothing; its swarm snapshots, which do, are not asked for
  PlanTrace trace;
  o.trace = &trace;
  const Query q{to_point(start), to_point(goal)};
  Solution s;
  {
    py::gil_scoped_release free;  // other threads plan on the same World meanwhile
    s = solve(*world, q, o);
  }
  if (s.status == SolveStatus::bad_input) throw InputError(s.reason);
  if (s.status == SolveStatus::internal_error) throw std::runtime_error("psoplan internal error (please report it): " + s.reason);
  PlanReport plan_report{&s, world.get(), world->source(), q};
  plan_report.trace = &trace;
  const std::string report = plan_report_json(plan_report);
  py::dict d;
  d["status"] = to_string(s.status);
  // a world with moving obstacles plans timed paths: (x, y, t) rows
  d["path"] = world->has_motion() ? timed_array(s.timed_path) : points_array(s.path);
  d["arrival_time"] = s.arrival_time ? py::cast(*s.arrival_time) : py::none();
  d["static_lower_bound"] = s.static_lower_bound ? py::cast(*s.static_lower_bound) : py::none();
  d["report"] = report;
  d["convergence"] = py::array_t<double>(static_cast<py::ssize_t>(trace.convergence.size()), trace.convergence.data());
  // the COMPOUNDCURVE that `psoplan plan --curves --wkt` writes, or why there is none
  const bool curved = !s.curve.empty() && s.validation && s.validation->valid;
  d["curve"] = curved ? py::cast(format_curve(s.curve)) : py::none();
  // (solve keeps no curve among moving obstacles: a timed plan is a polyline)
  const std::string no_curve = world->has_motion() ? "a timed path among moving obstacles has no curve" : "no path";
  d["curve_note"] = curves && !curved ? py::cast(s.curve_note.empty() ? no_curve : s.curve_note) : py::none();
  return d;
}

// How to give a path on a world with moving obstacles, when it came without times.
const char* const kTimeThePath = "path: the world has moving obstacles: a path there needs its times, a (k, 3) "
                                 "array of (x, y, t) with t from 0 (as World.plan's Plan.path is on this world) or "
                                 "WKT LINESTRING M (x y t, ...)";

// A timed path from Python: a (k, 3) array, or WKT LINESTRING M text (as `psoplan validate`
// reads a timed path file); nothing for any other path.
std::optional<TimedPath> timed_input(const py::object& path) {
  if (py::isinstance<py::str>(path)) {
    const std::string text = py::cast<std::string>(path);
    if (!is_timed_path_text(text)) return std::nullopt;
    return parse_timed_path_file("path", text);  // (its reader checks the numbers)
  }
  if (!py::isinstance<py::array>(path)) return std::nullopt;
  const auto a = py::cast<py::array>(path);
  if (a.ndim() != 2 || a.shape(1) != 3) return std::nullopt;
  return to_timed(py::cast<DoubleArray>(path));
}

// The verdict on a path from Python: a timed one (a (k, 3) array, LINESTRING M) is judged with
// its times on any world, the rest (a (k, 2) array, other WKT) as `psoplan validate` judges an
// untimed path.
ValidationResult judged(const World& world, const py::object& path_in, const std::optional<std::tuple<double, double>>& start,
                        const std::optional<std::tuple<double, double>>& goal, std::vector<std::string>& warnings) {
  auto query = [&](Point first, Point last) {
    return Query{start ? to_point(*start) : first, goal ? to_point(*goal) : last};
  };
  auto too_short = [](std::size_t n) {
    if (std::string f = path_size_fault(n); !f.empty()) throw InputError(f);  // (before front() and back())
  };
  if (std::optional<TimedPath> timed = timed_input(path_in)) {
    too_short(timed->size());
    const Query q = query(timed->front().p(), timed->back().p());
    py::gil_scoped_release free;
    return validate(world, q, *timed);
  }
  const CurvedPath path = to_curve(path_in, warnings);
  if (world.has_motion()) throw InputError(kTimeThePath);
  too_short(path.size());
  const Query q = query(path.front().p, path.back().p);
  py::gil_scoped_release free;
  // without arcs, the polyline's own verdict (its messages count segments and vertices), as the CLI's
  return has_arc(path) ? validate(world, q, path) : validate(world, q, curve_points(path));
}

py::dict check(const std::shared_ptr<World>& world, const py::object& path_in,
               std::optional<std::tuple<double, double>> start, std::optional<std::tuple<double, double>> goal) {
  std::vector<std::string> warnings;
  const ValidationResult v = judged(*world, path_in, start, goal, warnings);
  if (v.violation && v.violation->kind == Violation::Kind::bad_arc) throw InputError("path: " + v.violation->message());
  py::dict d;
  d["valid"] = v.valid;
  d["length"] = v.length;
  d["clearance"] = v.has_clearance ? py::cast(v.clearance) : py::none();
  d["violation"] = v.violation ? py::cast(violation_message(*world, *v.violation)) : py::none();
  d["shortfall"] = v.violation && !v.violation->shortfall_exact.empty() ? py::cast(v.violation->shortfall_exact) : py::none();
  d["arrival_time"] = v.timed ? py::cast(v.arrival_time) : py::none();
  d["report"] = validation_report_json(world->source(), *world, "python", v);
  d["warnings"] = warnings;
  return d;
}

py::tuple svg(const std::shared_ptr<World>& world, const py::object& path_in, bool show_grid,
              std::optional<std::string> title, std::optional<std::tuple<double, double>> start,
              std::optional<std::tuple<double, double>> goal) {
  std::vector<std::string> warnings;
  const CurvedPath curve = path_in.is_none() ? CurvedPath{} : to_curve(path_in, warnings);
  const std::vector<Point> path = curve_points(curve);
  std::optional<Point> s = start ? std::optional<Point>(to_point(*start)) : std::nullopt;
  std::optional<Point> g = goal ? std::optional<Point>(to_point(*goal)) : std::nullopt;
  if (!s && !path.empty()) s = path.front();
  if (!g && !path.empty()) g = path.back();
  if (show_grid && !(s && g)) throw InputError("show_grid: the grid lines need a start and a goal (or a path)");
  const ConfigurationSpace& cs = world->cspace();
  std::vector<GridLine> grid;
  if (show_grid) grid = make_grid_lines(*s, *g, 100, grid_clip_box(*s, *g, cs.free_box(), cs.extent()));
  Figure f{world.get(), s, g, &cs, show_grid ? &grid : nullptr, title.value_or(world->source()), {}, {}};
  if (!path.empty()) {
    FigurePath p;
    p.label = "path";
    if (has_arc(curve)) p.curve = curve;  // drawn as the curve, as `psoplan render` draws one
    else p.points = path;
    p.mark_vertices = show_grid;
    f.paths.push_back(std::move(p));
  }
  const std::string text = render_svg(f, &warnings);  // + text that did not fit (cut, as the CLI warns)
  return py::make_tuple(text, warnings);
}

// World.svg(time=...), World.animation_svg, World.instants_svg: the figures of a moving scene
// (render_motion_at / _animation / _instants, as `psoplan render --time / --animation-svg /
// --instants-svg` draws them), the robot on a timed path when one is given.
py::tuple motion_svg(const std::shared_ptr<World>& world, const std::string& kind, const py::object& path_in,
                     std::optional<double> t, std::int64_t instants, std::optional<std::string> title,
                     std::optional<std::string> name, std::optional<std::tuple<double, double>> start, std::optional<std::tuple<double, double>> goal) {
  MotionFigure f;
  f.world = world.get();
  if (!path_in.is_none()) {
    std::optional<TimedPath> timed = timed_input(path_in);
    if (!timed)
      throw InputError("path: the robot's path needs its times: a (k, 3) array of (x, y, t) or WKT LINESTRING M "
                       "(x y t, ...), as World.plan's Plan.path is on a world with moving obstacles");
    f.path = std::move(*timed);
  }
  if (!world->has_motion() && f.path.empty())
    throw InputError((kind == "time" ? std::string("time") : kind + "_svg") +
                     ": nothing moves: the world has no moving obstacles and no timed path is given");
  f.start = start ? std::optional<Point>(to_point(*start)) : std::nullopt;
  f.goal = goal ? std::optional<Point>(to_point(*goal)) : std::nullopt;
  if (!f.start && !f.path.empty()) f.start = f.path.front().p();
  if (!f.goal && !f.path.empty()) f.goal = f.path.back().p();
  f.path_label = "path";
  f.title = title ? *title : name.value_or(world->source());  // a scenario's name, else the file
  std::vector<std::string> warnings;
  std::string text;
  if (kind == "time") {
    char at[64];
    std::snprintf(at, sizeof at, " at t = %.6g s", t.value_or(0));
    if (!title) f.title += at;
    text = render_motion_at(f, t.value_or(0), &warnings);
  } else if (kind == "animation") {
    text = render_motion_animation(f, &warnings);
  } else {
    if (instants < 1 || instants > kMaxInstants)  // (before the cast to int)
      throw InputError("instants: " + std::to_string(instants) + " is not a count from 1 to " + std::to_string(kMaxInstants));
    text = render_motion_instants(f, static_cast<int>(instants), &warnings);
  }
  return py::make_tuple(text, warnings);
}

py::list planners() {
  py::list out;
  for (const PlannerInfo& p : planner_infos()) {
    py::list parameters;
    for (const ParameterSpec& s : p.parameters) {
      py::dict d;
      d["name"] = s.name;
      d["type"] = s.type == ParameterType::boolean ? "bool" : s.type == ParameterType::integer ? "int" : "float";
      std::visit([&](const auto& v) { d["default"] = v; }, s.default_value);
      d["range"] = format_range(s);
      d["help"] = s.help;
      parameters.append(d);
    }
    const PlannerCapabilities& c = p.capabilities;
    py::dict can;
    can["runs_swarm"] = c.runs_swarm;
    can["has_convergence"] = c.has_convergence;
    can["convergence_is_path_cost"] = c.convergence_is_path_cost;
    can["convergence_note"] = c.convergence_note;
    can["returns_optimum"] = c.returns_optimum;
    can["honours_time_limit"] = c.honours_time_limit;
    can["takes_moving_obstacles"] = c.takes_moving_obstacles;
    py::dict d;
    d["name"] = p.name;
    d["summary"] = p.summary;
    d["parameters"] = parameters;
    d["capabilities"] = can;
    out.append(d);
  }
  return out;
}

py::dict load(const std::string& path, std::int64_t sides, const std::string& cspace, std::optional<double> robot_speed) {
  LoadOptions o = load_options(sides, cspace, FileNeeds::query);
  o.overrides.robot_speed = robot_speed;
  Problem p = load_problem(path, o);
  py::dict d;
  d["start"] = py::make_tuple(p.start->x, p.start->y);
  d["goal"] = py::make_tuple(p.goal->x, p.goal->y);
  d["name"] = p.name;
  d["warnings"] = p.warnings;
  d["world"] = std::make_shared<World>(std::move(p.world));
  return d;
}

// A batch or merge, the GIL released: the workers plan meanwhile; nothing here calls into Python.
template <class F>
BatchSummary without_gil(F&& f) {
  py::gil_scoped_release free;
  return f();
}

py::dict summary_dict(const BatchSummary& s, const std::vector<std::string>& warnings) {
  py::dict d;
  d["results_file"] = s.results_file;
  const std::pair<const char*, std::size_t> counts[] = {
      {"items", s.items},     {"ok", s.ok},
      {"no_path", s.no_path}, {"not_found", s.not_found}, {"bad_input", s.bad_input},
      {"timeout", s.timeout}, {"internal_error", s.internal_error},
      {"skipped", s.skipped}, {"replanned", s.replanned},
      {"missing", s.missing}, {"missing_shards", s.missing_shards}};
  for (const auto& [key, count] : counts) d[key] = count;
  const std::pair<const char*, std::optional<double>> values[] = {
      {"median_gap", s.median_gap}, {"max_gap", s.max_gap}, {"median_plan_ms", s.median_plan_ms},
      {"seconds", s.seconds},       {"peak_rss_mb", s.peak_rss_mb}};
  for (const auto& [key, value] : values) d[key] = value ? py::cast(*value) : py::none();
  d["status"] = to_string(s.worst());
  d["table"] = summary_table(s);
  d["warnings"] = warnings;
  return d;
}

// psoplan.batch: the options as `psoplan batch` takes them from its flags (the Python side has
// checked the types), the summary and the warnings back.
py::dict batch(const std::vector<std::string>& inputs, const std::string& out_dir, const std::string& planner,
               std::uint64_t seed, std::optional<double> time_limit_ms, bool compare_optimal,
               std::optional<std::tuple<double, double>> start, std::optional<std::tuple<double, double>> goal,
               std::optional<double> robot_radius, std::optional<double> robot_speed, std::int64_t sides, const std::string& cspace, bool svg,
               unsigned jobs, const std::optional<std::string>& shard, bool resume,
               const std::vector<std::string>& worlds, const std::string& obstacles, const std::string& movers,
               const py::dict& kwargs) {
  const PlannerInfo* info = find_planner_info(planner);
  if (!info) throw InputError("planner: " + unknown_planner_fault(planner));
  BatchOptions o;
  o.inputs = inputs;
  o.out_dir = out_dir;
  o.solve.planner = planner;
  o.solve.parameters = parameter_values(*info, kwargs, "batch");
  o.solve.seed = seed;
  o.solve.time_limit_ms = time_limit_ms;
  o.solve.compare_optimal = compare_optimal;
  if (start) o.overrides.start = to_point(*start);
  if (goal) o.overrides.goal = to_point(*goal);
  o.overrides.robot_radius = robot_radius;
  o.overrides.robot_speed = robot_speed;
  o.disk_sides = disk_sides(sides);
  o.cspace = cspace_model(cspace);
  o.svg = svg;
  o.jobs = jobs;
  o.resume = resume;
  o.world_files = worlds;
  o.obstacles_file = obstacles;
  o.movers_file = movers;
  o.names.world_files = "worlds";  // psoplan.batch's keywords; the other names are the defaults
  o.names.obstacles_file = "obstacles";
  o.names.movers_file = "movers";
  std::vector<std::string> warnings;  // collected on the workers, warned in Python afterwards
  o.on_warning = [&warnings](const std::string& w) { warnings.push_back(w); };
  const BatchSummary s = without_gil([&] {
    if (shard) o.shard = parse_shard(*shard, o.names.shard);
    return run_batch(o);
  });
  return summary_dict(s, warnings);
}

py::dict merge(const std::vector<std::string>& dirs, const std::string& out_dir, bool allow_incomplete) {
  BatchMergeOptions o;
  o.dirs = dirs;
  o.out_dir = out_dir;
  o.allow_incomplete = allow_incomplete;
  std::vector<std::string> warnings;
  o.on_warning = [&warnings](const std::string& w) { warnings.push_back(w); };
  const BatchSummary s = without_gil([&] { return merge_batches(o); });
  if (s.missing || s.missing_shards)
    warnings.push_back("merge: " + out_dir + " is incomplete: " + std::to_string(s.missing) + " items and " +
                       std::to_string(s.missing_shards) + " shards missing (listed in its batch.json)");
  return summary_dict(s, warnings);
}

}  // namespace

PYBIND11_MODULE(_psoplan, m) {
  m.doc() = "psoplan's C++ core; use the psoplan package";
  py::register_exception<InputError>(m, "InputError", PyExc_ValueError);
  // a file that cannot be written (psoplan/__init__.py checks the folder first, to raise the
  // OSError subclass Python's open() would)
  py::register_exception<OutputError>(m, "OutputError", PyExc_OSError);
  py::class_<World, std::shared_ptr<World>>(m, "World")
      .def_property_readonly("robot_radius", &World::robot_radius)
      .def_property_readonly("disk_sides", [](const World& w) { return w.options().disk_sides; })
      .def_property_readonly("cspace", [](const World& w) { return std::string(to_string(w.options().cspace)); })
      .def_property_readonly("bounds", [](const World& w) -> py::object {
        if (!w.options().bounds) return py::none();
        const Box& b = *w.options().bounds;
        return py::make_tuple(b.xmin, b.ymin, b.xmax, b.ymax);
      })
      .def_property_readonly("obstacle_count", [](const World& w) { return w.obstacles().size(); })
      .def_property_readonly("source", &World::source)
      .def_property_readonly("moving_count", [](const World& w) { return w.moving_obstacles().size(); })
      .def_property_readonly("robot_speed", [](const World& w) { return w.options().robot_speed; })
      .def_property_readonly("after_arrival", [](const World& w) { return std::string(after_arrival_name(w.options().after_arrival)); })
      // as `psoplan plan --cspace-wkt` / `--kgon-cspace-wkt` write them
      // (the text, and what was drawn otherwise than by the disk: Python warns with it)
      .def("cspace_wkt", [](const World& w) {
        py::gil_scoped_release free;
        const ConfigurationSpace& cs = w.cspace();
        if (cs.options().cspace != CSpaceModel::disk)
          return std::make_pair(format_multipolygon(cs.exact_union()), std::vector<std::string>());
        return std::make_pair(format_curve_polygons(cs.disk_union()), cs.disk_union_warnings());
      })
      .def("kgon_cspace_wkt", [](const World& w) {
        py::gil_scoped_release free;
        return format_multipolygon(w.cspace().exact_union());
      })
      .def("prepare", [](const World& w) {
        py::gil_scoped_release free;
        w.cspace();
      })
      .def("write_prepared", [](const World& w, const std::string& path) {
        py::gil_scoped_release free;
        write_prepared_world(w, path);
      })
      .def("load_prepared", [](World& w, const std::string& path) { load_prepared_world(w, path); });
  m.def("make_world", &world_from_items);
  m.def("load_world", &world_from_file);
  m.def("plan", &plan);
  m.def("validate", &check);
  m.def("svg", &svg);
  m.def("motion_svg", &motion_svg);
  m.def("planners", &planners);
  m.def("load_scenario", &load);
  m.def("batch", &batch);
  m.def("merge", &merge);
  m.attr("version") = PSOPLAN_VERSION;
}
