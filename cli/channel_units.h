#pragma once
/// Units of the channels of timeseries.csv (docs/outputs.md), for the sidecar file
/// DIR/timeseries.units.json that `simulate` writes beside it.
#include <nlohmann/json.hpp>
#include <numbers>
#include <string>
#include <vector>

#include "touchdown/sim/channel.h"

namespace touchdown::cli {

/// rpm per rad/s (speeds are rad/s in every output; the console and the report show rpm).
inline constexpr double kRadPerSecToRpm = 60.0 / (2.0 * std::numbers::pi);

/// {"columns": [{"name", "unit", "description"}...], provenance added by the caller}: one
/// column per name of `header` (timeseries.csv's), "time" in s, every other from the run's
/// channels (touchdown::sim::Channels(model): units and descriptions come from the force
/// elements); "" for a name that is not a channel.
nlohmann::json TimeseriesUnitsJson(const std::vector<std::string>& header,
                                   const std::vector<sim::ChannelInfo>& channels);

/// The header (column names) of a CSV file; empty when it cannot be read.
std::vector<std::string> ReadCsvHeader(const std::string& path);

}  // namespace touchdown::cli
