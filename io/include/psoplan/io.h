#pragma once
// psoplan io, the public part: the file formats: scenarios, polygon and GeoJSON files, WKT,
// batch inputs, prepared worlds, JSON reports.
#include "psoplan/io/batch_input.h"
#include "psoplan/io/errors.h"
#include "psoplan/io/files.h"
#include "psoplan/io/geojson.h"
#include "psoplan/io/obstacle_file.h"
#include "psoplan/io/prepared_world.h"
#include "psoplan/io/report.h"
#include "psoplan/io/suggest.h"
#include "psoplan/io/wkt.h"
#include "psoplan/io/world_io.h"
