#pragma once
// psoplan geometry, the public part: obstacles and worlds, the exact configuration space, the
// validator's verdicts.
#include "psoplan/geometry/configuration_space.h"
#include "psoplan/geometry/errors.h"
#include "psoplan/geometry/number_text.h"
#include "psoplan/geometry/primitives.h"
#include "psoplan/geometry/validation.h"
#include "psoplan/geometry/world.h"
