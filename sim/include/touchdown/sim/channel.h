#pragma once
/// One output channel of a run (a column of timeseries.csv after `time`): its name, its unit
/// and a one-line description. The force elements declare their channels (docs/elements.md);
/// timeseries.units.json is written from these.
#include <string>

namespace touchdown::sim {

struct ChannelInfo {
  std::string name;         ///< e.g. "BB1.x", "rotor.speed"
  std::string unit;         ///< SI unit, e.g. "m", "N", "rad", "rad/s"
  std::string description;  ///< one line, e.g. "rotor spin speed"
};

}  // namespace touchdown::sim
