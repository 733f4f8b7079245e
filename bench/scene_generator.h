#pragma once
// Seeded random scenes for the benchmarks: convex polygons, circles, concave L and U shapes,
// and (every fourth scene) a cup around the start that opens away from the goal.
#include <cstdint>
#include <string>
#include <vector>

#include "psoplan/io/world_io.h"

namespace psoplan::bench {

std::vector<Problem> random_scenes(int count, std::uint64_t seed);
std::vector<Problem> paper_scenes(const std::string& data_dir);

}  // namespace psoplan::bench
