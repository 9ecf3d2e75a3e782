#include "touchdown/identify/synthesize.h"

#include <algorithm>
#include <cmath>
#include <random>
#include <sstream>

#include "simulation_adapter.h"
#include "touchdown/core/error.h"
#include "touchdown/core/yaml_reader.h"

namespace touchdown::identify {
namespace {
constexpr double kMaxSynthesizedRows = 2e7;  // 20 million samples per channel
}  // namespace

bool SynthesizeOptions::IsValid(const MeasuredData& record, std::string* why) const {
  const auto fail = [&](const std::string& m) {
    if (why) *why = m;
    return false;
  };
  if (record.rows() == 0) return fail(record.file + " has no samples");
  const auto known = [&](const std::string& c) { return record.Find(c) >= 0; };
  const auto unknown = [&](const std::string& what, const std::string& c) {
    std::string hint = touchdown::DidYouMeanHint(c, record.channels);
    return fail(what + ": '" + c + "' is not a channel of " + record.file +
                (hint.empty() ? "" : " (" + hint + ")"));
  };
  for (const std::string& c : channels)
    if (!known(c)) return unknown("channels", c);
  for (const auto& [c, s] : noise) {
    if (!known(c)) return unknown("noise", c);
    if (!(s >= 0) || !std::isfinite(s)) return fail("noise of " + c + " must be a number >= 0");
  }
  for (const auto& [c, s] : offset) {
    if (!known(c)) return unknown("offset", c);
    if (!std::isfinite(s)) return fail("offset of " + c + " must be finite");
  }
  if (!(sample_rate >= 0) || !std::isfinite(sample_rate)) return fail("sample rate must be >= 0");
  if (!(to > from)) return fail("'to' must be after 'from'");
  // Resampling makes (span x rate) rows in memory: bounded like a simulation's record.
  const double span = std::min(to, record.time.back()) - std::max(from, record.time.front());
  if (sample_rate > 0 && span > 0 && span * sample_rate > kMaxSynthesizedRows)
    return fail("sample rate " + touchdown::FormatNumber(sample_rate) + " Hz over " +
                touchdown::FormatNumber(span) + " s gives more than " +
                touchdown::FormatNumber(kMaxSynthesizedRows) +
                " rows (expected a rate that a sensor records; lower it or shorten the window)");
  return true;
}

MeasuredData Synthesize(const MeasuredData& record, const SynthesizeOptions& o) {
  std::string why;
  if (!o.IsValid(record, &why)) throw touchdown::InputError("synthesize: " + why);
  MeasuredData out;
  out.file = "synthetic";
  out.channels = o.channels.empty() ? record.channels : o.channels;
  const double t0 = std::max(o.from, record.time.front());
  const double t1 = std::min(o.to, record.time.back());
  if (o.sample_rate > 0) {
    const long k0 = static_cast<long>(std::ceil(t0 * o.sample_rate - 1e-9));
    const long k1 = static_cast<long>(std::floor(t1 * o.sample_rate + 1e-9));
    for (long k = k0; k <= k1; ++k) out.time.push_back(k / o.sample_rate);
  } else {
    for (double t : record.time)
      if (t >= t0 && t <= t1) out.time.push_back(t);
  }
  if (out.time.empty())
    throw touchdown::InputError("synthesize: no sample of " + record.file + " (" +
                                touchdown::FormatNumber(record.time.front()) + " to " +
                                touchdown::FormatNumber(record.time.back()) +
                                " s) lies in the window " + touchdown::FormatNumber(o.from) +
                                " to " + touchdown::FormatNumber(o.to) +
                                " s (expected a window that overlaps the record)");
  for (const std::string& c : out.channels) {
    if (o.sample_rate > 0) {
      out.columns.push_back(ChannelInterpolant(record, c).At(out.time));
    } else {
      const std::vector<double>& src = record.Column(c);
      std::vector<double> col;
      for (int i = 0; i < record.rows(); ++i)
        if (record.time[i] >= t0 && record.time[i] <= t1) col.push_back(src[i]);
      out.columns.push_back(std::move(col));
    }
  }
  std::mt19937 rng(o.seed);
  std::normal_distribution<double> gauss(0.0, 1.0);
  std::vector<double> sigma(out.channels.size(), 0.0), bias(out.channels.size(), 0.0);
  for (size_t c = 0; c < out.channels.size(); ++c) {
    if (const auto it = o.noise.find(out.channels[c]); it != o.noise.end()) sigma[c] = it->second;
    if (const auto it = o.offset.find(out.channels[c]); it != o.offset.end()) bias[c] = it->second;
  }
  for (size_t i = 0; i < out.time.size(); ++i)
    for (size_t c = 0; c < out.channels.size(); ++c)
      if (sigma[c] > 0 || bias[c] != 0)
        out.columns[c][i] += bias[c] + (sigma[c] > 0 ? sigma[c] * gauss(rng) : 0.0);
  return out;
}

MeasuredData SimulateRecord(const sim::ProblemSpec& spec, sim::SimulationSummary* summary) {
  MeasuredData d;
  internal::SampledRun run = internal::SimulateAll(spec, &d.channels);
  if (summary) *summary = run.summary;
  d.file = spec.source_file.empty() ? "simulation" : spec.source_file;
  d.time = std::move(run.time);
  d.columns = std::move(run.columns);
  return d;
}

std::string ToCsv(const MeasuredData& d) {
  std::ostringstream s;
  s << "time";
  for (const std::string& c : d.channels) s << "," << c;
  s << "\n";
  for (size_t i = 0; i < d.time.size(); ++i) {
    s << touchdown::FormatNumber(d.time[i]);
    for (const std::vector<double>& col : d.columns) s << "," << touchdown::FormatNumber(col[i]);
    s << "\n";
  }
  return s.str();
}

}  // namespace touchdown::identify
