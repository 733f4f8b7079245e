#pragma once
#include <vector>

#include "psoplan/geometry/configuration_space.h"

namespace psoplan::detail {

using Piece = std::vector<Point>;

// Convex pieces (counter-clockwise, original vertices) whose union is the closed polygon.
std::vector<Piece> convex_pieces(const Polygon& polygon);

// piece (+) kgon, exactly, then rounded outward to a double convex polygon and certified in
// exact arithmetic to contain it. Returns false when the result has no interior.
bool grow_piece(const Piece& piece, const std::vector<Point>& kgon, ConvexCell& cell);

// One cell per convex piece of every obstacle (circles: the k-gon around radius R + r).
std::vector<ConvexCell> build_cells(const std::vector<Obstacle>& obstacles, double robot_radius,
                                    int disk_sides);

}  // namespace psoplan::detail
