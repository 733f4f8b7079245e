#include "ompl_runner.h"

#include <ompl/base/objectives/PathLengthOptimizationObjective.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/SimpleSetup.h>
#include <ompl/geometric/planners/informedtrees/BITstar.h>
#include <ompl/geometric/planners/rrt/RRTstar.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include <chrono>

#include "psoplan/geometry/path_validator.h"

namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace psoplan::bench {

std::vector<OmplSetting> ompl_settings() {
  return {{"RRT* 0.1 s", "rrtstar", 0.1}, {"RRT* 1 s", "rrtstar", 1.0},
          {"BIT* 0.1 s", "bitstar", 0.1}, {"BIT* 1 s", "bitstar", 1.0}};
}

// The usual OMPL set-up: a 2-D real vector space over the bounds shrunk by r, a validity
// checker that tests the robot disk at a state (point clearance), and OMPL's default discrete
// motion validator (states every 1 % of the space's extent along each motion).
OmplRun run_ompl(const Problem& s, const OmplSetting& setting, unsigned seed) {
  static bool seeded = false;
  if (!seeded) {
    ompl::msg::setLogLevel(ompl::msg::LOG_NONE);
    ompl::RNG::setSeed(seed);
    seeded = true;
  }
  const double r = s.world.robot_radius();
  auto space = std::make_shared<ob::RealVectorStateSpace>(2);
  ob::RealVectorBounds bounds(2);
  bounds.setLow(0, s.world.options().bounds->xmin + r);
  bounds.setHigh(0, s.world.options().bounds->xmax - r);
  bounds.setLow(1, s.world.options().bounds->ymin + r);
  bounds.setHigh(1, s.world.options().bounds->ymax - r);
  space->setBounds(bounds);
  og::SimpleSetup ss(space);
  const std::vector<Obstacle>* obstacles = &s.world.obstacles();
  ss.setStateValidityChecker([obstacles, r, space](const ob::State* st) {
    const auto* v = st->as<ob::RealVectorStateSpace::StateType>();
    return space->satisfiesBounds(st) && !obstacle_too_close(*obstacles, r, {v->values[0], v->values[1]});
  });
  ob::ScopedState<> start(space), goal(space);
  start[0] = s.start->x;
  start[1] = s.start->y;
  goal[0] = s.goal->x;
  goal[1] = s.goal->y;
  ss.setStartAndGoalStates(start, goal);
  auto si = ss.getSpaceInformation();
  ss.setOptimizationObjective(std::make_shared<ob::PathLengthOptimizationObjective>(si));
  if (setting.planner == "bitstar") ss.setPlanner(std::make_shared<og::BITstar>(si));
  else ss.setPlanner(std::make_shared<og::RRTstar>(si));
  ss.setup();
  OmplRun run;
  const auto t0 = std::chrono::steady_clock::now();
  ob::PlannerStatus status = ss.solve(setting.seconds);
  run.ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  if (status != ob::PlannerStatus::EXACT_SOLUTION) return run;
  run.solved = true;
  for (const ob::State* st : ss.getSolutionPath().getStates()) {
    const auto* v = st->as<ob::RealVectorStateSpace::StateType>();
    run.path.push_back({v->values[0], v->values[1]});
  }
  // OMPL's goal state is a copy of ours; make the endpoints bit-identical for the validator.
  run.path.front() = *s.start;
  run.path.back() = *s.goal;
  return run;
}

}  // namespace psoplan::bench
