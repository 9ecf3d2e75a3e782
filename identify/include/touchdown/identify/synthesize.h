#pragma once
/// Synthetic test-bed data (docs/identify.md): turns a simulated record (a `simulate` output's
/// timeseries.csv, or a run in memory) into a measured-like record with a chosen sample rate,
/// channel subset, sensor noise (Gaussian, per channel) and offset (per channel), seeded. For
/// tests, demos, and planning a test campaign (which sensors make which parameter identifiable).
#include <map>
#include <string>
#include <vector>

#include "touchdown/identify/measured_data.h"
#include "touchdown/sim/problem_spec.h"
#include "touchdown/sim/simulator.h"

namespace touchdown::identify {

struct SynthesizeOptions {
  double sample_rate = 0;                ///< Hz; 0: the record's own samples
  std::vector<std::string> channels;     ///< kept channels, in this order; empty: all
  std::map<std::string, double> noise;   ///< channel -> noise standard deviation (unit)
  std::map<std::string, double> offset;  ///< channel -> constant sensor offset (unit)
  unsigned seed = 1;                     ///< of the noise (std::mt19937)
  double from = 0;                       ///< s, first time kept
  double to = 1e300;                     ///< s, last time kept
  /// False with the reason for unknown channels in noise/offset/channels, or bad values.
  bool IsValid(const MeasuredData& record, std::string* why) const;
};

/// The measured-like record. Resampling (sample_rate > 0) interpolates the record with PCHIP;
/// the noise is drawn row by row, channel by channel, so a seed gives the same file everywhere.
/// Throws InputError when !options.IsValid(record).
MeasuredData Synthesize(const MeasuredData& record, const SynthesizeOptions& options);

/// Runs the drop of `spec` in memory and returns every channel at its output samples (the
/// record a `simulate` run writes to timeseries.csv); `summary` (may be null) gets the summary.
MeasuredData SimulateRecord(const sim::ProblemSpec& spec, sim::SimulationSummary* summary);

/// CSV text (`time,<channel>,...`, shortest round-trip numbers).
std::string ToCsv(const MeasuredData& data);

}  // namespace touchdown::identify
