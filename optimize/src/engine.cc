// The evaluation engine (engine.h): parallel simulations on TBB, placed by index; the content-
// keyed cache in DIR/evaluations.csv, written in a fixed order and flushed per row.
#include "touchdown/optimize/engine.h"

#include <tbb/blocked_range.h>
#include <tbb/global_control.h>
#include <tbb/parallel_for.h>
#include <tbb/partitioner.h>
#include <tbb/task_arena.h>

#include <cmath>
#include <filesystem>
#include <mutex>
#include <thread>

#include "csv.h"
#include "study_output.h"
#include "touchdown/core/yaml_reader.h"

namespace touchdown::optimize {
namespace fs = std::filesystem;

namespace {
constexpr const char* kEvaluations = "evaluations.csv";
constexpr const char* kResumeScratch = "evaluations.resume.csv";
const std::vector<std::string> kFixedColumns = {"point", "scenario", "member",
                                                "key",   "status",   "reason"};

void LoadCache(const std::string& path, const std::vector<std::string>& metric_names,
               std::map<std::string, SimulationResult>* cache) {
  std::error_code ec;
  if (!fs::exists(path, ec)) return;  // an unreadable path is no cache; writing it reports why
  const CsvTable t = ReadCsvFile(path);
  const int key = t.Column("key"), status = t.Column("status"), reason = t.Column("reason");
  if (key < 0 || status < 0 || reason < 0)
    throw touchdown::InputError(path +
                                ": not an evaluations.csv of a study (no key/status/reason "
                                "columns); remove it or choose another -o");
  std::vector<std::pair<std::string, int>> columns;
  for (const std::string& m : metric_names) columns.push_back({m, t.Column(m)});
  for (const auto& row : t.rows) {
    if (cache->count(row[key])) continue;
    SimulationResult r;
    r.status = row[status];
    r.reason = row[reason];
    if (r.status == "interrupted") continue;
    try {
      for (const auto& [name, c] : columns)
        if (c >= 0 && !row[c].empty()) r.metrics[name] = CsvToNumber(row[c]);
    } catch (const std::exception&) {
      continue;  // a damaged row is simply run again
    }
    (*cache)[row[key]] = std::move(r);
  }
}

}  // namespace

bool EngineOptions::IsValid(std::string* why) const {
  if (threads < 0) {
    if (why) *why = "threads must be >= 0 (0 = all hardware threads)";
    return false;
  }
  if (resume && output_dir.empty()) {
    if (why) *why = "resume needs an output directory";
    return false;
  }
  return true;
}

struct Engine::Impl {
  std::map<std::string, SimulationResult> cache;
  CsvWriter evaluations;
  std::string scratch_path;
  std::mutex mutex;
  std::chrono::steady_clock::time_point start = std::chrono::steady_clock::now();
  std::unique_ptr<tbb::global_control> parallelism;  // lets --threads exceed the core count
  std::unique_ptr<tbb::task_arena> arena;
  bool interrupted = false;
};

std::vector<std::vector<double>> PointResult::Values(const std::string& metric) const {
  std::vector<std::vector<double>> v(scenarios, std::vector<double>(members, std::nan("")));
  for (int s = 0; s < scenarios; ++s)
    for (int m = 0; m < members; ++m) {
      const SimulationResult& r = sims[s * members + m];
      if (!r.IsSuccess()) continue;
      const auto it = r.metrics.find(metric);
      if (it != r.metrics.end()) v[s][m] = it->second;
    }
  return v;
}

std::string PointResult::FirstFailure(const std::vector<std::string>& scenario_names) const {
  for (int s = 0; s < scenarios; ++s)
    for (int m = 0; m < members; ++m) {
      const SimulationResult& r = sims[s * members + m];
      if (!r.IsSuccess())
        return scenario_names[s] + "/" + std::to_string(m) + ": " + r.status + " (" + r.reason +
               ")";
    }
  return "";
}

Engine::Engine(const StudySpec& study, std::shared_ptr<const Evaluator> evaluator,
               EngineOptions options)
    : study_(study),
      evaluator_(std::move(evaluator)),
      options_(std::move(options)),
      impl_(std::make_unique<Impl>()) {
  std::string why;
  if (!options_.IsValid(&why)) throw touchdown::InputError("engine options: " + why);
  metric_names_ = evaluator_->MetricNames();
  const int threads = options_.threads > 0
                          ? options_.threads
                          : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  impl_->parallelism = std::make_unique<tbb::global_control>(
      tbb::global_control::max_allowed_parallelism, static_cast<std::size_t>(threads));
  impl_->arena = std::make_unique<tbb::task_arena>(threads);
  if (options_.output_dir.empty()) return;

  fs::create_directories(options_.output_dir);
  const std::string evals = (fs::path(options_.output_dir) / kEvaluations).string();
  impl_->scratch_path = (fs::path(options_.output_dir) / kResumeScratch).string();
  if (options_.resume) {
    // Everything finished so far, from the last run and from an interrupted resume.
    LoadCache(evals, metric_names_, &impl_->cache);
    LoadCache(impl_->scratch_path, metric_names_, &impl_->cache);
    // Keep it safe while evaluations.csv is rewritten in the study's order.
    CsvWriter scratch;
    const std::string tmp = impl_->scratch_path + ".tmp";
    std::vector<std::string> header = {"key", "status", "reason"};
    header.insert(header.end(), metric_names_.begin(), metric_names_.end());
    scratch.Open(tmp, header);
    for (const auto& [key, r] : impl_->cache) {
      std::vector<std::string> row = {key, r.status, r.reason};
      for (const std::string& m : metric_names_) {
        const auto it = r.metrics.find(m);
        row.push_back(it == r.metrics.end() ? "" : CsvNumber(it->second));
      }
      scratch.Write(row);
    }
    scratch.Close();
    fs::rename(tmp, impl_->scratch_path);
  } else if (std::error_code ec; fs::exists(evals, ec)) {
    throw touchdown::InputError(options_.output_dir + " already holds a study (" + kEvaluations +
                                "); continue it with --resume or choose another -o DIR");
  }
  std::vector<std::string> header = kFixedColumns;
  header.insert(header.end(), metric_names_.begin(), metric_names_.end());
  impl_->evaluations.Open(evals, header);
  // The study's base problem resolved (its file with the study's --set settings, every key
  // written out): it reloads to the spec every simulation starts from.
  try {
    const std::string problem = evaluator_->ProblemYaml({});
    if (!problem.empty()) WriteTextAtomically(options_.output_dir, "problem.yaml", problem);
  } catch (const touchdown::InputError&) {
    // The base problem does not load: every simulation reports why.
  }
}

Engine::~Engine() = default;

void Engine::Plan(long simulations) {
  std::lock_guard<std::mutex> lock(impl_->mutex);
  progress_.total += simulations;
}

void Engine::SetBest(const std::string& text) {
  std::lock_guard<std::mutex> lock(impl_->mutex);
  progress_.best = text;
}

bool Engine::interrupted() const {
  return impl_->interrupted || (options_.interrupt && options_.interrupt->load());
}

double Engine::elapsed() const {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - impl_->start).count();
}

void Engine::Finish() {
  impl_->evaluations.Close();
  if (!impl_->scratch_path.empty() && !interrupted()) {
    std::error_code ec;
    fs::remove(impl_->scratch_path, ec);
  }
}

std::vector<Setting> Engine::DesignSettings(const std::vector<Variable>& variables,
                                            const std::vector<double>& x) {
  std::vector<Setting> s;
  for (std::size_t i = 0; i < variables.size(); ++i)
    s.push_back({variables[i].path, touchdown::FormatNumber(x[i])});
  return s;
}

std::vector<PointResult> Engine::Evaluate(const std::vector<std::vector<Setting>>& designs,
                                          const std::vector<std::vector<Setting>>& members) {
  const int S = static_cast<int>(study_.scenarios.size());
  const int M = static_cast<int>(members.size());
  const int per_point = S * M;
  const int n = static_cast<int>(designs.size()) * per_point;
  TD_CHECK(M > 0, "an ensemble has at least one member");

  std::vector<PointResult> points(designs.size());
  for (std::size_t p = 0; p < designs.size(); ++p) {
    points[p].id = next_point_++;
    points[p].design = designs[p];
    points[p].scenarios = S;
    points[p].members = M;
    points[p].sims.resize(per_point);
  }
  auto result_of = [&](int i) -> SimulationResult& {
    return points[i / per_point].sims[i % per_point];
  };

  // Settings and keys; which simulations must run (first occurrence of each uncached key).
  std::vector<std::vector<Setting>> settings(n);
  std::vector<std::string> keys(n);
  std::vector<int> source(n, -1);  // index whose result this one copies (-1: from the cache)
  std::vector<char> known(n, 0);
  std::vector<int> tasks;
  std::map<std::string, int> first;
  for (int i = 0; i < n; ++i) {
    const int p = i / per_point, s = (i % per_point) / M, m = i % M;
    std::vector<Setting>& set = settings[i];
    set = study_.scenarios[s].settings;
    set.insert(set.end(), members[m].begin(), members[m].end());
    set.insert(set.end(), designs[p].begin(), designs[p].end());
    keys[i] = evaluator_->Key(set);
    const auto c = impl_->cache.find(keys[i]);
    if (c != impl_->cache.end()) {
      result_of(i) = c->second;
      known[i] = 1;
    } else if (const auto f = first.find(keys[i]); f != first.end()) {
      source[i] = f->second;
    } else {
      first[keys[i]] = i;
      source[i] = i;
      tasks.push_back(i);
    }
  }

  int next_row = 0;
  auto row_of = [&](int i) {
    const int s = (i % per_point) / M, m = i % M;
    const SimulationResult& r = result_of(i);
    std::vector<std::string> row = {std::to_string(points[i / per_point].id),
                                    study_.scenarios[s].name,
                                    std::to_string(m),
                                    keys[i],
                                    r.status,
                                    r.reason};
    for (const std::string& name : metric_names_) {
      const auto it = r.metrics.find(name);
      row.push_back(it == r.metrics.end() ? "" : CsvNumber(it->second));
    }
    return row;
  };
  auto report = [&](bool from_cache, bool failed) {
    ++progress_.done;
    if (!from_cache) ++progress_.run;
    if (failed) ++progress_.failed;
    progress_.elapsed = elapsed();
    if (options_.progress) options_.progress(progress_);
  };

  std::vector<char> written(n, 0);
  // Under the lock: resolve copies, write the ready prefix of rows in index order.
  auto flush_ready = [&] {
    while (next_row < n) {
      const int i = next_row;
      if (!known[i] && source[i] >= 0 && source[i] != i && known[source[i]]) {
        result_of(i) = result_of(source[i]);
        known[i] = 1;
        if (result_of(i).status != "interrupted") report(true, !result_of(i).IsSuccess());
      }
      if (!known[i]) break;
      if (impl_->evaluations.is_open() && result_of(i).status != "interrupted")
        impl_->evaluations.Write(row_of(i));
      written[i] = 1;
      ++next_row;
    }
  };
  {
    std::lock_guard<std::mutex> lock(impl_->mutex);
    for (int i = 0; i < n; ++i)
      if (known[i]) report(true, !result_of(i).IsSuccess());
    flush_ready();
  }

  const std::atomic<bool>* interrupt = options_.interrupt;
  impl_->arena->execute([&] {
    tbb::parallel_for(
        tbb::blocked_range<int>(0, static_cast<int>(tasks.size()), 1),
        [&](const tbb::blocked_range<int>& range) {
          for (int t = range.begin(); t != range.end(); ++t) {
            const int i = tasks[t];
            SimulationResult r;
            if (interrupt && interrupt->load()) {
              r.status = "interrupted";
              r.reason = "the study was interrupted before this simulation started";
            } else {
              r = evaluator_->Run(settings[i], interrupt);
              if (r.status != "interrupted" && interrupt && interrupt->load() && !r.IsSuccess())
                r.status = "interrupted";
            }
            std::lock_guard<std::mutex> lock(impl_->mutex);
            const bool done = r.status != "interrupted";
            if (done)
              impl_->cache[keys[i]] = r;
            else
              impl_->interrupted = true;
            result_of(i) = std::move(r);
            known[i] = 1;
            if (done) report(false, !result_of(i).IsSuccess());
            flush_ready();
          }
        },
        tbb::simple_partitioner());
  });

  std::lock_guard<std::mutex> lock(impl_->mutex);
  // Copies of interrupted simulations are interrupted too; rows not yet written (after an
  // interrupted one) are written now, out of order: they are in the cache for --resume, and a
  // resumed study rewrites evaluations.csv in order.
  for (int i = 0; i < n; ++i) {
    if (!known[i] && source[i] >= 0) {
      result_of(i) = result_of(source[i]);
      known[i] = 1;
    }
    if (!written[i] && impl_->evaluations.is_open() && result_of(i).status != "interrupted")
      impl_->evaluations.Write(row_of(i));
    written[i] = 1;
  }
  for (PointResult& p : points)
    for (const SimulationResult& r : p.sims) {
      if (r.status == "interrupted")
        p.interrupted = true;
      else if (!r.IsSuccess())
        ++p.failed;
    }
  return points;
}

}  // namespace touchdown::optimize
