#include "report_timeseries.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <limits>
#include <memory>
#include <numbers>
#include <optional>

#include "channel_units.h"
#include "report_csv.h"
#include "report_data.h"
#include "touchdown/core/error.h"

namespace touchdown::cli::report {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr size_t kBlockBytes = size_t{1} << 20;  // read 1 MiB at a time

// Radial BB names: components of type "bb" in model.json; without it, every <name> with
// <name>.x, <name>.y and <name>.force columns (AMBs have no force channel).
std::vector<std::string> BearingNames(const std::vector<std::string>& names,
                                      const nlohmann::ordered_json* model) {
  std::vector<std::string> out;
  auto has = [&names](const std::string& n) { return FindColumn(names, n) >= 0; };
  if (model && model->contains("components") && (*model)["components"].is_object()) {
    for (const auto& [name, c] : (*model)["components"].items())
      if (c.is_object() && c.value("type", "") == "bb" && has(name + ".x") && has(name + ".y"))
        out.push_back(name);
    return out;
  }
  for (const std::string& n : names)
    if (n.size() > 2 && n.compare(n.size() - 2, 2, ".x") == 0) {
      const std::string base = n.substr(0, n.size() - 2);
      if (has(base + ".y") && has(base + ".force")) out.push_back(base);
    }
  return out;
}

}  // namespace

// ---------------------------------------------------------------------------------------------
// EnvelopeDecimator

EnvelopeDecimator::EnvelopeDecimator(size_t max_points) : max_points_(max_points) {}

void EnvelopeDecimator::Add(double t, double v, double speed) {
  const KeptSample p{n_, t, v, speed};
  if (n_ == 0) first_ = p;
  last_ = p;
  // Width 1: one point per bucket; wider: up to two.
  auto budget = [this] {
    return width_ == 1 ? std::max<size_t>(2, max_points_) : std::max<size_t>(1, max_points_ / 2);
  };
  while (n_ % width_ == 0 && buckets_.size() >= budget()) Merge();
  if (n_ % width_ == 0) {
    Bucket b;
    b.lo = b.hi = p;
    b.finite = !std::isnan(v);
    buckets_.push_back(b);
    max_buckets_ = std::max(max_buckets_, buckets_.size());
  } else {
    Bucket& b = buckets_.back();
    if (!std::isnan(v)) {
      if (!b.finite) {
        b.lo = b.hi = p;
        b.finite = true;
      } else {
        if (v < b.lo.v) b.lo = p;
        if (v > b.hi.v) b.hi = p;
      }
    }
  }
  ++n_;
}

void EnvelopeDecimator::Merge() {
  size_t k = 0;
  for (size_t i = 0; i < buckets_.size(); i += 2, ++k) {
    Bucket m = buckets_[i];
    if (i + 1 < buckets_.size()) {
      const Bucket& b = buckets_[i + 1];
      if (m.finite && b.finite) {
        if (b.lo.v < m.lo.v) m.lo = b.lo;  // ties: the earlier sample
        if (b.hi.v > m.hi.v) m.hi = b.hi;
      } else if (b.finite) {
        m = b;
      }
    }
    buckets_[k] = m;
  }
  buckets_.resize(k);
  width_ *= 2;
}

std::vector<KeptSample> EnvelopeDecimator::Kept() const {
  std::vector<KeptSample> out;
  if (n_ == 0) return out;
  out.reserve(2 * buckets_.size() + 2);
  auto push = [&out](const KeptSample& s) {
    if (out.empty() || out.back().index < s.index) out.push_back(s);
  };
  push(first_);
  for (const Bucket& b : buckets_) {
    const bool lo_first = b.lo.index <= b.hi.index;
    push(lo_first ? b.lo : b.hi);
    push(lo_first ? b.hi : b.lo);
  }
  push(last_);
  return out;
}

// ---------------------------------------------------------------------------------------------
// OrbitSampler

OrbitSampler::OrbitSampler(size_t windows, size_t points, size_t values)
    : windows_(std::max<size_t>(1, windows)),
      points_(std::max<size_t>(2, points)),
      values_(values) {}

void OrbitSampler::Add(double t, const double* values) {
  const size_t runs = windows_ * kRunsPerWindow;
  if (n_ / stride_ >= runs) {  // a run beyond the budget: halve the runs
    while (n_ / stride_ >= runs) stride_ *= 2;
    size_t k = 0;
    for (size_t j = 0; j < index_.size(); ++j) {
      if (!InRun(index_[j], stride_)) continue;
      index_[k] = index_[j];
      std::copy_n(data_.begin() + j * (1 + values_), 1 + values_,
                  data_.begin() + k * (1 + values_));
      ++k;
    }
    index_.resize(k);
    data_.resize(k * (1 + values_));
  }
  if (InRun(n_, stride_)) {
    index_.push_back(n_);
    data_.push_back(t);
    data_.insert(data_.end(), values, values + values_);
    max_stored_ = std::max(max_stored_, index_.size());
  }
  last_t_ = t;
  ++n_;
}

std::vector<OrbitSampler::Window> OrbitSampler::Windows() const {
  std::vector<Window> out;
  const size_t w_count = std::min(windows_, n_);
  std::vector<size_t> start(w_count + 1, n_);
  for (size_t w = 0; w < w_count; ++w) {
    const size_t b = w * n_ / w_count;
    start[w] = std::min(n_, (b + stride_ - 1) / stride_ * stride_);
  }
  for (size_t w = 0; w < w_count; ++w) {
    Window win;
    win.begin = start[w];
    win.next = std::max(start[w], start[w + 1]);
    win.end = std::min(win.next, win.begin + points_);
    if (win.begin >= win.end) continue;
    win.window_end = win.next < n_ ? Time(win.next) : last_t_;
    out.push_back(win);
  }
  return out;
}

size_t OrbitSampler::Find(size_t i) const {
  const auto it = std::lower_bound(index_.begin(), index_.end(), i);
  TD_CHECK(it != index_.end() && *it == i,
           "OrbitSampler: sample " + std::to_string(i) + " is not stored");
  return static_cast<size_t>(it - index_.begin());
}

double OrbitSampler::Time(size_t i) const { return data_[Find(i) * (1 + values_)]; }

double OrbitSampler::Value(size_t i, size_t k) const {
  return data_[Find(i) * (1 + values_) + 1 + k];
}

// ---------------------------------------------------------------------------------------------
// ReadTimeseriesForDisplay

TimeseriesDisplay ReadTimeseriesForDisplay(const std::string& path,
                                           const nlohmann::ordered_json* model, double drop_time,
                                           size_t max_points, size_t orbit_windows) {
  TimeseriesDisplay out;
  std::unique_ptr<std::FILE, int (*)(std::FILE*)> file(std::fopen(path.c_str(), "rb"),
                                                       &std::fclose);
  if (!file) throw touchdown::InputError("report: cannot read " + path);

  // Set from the header.
  bool header = true;
  int time_col = -1, speed_col = -1;
  std::vector<bool> numeric;
  std::vector<std::optional<EnvelopeDecimator>> envelope;  // per column (none: time, text)
  std::vector<std::string> bearings;
  std::vector<int> orbit_cols;  // x, y column of each bearing
  const size_t points = std::max<size_t>(2, max_points / std::max<size_t>(1, orbit_windows));
  std::optional<OrbitSampler> whole, after_drop;  // orbits from row 0 / from the drop on
  std::vector<double> orbit_values, row;

  auto on_header = [&](const CsvRecord& rec) {
    for (size_t c = 0; c < rec.size(); ++c) out.names.push_back(rec[c]);
    time_col = FindColumn(out.names, "time");
    if (time_col < 0)
      throw touchdown::InputError(
          "report: " + path + ": expected a numeric `time` column (docs/outputs.md), found none");
    speed_col = FindColumn(out.names, "rotor.speed");
    numeric.assign(out.names.size(), true);
    envelope.resize(out.names.size());
    for (size_t c = 0; c < out.names.size(); ++c)
      if (static_cast<int>(c) != time_col) envelope[c].emplace(max_points);
    bearings = BearingNames(out.names, model);
    for (const std::string& bb : bearings) {
      orbit_cols.push_back(FindColumn(out.names, bb + ".x"));
      orbit_cols.push_back(FindColumn(out.names, bb + ".y"));
    }
    orbit_values.resize(orbit_cols.size());
    row.resize(out.names.size());
    whole.emplace(orbit_windows, points, orbit_cols.size());
  };

  auto on_record = [&](const CsvRecord& rec, int line) {
    if (header) {
      on_header(rec);
      header = false;
      return;
    }
    if (rec.size() != out.names.size())
      throw touchdown::InputError("report: " + path + ":" + std::to_string(line) + ": expected " +
                                  std::to_string(out.names.size()) +
                                  " fields (as in the header), found " +
                                  std::to_string(rec.size()));
    for (size_t c = 0; c < rec.size(); ++c) {
      row[c] = kNaN;
      if (!rec[c].empty() && !ParseCsvNumber(rec[c], &row[c])) {
        row[c] = kNaN;
        if (numeric[c] && static_cast<int>(c) == time_col)
          throw touchdown::InputError("report: " + path + ":" + std::to_string(line) +
                                      ": expected a numeric `time` column (docs/outputs.md), found "
                                      "text");
        numeric[c] = false;
        envelope[c].reset();  // a text column is not drawn
      }
    }
    const double t = row[time_col];
    const double speed = speed_col >= 0 ? row[speed_col] : kNaN;
    for (size_t c = 0; c < rec.size(); ++c)
      if (envelope[c]) envelope[c]->Add(t, row[c], speed);
    for (size_t k = 0; k < orbit_cols.size(); ++k) orbit_values[k] = row[orbit_cols[k]];
    if (!after_drop && !(t < drop_time)) {
      after_drop.emplace(orbit_windows, points, orbit_cols.size());
      out.max_orbit_samples = whole->max_stored();
      whole.reset();
    }
    (after_drop ? *after_drop : *whole).Add(t, orbit_values.data());
    if (out.rows == 0) out.t_first = t;
    out.t_last = t;
    ++out.rows;
  };

  CsvRecordParser parser;
  std::vector<char> block(kBlockBytes);
  size_t total = 0;
  char last = 0;
  while (true) {
    const size_t got = std::fread(block.data(), 1, block.size(), file.get());
    if (got == 0) break;
    size_t skip = 0;
    if (total == 0 && got >= 3 && block[0] == '\xEF' && block[1] == '\xBB' && block[2] == '\xBF')
      skip = 3;  // UTF-8 BOM
    total += got;
    last = block[got - 1];
    parser.Feed(block.data() + skip, got - skip, on_record);
  }
  if (std::ferror(file.get())) throw touchdown::InputError("report: cannot read " + path);
  if (total > 0 && last != '\n') {
    out.truncated = true;  // the last line is incomplete: dropped
  } else {
    parser.Finish(on_record);
  }
  if (header) {
    if (out.truncated) return out;  // not even a whole header line
    throw touchdown::InputError("report: " + path +
                                ": expected a header line, found an empty file");
  }

  // The page's data.
  const bool rpm = speed_col >= 0 && numeric[speed_col];
  for (size_t c = 0; c < out.names.size(); ++c) {
    if (!envelope[c]) continue;
    out.max_buckets = std::max(out.max_buckets, envelope[c]->max_buckets());
    nlohmann::ordered_json ts = nlohmann::ordered_json::array(),
                           ys = nlohmann::ordered_json::array(),
                           rs = nlohmann::ordered_json::array();
    for (const KeptSample& s : envelope[c]->Kept()) {
      ts.push_back(RoundForDisplay(s.t));
      ys.push_back(RoundForDisplay(s.v));
      if (rpm) rs.push_back(RoundForDisplay(s.speed * kRadPerSecToRpm));
    }
    out.channels[out.names[c]] = {{"t", std::move(ts)}, {"y", std::move(ys)}};
    if (rpm) out.channels[out.names[c]]["rpm"] = std::move(rs);
  }
  const OrbitSampler& orbit = after_drop ? *after_drop : *whole;
  out.max_orbit_samples = std::max(out.max_orbit_samples, orbit.max_stored());
  out.orbit_bound = orbit.StoredBound();
  const std::vector<OrbitSampler::Window> windows = orbit.Windows();
  for (size_t b = 0; b < bearings.size(); ++b) {
    nlohmann::ordered_json list = nlohmann::ordered_json::array();
    for (const OrbitSampler::Window& w : windows) {
      nlohmann::ordered_json x = nlohmann::ordered_json::array(),
                             y = nlohmann::ordered_json::array();
      for (size_t i = w.begin; i < w.end; ++i) {
        x.push_back(RoundForDisplay(orbit.Value(i, 2 * b)));
        y.push_back(RoundForDisplay(orbit.Value(i, 2 * b + 1)));
      }
      list.push_back({{"t0", RoundForDisplay(orbit.Time(w.begin))},
                      {"t1", RoundForDisplay(orbit.Time(w.end - 1))},
                      {"window_end", RoundForDisplay(w.window_end)},
                      {"x", std::move(x)},
                      {"y", std::move(y)}});
    }
    out.orbits[bearings[b]] = {{"windows", std::move(list)}};
  }
  return out;
}

}  // namespace touchdown::cli::report
