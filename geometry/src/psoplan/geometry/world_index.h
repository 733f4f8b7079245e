#pragma once
// Internal: the exact judge's spatial index of a world's obstacles (path_validator.h), made on
// the first call (thread-safe) and kept by the world.
#include "psoplan/geometry/path_validator.h"
#include "psoplan/geometry/world.h"

namespace psoplan {

const JudgeIndex& judge_index_of(const World& world);

}  // namespace psoplan
