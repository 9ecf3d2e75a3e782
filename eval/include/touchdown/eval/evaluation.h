#pragma once
/// The evaluation layer: one base problem and a list of key paths, resolved once; an item (a
/// value per path, plus overrides such as a scenario's settings or an ensemble member's draws)
/// is applied through the typed schema, assembled on a shared rotor and simulated. A batch of
/// items runs on an Executor and returns its results in input order, the same for any thread
/// count; a ResultCache keyed by content (code version + effective problem + what is recorded)
/// keeps any simulation from running twice. optimize and identify evaluate through this.
///
///   auto base = eval::BaseProblem::FromFile("problems/turbo_2400kg.yaml");
///   eval::Evaluation e(base, {"backup_bearings.BB1.friction"});
///   auto executor = eval::MakeThreadExecutor(0);
///   eval::ResultCache cache;
///   std::vector<eval::Result> r = e.Run({{{}, {0.1}}, {{}, {0.2}}}, *executor, &cache);
///   // r[1].metrics["peak_force.BB1"]: N, of the run with friction 0.2
#include <atomic>
#include <memory>
#include <string>
#include <vector>

#include "touchdown/eval/batch.h"
#include "touchdown/eval/executor.h"
#include "touchdown/eval/result.h"
#include "touchdown/eval/rotor_cache.h"
#include "touchdown/sim/problem_loader.h"
#include "touchdown/sim/problem_schema.h"

namespace touchdown::eval {

/// The problem every item starts from: a problem file (or text) with overrides (`--set`, a
/// drop test's), loaded once. Immutable; share it by shared_ptr.
class BaseProblem {
 public:
  /// sim::LoadProblem(path, overrides); a reload (Reload) reads the file again the same way.
  static std::shared_ptr<const BaseProblem> FromFile(
      const std::string& path, std::vector<touchdown::Override> overrides = {});
  /// sim::LoadProblemFromString(text, label, overrides).
  static std::shared_ptr<const BaseProblem> FromText(
      std::string text, std::string label, std::vector<touchdown::Override> overrides = {});

  const sim::ProblemSpec& spec() const { return spec_; }
  const std::string& file() const { return file_; }  ///< path or label
  const std::vector<touchdown::Override>& overrides() const { return overrides_; }
  /// The problem loaded again with the base overrides, then `more` (the loader's messages).
  sim::ProblemSpec Reload(const std::vector<touchdown::Override>& more) const;
  /// The file (label) and its text: identifies the base in keys of rejected items.
  std::string Identity() const;

 private:
  BaseProblem() = default;
  std::string file_, text_;
  bool from_file_ = false;
  std::vector<touchdown::Override> overrides_;
  sim::ProblemSpec spec_;
};

/// One simulation of an Evaluation.
struct Item {
  /// Applied first, in order, each by sim::SetText (scenario settings, ensemble draws).
  std::vector<touchdown::Override> overrides;
  std::vector<double> values;  ///< one per path of the Evaluation, applied last (SetNumber)
  Sampling sampling;           ///< samples to record besides the summary metrics
};

struct EvaluationOptions {
  bool stop_when_rotor_stopped = true;  ///< sim::SimulateOptions of every run
};

class Evaluation {
 public:
  /// Resolves `paths` on the base problem once. Throws InputError for a path the problem does
  /// not have (the loader's message, with its "did you mean") or one that holds no number.
  /// A path the typed schema cannot set in place (a key absent from the file that only the
  /// loader creates) is accepted and always applied by reloading. `rotors` may be shared by
  /// several Evaluations (null: a cache of its own).
  Evaluation(std::shared_ptr<const BaseProblem> base, std::vector<std::string> paths,
             EvaluationOptions options = {}, std::shared_ptr<RotorCache> rotors = nullptr);

  const BaseProblem& base() const { return *base_; }
  const std::vector<std::string>& paths() const { return paths_; }

  /// The problem of `item`: a copy of the base spec changed by sim::SetText per override and
  /// sim::SetNumber per value, then sim::ValidateProblem. A structural key (rotor.*, `at`), a
  /// key the schema cannot set in place, or a value it rejects reloads the file instead with
  /// the base overrides, the item's overrides and the values as text (the loader's derived
  /// values and error messages; both ways give equal problems). Throws InputError when the
  /// problem rejects the item. Needs item.values.size() == paths().size().
  sim::ProblemSpec Apply(const Item& item) const;

  /// The content key of `item`: SHA-1 of the code version, the effective problem
  /// (sim::WriteProblemYaml of Apply) and, when not the default, the run options and the
  /// sampling. Items that reach the same problem by different texts share a key. A rejected
  /// item keys on its texts. Never throws.
  std::string Key(const Item& item) const;

  /// Applies, assembles (shared rotor) and simulates `item`. Never throws: a rejected item or a
  /// failed assembly or run is a failed result with the reason. With `interrupt` set and true
  /// the run ends early with status "interrupted".
  Result Simulate(const Item& item, const std::atomic<bool>* interrupt = nullptr) const;

  /// A batch of items (RunKeyed with Key and Simulate); results in input order.
  std::vector<Result> Run(const std::vector<Item>& items, Executor& executor, ResultCache* cache,
                          const BatchOptions& options = {}) const;

 private:
  std::shared_ptr<const BaseProblem> base_;
  std::vector<std::string> paths_;
  std::vector<bool> in_place_;  ///< per path: the typed schema sets it on the base spec
  EvaluationOptions options_;
  std::shared_ptr<RotorCache> rotors_;
};

/// One item of a batch over several Evaluations (e.g. one per drop test of a fit).
struct Job {
  const Evaluation* evaluation = nullptr;
  Item item;
};

/// A batch over several Evaluations in one parallel run; results in input order.
std::vector<Result> Run(const std::vector<Job>& jobs, Executor& executor, ResultCache* cache,
                        const BatchOptions& options = {});

}  // namespace touchdown::eval
