#pragma once
// psoplan geometry: obstacles, the exact configuration space, the exact path validator.
#include "psoplan/geometry/configuration_space.h"
#include "psoplan/geometry/corner_graph.h"
#include "psoplan/geometry/margin_escape.h"
#include "psoplan/geometry/path_validator.h"
#include "psoplan/geometry/polygon_validity.h"
#include "psoplan/geometry/predicates.h"
#include "psoplan/geometry/primitives.h"
#include "psoplan/geometry/validation.h"
#include "psoplan/geometry/world.h"
