#include "output/metrics.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

#include "touchdown/core/error.h"

namespace touchdown::sim {

void CompensatedSum::Add(double v) {
  const double t = sum_ + v;
  if (std::abs(sum_) >= std::abs(v)) {
    compensation_ += (sum_ - t) + v;
  } else {
    compensation_ += (v - t) + sum_;
  }
  sum_ = t;
}

// ---------------------------------------------------------------------------------------------
// VvalAccumulator

VvalAccumulator::VvalAccumulator(double clearance_m, double sample_rate_hz, int64_t window_samples)
    : clearance_(clearance_m), sample_rate_(sample_rate_hz), window_(window_samples) {
  TD_CHECK(clearance_m > 0.0 && std::isfinite(clearance_m),
           "Vval clearance must be finite and > 0, got " + std::to_string(clearance_m));
  TD_CHECK(sample_rate_hz > 0.0 && std::isfinite(sample_rate_hz),
           "Vval sample rate must be finite and > 0, got " + std::to_string(sample_rate_hz));
  TD_CHECK(window_samples >= 0,
           "Vval window must be >= 0 samples, got " + std::to_string(window_samples));
}

void VvalAccumulator::Add(double t, double x, double y) {
  if (samples_++ == 0) {
    prev_x_ = x;
    prev_y_ = y;
    window_t_start_ = t;
    return;
  }
  const double dx = x - prev_x_;
  const double dy = y - prev_y_;
  const double d = std::sqrt(dx * dx + dy * dy);
  prev_x_ = x;
  prev_y_ = y;
  total_.Add(d);
  if (window_ <= 0) return;
  window_sum_.Add(d);
  if (++window_terms_ == window_) {
    const double dval = window_sum_.value() / clearance_;
    windows_.push_back({window_t_start_, t, dval * sample_rate_ / window_});
    window_sum_.Reset();
    window_terms_ = 0;
    window_t_start_ = t;  // sample kn starts window k+1
  }
}

double VvalAccumulator::whole_record_dval() const { return total_.value() / clearance_; }

double VvalAccumulator::whole_record_vval() const {
  const int64_t n = terms();
  if (n == 0) return 0.0;
  return whole_record_dval() * sample_rate_ / static_cast<double>(n);
}

double VvalAccumulator::max_window_vval() const {
  if (windows_.empty()) return whole_record_vval();
  double m = windows_.front().vval;
  for (const VvalWindow& w : windows_) m = std::max(m, w.vval);
  return m;
}

// ---------------------------------------------------------------------------------------------
// WhirlEstimator

void WhirlEstimator::Add(double t, double x, double y, bool in_contact) {
  ++samples_;
  if (in_contact) ++contact_samples_;
  const bool valid = in_contact && (x != 0.0 || y != 0.0);
  if (valid && prev_valid_) {
    // Angle from the previous to the current position vector, in [-pi, pi]; atan2 of
    // (cross, dot) is exact across the +-pi cut of atan2(y, x).
    const double cross = prev_x_ * y - prev_y_ * x;
    const double dot = prev_x_ * x + prev_y_ * y;
    double dtheta = std::atan2(cross, dot);
    if (dtheta <= -std::numbers::pi) dtheta += 2.0 * std::numbers::pi;  // into (-pi, pi]
    angle_.Add(dtheta);
    (dtheta > 0 ? forward_ : backward_).Add(std::abs(dtheta));
    contact_time_.Add(t - prev_t_);
  }
  prev_valid_ = valid;
  prev_t_ = t;
  prev_x_ = x;
  prev_y_ = y;
}

double WhirlEstimator::contact_fraction() const {
  if (samples_ == 0) return 0.0;
  return static_cast<double>(contact_samples_) / static_cast<double>(samples_);
}

double WhirlEstimator::frequency_hz() const {
  const double time = contact_time_.value();
  if (!(time > 0.0)) return 0.0;
  return angle_.value() / (2.0 * std::numbers::pi * time);
}

// ---------------------------------------------------------------------------------------------
// PeakTracker

void PeakTracker::Add(double t, double value) {
  if (std::isnan(value)) return;
  if (!has_peak_ || value > peak_) {
    has_peak_ = true;
    peak_ = value;
    peak_time_ = t;
  }
  if (!first_time_ && value > threshold_) first_time_ = t;
}

std::optional<double> PeakTracker::peak_time() const {
  if (!has_peak_) return std::nullopt;
  return peak_time_;
}

}  // namespace touchdown::sim
