#include "report_data.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <limits>
#include <set>
#include <sstream>

#include "touchdown/sim/error.h"

namespace touchdown::cli::report {
namespace {

namespace fs = std::filesystem;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

std::string ReadFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw sim::InputError("report: cannot read " + path);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string Trim(const std::string& s) {
  const size_t b = s.find_first_not_of(" \t");
  if (b == std::string::npos) return "";
  const size_t e = s.find_last_not_of(" \t");
  return s.substr(b, e - b + 1);
}

// Parses a whole cell as a number (optional '+', nan, inf); false if it is not one.
bool ParseNumber(const std::string& cell, double* v) {
  const char* b = cell.data();
  const char* e = b + cell.size();
  if (b != e && *b == '+') ++b;
  if (b == e) return false;
  const auto r = std::from_chars(b, e, *v);
  return r.ec == std::errc() && r.ptr == e;
}

// Calls on_record(fields, line) for each record of CSV text (quotes, "" escapes, CRLF, blank
// lines skipped); `line` is the 1-based line where the record starts. `fields` is reused.
template <typename F>
void ForEachCsvRecord(const std::string& text, F&& on_record) {
  std::vector<std::string> record;
  std::string field;
  bool quoted = false, any = false;
  int line = 1, record_line = 1;
  size_t i = text.compare(0, 3, "\xEF\xBB\xBF") == 0 ? 3 : 0;
  auto end_record = [&] {
    if (any || !record.empty()) {
      record.push_back(Trim(field));
      on_record(record, record_line);
    }
    record.clear();
    field.clear();
    any = false;
  };
  for (; i < text.size(); ++i) {
    const char c = text[i];
    if (quoted) {
      if (c == '"' && i + 1 < text.size() && text[i + 1] == '"') {
        field += '"';
        ++i;
      } else if (c == '"') {
        quoted = false;
      } else {
        if (c == '\n') ++line;
        field += c;
      }
      continue;
    }
    if (c == '"') {
      quoted = any = true;
    } else if (c == ',') {
      record.push_back(Trim(field));
      field.clear();
      any = true;
    } else if (c == '\n' || c == '\r') {
      if (c == '\r' && i + 1 < text.size() && text[i + 1] == '\n') ++i;
      end_record();
      record_line = ++line;
    } else {
      field += c;
      if (c != ' ' && c != '\t') any = true;
    }
  }
  end_record();
}

nlohmann::ordered_json ReadJsonFile(const std::string& path) {
  const std::string text = ReadFile(path);
  try {
    return nlohmann::ordered_json::parse(text);
  } catch (const nlohmann::ordered_json::parse_error& e) {
    throw sim::InputError("report: " + path + " is not valid JSON: " + e.what());
  }
}

nlohmann::ordered_json Rounded(const std::vector<double>& v, const std::vector<size_t>& idx) {
  nlohmann::ordered_json a = nlohmann::ordered_json::array();
  for (size_t i : idx) a.push_back(RoundForDisplay(v[i]));
  return a;
}

// {t, y} per numeric channel, each decimated on its own.
nlohmann::ordered_json DecimatedChannels(const Table& t, int time_col, size_t max_points) {
  nlohmann::ordered_json channels = nlohmann::ordered_json::object();
  const std::vector<double>& time = t.numbers[time_col];
  for (size_t c = 0; c < t.names.size(); ++c) {
    if (static_cast<int>(c) == time_col || !t.IsNumeric(c)) continue;
    const std::vector<size_t> idx = DecimationIndices({&t.numbers[c]}, max_points);
    channels[t.names[c]] = {{"t", Rounded(time, idx)}, {"y", Rounded(t.numbers[c], idx)}};
  }
  return channels;
}

nlohmann::ordered_json TableJson(const Table& t) {
  nlohmann::ordered_json cols = nlohmann::ordered_json::array();
  for (size_t c = 0; c < t.names.size(); ++c) {
    nlohmann::ordered_json values = nlohmann::ordered_json::array();
    if (t.IsNumeric(c))
      for (double v : t.numbers[c]) values.push_back(v);
    else
      for (const std::string& s : t.text[c]) values.push_back(s);
    cols.push_back({{"name", t.names[c]}, {"numeric", t.IsNumeric(c)}, {"values", values}});
  }
  return {{"rows", t.rows}, {"columns", cols}};
}

// Radial BB names: components of type "bb" in model.json; without it, every <name> with
// <name>.x, <name>.y and <name>.force columns (AMBs have no force channel).
std::vector<std::string> BearingNames(const Table& t, const nlohmann::ordered_json* model) {
  std::vector<std::string> out;
  auto has = [&t](const std::string& n) { return t.Find(n) >= 0; };
  if (model && model->contains("components") && (*model)["components"].is_object()) {
    for (const auto& [name, c] : (*model)["components"].items())
      if (c.value("type", "") == "bb" && has(name + ".x") && has(name + ".y")) out.push_back(name);
    return out;
  }
  for (const std::string& n : t.names)
    if (n.size() > 2 && n.compare(n.size() - 2, 2, ".x") == 0) {
      const std::string base = n.substr(0, n.size() - 2);
      if (has(base + ".y") && has(base + ".force")) out.push_back(base);
    }
  return out;
}

nlohmann::ordered_json SimulationData(const std::string& dir, const nlohmann::ordered_json* model,
                                      const CollectOptions& o, bool has_summary, bool has_series) {
  nlohmann::ordered_json sim = nlohmann::ordered_json::object();
  if (has_summary) sim["summary"] = ReadJsonFile((fs::path(dir) / "summary.json").string());
  if (!has_series) return sim;
  const Table t = ReadCsv((fs::path(dir) / "timeseries.csv").string());
  const int tc = t.Find("time");
  if (tc < 0 || !t.IsNumeric(tc))
    throw sim::InputError("report: " + t.path + ": expected a numeric `time` column (SPEC sec. 3)");
  sim["samples"] = t.rows;
  sim["max_points"] = o.max_points;
  if (t.rows > 0) sim["time_range"] = {t.numbers[tc].front(), t.numbers[tc].back()};
  sim["channels"] = DecimatedChannels(t, tc, o.max_points);
  nlohmann::ordered_json orbits = nlohmann::ordered_json::object();
  for (const std::string& bb : BearingNames(t, model)) {
    const std::vector<double>& x = t.numbers[t.Find(bb + ".x")];
    const std::vector<double>& y = t.numbers[t.Find(bb + ".y")];
    std::vector<double> r(x.size());
    for (size_t i = 0; i < r.size(); ++i) r[i] = std::hypot(x[i], y[i]);
    const std::vector<size_t> idx = DecimationIndices({&x, &y, &r}, o.max_points);
    orbits[bb] = {
        {"t", Rounded(t.numbers[tc], idx)}, {"x", Rounded(x, idx)}, {"y", Rounded(y, idx)}};
  }
  sim["orbits"] = orbits;
  return sim;
}

}  // namespace

int Table::Find(const std::string& name) const {
  for (size_t i = 0; i < names.size(); ++i)
    if (names[i] == name) return static_cast<int>(i);
  return -1;
}

Table ReadCsv(const std::string& path) {
  Table t;
  t.path = path;
  const std::string text = ReadFile(path);
  // Pass 1: header, row count, field counts, which columns are numeric (nothing stored, so a
  // long timeseries.csv costs its numbers only, not a string per cell).
  bool header = true;
  std::vector<bool> numeric;
  ForEachCsvRecord(text, [&](const std::vector<std::string>& rec, int line) {
    if (header) {
      t.names = rec;
      numeric.assign(rec.size(), true);
      header = false;
      return;
    }
    if (rec.size() != t.names.size())
      throw sim::InputError("report: " + path + ":" + std::to_string(line) + ": expected " +
                            std::to_string(t.names.size()) + " fields (as in the header), found " +
                            std::to_string(rec.size()));
    double v;
    for (size_t c = 0; c < rec.size(); ++c)
      if (numeric[c] && !rec[c].empty() && !ParseNumber(rec[c], &v)) numeric[c] = false;
    ++t.rows;
  });
  if (header)
    throw sim::InputError("report: " + path + ": expected a header line, found an empty file");
  // Pass 2: numbers (NaN where empty or not a number) and the text of text columns.
  const size_t nc = t.names.size();
  t.numbers.assign(nc, std::vector<double>(t.rows, kNaN));
  t.text.assign(nc, {});
  for (size_t c = 0; c < nc; ++c)
    if (!numeric[c]) t.text[c].reserve(t.rows);
  size_t r = 0;
  header = true;
  ForEachCsvRecord(text, [&](const std::vector<std::string>& rec, int) {
    if (header) {
      header = false;
      return;
    }
    for (size_t c = 0; c < nc; ++c) {
      if (!rec[c].empty()) ParseNumber(rec[c], &t.numbers[c][r]);
      if (!numeric[c]) t.text[c].push_back(rec[c]);
    }
    ++r;
  });
  return t;
}

std::vector<size_t> DecimationIndices(const std::vector<const std::vector<double>*>& series,
                                      size_t max_points) {
  const size_t n = series.empty() ? 0 : series.front()->size();
  std::vector<size_t> idx;
  if (n <= std::max<size_t>(max_points, 2)) {
    idx.resize(n);
    for (size_t i = 0; i < n; ++i) idx[i] = i;
    return idx;
  }
  const size_t k = series.size();
  const size_t buckets = std::max<size_t>(1, max_points / (2 * k));
  idx.reserve(2 + 2 * k * buckets);
  idx.push_back(0);
  for (size_t b = 0; b < buckets; ++b) {
    const size_t lo = b * n / buckets, hi = (b + 1) * n / buckets;  // [lo, hi)
    bool any = false;
    for (const std::vector<double>* s : series) {
      size_t imin = lo, imax = lo;
      bool found = false;
      for (size_t i = lo; i < hi; ++i) {
        const double v = (*s)[i];
        if (std::isnan(v)) continue;
        if (!found || v < (*s)[imin]) imin = i;
        if (!found || v > (*s)[imax]) imax = i;
        found = true;
      }
      if (found) {
        idx.push_back(imin);
        idx.push_back(imax);
        any = true;
      }
    }
    if (!any) idx.push_back(lo);
  }
  idx.push_back(n - 1);
  std::sort(idx.begin(), idx.end());
  idx.erase(std::unique(idx.begin(), idx.end()), idx.end());
  return idx;
}

double RoundForDisplay(double v) {
  if (!std::isfinite(v) || v == 0) return v;
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return std::strtod(buf, nullptr);
}

std::string ExpectedFilesMessage() {
  return "summary.json and/or timeseries.csv (+ model.json) from `simulate -o DIR`, modes.json "
         "from `modes -o DIR`, sweep.csv from `sweep`, history.csv / result.json / best.yaml from "
         "`optimize`, result.json / fit.csv from `identify`";
}

nlohmann::ordered_json CollectReportData(const std::string& dir, const CollectOptions& o) {
  std::error_code ec;
  if (!fs::is_directory(dir, ec))
    throw sim::InputError("report: " + dir +
                          " is not a directory; expected an output directory with " +
                          ExpectedFilesMessage());
  const std::vector<std::string> known = {"summary.json", "timeseries.csv", "model.json",
                                          "modes.json",   "sweep.csv",      "history.csv",
                                          "result.json",  "best.yaml",      "fit.csv"};
  std::set<std::string> present;
  for (const std::string& f : known)
    if (fs::is_regular_file(fs::path(dir) / f, ec)) present.insert(f);
  auto has = [&present](const std::string& f) { return present.count(f) > 0; };
  auto path = [&dir](const std::string& f) { return (fs::path(dir) / f).string(); };

  nlohmann::ordered_json data;
  data["dir"] = dir;
  const fs::path canon = fs::weakly_canonical(fs::absolute(dir, ec), ec);
  data["dir_name"] = canon.filename().empty() ? canon.parent_path().filename().string()
                                              : canon.filename().string();
  data["files"] = nlohmann::ordered_json::array();
  for (const std::string& f : known)
    if (has(f)) data["files"].push_back(f);
  nlohmann::ordered_json kinds = nlohmann::ordered_json::array();

  if (has("model.json")) data["model"] = ReadJsonFile(path("model.json"));
  if (has("summary.json") || has("timeseries.csv")) {
    kinds.push_back("simulation");
    data["simulation"] = SimulationData(dir, data.contains("model") ? &data["model"] : nullptr, o,
                                        has("summary.json"), has("timeseries.csv"));
  }
  if (has("modes.json")) {
    kinds.push_back("modes");
    data["modes"] = ReadJsonFile(path("modes.json"));
  }
  if (has("sweep.csv")) {
    kinds.push_back("sweep");
    data["sweep"] = TableJson(ReadCsv(path("sweep.csv")));
  }
  nlohmann::ordered_json result;
  if (has("result.json")) data["result"] = result = ReadJsonFile(path("result.json"));
  const bool result_opt = result.is_object() && result.contains("best");
  const bool result_id = result.is_object() && result.contains("parameters");
  if (has("history.csv") || result_opt) {
    kinds.push_back("optimization");
    if (has("history.csv")) data["history"] = TableJson(ReadCsv(path("history.csv")));
  }
  if (has("best.yaml")) data["best_yaml"] = ReadFile(path("best.yaml"));
  if (has("fit.csv") || result_id) {
    kinds.push_back("identification");
    if (has("fit.csv")) {
      const Table fit = ReadCsv(path("fit.csv"));
      int tc = fit.Find("time");
      if (tc < 0 && !fit.names.empty() && fit.IsNumeric(0)) tc = 0;
      if (tc >= 0 && fit.IsNumeric(tc))
        data["fit"] = {{"time", fit.names[tc]},
                       {"rows", fit.rows},
                       {"channels", DecimatedChannels(fit, tc, o.max_points)}};
      else
        data["fit"] = {{"table", TableJson(fit)}};
    }
  }
  if (kinds.empty() && has("result.json")) kinds.push_back("result");
  if (kinds.empty() && has("model.json")) kinds.push_back("model");
  if (kinds.empty())
    throw sim::InputError("report: " + dir +
                          " holds none of the files a report is made from; "
                          "expected " +
                          ExpectedFilesMessage());
  data["kinds"] = kinds;
  return data;
}

}  // namespace touchdown::cli::report
