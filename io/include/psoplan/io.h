#pragma once
// psoplan io: scenarios in, WKT / SVG / JSON out.
#include "psoplan/io/batch_input.h"
#include "psoplan/io/errors.h"
#include "psoplan/io/files.h"
#include "psoplan/io/geojson.h"
#include "psoplan/io/obstacle_file.h"
#include "psoplan/io/prepared_world.h"
#include "psoplan/io/report.h"
#include "psoplan/io/suggest.h"
#include "psoplan/io/svg.h"
#include "psoplan/io/wkt.h"
#include "psoplan/io/world_io.h"
