#include "channel_units.h"

#include <fstream>

namespace touchdown::cli {
namespace {

bool EndsWith(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() &&
         s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

}  // namespace

std::string ChannelUnit(const std::string& n) {
  if (n == "time") return "s";
  if (EndsWith(n, "speed")) return "rad/s";
  if (EndsWith(n, ".force")) return "N";
  if (EndsWith(n, ".tilt")) return "rad";
  if (EndsWith(n, ".x") || EndsWith(n, ".y") || EndsWith(n, ".z")) return "m";
  return "";
}

std::string ChannelDescription(const std::string& n) {
  if (n == "time") return "simulated time";
  if (n == "rotor.speed") return "rotor spin speed";
  if (EndsWith(n, ".inner_race_speed")) return "spin speed of the backup bearing's inner race";
  if (n.find(".pad") != std::string::npos && EndsWith(n, ".force"))
    return "axial contact force on one pad of the axial backup bearing";
  if (EndsWith(n, ".force")) return "contact force magnitude on the rotor at this bearing";
  if (EndsWith(n, ".tilt")) return "tilt of the rotor's runner at the axial backup bearing";
  if (EndsWith(n, ".z")) return "axial displacement of the rotor at this component";
  if (EndsWith(n, ".x") || EndsWith(n, ".y"))
    return "lateral displacement of the rotor relative to the housing at this component";
  return "";
}

nlohmann::json TimeseriesUnitsJson(const std::vector<std::string>& header) {
  nlohmann::json cols = nlohmann::json::array();
  for (const std::string& n : header)
    cols.push_back({{"name", n}, {"unit", ChannelUnit(n)}, {"description", ChannelDescription(n)}});
  return {{"file", "timeseries.csv"}, {"columns", cols}};
}

std::vector<std::string> ReadCsvHeader(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::string line;
  std::vector<std::string> names;
  if (!std::getline(in, line)) return names;
  if (!line.empty() && line.back() == '\r') line.pop_back();
  size_t start = 0;
  while (true) {
    const size_t comma = line.find(',', start);
    names.push_back(
        line.substr(start, comma == std::string::npos ? std::string::npos : comma - start));
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  return names;
}

}  // namespace touchdown::cli
