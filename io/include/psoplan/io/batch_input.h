#pragma once
// The items of a batch: scenario files, directories of them, and queries CSV rows.
#include <cstddef>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "psoplan/geometry/primitives.h"
#include "psoplan/io/world_io.h"

namespace psoplan {

// The caller's names of the options expand_batch_inputs's messages name: the CLI passes its
// flags (--obstacles ...), Python its keywords. The defaults are the C++ names.
struct BatchInputNames {
  std::string obstacles_file = "obstacles_file", movers_file = "movers_file";
  std::string start = "start", goal = "goal", robot_radius = "robot_radius", robot_speed = "robot_speed";  // FileOverrides'
};

struct BatchItem {
  std::size_t index = 0;  // position in the whole input, before sharding
  std::string id;         // unique: the scenario path, or "<csv>:<row>" (data rows from 1)
  std::string name;       // unique output file name without extension: "env1", "queries-3"
  std::string scenario;   // a scenario (or polygon / GeoJSON) file, or empty for a query
  // a query row: obstacles file (resolved against the CSV's folder), start, goal, radius, bounds
  std::string obstacles;
  Point start, goal;
  double radius = 0;
  std::optional<Box> bounds;
  std::string row_text;   // the row as written (part of the item's input hash)
  bool parsed = false;    // start, goal and radius were read (or given on the command line)
  std::vector<std::pair<std::string, std::string>> columns;  // extra CSV columns, carried along
  std::string error;  // a row that could not be read: the item is bad input
};

// Expands INPUT arguments in order: a directory gives its *.json files (sorted), a *.csv file
// its rows, anything else is a scenario file (or a polygon / GeoJSON file). A CSV's header
// needs obstacles,start_x,start_y,goal_x,goal_y,radius, except the columns `overrides` give
// (their values replace the rows'); xmin,ymin,xmax,ymax (all four) are optional bounds.
// `obstacles_file` (relative to the working folder) stands in for the obstacles column of
// every CSV; a CSV that has the column as well is refused, as neither may win silently, and so
// are an `obstacles_file` that cannot be read and one given with no CSV among the inputs.
// Throws InputError for a CSV without the required header or a missing input; its message
// calls the options by `names`.
std::vector<BatchItem> expand_batch_inputs(const std::vector<std::string>& inputs,
                                           const FileOverrides& overrides = {},
                                           const std::string& obstacles_file = {},
                                           const BatchInputNames& names = {});

}  // namespace psoplan
