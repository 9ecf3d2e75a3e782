#pragma once
/// The outcome of an identification (output-error or equation-error fit): estimates with
/// standard errors and correlations from ceres::Covariance, RMS per channel, Ceres' termination,
/// and whether the data identify the parameters at all (`identifiable: false` with the reason:
/// rank-deficient or ill-conditioned Jacobian, or a parameter at a bound).
#include <map>
#include <string>
#include <vector>

namespace touchdown::identify {

struct ParameterEstimate {
  std::string path;      ///< problem key path
  double value = 0;      ///< estimate (the key's unit)
  double std_error = 0;  ///< 1-sigma standard error from the covariance; NaN if unavailable
  double initial = 0;
  double lower = 0, upper = 0;
  bool at_bound = false;  ///< the estimate sits on a bound (covariance then means nothing)
};

struct FitResult {
  std::string method;  ///< "output_error" | "equation_error"
  std::vector<ParameterEstimate> parameters;
  std::vector<std::vector<double>> correlation;  ///< parameters x parameters (NaN if unavailable)
  double cost = 0;          ///< Ceres cost 1/2 sum r^2 (r in sigmas) at the estimate
  double initial_cost = 0;  ///< the same at the initial values
  int residuals = 0;        ///< number of residuals (samples x channels)
  /// 2 cost / (residuals - parameters): about 1 when the sigmas are right and the model fits.
  double reduced_chi2 = 0;
  std::map<std::string, double> rms;  ///< channel -> RMS of simulated - measured (channel unit)
  std::string termination;            ///< Ceres: "CONVERGENCE", "NO_CONVERGENCE", "FAILURE"...
  std::string message;                ///< Ceres' message (or why the fit did not run)
  bool identifiable = false;
  std::string identifiable_reason;  ///< why not (empty when identifiable)
  double condition_number = 0;      ///< of the Jacobian in scaled parameters (sigma_max/min)
  int iterations = 0;
  long simulations = 0;  ///< simulator runs (0 for the equation-error fit)
  double wall_time = 0;  ///< s

  bool IsSuccess() const { return termination == "CONVERGENCE" || termination == "USER_SUCCESS"; }
  /// Value of a parameter by path (TD_CHECKed).
  const ParameterEstimate& Parameter(const std::string& path) const;
  std::string BriefReport() const;  ///< a few lines for humans
  std::string ToJson() const;       ///< result.json (docs/identify.md)
};

}  // namespace touchdown::identify
