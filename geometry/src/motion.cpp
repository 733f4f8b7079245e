#include "psoplan/geometry/motion.h"

#include <algorithm>
#include <sstream>

#include "psoplan/geometry/number_text.h"

namespace psoplan {
namespace {

std::string number(double v) {
  std::ostringstream o;
  o.precision(17);
  o << v;
  return o.str();
}

}  // namespace

const char* after_arrival_name(AfterArrival a) { return a == AfterArrival::leave ? "leave" : "stay"; }

std::optional<AfterArrival> after_arrival_from(const std::string& word) {
  if (word == "stay") return AfterArrival::stay;
  if (word == "leave") return AfterArrival::leave;
  return std::nullopt;
}

std::string speed_fault(double v) {
  if (acceptable_speed(v)) return "";
  return "must be a finite number in [1e-100, 1e150], not " + shortest_text(v) +
         " (see docs/formats.md, Speeds and times)";
}

std::string motion_fault(const Motion& motion) {
  if (motion.empty()) return "motion: needs at least one [t, dx, dy]";
  for (std::size_t i = 0; i < motion.size(); ++i) {
    const MotionKey& k = motion[i];
    const std::string at = "motion[" + std::to_string(i) + "]: ";
    for (double v : {k.t, k.dx, k.dy})
      if (!acceptable_magnitude(v)) return at + "not a finite number of magnitude at most 1e150";
    if (i > 0 && !(motion[i - 1].t < k.t))
      return at + "time " + number(k.t) + " is not after " + number(motion[i - 1].t) +
             " (times must increase strictly)";
  }
  return "";
}

Point offset_at(const Motion& motion, double t) {
  if (motion.empty()) return {0, 0};
  if (t <= motion.front().t) return {motion.front().dx, motion.front().dy};
  if (t >= motion.back().t) return {motion.back().dx, motion.back().dy};
  // the first key at or after t (binary search: a figure asks at every frame of a long motion)
  const std::size_t i = static_cast<std::size_t>(
      std::partition_point(motion.begin() + 1, motion.end(), [t](const MotionKey& k) { return k.t < t; }) -
      motion.begin());
  const MotionKey& a = motion[i - 1];
  const MotionKey& b = motion[i];
  const double u = (t - a.t) / (b.t - a.t);
  return {a.dx + u * (b.dx - a.dx), a.dy + u * (b.dy - a.dy)};
}

Obstacle translated(const Obstacle& shape, Point d) {
  Obstacle o = shape;
  o.circle.center = {o.circle.center.x + d.x, o.circle.center.y + d.y};
  for (Polygon& p : o.polygons) {
    for (Point& q : p.outer) q = {q.x + d.x, q.y + d.y};
    for (Ring& h : p.holes)
      for (Point& q : h) q = {q.x + d.x, q.y + d.y};
  }
  return o;
}

Point position_at(const TimedPath& path, double t) {
  if (path.empty()) return {0, 0};
  if (t <= path.front().t) return path.front().p();
  if (t >= path.back().t) return path.back().p();
  std::size_t i = 1;
  while (path[i].t < t) ++i;
  const TimedPoint& a = path[i - 1];
  const TimedPoint& b = path[i];
  const double u = (t - a.t) / (b.t - a.t);  // a.t < t <= b.t: no division by 0
  return {a.x + u * (b.x - a.x), a.y + u * (b.y - a.y)};
}

std::vector<Point> timed_points(const TimedPath& path) {
  std::vector<Point> points;
  points.reserve(path.size());
  for (const TimedPoint& q : path) points.push_back(q.p());
  return points;
}

}  // namespace psoplan
