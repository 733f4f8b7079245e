#pragma once
// The configuration space of a disk robot among obstacles: every obstacle grown by a regular
// k-gon that contains the robot disk (so the C-space is conservative), joined exactly.
#include <cstddef>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "psoplan/geometry/primitives.h"

namespace psoplan {

// What decides a point or segment: `disk`, the true disk (the k-gon cells are a certified filter:
// free in them is free; where a cell blocks, the exact distance to that cell's piece of the
// obstacle decides, >= r being free); `kgon`, the k-gon cells alone (conservative: they close
// gaps up to 2r / cos(pi / k) wide).
enum class CSpaceModel { disk, kgon };
const char* to_string(CSpaceModel model);  // "disk", "kgon"

struct CSpaceOptions {
  double robot_radius = 0;
  int disk_sides = 32;
  CSpaceModel cspace = CSpaceModel::disk;  // as WorldOptions::cspace, the CLI's --cspace, Python's cspace=
  // Model kgon only: grow by a k-gon inscribed in the disk. That C-space lies inside the true
  // one, so its shortest path is a certified lower bound on the true disk's (tests, benches).
  bool inscribed = false;
  std::optional<Box> bounds;  // the whole disk must stay inside
  bool spatial_index = true;  // a grid (or, for crowded cells, an R-tree) over the cells; false scans them all (a baseline)
};

// A convex polygon with double vertices, certified in exact arithmetic to contain one convex
// piece of one obstacle grown by the k-gon. The planner's tests run on these cells.
struct ConvexCell {
  std::vector<Point> vertices;  // counter-clockwise, no three collinear
  Box box;
  std::size_t obstacle = 0;  // index in the obstacle list
  std::vector<Point> piece;  // the convex piece of the polygon it grows (empty for a circle)
};

class ConfigurationSpace {
 public:
  // Obstacles must already be normalised (make_polygon / make_circle in world.h).
  ConfigurationSpace(const std::vector<Obstacle>& obstacles, const CSpaceOptions& options);
  ~ConfigurationSpace();
  ConfigurationSpace(ConfigurationSpace&&) noexcept;
  ConfigurationSpace& operator=(ConfigurationSpace&&) noexcept;

  // Exact tests, plus the bounds shrunk by r. Model disk: free exactly when the distance to
  // every obstacle is >= r. Model kgon: against the open interior of the cells (conservative:
  // a free point or segment keeps distance >= r from every obstacle).
  bool point_free(Point p) const;
  bool segment_free(Point a, Point b) const;

  const std::vector<ConvexCell>& cells() const;
  const std::vector<Obstacle>& obstacles() const;  // as given (a cell's `obstacle` indexes them)
  const CSpaceOptions& options() const;
  // Bounding box of all cells (and of the free box when bounds are given); empty if none.
  std::optional<Box> extent() const;
  // The region the robot centre must stay in (bounds shrunk by r, rounded inward exactly).
  std::optional<Box> free_box() const;
  // The polygon that replaces the disk of radius r (vertices relative to the centre).
  const std::vector<Point>& disk_polygon() const;

  // The exact C-space, computed on first use: CGAL minkowski_sum_2 of every obstacle with the
  // k-gon, joined with Boolean set operations. Vertices rounded to the nearest double.
  const std::vector<Polygon>& exact_union() const;

  // The C-space of the true disk, computed on first use (thread-safe): every polygon grown by
  // the disk of radius r (straight pieces: the edges offset by r, replaced by tangent segments
  // at most ~1e-10 (edge length + r) farther OUT; arcs: the exact circles of radius r around
  // the convex vertices), every circle as the exact circle of radius R + r, joined exactly
  // (CGAL circle-segment Boolean operations). It contains the true C-space. Vertices rounded
  // to double; an arc is given by its start, a point near its middle and its end, and turns at
  // most 180 degrees (see CurvePolygon). r = 0: the obstacles themselves. A strictly convex
  // polygon of 64 or more vertices, alone (its grown box meets no other obstacle's), is drawn
  // as its offset directly, in doubles (CGAL took 0.3 ms a vertex there).
  const std::vector<CurvePolygon>& disk_union() const;
  // What disk_union() drew otherwise, one line each (computes it): an obstacle whose slanted
  // edges' lengths span more than 2^41 (where CGAL's offset would not end) is grown by a
  // certified 64-gon (0.13 % of r beyond the disk at most) instead of the disk. Empty normally.
  const std::vector<std::string>& disk_union_warnings() const;

  // The C-space's convex vertices: every cell vertex outside every other cell, with its
  // neighbours in each cell it belongs to. Computed once, on first use (thread-safe).
  struct Corner {
    Point p;
    std::vector<std::pair<Point, Point>> neighbours;  // (previous, next) in each cell
  };
  const std::vector<Corner>& corners() const;

  // Every edge of the cells' `vertices` whose box comes within `reach` (on each axis) of box,
  // appended to out (a few farther ones too): for rounded objective terms, such as pso's
  // clearance reward. A cell of many vertices is searched through a grid of its edges, made on
  // first use (thread-safe).
  void cell_edges_near(const Box& box, double reach, std::vector<std::pair<Point, Point>>& out) const;

  double build_ms() const;

  // The cells (and seams) as bytes: a prepared world's payload (psoplan/io/prepared_world.h).
  // Host doubles, bit for bit.
  std::string cells_bytes() const;
  // A C-space made from cells_bytes() of an earlier one instead of building them: the same
  // cells, so the same answers, when the obstacles and options are the same (the prepared
  // world's fingerprint checks that). Throws std::invalid_argument for malformed bytes.
  static ConfigurationSpace from_cells_bytes(const std::vector<Obstacle>& obstacles, const CSpaceOptions& options,
                                             std::string_view bytes);

 private:
  ConfigurationSpace(const std::vector<Obstacle>& obstacles, const CSpaceOptions& options, const std::string_view* cells);
  struct Impl;
  std::unique_ptr<Impl> impl_;
  friend struct CSpaceInternals;  // what the planners' search reaches (internal: cspace_internals.h)
};

}  // namespace psoplan
