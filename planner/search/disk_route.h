#pragma once
// The shortest route for the true disk: A* over the tangent graph (tangent_graph.h), and the
// exactly valid polyline and curve that stand for it. Internal to the planner library.
#include "psoplan/geometry/stop.h"
#include <cstdint>
#include <functional>
#include <optional>
#include <vector>

#include "psoplan/geometry/configuration_space.h"
#include "psoplan/search/tangent_graph.h"
#include "psoplan/planner/solve.h"

namespace psoplan {

// start, then the circles it turns round (each: arrive at `from`, sweep `swept` radians towards
// `side`), then the goal. Angles on the graph's grown circles.
struct DiskRoute {
  struct Turn {
    std::uint32_t circle = 0;
    int side = 1;
    double from = 0, swept = 0;
    Point arrive, leave;  // the rounded tangent points on the grown circle
  };
  std::vector<Turn> turns;
  double length = 0;  // on the grown circles (the search's cost)
};

// Lazy A*: a state is the tangent segment the route arrived by; its exact test, and the test of
// the arc before it (when not its circle's whole exposed arc is free), run when the offer is
// first taken from the queue. `tests` counts segment and arc tests. When `stop` says so (asked
// as lazy_astar asks it) it ends with nullopt and `timed_out` set.
std::optional<DiskRoute> shortest_disk_route(const ConfigurationSpace& cs, const TangentGraph& graph, Point start,
                                             Point goal, long long& tests, const Stop& stop, bool& timed_out);

// The route on the true circles (radius r, R + r): its exact length lies in [lower, upper].
LengthBounds true_route_length(const TangentGraph& graph, const DiskRoute& route, Point start, Point goal);

// Arcs circumscribed by tangent pieces of half-angle <= h: start, arc vertices, goal.
// round_of (optional): per segment, k + 1 when it is a piece of the arc round circle k (the
// exact test: TangentGraph::arc_piece_free, none inside an isolated circle's ring), 0 for a
// tangent segment (the exact test: the C-space's). Through a door exactly 2r wide the pieces
// next to it lie exactly on its line (turn_polyline); nullopt when that line holds no double there.
// With `refine` (the exact test of a piece of the arc round circle k), each arc is cut finer
// where a piece is blocked (turn_polyline); its pieces are then tested already (round_of:
// kArcPieceTested), and nullopt when one stays blocked.
using ArcPieceTest = std::function<bool(std::size_t, Point, Point)>;
inline constexpr std::uint32_t kArcPieceTested = 0xffffffffu;
std::optional<std::vector<Point>> route_polyline(const TangentGraph& graph, const DiskRoute& route, Point start,
                                                 Point goal, double h,
                                                 std::vector<std::uint32_t>* round_of = nullptr,
                                                 const ArcPieceTest* refine = nullptr);
// The half-angle that keeps route_polyline within `tolerance` (relative) of the route's length.
double half_angle_for(const TangentGraph& graph, const DiskRoute& route, double tolerance);
// The route as tangent segments and CIRCULARSTRING-style arcs (tiny arcs as one vertex).
CurvedPath route_curve(const TangentGraph& graph, const DiskRoute& route, Point start, Point goal);

}  // namespace psoplan
