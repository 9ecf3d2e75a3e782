#pragma once
/// Linear stability of the dropped rotor at rest in its backup bearings: the static equilibrium
/// of the post-drop equations (AMBs failed, spin speed held at its initial value, no unbalance)
/// and the eigenvalues of the right-hand side linearised there (central differences), on the
/// states that feed back (reduced coordinates and rates, axial position and rate, BB housings,
/// controllers of AMBs that do not fail). An eigenvalue with a positive real part means the
/// resting rotor leaves its equilibrium by itself (a self-excited whirl, e.g. the seed ring's
/// whip, docs/study-seed.md); the study of the drop itself still needs the simulation.
#include <complex>
#include <string>
#include <vector>

namespace touchdown::sim {

struct Model;

struct DroppedStabilityOptions {
  int max_iterations = 200;         ///< pseudo-transient Newton iterations
  double first_pseudo_step = 1e-4;  ///< s, first pseudo-time step (grows as the residual falls)
  double tolerance = 1e-10;         ///< converged when every Newton step is below
                                    ///< tolerance * (|y| + scale) per state
  /// Start of the iteration (full state vector, e.g. the equilibrium of a neighbouring
  /// problem, for continuation); empty: the levitated initial state.
  std::vector<double> initial_state;
  bool IsValid(std::string* why) const;
};

struct DroppedStabilitySummary {
  bool converged = false;
  std::string termination;  ///< why it stopped ("converged", or the reason)
  int iterations = 0;
  std::vector<double> state;                      ///< the equilibrium (full state vector)
  std::complex<double> least_stable;              ///< eigenvalue of largest real part, 1/s
  std::vector<std::complex<double>> eigenvalues;  ///< all, 1/s
  std::vector<double> bb_force;   ///< per radial BB: normal force at the equilibrium, N
  std::vector<double> abb_force;  ///< per ABB: normal force, N
  std::vector<double> abb_tilt;   ///< per ABB: tilt phi at the node, rad
  std::string BriefReport() const;
};

/// Throws InputError when the problem has an unbalance with a non-zero amount (the dropped
/// state is then periodic, not static).
DroppedStabilitySummary AnalyzeDroppedStability(const Model& model,
                                                const DroppedStabilityOptions& options = {});

}  // namespace touchdown::sim
