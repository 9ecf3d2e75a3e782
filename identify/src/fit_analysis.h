#pragma once
// Uncertainty and identifiability of a solved Ceres problem (private to identify/src): the
// Jacobian's singular values in scaled parameters, standard errors and correlations from
// ceres::Covariance, and the at-bound check.
#include <ceres/ceres.h>

#include <vector>

#include "touchdown/identify/fit_result.h"

namespace touchdown::identify::internal {

/// `blocks[i]` is the scaled parameter x_i = value_i / scale[i] (one 1-d block per parameter of
/// result->parameters, same order); constant blocks are skipped. Fills std_error, correlation,
/// condition_number, identifiable and identifiable_reason (rank, conditioning, a parameter at
/// a bound, a standard error above max_relative_std_error |value|), and at_bound.
void AnalyzeFit(ceres::Problem* problem, const std::vector<double*>& blocks,
                const std::vector<double>& scale, double max_condition,
                double max_relative_std_error, FitResult* result);

/// Ceres' termination type as text ("CONVERGENCE", ...).
const char* TerminationName(ceres::TerminationType t);

}  // namespace touchdown::identify::internal
