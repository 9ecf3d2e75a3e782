#pragma once
/// `touchdown optimize`: minimises an ensemble/scenario aggregate of a summary metric over the
/// design variables with any NLopt algorithm (by name), subject to aggregated constraints, with
/// multi-start for local algorithms, then validates the best design against the initial one on
/// a fresh, larger ensemble. Writes DIR/history.csv, evaluations.csv, best.yaml, result.json.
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
  std::vector<bool> active_bounds;  ///< best within 1e-3 of the range at a bound
  std::optional<ValidationResult> validation;
  double wall_time = 0;
  std::string BriefReport() const;
};

OptimizeSummary RunOptimize(const StudySpec& study, std::shared_ptr<const Evaluator> evaluator,
                            const EngineOptions& options);

/// Penalised objective of a design point whose simulations did not all succeed:
/// worst successful objective so far + max(|worst|, 1); 1e30 before any success.
double FailurePenalty(double worst_so_far, bool any_success);

}  // namespace touchdown::optimize
