#pragma once
// Internal: when a robot moving along a straight edge (or standing still) meets a moving
// obstacle: the departure times to avoid, for the safe-interval search (sipp_planner.cpp).
//
// Found in floating point (the disk grown by kUnsafeMargin of the scene's scale, each interval
// widened as much) and certified exactly (departures.h): no departure outside an interval meets
// its feature, else the whole range is unsafe. So the sets contain the exact unsafe sets; the
// plan is judged by the exact timed test all the same (solve()).
#include <limits>
#include <vector>

#include "psoplan/geometry/motion.h"
#include "psoplan/geometry/stop.h"

namespace psoplan {

struct TimeInterval {
  double lo = 0, hi = 0;  // closed; hi may be +inf
};
using TimeSet = std::vector<TimeInterval>;  // sorted, disjoint

inline constexpr double kUnsafeMargin = 1e-9;

// The departure times tau >= 0 at which a robot of radius r leaving a at tau and moving straight
// to b, arriving at tau + duration (duration 0 and a == b: standing at a at tau), comes closer
// than r to the obstacle at some time of [tau, tau + duration].
//
// Why intervals: on one piece of the motion, the robot seen from the obstacle is an affine
// function of (tau, s) (s the time since departure), so its distance to a convex feature (an
// edge, a circle's centre) is convex in (tau, s); minimised over s, it stays convex in tau, and
// the times it is below r form one interval, found by golden-section search and bisection. A
// polygon's interior adds the gaps between those intervals in which the robot is inside.
// `poll` (optional) ticks per piece of the motion: a long motion is a long loop, which a time
// limit must be able to end (Stopped).
TimeSet unsafe_departures(const MovingObstacle& obstacle, double r, Point a, Point b, double duration,
                          StopPoll* poll = nullptr);

// The least distance, rounded, from the robot moving straight from a to b (a.t <= b.t) to the
// obstacle as it moves (0 when the robot is inside it): a filter for the swarm's fitness, which
// decides exactly (timed_segment_clears) when this is within a band of r. Pieces of the motion
// in which the obstacle's box stays farther than `reach` from the segment's are skipped: +inf
// when all are. Only the pieces within [a.t, b.t] are visited (binary search on the keys);
// `poll` (optional) ticks per piece.
double timed_segment_distance(const MovingObstacle& obstacle, TimedPoint a, TimedPoint b,
                              double reach = std::numeric_limits<double>::infinity(), StopPoll* poll = nullptr);

// The union of sets, sorted and merged.
TimeSet merged(TimeSet set);
// [0, inf) minus the set: the safe times.
TimeSet safe_times(const TimeSet& unsafe);

}  // namespace psoplan
