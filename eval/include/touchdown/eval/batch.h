#pragma once
/// A batch of keyed simulations on an Executor: results in input order whatever the scheduling,
/// each distinct key simulated once (later items with the same key copy the first one's result),
/// keys found in a ResultCache not simulated at all. Used by Evaluation::Run and by callers with
/// their own simulation function (optimize's Evaluator interface).
#include <atomic>
#include <cstddef>
#include <functional>
#include <map>
#include <mutex>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "touchdown/eval/executor.h"
#include "touchdown/eval/result.h"

namespace touchdown::eval {

/// Results by content key (thread-safe). Interrupted results are never stored.
class ResultCache {
 public:
  /// max_entries = 0: unbounded; else a store into a cache holding more than max_entries
  /// empties it first (old points of a fit are rarely asked again).
  explicit ResultCache(std::size_t max_entries = 0) : max_entries_(max_entries) {}
  std::optional<Result> Find(const std::string& key) const;
  bool Contains(const std::string& key) const;
  /// Stores (replaces) the result of `key`.
  void Store(const std::string& key, Result result);
  std::size_t size() const;
  /// Every entry, by key (for persisting the cache).
  std::vector<std::pair<std::string, Result>> Entries() const;

 private:
  std::size_t max_entries_;
  mutable std::mutex mutex_;
  std::map<std::string, Result> map_;
};

/// How an item's result was obtained.
enum class Origin {
  kRun,    ///< simulated in this batch
  kCache,  ///< found in the cache
  kCopy,   ///< copied from an earlier item of the batch with the same key
};

struct BatchOptions {
  /// When set and true: items not yet started are not run (status "interrupted"), and a run that
  /// fails while it is set is "interrupted" too. Interrupted results are not cached.
  const std::atomic<bool>* interrupt = nullptr;
  /// Called (under the batch's lock) as soon as item i's result is known, in any order.
  std::function<void(std::size_t, const Result&, Origin)> on_done;
  /// Called (under the batch's lock) for the items in input order: item i once items 0..i have
  /// their results.
  std::function<void(std::size_t, const Result&, Origin)> on_ready;
};

/// Runs item i (the simulation of keys[i]) through run(i) for each distinct key not in `cache`
/// (may be null), on `executor`; stores new results in `cache`. run must be thread-safe; what it
/// throws becomes a failed result. Returns the results in input order.
std::vector<Result> RunKeyed(Executor& executor, const std::vector<std::string>& keys,
                             const std::function<Result(std::size_t)>& run, ResultCache* cache,
                             const BatchOptions& options = {});

}  // namespace touchdown::eval
