#pragma once
// InputError and OutputError live in the geometry layer (solve and validate throw them too).
#include "psoplan/geometry/errors.h"
