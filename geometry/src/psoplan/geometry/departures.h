#pragma once
// Internal: exact facts about departures, for sipp's unsafe departure times (planner/src/
// unsafe_times.cpp), which finds them in floating point and certifies them with these: a robot
// leaving a at time tau and moving straight to b, arriving at tau + duration, against one convex
// feature of a moving obstacle during one piece of its motion. Decided in rationals (GMP); the
// offsets are interpolated exactly from the motion's keys.
#include "psoplan/geometry/primitives.h"

namespace psoplan {

// A convex feature of an obstacle as written: the segment u-w (u == w: a point), grown by
// `reach` (a circle's radius; 0 for a polygon's edge).
struct ObstacleFeature {
  Point u, w;
  double reach = 0;
};
// One piece of a motion: between key times ka < kb, with the offsets there. ka = -inf: before the
// first key (the offset stays at_kb); kb = +inf: after the last (it stays at_ka).
struct MotionSpan {
  double ka = 0, kb = 0;
  Point at_ka, at_kb;
};
struct Departure {
  Point a, b;
  double duration = 0;  // >= 0; 0 with a == b: standing at a
};

// Departing at tau, is the robot (radius r) at distance >= r from the grown feature all through
// the part of its move that falls in the span? (True when no part does.)
bool departure_clears(const ObstacleFeature& f, const MotionSpan& span, const Departure& d, double r, double tau);
// Is every departure in [lo, hi] clear? Decided on the whole set of relative positions those
// departures take (an affine image of a convex polygon of (tau, time since departure)).
bool departures_clear(const ObstacleFeature& f, const MotionSpan& span, const Departure& d, double r, double lo,
                      double hi);
// Departing at tau, does the robot's centre start (its first moment in the span) strictly
// inside the polygon obstacle `shape` as written?
bool departure_starts_inside(const Obstacle& shape, const MotionSpan& span, const Departure& d, double tau);

}  // namespace psoplan
