#pragma once
/// `touchdown optimize`: minimises an ensemble/scenario aggregate of a summary metric over the
/// design variables with any NLopt algorithm (by name), subject to aggregated constraints, with
/// multi-start for local algorithms, then validates the best design against the initial one on
/// a fresh, larger ensemble. Optimize computes (and keeps the study's running records:
/// DIR/evaluations.csv, history.csv, best.yaml); WriteOptimizeResult writes DIR/result.json;
/// RunOptimize does both.
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "touchdown/optimize/engine.h"
#include "touchdown/optimize/statistics.h"

namespace touchdown::optimize {

struct ValidationResult {
  int members = 0;
  Estimate initial, best, paired_difference;  ///< paired_difference = best - initial
};

struct OptimizeSummary {
  std::string termination = "completed";  ///< "completed" | "interrupted" | "no_feasible_point"
  std::string nlopt_result;               ///< "XTOL_REACHED", "MAXEVAL_REACHED", ...
  std::vector<double> initial, best;      ///< variable values
  bool feasible = false;                  ///< best satisfies every constraint
  Estimate objective;                     ///< at `best`
  std::vector<Estimate> constraints;      ///< at `best`, study order
  int evaluations = 0, failed_evaluations = 0;  ///< design points
  long simulations = 0, run = 0, failed_simulations = 0;
  std::vector<double> best_unit;    ///< `best` on the unit cube of the variables (NLopt's point)
  std::vector<bool> active_bounds;  ///< best within 1e-3 of the range at a bound
  std::optional<ValidationResult> validation;
  double wall_time = 0;
  std::string BriefReport() const;
};

/// Runs the optimization and the validation. With options.output_dir it writes the running
/// records (evaluations.csv, history.csv, best.yaml), not result.json.
OptimizeSummary Optimize(const StudySpec& study, std::shared_ptr<const Evaluator> evaluator,
                         const EngineOptions& options);

/// result.json of a finished optimization (docs/optimize.md): best and initial designs, the
/// objective and constraints at the best with their standard errors, active bounds, the NLopt
/// result, counts and the validation.
std::string OptimizeResultJson(const StudySpec& study, const OptimizeSummary& summary);

/// Writes OptimizeResultJson to DIR/result.json (atomically; nothing when dir is "").
void WriteOptimizeResult(const StudySpec& study, const OptimizeSummary& summary,
                         const std::string& dir);

/// Optimize, then WriteOptimizeResult to options.output_dir (the `touchdown optimize` command).
OptimizeSummary RunOptimize(const StudySpec& study, std::shared_ptr<const Evaluator> evaluator,
                            const EngineOptions& options);

/// Penalised objective of a design point whose simulations did not all succeed:
/// worst successful objective so far + max(|worst|, 1); 1e30 before any success.
double FailurePenalty(double worst_so_far, bool any_success);

}  // namespace touchdown::optimize
