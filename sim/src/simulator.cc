#include "touchdown/sim/simulator.h"

#include <algorithm>
#include <boost/numeric/odeint.hpp>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <memory>

#include "drop_dynamics.h"
#include "touchdown/sim/metrics.h"

namespace touchdown::sim {
namespace {

/// A number with 4 significant digits, for messages.
std::string Sig(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.4g", v);
  return buf;
}

namespace odeint = boost::numeric::odeint;
using State = std::vector<double>;

/// Online metrics of one radial BB.
struct BearingMetrics {
  std::string name;
  int ix = -1, iy = -1, iforce = -1;  // channel indices
  VvalAccumulator vval;
  WhirlEstimator whirl;
  PeakTracker force;
  bool scored = false;   // listed in metrics.bearings
  double clearance = 0;  // m
};

struct AbbMetrics {
  std::string name;
  int iforce = -1;
  PeakTracker force;
  int itilt = -1;
  double radius = 0, airgap = 0;  ///< for the tilt validity check
};

/// Error control with one absolute tolerance per state component (odeint's default checker has
/// a single one): err = max_i |e_i| / (atol_i + rtol (|x_i| + dt |x'_i|)).
class WeightedErrorChecker {
 public:
  using value_type = double;
  using algebra_type = odeint::range_algebra;
  using operations_type = odeint::default_operations;
  WeightedErrorChecker(std::vector<double> atol, double rtol)
      : atol_(std::move(atol)), rtol_(rtol) {}
  template <class S, class D, class E, class T>
  double error(const S& x, const D& dxdt, E& err, T dt) const {
    double m = 0;
    for (size_t i = 0; i < err.size(); ++i)
      m = std::max(m, std::abs(err[i]) /
                          (atol_[i] + rtol_ * (std::abs(x[i]) + std::abs(dt) * std::abs(dxdt[i]))));
    return m;
  }
  template <class S, class D, class E, class T>
  double error(algebra_type&, const S& x, const D& dxdt, E& err, T dt) const {
    return error(x, dxdt, err, dt);
  }

 private:
  std::vector<double> atol_;
  double rtol_;
};

int ChannelIndex(const std::vector<std::string>& names, const std::string& name) {
  const auto it = std::find(names.begin(), names.end(), name);
  TD_CHECK(it != names.end(), "missing channel " + name);
  return static_cast<int>(it - names.begin());
}

}  // namespace

const char* ToString(SimulationStatus s) {
  switch (s) {
    case SimulationStatus::kCompleted:
      return "completed";
    case SimulationStatus::kRotorStopped:
      return "rotor_stopped";
    default:
      return "failed";
  }
}

bool SimulateOptions::IsValid(std::string* why) const {
  if (!(progress_interval > 0) || !std::isfinite(progress_interval))
    return *why = "SimulateOptions.progress_interval must be a finite number > 0, found " +
                  Sig(progress_interval),
           false;
  return true;
}

std::vector<std::string> ChannelNames(const Model& model) { return model.dynamics->ChannelNames(); }

namespace {

/// The sample times of a run: the metric grid k / fs, merged with the sink's times (its own
/// list, or the same grid). Next() is the earliest pending time; Pop() consumes it and says
/// which stream(s) it belongs to.
class SampleClock {
 public:
  SampleClock(double fs, bool has_sink, std::vector<double> sink_times)
      : fs_(fs), has_sink_(has_sink), sink_times_(std::move(sink_times)) {}
  double Next() const {
    double t = MetricTime();
    if (has_sink_ && !sink_times_.empty() && j_ < sink_times_.size())
      t = std::min(t, sink_times_[j_]);
    return t;
  }
  /// Consumes Next(): sets whether it is a metric sample and whether the sink gets it.
  double Pop(bool* metric, bool* output) {
    const double t = Next();
    *metric = MetricTime() == t;
    if (sink_times_.empty()) {
      *output = has_sink_ && *metric;
    } else {
      *output = j_ < sink_times_.size() && sink_times_[j_] == t;
      if (*output) ++j_;
    }
    if (*metric) ++k_;
    return t;
  }

 private:
  double MetricTime() const { return static_cast<double>(k_) / fs_; }
  double fs_;
  bool has_sink_;
  std::vector<double> sink_times_;
  long k_ = 0;
  size_t j_ = 0;
};

}  // namespace

SimulationSummary Simulate(const Model& model, const SimulateOptions& options, SampleSink* sink) {
  const auto wall0 = std::chrono::steady_clock::now();
  auto wall = [&] {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  };
  const ProblemSpec& spec = model.spec;
  const SimulationSpec& sim = spec.simulation;
  SimulationSummary summary;
  summary.drop_time = spec.drop.time;
  auto fail_early = [&](const std::string& why) {
    summary.status = SimulationStatus::kFailed;
    summary.message = why;
    summary.wall_time = wall();
    return summary;
  };
  std::string why;
  if (!options.IsValid(&why)) return fail_early("invalid SimulateOptions: " + why);
  std::vector<double> sink_times;
  if (sink) {
    sink_times = sink->SampleTimes();
    for (size_t i = 0; i < sink_times.size(); ++i)
      if (!std::isfinite(sink_times[i]) || sink_times[i] < 0 ||
          (i > 0 && !(sink_times[i] > sink_times[i - 1])))
        return fail_early(
            "the sample sink's times must be finite, >= 0 and strictly "
            "ascending; time " +
            std::to_string(i) + " is " + Sig(sink_times[i]));
  }

  const DropDynamics& dyn = *model.dynamics;
  DropWorkspace ws = dyn.NewWorkspace();  // this run's scratch; the model is shared
  const std::vector<std::string> channels = dyn.ChannelNames();
  std::string sink_error;  // a sink's exception ends the run as failed
  auto call_sink = [&](auto&& f) {
    if (!sink || !sink_error.empty()) return;
    try {
      f();
    } catch (const std::exception& e) {
      sink_error = std::string("sample sink: ") + e.what();
    }
  };
  call_sink([&] { sink->Begin(channels); });
  if (!sink_error.empty()) {
    try {
      sink->End();
    } catch (const std::exception&) {
    }
    return fail_early(sink_error);
  }

  // Metrics.
  const double fs = sim.sample_rate;
  const int window = spec.metrics.window > 0
                         ? std::max(1, static_cast<int>(std::lround(spec.metrics.window * fs)))
                         : 0;
  std::vector<BearingMetrics> bms;
  for (const BackupBearingSpec& b : spec.backup_bearings) {
    const auto& list = spec.metrics.bearings;
    BearingMetrics m{b.name,
                     ChannelIndex(channels, b.name + ".x"),
                     ChannelIndex(channels, b.name + ".y"),
                     ChannelIndex(channels, b.name + ".force"),
                     VvalAccumulator(b.clearance, fs, window),
                     WhirlEstimator(),
                     PeakTracker(),
                     list.empty() || std::find(list.begin(), list.end(), b.name) != list.end()};
    m.clearance = b.clearance;
    bms.push_back(std::move(m));
  }
  std::vector<AbbMetrics> ams;
  for (const AxialBackupBearingSpec& b : spec.axial_backup_bearings)
    ams.push_back({b.name, ChannelIndex(channels, b.name + ".force"), PeakTracker(),
                   ChannelIndex(channels, b.name + ".tilt"), b.radius, b.airgap});
  const int ispeed = ChannelIndex(channels, "rotor.speed");

  // Integration in two segments: before the drop, and after it (the drop is a discontinuity).
  State x = dyn.InitialState();
  const std::vector<double> atol = dyn.AbsoluteTolerances(sim.atol);
  const double e0 = dyn.MechanicalEnergy(x.data());
  const double t_end = sim.duration, t_drop = std::min(spec.drop.time, t_end);
  const double max_step = sim.max_step > 0 ? sim.max_step : 1.0 / fs;
  std::vector<double> values(channels.size());
  State xs(x.size());
  SampleClock clock(fs, sink != nullptr, std::move(sink_times));
  double omega_drop = -1;
  double next_progress = options.progress_interval;
  bool failed_phase = false, stopped = false;
  std::string failure;
  std::string invalid;  // set by process_sample when the contact model leaves its validity
  double t = 0;

  // One sample at time ts of state xv: to the sink (output) and/or the metrics (metric).
  auto process_sample = [&](double ts, const State& xv, bool metric, bool output) {
    dyn.Channels(xv.data(), ts, failed_phase, ws, values.data());
    if (output) {
      call_sink([&] { sink->Sample(ts, values.data(), values.size()); });
      ++summary.output_samples;
    }
    if (!metric) return;
    ++summary.samples;
    if (ts + 1e-12 < t_drop) return;
    const double speed = values[ispeed];
    if (omega_drop < 0) omega_drop = speed;
    for (BearingMetrics& m : bms) {
      const double penetration = std::hypot(values[m.ix], values[m.iy]) - m.clearance;
      if (sim.max_penetration > 0 && penetration > sim.max_penetration * m.clearance &&
          invalid.empty())
        invalid = "contact penetration at " + m.name + " reached " +
                  std::to_string(penetration * 1e6) +
                  " um (> simulation.max_penetration = " + std::to_string(sim.max_penetration) +
                  " x clearance) at t = " + std::to_string(ts) +
                  " s: the penalty contact is outside its range of validity (raise the contact "
                  "stiffness, or the rotor has left the bearing)";
      m.vval.Add(ts, values[m.ix], values[m.iy]);
      m.whirl.Add(ts, values[m.ix], values[m.iy], values[m.iforce] > 0);
      m.force.Add(ts, values[m.iforce]);
    }
    for (AbbMetrics& m : ams) {
      // The ABB laws assume small tilt: the collar edge may move axially by R phi, but not by
      // more than the airgap (beyond it the collar would sweep through the bearing face).
      const double edge = m.radius * values[m.itilt];
      if (sim.max_abb_tilt > 0 && edge > sim.max_abb_tilt * m.airgap && invalid.empty())
        invalid = "collar tilt at " + m.name + " reached " + Sig(values[m.itilt]) +
                  " rad: R_ABB * tilt = " + Sig(edge * 1e6) +
                  " um (> simulation.max_abb_tilt = " + Sig(sim.max_abb_tilt) +
                  " x airgap = " + Sig(sim.max_abb_tilt * m.airgap * 1e6) +
                  " um) at t = " + std::to_string(ts) +
                  " s: the small-tilt ABB model is outside its range of validity";
      m.force.Add(ts, values[m.iforce]);
    }
    if (!summary.stop_time && omega_drop > 0 && std::abs(speed) < 1e-3 * omega_drop) {
      summary.stop_time = ts;
      if (options.stop_when_rotor_stopped) stopped = true;
    }
  };

  // The samples at t = 0 (before any step; also when the first segment has zero length).
  while (!stopped && clock.Next() <= 0) {
    bool metric = false, output = false;
    const double ts = clock.Pop(&metric, &output);
    process_sample(ts, x, metric, output);
  }
  for (int segment = 0; segment < 2 && failure.empty() && sink_error.empty() && !stopped;
       ++segment) {
    failed_phase = segment == 1;
    const double seg_end = failed_phase ? t_end : t_drop;
    if (!(seg_end > t)) continue;  // a zero-length segment: nothing to integrate
    auto system = [&](const State& xv, State& dxdt, double tv) {
      dyn.Rhs(xv.data(), dxdt.data(), tv, failed_phase, ws);
    };
    using Dopri = odeint::runge_kutta_dopri5<State>;
    using Controlled =
        odeint::controlled_runge_kutta<Dopri, WeightedErrorChecker,
                                       odeint::default_step_adjuster<double, double>>;
    odeint::dense_output_runge_kutta<Controlled> stepper(
        Controlled(WeightedErrorChecker(atol, sim.rtol),
                   odeint::default_step_adjuster<double, double>(max_step), Dopri()));
    stepper.initialize(x, t, std::min(1e-6, max_step));
    // Samples at the segment start belong to the earlier physics (already processed).
    long segment_steps = 0;
    while (stepper.current_time() < seg_end && !stopped) {
      try {
        stepper.do_step(system);
      } catch (const std::exception& e) {
        failure = std::string("integrator gave up near t = ") +
                  std::to_string(stepper.current_time()) + " s: " + e.what();
        break;
      }
      ++summary.steps;
      ++segment_steps;
      const State& xc = stepper.current_state();
      if (!std::all_of(xc.begin(), xc.end(), [](double v) { return std::isfinite(v); })) {
        failure = "state became non-finite at t = " + std::to_string(stepper.current_time()) + " s";
        break;
      }
      if (stepper.current_time_step() < sim.min_step) {
        failure = "step size collapsed to " + std::to_string(stepper.current_time_step()) +
                  " s at t = " + std::to_string(stepper.current_time()) + " s";
        break;
      }
      if (options.interrupt && options.interrupt->load(std::memory_order_relaxed)) {
        failure = "interrupted at t = " + std::to_string(stepper.current_time()) +
                  " s; the samples and metrics up to then are kept";
        break;
      }
      if (summary.steps >= sim.max_steps) {
        failure = "step budget simulation.max_steps = " + std::to_string(sim.max_steps) +
                  " exhausted at t = " + std::to_string(stepper.current_time()) + " s";
        break;
      }
      const double reach = std::min(stepper.current_time(), seg_end);
      while (!stopped && clock.Next() <= reach + 1e-12 * reach) {
        bool metric = false, output = false;
        const double tk = clock.Pop(&metric, &output);
        stepper.calc_state(std::min(tk, seg_end), xs);
        process_sample(tk, xs, metric, output);
      }
      if (!invalid.empty()) {
        failure = invalid;
        break;
      }
      if (!sink_error.empty()) {
        failure = sink_error;
        break;
      }
      if ((summary.steps & 255) == 0 && options.progress && wall() >= next_progress) {
        options.progress(stepper.current_time(), t_end);
        next_progress = wall() + options.progress_interval;
      }
    }
    if (segment_steps == 0) continue;  // no step taken: x and t are those of the start
    if (!failure.empty()) {
      t = stepper.current_time();
      x = stepper.current_state();  // speed_final and energies at the failure, not the drop
      break;
    }
    const double t_stop = std::min(stepper.current_time(), seg_end);
    stepper.calc_state(t_stop, x);
    t = t_stop;
    if (stopped && summary.stop_time) {
      t = *summary.stop_time;
      stepper.calc_state(t, x);
    }
  }
  if (failure.empty() && !sink_error.empty()) failure = sink_error;

  // Summary.
  summary.end_time = t;
  summary.speed_final = dyn.SpinSpeed(x.data());
  if (!failure.empty()) {
    summary.status = SimulationStatus::kFailed;
    summary.message = failure;
  } else if (stopped) {
    summary.status = SimulationStatus::kRotorStopped;
    summary.message = "rotor speed fell below 1e-3 of its value at the drop";
  } else {
    summary.status = SimulationStatus::kCompleted;
    summary.message = "reached simulation.duration";
  }
  for (BearingMetrics& m : bms) {
    summary.first_contact_time[m.name] = m.force.first_time();
    summary.peak_force[m.name] = m.force.peak();
    summary.whirl[m.name] = {m.whirl.contact_fraction(), m.whirl.frequency_hz()};
    if (!m.scored) continue;
    summary.vval[m.name] = m.vval.whole_record_vval();
    auto& w = summary.vval_windows[m.name];
    for (const VvalWindow& vw : m.vval.windows()) w.push_back({vw.t_start, vw.t_end, vw.vval});
    summary.vval_max = std::max(summary.vval_max,
                                window > 0 ? m.vval.max_window_vval() : m.vval.whole_record_vval());
  }
  for (AbbMetrics& m : ams) {
    summary.first_contact_time[m.name] = m.force.first_time();
    summary.peak_force[m.name] = m.force.peak();
  }
  const Eigen::Vector4d acc = dyn.EnergyAccounts(x.data());
  summary.energy_friction = acc(0);
  summary.energy_contact_damping = acc(1);
  summary.energy_other_damping = acc(2);
  summary.energy_input = acc(3);
  summary.energy_change = dyn.MechanicalEnergy(x.data()) - e0;
  summary.energy_balance_error = summary.energy_change - (acc(3) - acc(0) - acc(1) - acc(2));
  if (sink) {
    try {
      sink->End();
    } catch (const std::exception& e) {
      if (summary.status != SimulationStatus::kFailed) {
        summary.status = SimulationStatus::kFailed;
        summary.message = std::string("sample sink: ") + e.what();
      }
    }
  }
  summary.wall_time = wall();
  return summary;
}

}  // namespace touchdown::sim
