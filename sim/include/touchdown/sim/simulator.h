#pragma once
/// Rotor-drop simulation (after Ceres' Solver::Options / Solver::Summary): Simulate() runs one
/// rotor delevitation event on a shared, immutable Model and returns a SimulationSummary; a run
/// that fails (step-size collapse, NaN, step budget) returns status kFailed with the time and the
/// reason, it does not throw. Samples are streamed to DIR/timeseries.csv, metrics are computed
/// online (no history is kept in memory).
#include <atomic>
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "touchdown/sim/model.h"

namespace touchdown::sim {

struct SimulateOptions {
  std::string output_dir;        ///< "" = write no files (optimizer evaluations)
  bool write_timeseries = true;  ///< DIR/timeseries.csv (when output_dir is set)
  bool write_summary = true;     ///< DIR/summary.json (when output_dir is set)
  /// Called about every `progress_interval` s of wall time with (simulated t, end time).
  std::function<void(double, double)> progress;
  double progress_interval = 0.5;       ///< s of wall time between progress calls
  bool stop_when_rotor_stopped = true;  ///< end the run at stop_time (status rotor_stopped)
  /// When set and it becomes true (e.g. from a SIGINT handler), the run ends at the next step
  /// with status kFailed and "interrupted" in the message; the samples so far are written and
  /// the summary covers them. Read once per accepted step.
  const std::atomic<bool>* interrupt = nullptr;
  bool IsValid(std::string* why) const;
};

enum class SimulationStatus { kCompleted, kRotorStopped, kFailed };
const char* ToString(SimulationStatus s);  ///< "completed" | "rotor_stopped" | "failed"

struct VvalWindowResult {
  double t_start = 0, t_end = 0;  ///< s
  double vval = 0;                ///< 1/s
};

struct WhirlResult {
  double contact_fraction = 0;  ///< fraction of samples after the drop in contact, 0..1
  double frequency_hz = 0;      ///< signed mean whirl frequency in contact, + forward
};

struct SimulationSummary {
  SimulationStatus status = SimulationStatus::kFailed;
  std::string message;                 ///< reason for the termination
  double drop_time = 0;                ///< s
  std::map<std::string, double> vval;  ///< BB -> whole record, 1/s
  std::map<std::string, std::vector<VvalWindowResult>> vval_windows;  ///< BB -> windows
  double vval_max = 0;  ///< max over BBs and windows, 1/s
  std::map<std::string, std::optional<double>> first_contact_time;  ///< BB/ABB -> s
  std::map<std::string, double> peak_force;                         ///< BB/ABB -> N
  std::map<std::string, WhirlResult> whirl;                         ///< BB -> whirl
  std::optional<double> stop_time;  ///< s, first time speed < 1e-3 of the drop speed
  double speed_final = 0;           ///< rad/s
  double wall_time = 0;             ///< s
  long steps = 0;                   ///< accepted integrator steps
  double end_time = 0;              ///< simulated time reached, s
  int samples = 0;                  ///< rows written / processed
  /// Energy accounts at the end (J): friction, contact damping, other damping, input work, and
  /// the change of mechanical energy; balance_error = dE - (input - dissipated).
  double energy_friction = 0, energy_contact_damping = 0, energy_other_damping = 0;
  double energy_input = 0, energy_change = 0, energy_balance_error = 0;

  bool IsSuccess() const { return status != SimulationStatus::kFailed; }
  std::string BriefReport() const;  ///< one paragraph for humans
  std::string ToJson() const;       ///< summary.json (SPEC section 3)
  /// A number by dotted name, as in study files: "vval_max", "vval.BB1", "peak_force.ABB",
  /// "whirl.BB1.frequency_hz", "stop_time", ... Throws InputError for unknown names.
  double Metric(const std::string& name) const;
};

/// Runs the drop. `model` must outlive the call; it is not modified.
SimulationSummary Simulate(const Model& model, const SimulateOptions& options = {});

}  // namespace touchdown::sim
