#include "output/run_metrics.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "touchdown/core/error.h"
#include "touchdown/core/message_text.h"

namespace touchdown::sim {
namespace {

int ChannelIndex(const std::vector<std::string>& names, const std::string& name) {
  const auto it = std::find(names.begin(), names.end(), name);
  TD_CHECK(it != names.end(), "missing channel " + name);
  return static_cast<int>(it - names.begin());
}

}  // namespace

RunMetrics::RunMetrics(const Model& model, const std::vector<std::string>& channels)
    : sim_(model.spec.simulation),
      t_drop_(std::min(model.spec.drop.time, model.spec.simulation.duration)) {
  const ProblemSpec& spec = model.spec;
  const double fs = sim_.sample_rate;
  // 64-bit: a window of 3e5 s at 10 kHz is 3e9 samples.
  const double n = spec.metrics.window * fs;
  window_ = spec.metrics.window > 0 ? std::max<int64_t>(1, std::llround(std::min(n, 9e18))) : 0;
  for (const BackupBearingSpec& b : spec.backup_bearings) {
    const auto& list = spec.metrics.bearings;
    Bearing m{b.name,
              ChannelIndex(channels, b.name + ".x"),
              ChannelIndex(channels, b.name + ".y"),
              ChannelIndex(channels, b.name + ".force"),
              VvalAccumulator(b.clearance, fs, window_),
              WhirlEstimator(),
              PeakTracker(),
              list.empty() || std::find(list.begin(), list.end(), b.name) != list.end()};
    m.clearance = b.clearance;
    min_clearance_ = min_clearance_ == 0 ? b.clearance : std::min(min_clearance_, b.clearance);
    bbs_.push_back(std::move(m));
  }
  for (const AxialBackupBearingSpec& b : spec.axial_backup_bearings) {
    Axial a;
    a.name = b.name;
    a.iforce = ChannelIndex(channels, b.name + ".force");
    a.itilt = ChannelIndex(channels, b.name + ".tilt");
    a.radius = b.radius;
    a.airgap = b.airgap;
    abbs_.push_back(std::move(a));
  }
  for (const MagneticBearingSpec& a : spec.magnetic_bearings)
    if (a.type == MagneticBearingSpec::Type::kRadial) {
      iamb_.push_back(ChannelIndex(channels, a.name + ".x"));
      iamb_.push_back(ChannelIndex(channels, a.name + ".y"));
    }
  ispeed_ = ChannelIndex(channels, "rotor.speed");
}

void RunMetrics::Add(double ts, const double* values) {
  if (ts + 1e-12 < t_drop_) {
    // Before the drop: the AMBs should hold the rotor clear of the backup bearings.
    for (Bearing& m : bbs_) m.pre_drop_force = std::max(m.pre_drop_force, values[m.iforce]);
    for (size_t i = 0; i + 1 < iamb_.size(); i += 2)
      pre_drop_amb_ = std::max(pre_drop_amb_, std::hypot(values[iamb_[i]], values[iamb_[i + 1]]));
    return;
  }
  const double speed = values[ispeed_];
  if (omega_drop_ < 0) omega_drop_ = speed;
  for (Bearing& m : bbs_) {
    const double penetration = std::hypot(values[m.ix], values[m.iy]) - m.clearance;
    m.max_penetration = std::max(m.max_penetration, penetration);
    if (sim_.max_penetration > 0 && penetration > sim_.max_penetration * m.clearance &&
        invalid_.empty())
      invalid_ = "contact penetration at " + m.name + " reached " +
                 std::to_string(penetration * 1e6) +
                 " um (> simulation.max_penetration = " + std::to_string(sim_.max_penetration) +
                 " x clearance) at t = " + std::to_string(ts) +
                 " s: the penalty contact is outside its range of validity (raise the contact "
                 "stiffness, or the rotor has left the bearing)";
    m.vval.Add(ts, values[m.ix], values[m.iy]);
    m.whirl.Add(ts, values[m.ix], values[m.iy], values[m.iforce] > 0);
    m.force.Add(ts, values[m.iforce]);
  }
  for (Axial& m : abbs_) {
    // The ABB laws assume small tilt: the collar edge may move axially by R phi, but not by
    // more than the airgap (beyond it the collar would sweep through the bearing face).
    const double tilt = values[m.itilt], force = values[m.iforce];
    const double edge = m.radius * tilt;
    if (sim_.max_abb_tilt > 0 && edge > sim_.max_abb_tilt * m.airgap && invalid_.empty())
      invalid_ = "collar tilt at " + m.name + " reached " + Sig(tilt) +
                 " rad: R_ABB * tilt = " + Sig(edge * 1e6) +
                 " um (> simulation.max_abb_tilt = " + Sig(sim_.max_abb_tilt) +
                 " x airgap = " + Sig(sim_.max_abb_tilt * m.airgap * 1e6) +
                 " um) at t = " + std::to_string(ts) +
                 " s: the small-tilt ABB model is outside its range of validity";
    m.force.Add(ts, force);
    ++m.samples;
    if (force > 0) ++m.contact_samples;
    m.force_sum.Add(force);
    m.max_tilt = std::max(m.max_tilt, tilt);
  }
  if (!stop_time_ && omega_drop_ > 0 && std::abs(speed) < 1e-3 * omega_drop_) stop_time_ = ts;
}

void RunMetrics::Fill(SimulationSummary* s) const {
  for (const Bearing& m : bbs_) {
    s->first_contact_time[m.name] = m.force.first_time();
    s->peak_force[m.name] = m.force.peak();
    s->peak_force_time[m.name] = m.force.peak() > 0 ? m.force.peak_time() : std::optional<double>();
    s->max_penetration[m.name] = std::max(0.0, m.max_penetration);
    WhirlResult w{m.whirl.contact_fraction(), m.whirl.frequency_hz(), WhirlDirection::kNone};
    const double fwd = m.whirl.forward_angle(), bwd = m.whirl.backward_angle();
    if (m.whirl.contact_time() > 0 && fwd + bwd > 0)
      w.direction = bwd <= 0.1 * (fwd + bwd)   ? WhirlDirection::kForward
                    : fwd <= 0.1 * (fwd + bwd) ? WhirlDirection::kBackward
                                               : WhirlDirection::kMixed;
    s->whirl[m.name] = w;
    if (m.pre_drop_force > 0)
      s->warnings.push_back(m.name + " carries " + Sig(m.pre_drop_force) +
                            " N before the drop: the magnetic bearings do not hold the rotor "
                            "clear of its backup bearings (too weak, or unstable)");
    if (!m.scored) continue;
    s->vval[m.name] = m.vval.whole_record_vval();
    auto& wl = s->vval_windows[m.name];
    for (const VvalWindow& vw : m.vval.windows()) wl.push_back({vw.t_start, vw.t_end, vw.vval});
    s->vval_max =
        std::max(s->vval_max, window_ > 0 ? m.vval.max_window_vval() : m.vval.whole_record_vval());
  }
  if (min_clearance_ > 0 && pre_drop_amb_ > 0.5 * min_clearance_)
    s->warnings.push_back("a radial magnetic bearing journal moved " + Sig(pre_drop_amb_ * 1e6) +
                          " um from its centre before the drop (more than half the smallest BB "
                          "clearance): the AMB loop is too weak or unstable");
  for (const Axial& m : abbs_) {
    s->first_contact_time[m.name] = m.force.first_time();
    s->peak_force[m.name] = m.force.peak();
    s->peak_force_time[m.name] = m.force.peak() > 0 ? m.force.peak_time() : std::optional<double>();
    AbbResult r;
    if (m.samples > 0) {
      r.contact_fraction = static_cast<double>(m.contact_samples) / static_cast<double>(m.samples);
      r.mean_force = m.force_sum.value() / static_cast<double>(m.samples);
    }
    r.peak_force = m.force.peak();
    r.max_tilt = m.max_tilt;
    s->abb[m.name] = r;
  }
}

}  // namespace touchdown::sim
