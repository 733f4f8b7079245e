#pragma once
#include <vector>

#include "psoplan/geometry/configuration_space.h"

namespace psoplan::detail {

using Piece = std::vector<Point>;

// Convex pieces (counter-clockwise, original vertices) whose union is the closed polygon.
std::vector<Piece> convex_pieces(const Polygon& polygon);

// piece (+) kgon, exactly, then rounded outward to a double convex polygon that contains it by
// construction (see grow_piece). Returns false when the result has no interior.
bool grow_piece(const Piece& piece, const std::vector<Point>& kgon, ConvexCell& cell);

// Test hook: is grow_piece's exact sum (the edges merged by angle) the convex hull of all the
// vertex sums, vertex for vertex, counter-clockwise?
bool sum_matches_hull(const Piece& piece, const std::vector<Point>& kgon);
// Test hook: does grow_piece's outward-rounded cell contain the exact sum, every vertex checked
// in exact arithmetic?
bool cell_contains_exact_sum(const Piece& piece, const std::vector<Point>& kgon);

struct Seam {
  Point a, b;
};

struct CellSet {
  std::vector<ConvexCell> cells;
  // Point robot only: piece edges inside an obstacle (partition diagonals). Their relative
  // interiors lie in the obstacle's interior but on no cell's open interior.
  std::vector<Seam> seams;
};

// One cell per convex piece of every obstacle (circles: the k-gon around radius R + r).
// inscribed: the k-gon inside the disk instead (a C-space contained in the true one: lower bounds).
CellSet build_cells(const std::vector<Obstacle>& obstacles, double robot_radius, int disk_sides,
                    bool inscribed = false);

}  // namespace psoplan::detail
