#pragma once
/// Where the samples of a run go. Simulate() does no file I/O: it hands every output sample to a
/// SampleSink, if one is given (none = no samples kept; the metrics are computed online either
/// way). Sinks: CsvSampleSink (timeseries.csv, timeseries_writer.h), SampleRecorder (in memory,
/// below), or any class of the caller's.
///
/// Call sequence of one run: Begin(channels) once, then Sample(t, values) for each output sample
/// in increasing t, then End() once (also when the run fails). An exception thrown by a sink ends
/// the run with status failed and the exception's text in the summary's message.
#include <cstddef>
#include <string>
#include <vector>

namespace touchdown::sim {

class SampleSink {
 public:
  virtual ~SampleSink() = default;

  /// Times (s) at which this sink wants its samples, ascending, finite, >= 0; empty (the
  /// default) = the run's output grid t_k = k / simulation.sample_rate. Read once, before
  /// Begin. Requested times beyond the end of the run are not sampled.
  virtual std::vector<double> SampleTimes() const { return {}; }

  /// The channel names of every Sample() call (without `time`), e.g. "BB1.x", "rotor.speed".
  virtual void Begin(const std::vector<std::string>& channels) = 0;
  /// One sample: time t (s) and `n` channel values (units per channel, docs/outputs.md) in
  /// Begin's order; `values` is valid only during the call.
  virtual void Sample(double t, const double* values, size_t n) = 0;
  /// After the last sample (flush, close).
  virtual void End() {}
};

/// Keeps samples in memory: every output sample or only those at chosen times, all channels or
/// only chosen ones. Reusable: Begin() clears what an earlier run recorded. One recorder per run
/// (not thread-safe; give each concurrent run its own).
class SampleRecorder : public SampleSink {
 public:
  SampleRecorder() = default;

  /// Record only at these times (s; ascending, finite, >= 0). The simulator evaluates its dense
  /// output at exactly these times. Empty (the default) = every output sample.
  void set_times(std::vector<double> times) { times_ = std::move(times); }
  /// Record only these channels, in this order. Empty (the default) = all channels. A name that
  /// is not a channel of the run makes Begin throw (the run then fails with that message).
  void set_channels(std::vector<std::string> names) { wanted_ = std::move(names); }

  std::vector<double> SampleTimes() const override { return times_; }
  void Begin(const std::vector<std::string>& channels) override;
  void Sample(double t, const double* values, size_t n) override;

  /// Recorded channel names (the chosen ones, or all), in column order.
  const std::vector<std::string>& channels() const { return names_; }
  /// Sample times, s (size()).
  const std::vector<double>& time() const { return time_; }
  /// Values row-major: value(i, c) = values()[i * channels().size() + c].
  const std::vector<double>& values() const { return values_; }
  size_t size() const { return time_.size(); }  ///< number of recorded samples
  double value(size_t sample, size_t channel) const {
    return values_[sample * names_.size() + channel];
  }
  /// Column index of a recorded channel; throws InputError (with a close name) if absent.
  size_t ChannelIndex(const std::string& name) const;
  /// One channel over all samples (size()).
  std::vector<double> Column(const std::string& name) const;

 private:
  std::vector<double> times_;
  std::vector<std::string> wanted_;
  std::vector<std::string> names_;
  std::vector<size_t> source_;  // recorded column c <- channel source_[c]
  std::vector<double> time_, values_;
};

}  // namespace touchdown::sim
