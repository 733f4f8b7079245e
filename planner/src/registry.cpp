// The planner registry: every planner declares its name and parameters in its own file
// (a *_registration() function) and is listed here once.
#include <cmath>
#include <cstdio>
#include <optional>

#include "psoplan/planner/planner.h"

namespace psoplan {

PlannerRegistration pso_registration();         // pso_planner.cpp
PlannerRegistration visibility_registration();  // visibility_planner.cpp
PlannerRegistration paper_registration();       // paper_planner.cpp
PlannerRegistration sipp_registration();        // sipp_planner.cpp

const std::vector<PlannerRegistration>& planner_registrations() {
  static const std::vector<PlannerRegistration> all{
      pso_registration(),  // the default
      visibility_registration(),
      paper_registration(),
      sipp_registration(),
  };
  return all;
}

const PlannerRegistration* find_planner_registration(const std::string& name) {
  for (const PlannerRegistration& r : planner_registrations())
    if (r.info.name == name) return &r;
  return nullptr;
}

const PlannerRegistration* optimum_planner_registration() {
  for (const PlannerRegistration& r : planner_registrations())
    if (r.info.capabilities.returns_optimum) return &r;
  return nullptr;
}

std::string planners_that(bool PlannerCapabilities::*capability) {
  std::string names;
  for (const PlannerInfo& p : planner_infos())
    if (p.capabilities.*capability) names += (names.empty() ? "" : " or ") + p.name;
  return names;
}

const std::vector<PlannerInfo>& planner_infos() {
  static const std::vector<PlannerInfo> infos = [] {
    std::vector<PlannerInfo> out;
    for (const PlannerRegistration& r : planner_registrations()) out.push_back(r.info);
    return out;
  }();
  return infos;
}

const PlannerInfo* find_planner_info(const std::string& name) {
  const PlannerRegistration* r = find_planner_registration(name);
  return r ? &r->info : nullptr;
}

const ParameterSpec* PlannerInfo::find(const std::string& parameter) const {
  for (const ParameterSpec& s : parameters)
    if (s.name == parameter) return &s;
  return nullptr;
}

std::string PlannerInfo::parameter_names() const {
  std::string names;
  for (const ParameterSpec& s : parameters) names += (names.empty() ? "" : ", ") + s.name;
  return names;
}

std::string unknown_planner_fault(const std::string& name) {
  std::string known;
  for (const PlannerInfo& p : planner_infos()) known += (known.empty() ? "" : ", ") + p.name;
  return "unknown planner " + name + " (known: " + known + ")";
}

namespace {

std::string number(double v) {
  if (std::abs(v) == kMaxCoordinate) return v < 0 ? "-1e150" : "1e150";
  char b[32];
  std::snprintf(b, sizeof b, "%.15g", v);
  return b;
}

const char* type_name(ParameterType t) {
  return t == ParameterType::boolean ? "a boolean" : t == ParameterType::integer ? "an integer" : "a number";
}

// The value as a double when the spec's type takes it (an integer is a number too).
std::optional<double> numeric(const ParameterSpec& spec, const ParameterValue& v) {
  if (spec.type == ParameterType::boolean) return std::nullopt;
  if (const auto* i = std::get_if<std::int64_t>(&v)) return static_cast<double>(*i);
  if (const auto* u = std::get_if<std::uint64_t>(&v)) return static_cast<double>(*u);
  if (const auto* d = std::get_if<double>(&v))
    if (spec.type == ParameterType::real || (std::floor(*d) == *d && std::isfinite(*d))) return *d;
  return std::nullopt;
}

}  // namespace

std::string parameter_fault(const PlannerInfo& planner, const ParameterValues& values) {
  for (const auto& [name, value] : values) {
    const ParameterSpec* spec = planner.find(name);
    if (!spec) {
      const std::string known = planner.parameter_names();
      return "the " + planner.name + " planner has no parameter " + name +
             (known.empty() ? " (it takes none)" : " (it takes " + known + ")");
    }
    if (spec->type == ParameterType::boolean) {
      if (!std::holds_alternative<bool>(value)) return name + ": expected a boolean";
      continue;
    }
    const std::optional<double> v = numeric(*spec, value);
    if (!v) return name + ": expected " + type_name(spec->type);
    const bool low = spec->min_exclusive ? !(*v > spec->min) : !(*v >= spec->min);
    if (low || !(*v <= spec->max)) return name + ": " + format_parameter(value) + " is outside " + format_range(*spec);
  }
  return "";
}

std::string format_parameter(const ParameterValue& value) {
  if (const auto* b = std::get_if<bool>(&value)) return *b ? "true" : "false";
  if (const auto* i = std::get_if<std::int64_t>(&value)) return std::to_string(*i);
  if (const auto* u = std::get_if<std::uint64_t>(&value)) return std::to_string(*u);
  return number(std::get<double>(value));
}

std::string format_range(const ParameterSpec& spec) {
  if (spec.type == ParameterType::boolean) return "true/false";
  if (spec.min <= -kMaxCoordinate && spec.max >= kMaxCoordinate) return "any, of magnitude at most 1e150";
  return (spec.min_exclusive ? "(" : "[") + number(spec.min) + ", " + number(spec.max) + "]";
}

}  // namespace psoplan
