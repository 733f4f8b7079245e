#pragma once
// psoplan: exact, collision-free paths for a disk robot among polygon and circle obstacles.
// The whole public API in one header. It sits in the source tree's top-level include/, above the
// libraries it gathers, and is installed as PREFIX/include/psoplan/psoplan.h beside version.h;
// target psoplan::psoplan (find_package(psoplan)) links everything it declares.
//   geometry.h: World (obstacles, robot radius, bounds, the lazily built C-space), the verdicts;
//   planner.h: solve / validate (statuses that say what happened), planner_infos (every planner
//     and its parameters), the paper's grid lines, a plan's trace (grid lines, convergence, swarm);
//   io.h: the file formats: scenarios, polygon and GeoJSON files, WKT, prepared worlds, reports;
//   figures.h: SVG figures of a world and its paths, of convergence, of a swarm at work;
//   batch/batch.h: many queries on worker threads into a results folder (resume, shards, merge).
// CGAL stays inside the libraries: no CGAL header is needed to use these.
#include "psoplan/batch/batch.h"
#include "psoplan/figures.h"
#include "psoplan/geometry.h"
#include "psoplan/io.h"
#include "psoplan/planner.h"
#include "psoplan/version.h"  // PSOPLAN_VERSION, the project() version of CMakeLists.txt
