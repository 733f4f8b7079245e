#pragma once
// Internal to the libraries: a plan report as a JSON value, for the batch, which adds its own
// fields to each line (plan_report_json, report.h, is this value as text).
#include <nlohmann/json.hpp>

#include "psoplan/io/report.h"

namespace psoplan {

nlohmann::json plan_report_object(const PlanReport& report);

}  // namespace psoplan
