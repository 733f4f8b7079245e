#pragma once
// psoplan: exact, collision-free paths for a disk robot among polygon and circle obstacles.
// The whole public API in one header:
//   World (geometry/world.h): obstacles, robot radius, bounds, the lazily built C-space;
//   solve / validate (planner/solve.h): the one pipeline, statuses that say what happened;
//   planner_infos (planner/parameters.h): every planner and its parameters;
//   readers and writers (io/): scenarios, polygon and GeoJSON files, WKT, SVG, JSON reports.
// CGAL stays inside the libraries: no CGAL header is needed to use these.
#include "psoplan/geometry/configuration_space.h"
#include "psoplan/geometry/primitives.h"
#include "psoplan/geometry/validation.h"
#include "psoplan/geometry/world.h"
#include "psoplan/io/batch_input.h"
#include "psoplan/io/errors.h"
#include "psoplan/io/files.h"
#include "psoplan/io/geojson.h"
#include "psoplan/io/obstacle_file.h"
#include "psoplan/io/prepared_world.h"
#include "psoplan/io/report.h"
#include "psoplan/io/svg.h"
#include "psoplan/io/wkt.h"
#include "psoplan/io/world_io.h"
#include "psoplan/planner/grid_lines.h"
#include "psoplan/planner/parameters.h"
#include "psoplan/planner/solve.h"
#include "psoplan/version.h"  // PSOPLAN_VERSION, the project() version of CMakeLists.txt
