#pragma once
// SVG 1.1 figures in the style of the paper's Figs. 4-7: y up, axes in world units.
#include <string>
#include <vector>

#include "psoplan/geometry/configuration_space.h"
#include "psoplan/io/scenario.h"
#include "psoplan/planner/grid_lines.h"

namespace psoplan {

struct Figure {
  const Scenario* scenario = nullptr;
  const ConfigurationSpace* cspace = nullptr;  // outlined when given
  const std::vector<Point>* path = nullptr;    // drawn in red when given
  const std::vector<GridLine>* grid = nullptr;  // drawn when given (--show-grid)
  std::string title;
  // Drawn in red instead of `path` when given: segments, and arcs as SVG arc commands.
  const CurvedPath* curve = nullptr;
};

std::string render_svg(const Figure& figure);

// Best cost per iteration (NaN: no feasible particle yet), optionally on a log scale.
std::string render_convergence_svg(const std::vector<double>& series, const std::string& title,
                                   bool log_scale);

}  // namespace psoplan
