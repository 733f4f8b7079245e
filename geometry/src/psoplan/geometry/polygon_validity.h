#pragma once
#include <string>

#include "psoplan/geometry/primitives.h"

namespace psoplan {

// Cleans and checks a polygon read from user input, in exact predicates:
// drops repeated consecutive vertices; requires every ring to have >= 3 distinct vertices,
// every ring to be simple (no edge touches a non-adjacent edge, no spike that doubles back),
// holes strictly inside the shell and strictly apart from each other and from the shell.
// On success orients the shell counter-clockwise and holes clockwise and returns "";
// otherwise returns a short description of the first fault found.
std::string normalise_polygon(Polygon& polygon);

// The members of one MULTIPOLYGON (each already normalised) must not overlap or share a piece
// of edge; they may touch at points (as OGC requires). Returns "" or the first fault.
std::string multipolygon_fault(const std::vector<Polygon>& members);

}  // namespace psoplan
