#pragma once
/// Units of the channels of timeseries.csv (docs/outputs.md), for the sidecar file
/// DIR/timeseries.units.json that `simulate` writes beside it.
#include <nlohmann/json.hpp>
#include <numbers>
#include <string>
#include <vector>

namespace touchdown::cli {

/// rpm per rad/s (speeds are rad/s in every output; the console and the report show rpm).
inline constexpr double kRadPerSecToRpm = 60.0 / (2.0 * std::numbers::pi);

/// Unit of one channel by its name: "time" s; "<BB|AMB>.x|y" m; "<ABB|AMB>.z" m; "*.force" N;
/// "<ABB>.tilt" rad; "*.speed" and "<BB>.inner_race_speed" rad/s; "" when unknown.
std::string ChannelUnit(const std::string& name);

/// One-line description of a channel ("" when unknown).
std::string ChannelDescription(const std::string& name);

/// {"columns": [{"name", "unit", "description"}...], provenance added by the caller}.
nlohmann::json TimeseriesUnitsJson(const std::vector<std::string>& header);

/// The header (column names) of a CSV file; empty when it cannot be read.
std::vector<std::string> ReadCsvHeader(const std::string& path);

}  // namespace touchdown::cli
