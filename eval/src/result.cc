// Summary metrics (result.h): the scalars of summary.json by dotted name.
#include "touchdown/eval/result.h"

#include <cmath>
#include <nlohmann/json.hpp>

namespace touchdown::eval {
namespace {

void Flatten(const nlohmann::json& j, const std::string& prefix,
             std::map<std::string, double>* out) {
  for (auto it = j.begin(); it != j.end(); ++it) {
    const std::string name = prefix.empty() ? it.key() : prefix + "." + it.key();
    if (name == "wall_time") continue;
    if (it->is_object()) {
      Flatten(*it, name, out);
    } else if (it->is_number()) {
      (*out)[name] = it->get<double>();
    } else if (it->is_null()) {
      (*out)[name] = std::nan("");
    }
  }
}

}  // namespace

std::map<std::string, double> SummaryMetrics(const sim::SimulationSummary& summary) {
  std::map<std::string, double> out;
  Flatten(nlohmann::json::parse(summary.ToJson()), "", &out);
  return out;
}

}  // namespace touchdown::eval
