// Fuzz target: the scenario reader (JSON or polygon file, moving obstacles included), then, for
// small scenes, the whole pipeline through World and solve: C-space, the margin escape,
// visibility and a small pso (timed among moving obstacles), and the exact validator on what
// they return. Bad
// input must come back as InputError; a planned path the validator rejects is a bug (trap).
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>

#include "psoplan/psoplan.h"

using namespace psoplan;

namespace {

std::size_t vertex_count(const World& w) {
  std::size_t n = 0;
  for (const Obstacle& o : w.obstacles()) {
    n += o.kind == Obstacle::Kind::circle ? 32 : 0;
    for (const Polygon& p : o.polygons) {
      n += p.outer.size();
      for (const Ring& h : p.holes) n += h.size();
    }
  }
  return n;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  // no extension: JSON when it starts with '{' or '[', else a polygon file
  const std::string name = "fuzz-scenario";
  std::optional<Problem> s;
  try {
    // what the file lacks, given as the CLI's --start, --goal, --radius would give it
    LoadOptions as_read;
    as_read.needs = FileNeeds::nothing;
    as_read.disk_sides = 8;
    const Problem read = parse_problem(name, text, as_read);
    LoadOptions o = as_read;
    o.needs = FileNeeds::query;
    if (!read.start) o.overrides.start = Point{0, 0};
    if (!read.goal) o.overrides.goal = Point{3, 2};
    if (!read.radius_given) o.overrides.robot_radius = 0.1;
    s.emplace(parse_problem(name, text, o));
  } catch (const InputError&) {
    return 0;
  }
  const World& world = s->world;
  if (world.obstacles().size() > 8 || vertex_count(world) > 96 || world.robot_radius() > 1e6) return 0;
  if (world.moving_obstacles().size() > 4) return 0;
  // as `plan` does: World and solve (the margin escape, planning, exact validation); a path
  // solve calls ok must also pass validate, and none may fail validation (internal_error)
  const Query query = s->query();
  SolveOptions visibility, pso;
  visibility.planner = "visibility";
  pso.parameters = {{"particles", std::int64_t{5}}, {"iterations", std::int64_t{5}},
                    {"clearance_weight", static_cast<double>(size % 2)}};  // the code paths, not the optimisation
  for (const SolveOptions* how : {&visibility, &pso}) {
    const Solution r = solve(world, query, *how);
    if (r.status == SolveStatus::internal_error) __builtin_trap();  // a path the judge rejects
    if (!r.ok()) continue;  // (validate refuses a path of fewer than 2 points, as a refused plan's)
    // (on a moving world visibility is refused, and pso's plan is timed: judged with its times)
    const bool valid = world.has_motion() ? validate(world, query, r.timed_path).valid : validate(world, query, r.path).valid;
    if (!valid) __builtin_trap();
  }
  return 0;
}
