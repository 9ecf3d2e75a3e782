// SampleRecorder: in-memory sink (touchdown/sim/sample_sink.h).
#include "touchdown/sim/sample_sink.h"

#include <algorithm>

#include "touchdown/core/error.h"
#include "touchdown/core/yaml_reader.h"  // DidYouMeanHint

namespace touchdown::sim {
namespace {
std::string Hint(const std::string& name, const std::vector<std::string>& names) {
  const std::string h = DidYouMeanHint(name, names);
  return h.empty() ? "" : "; " + h;
}
}  // namespace

void SampleRecorder::Begin(const std::vector<std::string>& channels) {
  time_.clear();
  values_.clear();
  source_.clear();
  if (wanted_.empty()) {
    names_ = channels;
    for (size_t c = 0; c < channels.size(); ++c) source_.push_back(c);
    return;
  }
  names_ = wanted_;
  for (const std::string& name : wanted_) {
    const auto it = std::find(channels.begin(), channels.end(), name);
    if (it == channels.end())
      throw InputError("SampleRecorder: no channel '" + name + "' in this run" +
                       Hint(name, channels));
    source_.push_back(static_cast<size_t>(it - channels.begin()));
  }
}

void SampleRecorder::Sample(double t, const double* values, size_t n) {
  time_.push_back(t);
  for (const size_t c : source_) {
    TD_CHECK(c < n, "SampleRecorder: fewer values than channels");
    values_.push_back(values[c]);
  }
}

size_t SampleRecorder::ChannelIndex(const std::string& name) const {
  const auto it = std::find(names_.begin(), names_.end(), name);
  if (it == names_.end())
    throw InputError("SampleRecorder: no recorded channel '" + name + "'" + Hint(name, names_));
  return static_cast<size_t>(it - names_.begin());
}

std::vector<double> SampleRecorder::Column(const std::string& name) const {
  const size_t c = ChannelIndex(name);
  std::vector<double> out(size());
  for (size_t i = 0; i < size(); ++i) out[i] = value(i, c);
  return out;
}

}  // namespace touchdown::sim
