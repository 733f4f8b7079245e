#pragma once
// The items of a batch: scenario files, directories of them, and queries CSV rows.
#include <cstddef>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "psoplan/geometry/primitives.h"

namespace psoplan {

struct BatchItem {
  std::size_t index = 0;  // position in the whole input, before sharding
  std::string id;         // unique: the scenario path, or "<csv>:<row>"
  std::string scenario;   // a scenario file, or empty for a query
  // a query row: obstacles file (resolved against the CSV's folder), start, goal, radius
  std::string obstacles;
  Point start, goal;
  double radius = 0;
  std::vector<std::pair<std::string, std::string>> columns;  // extra CSV columns, carried along
  std::string error;  // a row that could not be read: the item is bad input
};

// Expands INPUT arguments in order: a directory gives its *.json files (sorted), a *.csv file
// its rows, anything else is a scenario file. Throws InputError for a CSV without the
// required header (obstacles,start_x,start_y,goal_x,goal_y,radius) or a missing input.
std::vector<BatchItem> expand_batch_inputs(const std::vector<std::string>& inputs);

}  // namespace psoplan
