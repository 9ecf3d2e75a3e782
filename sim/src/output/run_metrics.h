#pragma once
// Private to touchdown_sim: the online metrics of one run (the sampling/metrics stage of
// Simulate): Vval, whirl, peaks and first contacts, ABB metrics, maximum penetration, the
// validity checks of the contact models, the stop detection and the pre-drop warnings.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "output/metrics.h"
#include "touchdown/sim/model.h"
#include "touchdown/sim/simulator.h"

namespace touchdown::sim {

class RunMetrics {
 public:
  /// `channels`: the run's channel names (DropDynamics::ChannelNames order).
  RunMetrics(const Model& model, const std::vector<std::string>& channels);

  /// One sample at the metric rate: time t (s), channel values. Samples before the drop feed
  /// only the pre-drop checks.
  void Add(double t, const double* values);

  /// The first time the speed fell below 1e-3 of its value at the drop (s), if it did.
  const std::optional<double>& stop_time() const { return stop_time_; }
  /// Non-empty once a contact model left its range of validity (the reason).
  const std::string& invalid() const { return invalid_; }

  /// Writes the metrics into `s` (vval, windows, first contacts, peaks, whirl, ABB, warnings).
  void Fill(SimulationSummary* s) const;

 private:
  struct Bearing {
    std::string name;
    int ix = -1, iy = -1, iforce = -1;  // channel indices
    VvalAccumulator vval;
    WhirlEstimator whirl;
    PeakTracker force;
    bool scored = false;         // listed in metrics.bearings
    double clearance = 0;        // m
    double max_penetration = 0;  // m
    double pre_drop_force = 0;   // largest force before the drop, N
  };
  struct Axial {
    std::string name;
    int iforce = -1, itilt = -1;
    PeakTracker force;
    double radius = 0, airgap = 0;  // m, for the tilt validity check
    long samples = 0, contact_samples = 0;
    CompensatedSum force_sum;  // N
    double max_tilt = 0;       // rad
  };
  const SimulationSpec& sim_;
  double t_drop_;
  int64_t window_ = 0;  // samples per Vval window
  int ispeed_ = -1;
  std::vector<int> iamb_;  // radial AMB x, y channels
  double min_clearance_ = 0;
  double pre_drop_amb_ = 0;  // largest radial AMB displacement before the drop, m
  std::vector<Bearing> bbs_;
  std::vector<Axial> abbs_;
  double omega_drop_ = -1;
  std::optional<double> stop_time_;
  std::string invalid_;
};

}  // namespace touchdown::sim
