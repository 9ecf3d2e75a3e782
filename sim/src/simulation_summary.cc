// SimulationSummary: JSON (docs/outputs.md), brief report, metric lookup by name.
#include <cstdio>
#include <nlohmann/json.hpp>
#include <sstream>

#include "touchdown/sim/simulator.h"

namespace touchdown::sim {
namespace {

nlohmann::json Optional(const std::optional<double>& v) {
  return v ? nlohmann::json(*v) : nlohmann::json(nullptr);
}

nlohmann::json SummaryJson(const SimulationSummary& s) {
  nlohmann::json j;
  j["status"] = ToString(s.status);
  j["message"] = s.message;
  j["drop_time"] = s.drop_time;
  j["vval"] = s.vval;
  nlohmann::json windows = nlohmann::json::object();
  for (const auto& [name, list] : s.vval_windows) {
    nlohmann::json arr = nlohmann::json::array();
    for (const auto& w : list)
      arr.push_back({{"t_start", w.t_start}, {"t_end", w.t_end}, {"vval", w.vval}});
    windows[name] = arr;
  }
  j["vval_windows"] = windows;
  j["vval_max"] = s.vval_max;
  nlohmann::json first = nlohmann::json::object();
  for (const auto& [name, t] : s.first_contact_time) first[name] = Optional(t);
  j["first_contact_time"] = first;
  j["peak_force"] = s.peak_force;
  nlohmann::json whirl = nlohmann::json::object();
  for (const auto& [name, w] : s.whirl)
    whirl[name] = {{"contact_fraction", w.contact_fraction}, {"frequency_hz", w.frequency_hz}};
  j["whirl"] = whirl;
  j["stop_time"] = Optional(s.stop_time);
  j["speed_final"] = s.speed_final;
  j["wall_time"] = s.wall_time;
  j["steps"] = s.steps;
  j["end_time"] = s.end_time;
  j["samples"] = s.samples;
  j["output_samples"] = s.output_samples;
  j["energy"] = {
      {"friction", s.energy_friction},           {"contact_damping", s.energy_contact_damping},
      {"other_damping", s.energy_other_damping}, {"input_work", s.energy_input},
      {"mechanical_change", s.energy_change},    {"balance_error", s.energy_balance_error}};
  return j;
}

}  // namespace

std::string SimulationSummary::ToJson() const { return SummaryJson(*this).dump(2); }

std::string SimulationSummary::BriefReport() const {
  std::ostringstream o;
  o << "touchdown simulate: " << ToString(status) << " (" << message << ") at t = " << end_time
    << " s, " << steps << " steps, " << samples << " samples, wall " << wall_time << " s\n";
  o << "  vval_max " << vval_max << " 1/s";
  for (const auto& [name, v] : vval) o << ", vval." << name << " " << v;
  o << "\n  peak force:";
  for (const auto& [name, f] : peak_force) o << " " << name << " " << f << " N";
  o << "\n  speed final " << speed_final << " rad/s";
  if (stop_time) o << ", stopped at " << *stop_time << " s";
  o << "\n";
  return o.str();
}

double SimulationSummary::Metric(const std::string& name) const {
  const nlohmann::json j = SummaryJson(*this);
  const nlohmann::json* node = &j;
  std::string path;
  std::istringstream in(name);
  std::string part;
  while (std::getline(in, part, '.')) {
    path += (path.empty() ? "" : ".") + part;
    if (!node->is_object() || !node->contains(part))
      throw InputError("metric '" + name + "': no summary value at '" + path +
                       "' (expected a number from summary.json, e.g. vval_max, vval.<BB>, "
                       "peak_force.<BB or ABB>, whirl.<BB>.frequency_hz, stop_time)");
    node = &(*node)[part];
  }
  if (node->is_null()) return std::nan("");
  if (!node->is_number())
    throw InputError("metric '" + name + "': expected a number, found " +
                     std::string(node->type_name()));
  return node->get<double>();
}

}  // namespace touchdown::sim
