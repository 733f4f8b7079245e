#pragma once
// Internal: when a robot moving along a straight edge (or standing still) meets a moving
// obstacle: the departure times to avoid, for the safe-interval search (sipp_planner.cpp).
//
// Found in floating point (the disk grown by kUnsafeMargin of the scene's scale, each interval
// widened as much) and certified exactly (departures.h): no departure outside an interval meets
// its feature, else the whole range is unsafe. So the sets contain the exact unsafe sets; the
// plan is judged by the exact timed test all the same (solve()).
#include <limits>
#include <optional>
#include <vector>

#include "psoplan/geometry/motion.h"
#include "psoplan/geometry/stop.h"

namespace psoplan {

struct TimeInterval {
  double lo = 0, hi = 0;  // closed; hi may be +inf
};
using TimeSet = std::vector<TimeInterval>;  // sorted, disjoint

inline constexpr double kUnsafeMargin = 1e-9;

// A mover's pieces (before its first key, between keys, after its last) in a tree of the boxes
// its shape sweeps over them: an edge asks only the pieces whose box comes near it, so a mover
// far from the route, or 20,000 keys that never come near, cost a few box tests. Built once per
// search (O(keys)).
class MotionIndex {
 public:
  explicit MotionIndex(const MovingObstacle& m);
  // The pieces (0 before the first key ... keys after the last) whose swept box comes within
  // `reach` of the box of a and b, in time order (rounded: reach must hold a margin over it).
  std::vector<std::size_t> near(Point a, Point b, double reach) const;
  // The largest |dx|, |dy| of the motion's keys (what motion_scale would walk every key for).
  double largest_offset() const { return largest_offset_; }

 private:
  void build(std::size_t node, std::size_t lo, std::size_t hi, const std::vector<Box>& swept);
  void collect(std::size_t node, std::size_t lo, std::size_t hi, const Box& query, std::vector<std::size_t>& out) const;
  std::size_t pieces_;
  double largest_offset_ = 0;
  std::vector<Box> nodes_;  // node k's children: 2k + 1, 2k + 2; node 0 covers every piece
};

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
// `index` (optional, made from `obstacle`) visits only the pieces that come near the edge;
// `searched` (optional) counts the pieces searched (near the edge: the costly ones).
TimeSet unsafe_departures(const MovingObstacle& obstacle, double r, Point a, Point b, double duration,
                          StopPoll* poll = nullptr, const MotionIndex* index = nullptr, std::size_t* searched = nullptr);

// The least distance, rounded, from the robot moving straight from a to b (a.t <= b.t) to the
// obstacle as it moves (0 when the robot is inside it): a filter for the swarm's fitness, which
// decides exactly (timed_segment_clears) when this is within a band of r. Pieces of the motion
// in which the obstacle's box stays farther than `reach` from the segment's are skipped: +inf
// when all are. Only the pieces within [a.t, b.t] are visited (binary search on the keys);
// `poll` (optional) ticks per piece.
double timed_segment_distance(const MovingObstacle& obstacle, TimedPoint a, TimedPoint b,
                              double reach = std::numeric_limits<double>::infinity(), StopPoll* poll = nullptr);

// The rounded verdict on the robot moving straight from a to b against the obstacle, where
// timed_segment_distance decides it: true when it stays farther than r by a clear band, false
// when it comes nearer by that band, nullopt in between (the exact test, timed_segment_clears,
// decides there). The planners' filter in front of the exact test.
std::optional<bool> clearance_beyond_band(const MovingObstacle& obstacle, double r, TimedPoint a, TimedPoint b,
                                          StopPoll* poll = nullptr);

// The union of sets, sorted and merged.
TimeSet merged(TimeSet set);
// [0, inf) minus the set: the safe times.
TimeSet safe_times(const TimeSet& unsafe);

}  // namespace psoplan
