#include "touchdown/identify/fit_result.h"

#include <cmath>
#include <nlohmann/json.hpp>
#include <sstream>

#include "touchdown/core/error.h"
#include "touchdown/core/yaml_reader.h"

namespace touchdown::identify {
namespace {
nlohmann::ordered_json Number(double v) {
  return std::isfinite(v) ? nlohmann::ordered_json(v) : nlohmann::ordered_json();
}
}  // namespace

const ParameterEstimate& FitResult::Parameter(const std::string& path) const {
  for (const ParameterEstimate& p : parameters)
    if (p.path == path) return p;
  TD_CHECK(false, "no parameter " + path);
  return parameters.front();
}

std::string FitResult::BriefReport() const {
  std::ostringstream s;
  s << method << ": " << termination << " after " << iterations << " iterations";
  if (simulations > 0) s << ", " << simulations << " simulations";
  s << ", cost " << touchdown::FormatNumber(initial_cost) << " -> " << touchdown::FormatNumber(cost)
    << " (reduced chi2 " << touchdown::FormatNumber(reduced_chi2) << "), condition number "
    << touchdown::FormatNumber(condition_number) << ", wall "
    << touchdown::FormatNumber(std::round(wall_time * 1000) / 1000) << " s\n";
  for (const ParameterEstimate& p : parameters) {
    s << "  " << p.path << " = " << touchdown::FormatNumber(p.value);
    if (std::isfinite(p.std_error)) s << " +- " << touchdown::FormatNumber(p.std_error);
    if (p.at_bound) s << " (at a bound)";
    s << "  (initial " << touchdown::FormatNumber(p.initial) << ")\n";
  }
  for (const auto& [c, v] : rms) s << "  rms " << c << " " << touchdown::FormatNumber(v) << "\n";
  s << "  identifiable: " << (identifiable ? "true" : "false");
  if (!identifiable) s << " (" << identifiable_reason << ")";
  return s.str();
}

std::string FitResult::ToJson() const {
  nlohmann::ordered_json j;
  j["method"] = method;
  nlohmann::ordered_json params = nlohmann::ordered_json::object();
  for (const ParameterEstimate& p : parameters) {
    nlohmann::ordered_json e;
    e["value"] = Number(p.value);
    e["std_error"] = Number(p.std_error);
    e["initial"] = Number(p.initial);
    e["lower"] = Number(p.lower);
    e["upper"] = Number(p.upper);
    e["at_bound"] = p.at_bound;
    params[p.path] = e;
  }
  j["parameters"] = params;
  nlohmann::ordered_json corr = nlohmann::ordered_json::array();
  for (const std::vector<double>& row : correlation) {
    nlohmann::ordered_json r = nlohmann::ordered_json::array();
    for (double v : row) r.push_back(Number(v));
    corr.push_back(r);
  }
  j["correlation"] = corr;
  j["cost"] = Number(cost);
  j["initial_cost"] = Number(initial_cost);
  j["residuals"] = residuals;
  j["reduced_chi2"] = Number(reduced_chi2);
  nlohmann::ordered_json r = nlohmann::ordered_json::object();
  for (const auto& [c, v] : rms) r[c] = Number(v);
  j["rms"] = r;
  j["termination"] = termination;
  j["message"] = message;
  j["identifiable"] = identifiable;
  if (!identifiable) j["identifiable_reason"] = identifiable_reason;
  j["condition_number"] = Number(condition_number);
  j["iterations"] = iterations;
  j["simulations"] = simulations;
  j["wall_time"] = Number(wall_time);
  return j.dump(2) + "\n";
}

}  // namespace touchdown::identify
