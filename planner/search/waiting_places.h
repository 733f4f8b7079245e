#pragma once
// Internal: the places sipp's graph adds among moving obstacles (sipp_planner.cpp): points off
// the static corners where a robot may wait, or turn round an obstacle that moves. Each is a
// point the exact point test (ConfigurationSpace::point_free) says is free of the static
// obstacles; whether a mover is there, and when, the search's safe intervals decide.
#include <vector>

#include "psoplan/geometry/configuration_space.h"
#include "psoplan/geometry/motion.h"

namespace psoplan {

// Where the robot can stand out of the way of the static world: the C-space's pocket corners
// (where the union's boundary turns away from the obstacle: the back of a niche), the corners of
// the free box, and the points where the union's boundary meets the free box's sides (a niche
// whose back wall is the bounds), each moved a little into free space.
std::vector<Point> static_waiting_places(const ConfigurationSpace& cs);

// The corners of a mover's shape grown by r at the poses where it stands (its keys: the first,
// the last, and where it waits; at most `max_poses` of them, the first and last always), as a route round a parked cart needs them: a polygon's convex
// vertices each moved out along its bisector to where both edges' offset lines meet, a
// circle's circumscribed octagon, each a little farther out than r; only those free of the
// static obstacles.
std::vector<Point> mover_corner_places(const ConfigurationSpace& cs, const MovingObstacle& m, std::size_t max_poses = 16);

// Places to step aside to round c: 8 directions at 2r and 4r, those free of the static obstacles.
std::vector<Point> step_aside_places(const ConfigurationSpace& cs, Point c);

}  // namespace psoplan
