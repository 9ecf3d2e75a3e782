#include "output/metrics.h"

#include <cmath>
#include <cstdint>
#include <numbers>
#include <vector>

#include "util/test_util.h"

namespace touchdown::sim {
namespace {

using ::touchdown::testing::IsNear;
constexpr double kPi = std::numbers::pi;

// Circular orbit of radius rho at whirl frequency f_whirl (Hz, signed), sampled at f_s for
// `samples` samples starting at t0. The phase is reduced exactly with integer arithmetic
// (f_whirl * i / f_s as a rational), so the angle carries no error growing with time.
struct Orbit {
  double rho;
  int64_t f_whirl;  // Hz, integer so that the phase reduces exactly
  int64_t f_s;      // Hz
  double t0 = 0.0;
  double Angle(int64_t i) const {
    const int64_t k = ((f_whirl * i) % f_s + f_s) % f_s;
    return 2.0 * kPi * static_cast<double>(k) / static_cast<double>(f_s);
  }
  double T(int64_t i) const { return t0 + static_cast<double>(i) / static_cast<double>(f_s); }
  double X(int64_t i) const { return rho * std::cos(Angle(i)); }
  double Y(int64_t i) const { return rho * std::sin(Angle(i)); }
};

// ---------------------------------------------------------------------------------------------
// Vval

TEST(MetricsVval, CircularSynchronousOrbitMatchesExactChordFormula) {
  const double clearance = 2e-4;                   // m
  const Orbit orbit{0.8 * clearance, 100, 10000};  // 6000 rpm synchronous whirl, 10 kHz
  const int n = 250;
  const int64_t terms = 2000;  // 0.2 s, 8 windows
  VvalAccumulator vval(clearance, static_cast<double>(orbit.f_s), n);
  for (int64_t i = 0; i <= terms; ++i) vval.Add(orbit.T(i), orbit.X(i), orbit.Y(i));

  const double omega = 2.0 * kPi * static_cast<double>(orbit.f_whirl);  // rad/s
  const double fs = static_cast<double>(orbit.f_s);
  // Every sample step is a chord of length 2 rho sin(Omega / (2 f_s)).
  const double chord = 2.0 * orbit.rho * std::sin(omega / (2.0 * fs));
  const double exact = chord * fs / clearance;  // (n chords / clearance) * f_s / n
  EXPECT_EQ(vval.samples(), terms + 1);
  EXPECT_EQ(vval.terms(), terms);
  EXPECT_TRUE(IsNear(vval.whole_record_vval(), exact, 1e-12));
  EXPECT_TRUE(
      IsNear(vval.whole_record_dval(), chord * static_cast<double>(terms) / clearance, 1e-12));
  ASSERT_EQ(vval.windows().size(), 8u);
  for (size_t k = 0; k < vval.windows().size(); ++k) {
    const VvalWindow& w = vval.windows()[k];
    EXPECT_TRUE(IsNear(w.vval, exact, 1e-12)) << "window " << k;
    EXPECT_DOUBLE_EQ(w.t_start, orbit.T(static_cast<int64_t>(k) * n));
    EXPECT_DOUBLE_EQ(w.t_end, orbit.T(static_cast<int64_t>(k + 1) * n));
  }
  EXPECT_TRUE(IsNear(vval.max_window_vval(), exact, 1e-12));

  // Arc approximation rho * Omega / clearance: the chord/arc ratio is sin(h)/h with
  // h = Omega / (2 f_s), and 1 - h^2/6 <= sin(h)/h <= 1 - h^2/6 + h^4/120, so Vval falls short of
  // the arc value by a relative h^2/6 (to O(h^4)).
  const double arc = orbit.rho * omega / clearance;
  const double h = omega / (2.0 * fs);
  const double rel_short = (arc - vval.whole_record_vval()) / arc;
  EXPECT_GT(rel_short, 0.0);
  EXPECT_LE(rel_short, h * h / 6.0 + 1e-12);
  EXPECT_GE(rel_short, h * h / 6.0 - std::pow(h, 4) / 120.0 - 1e-12);
  EXPECT_TRUE(IsNear(vval.whole_record_vval(), arc, h * h / 6.0 + 1e-12));
}

// Toy path with 3-4-5 distances: 7 samples x_0..x_6 -> 6 distance terms.
//   d = 5, 4, 3 | 1, 2, 10
struct ToyPoint {
  double x, y;
};
const std::vector<ToyPoint> kToyPath{{0, 0}, {3, 4}, {3, 0}, {0, 0}, {1, 0}, {1, 2}, {7, 10}};

TEST(MetricsVval, ToyPathWindowSumsByHand) {
  const double clearance = 0.5, fs = 100.0, t0 = 0.25;
  VvalAccumulator vval(clearance, fs, 3);
  for (size_t i = 0; i < kToyPath.size(); ++i)
    vval.Add(t0 + static_cast<double>(i) / fs, kToyPath[i].x, kToyPath[i].y);

  ASSERT_EQ(vval.windows().size(), 2u);
  // Dval_1 = (5 + 4 + 3) / 0.5 = 24, Vval_1 = 24 * 100 / 3 = 800.
  EXPECT_TRUE(IsNear(vval.windows()[0].vval, 800.0, 1e-15));
  EXPECT_DOUBLE_EQ(vval.windows()[0].t_start, t0);
  EXPECT_DOUBLE_EQ(vval.windows()[0].t_end, t0 + 3 / fs);
  // Dval_2 = (1 + 2 + 10) / 0.5 = 26, Vval_2 = 26 * 100 / 3.
  EXPECT_TRUE(IsNear(vval.windows()[1].vval, 2600.0 / 3.0, 1e-15));
  EXPECT_DOUBLE_EQ(vval.windows()[1].t_start, t0 + 3 / fs);
  EXPECT_DOUBLE_EQ(vval.windows()[1].t_end, t0 + 6 / fs);
  EXPECT_TRUE(IsNear(vval.max_window_vval(), 2600.0 / 3.0, 1e-15));
  // Whole record: one window of N = 6 terms; Dval = 25 / 0.5 = 50 = Dval_1 + Dval_2.
  EXPECT_TRUE(IsNear(vval.whole_record_dval(), 50.0, 1e-15));
  EXPECT_TRUE(IsNear(vval.whole_record_vval(), 50.0 * 100.0 / 6.0, 1e-15));
  EXPECT_TRUE(IsNear(vval.whole_record_vval(),
                     (vval.windows()[0].vval + vval.windows()[1].vval) / 2.0, 1e-15));
}

TEST(MetricsVval, IncompleteTrailingWindowIsDroppedButCountsInWholeRecord) {
  const double clearance = 0.5, fs = 100.0;
  VvalAccumulator vval(clearance, fs, 4);  // 6 terms: one window of 4, 2 trailing terms dropped
  for (size_t i = 0; i < kToyPath.size(); ++i)
    vval.Add(static_cast<double>(i) / fs, kToyPath[i].x, kToyPath[i].y);
  ASSERT_EQ(vval.windows().size(), 1u);
  // Dval_1 = (5 + 4 + 3 + 1) / 0.5 = 26, Vval_1 = 26 * 100 / 4 = 650.
  EXPECT_TRUE(IsNear(vval.windows()[0].vval, 650.0, 1e-15));
  EXPECT_DOUBLE_EQ(vval.windows()[0].t_end, 4 / fs);
  EXPECT_TRUE(IsNear(vval.max_window_vval(), 650.0, 1e-15));  // not the larger trailing part
  EXPECT_TRUE(IsNear(vval.whole_record_vval(), 50.0 * 100.0 / 6.0, 1e-15));

  // Window 3 with an 8th sample: 7 terms, the 7th is an incomplete third window.
  VvalAccumulator vval3(clearance, fs, 3);
  for (size_t i = 0; i < kToyPath.size(); ++i)
    vval3.Add(static_cast<double>(i) / fs, kToyPath[i].x, kToyPath[i].y);
  vval3.Add(7 / fs, 7.0, 10.5);  // d_7 = 0.5
  EXPECT_EQ(vval3.windows().size(), 2u);
  EXPECT_TRUE(IsNear(vval3.whole_record_vval(), 51.0 * 100.0 / 7.0, 1e-15));
}

TEST(MetricsVval, WholeRecordOnlyAndDegenerateRecords) {
  VvalAccumulator none(0.5, 100.0, 0);
  EXPECT_EQ(none.whole_record_vval(), 0.0);  // no sample
  EXPECT_EQ(none.max_window_vval(), 0.0);
  none.Add(0.0, 1.0, 1.0);
  EXPECT_EQ(none.whole_record_vval(), 0.0);  // one sample: no distance term yet
  EXPECT_EQ(none.terms(), 0);
  for (size_t i = 1; i < kToyPath.size(); ++i)
    none.Add(static_cast<double>(i) / 100.0, kToyPath[i].x, kToyPath[i].y);
  EXPECT_TRUE(none.windows().empty());  // window 0: whole record only
  // First step from (1, 1) to (3, 4): sqrt(13); then 4 + 3 + 1 + 2 + 10.
  const double dval = (std::sqrt(13.0) + 20.0) / 0.5;
  EXPECT_TRUE(IsNear(none.whole_record_vval(), dval * 100.0 / 6.0, 1e-15));
  EXPECT_EQ(none.max_window_vval(), none.whole_record_vval());

  // Record shorter than one window: no window, max falls back to the whole record.
  VvalAccumulator short_record(0.5, 100.0, 1000);
  for (size_t i = 0; i < kToyPath.size(); ++i)
    short_record.Add(static_cast<double>(i) / 100.0, kToyPath[i].x, kToyPath[i].y);
  EXPECT_TRUE(short_record.windows().empty());
  EXPECT_TRUE(IsNear(short_record.max_window_vval(), 50.0 * 100.0 / 6.0, 1e-15));

  // A rotor at rest has Vval 0.
  VvalAccumulator rest(0.5, 100.0, 2);
  for (int i = 0; i < 10; ++i) rest.Add(i / 100.0, 0.1, -0.2);
  EXPECT_EQ(rest.whole_record_vval(), 0.0);
  EXPECT_EQ(rest.windows().size(), 4u);
  EXPECT_EQ(rest.max_window_vval(), 0.0);
}

TEST(MetricsVval, WindowOfOneTermIsPerStepSpeed) {
  VvalAccumulator vval(2.0, 10.0, 1);
  vval.Add(0.0, 0.0, 0.0);
  vval.Add(0.1, 3.0, 4.0);  // 5 m in 0.1 s = 50 m/s = 25 clearances/s
  vval.Add(0.2, 3.0, 4.0);
  ASSERT_EQ(vval.windows().size(), 2u);
  EXPECT_DOUBLE_EQ(vval.windows()[0].vval, 25.0);
  EXPECT_DOUBLE_EQ(vval.windows()[1].vval, 0.0);
  EXPECT_DOUBLE_EQ(vval.max_window_vval(), 25.0);
  EXPECT_DOUBLE_EQ(vval.whole_record_vval(), 12.5);
}

TEST(MetricsVvalDeathTest, RejectsInvalidConstruction) {
  EXPECT_DEATH(VvalAccumulator(0.0, 100.0, 1), "clearance");
  EXPECT_DEATH(VvalAccumulator(1e-3, -1.0, 1), "sample rate");
  EXPECT_DEATH(VvalAccumulator(1e-3, 100.0, -1), "window");
}

// ---------------------------------------------------------------------------------------------
// Whirl

TEST(MetricsWhirl, BackwardCircularOrbitMinus50Hz) {
  const Orbit orbit{1e-4, -50, 10000};
  WhirlEstimator whirl;
  for (int64_t i = 0; i <= 2000; ++i) whirl.Add(orbit.T(i), orbit.X(i), orbit.Y(i), true);
  EXPECT_NEAR(whirl.frequency_hz(), -50.0, 1e-9);
  EXPECT_EQ(whirl.contact_fraction(), 1.0);
  EXPECT_NEAR(whirl.contact_time(), 0.2, 1e-12);
  EXPECT_NEAR(whirl.whirl_angle(), -2.0 * kPi * 10.0, 1e-9);  // ten backward turns
}

TEST(MetricsWhirl, ForwardCircularOrbit) {
  const Orbit orbit{3e-4, 137, 10000, 1.5};
  WhirlEstimator whirl;
  for (int64_t i = 0; i <= 2000; ++i) whirl.Add(orbit.T(i), orbit.X(i), orbit.Y(i), true);
  EXPECT_NEAR(whirl.frequency_hz(), 137.0, 1e-9);
}

TEST(MetricsWhirl, CounterClockwiseIsPositive) {
  WhirlEstimator whirl;
  whirl.Add(0.0, 1.0, 0.0, true);
  whirl.Add(1.0, 0.0, 1.0, true);   // +pi/2
  whirl.Add(2.0, -1.0, 0.0, true);  // +pi/2
  EXPECT_DOUBLE_EQ(whirl.whirl_angle(), kPi);
  EXPECT_DOUBLE_EQ(whirl.frequency_hz(), 0.25);
  // A half turn per step is taken as +pi (the increment lies in (-pi, pi]).
  WhirlEstimator half;
  half.Add(0.0, 1.0, 0.0, true);
  half.Add(1.0, -1.0, -0.0, true);
  EXPECT_DOUBLE_EQ(half.whirl_angle(), kPi);
}

TEST(MetricsWhirl, ContactHalfTheTime) {
  const Orbit orbit{1e-4, -50, 10000};
  WhirlEstimator whirl;
  // 2000 samples in blocks of 100: in contact, free, in contact, ...
  for (int64_t i = 0; i < 2000; ++i) {
    const bool contact = (i / 100) % 2 == 0;
    // Off contact the rotor is somewhere else entirely (no whirl information there).
    const double scale = contact ? 1.0 : 0.3;
    whirl.Add(orbit.T(i), scale * orbit.X(i) + (contact ? 0.0 : 5e-5), scale * orbit.Y(i), contact);
  }
  EXPECT_EQ(whirl.contact_fraction(), 0.5);
  EXPECT_EQ(whirl.contact_samples(), 1000);
  EXPECT_NEAR(whirl.frequency_hz(), -50.0, 1e-9);
  EXPECT_NEAR(whirl.contact_time(), 10 * 99 / 10000.0, 1e-12);  // 99 in-contact pairs per block
}

TEST(MetricsWhirl, WrapAroundAcrossPlusMinusPi) {
  // Forward through the atan2 cut at +-pi: from pi - 0.1 in steps of +0.02 rad.
  WhirlEstimator fwd;
  for (int i = 0; i <= 10; ++i) {
    const double a = kPi - 0.1 + 0.02 * i;
    fwd.Add(i * 1e-3, 2.0 * std::cos(a), 2.0 * std::sin(a), true);
  }
  EXPECT_NEAR(fwd.whirl_angle(), 0.2, 1e-12);
  EXPECT_NEAR(fwd.frequency_hz(), 0.2 / (2.0 * kPi * 1e-2), 1e-9);
  // Backward through the cut: from -pi + 0.1 in steps of -0.03 rad.
  WhirlEstimator bwd;
  for (int i = 0; i <= 10; ++i) {
    const double a = -kPi + 0.1 - 0.03 * i;
    bwd.Add(i * 1e-3, std::cos(a), std::sin(a), true);
  }
  EXPECT_NEAR(bwd.whirl_angle(), -0.3, 1e-12);
  EXPECT_NEAR(bwd.frequency_hz(), -0.3 / (2.0 * kPi * 1e-2), 1e-9);
}

TEST(MetricsWhirl, NeverInContactAndJumpsOutOfContactDoNotCount) {
  WhirlEstimator never;
  EXPECT_EQ(never.contact_fraction(), 0.0);
  EXPECT_EQ(never.frequency_hz(), 0.0);
  for (int i = 0; i < 10; ++i) never.Add(i * 1e-3, std::cos(i), std::sin(i), false);
  EXPECT_EQ(never.contact_fraction(), 0.0);
  EXPECT_EQ(never.frequency_hz(), 0.0);

  // In contact from angle 0 to 0.5 (forward), lift off, come back at angle 3.0 and move
  // forward to 3.1: only the two contact arcs count (0.5 + 0.1 rad over 5 + 1 steps).
  WhirlEstimator w;
  int step = 0;
  for (int i = 0; i <= 5; ++i, ++step)
    w.Add(step * 1e-3, std::cos(0.1 * i), std::sin(0.1 * i), true);
  w.Add(step++ * 1e-3, 0.0, 0.0, false);
  w.Add(step++ * 1e-3, -0.5, -0.5, false);
  w.Add(step++ * 1e-3, std::cos(3.0), std::sin(3.0), true);
  w.Add(step++ * 1e-3, std::cos(3.1), std::sin(3.1), true);
  EXPECT_NEAR(w.whirl_angle(), 0.6, 1e-12);
  EXPECT_NEAR(w.contact_time(), 6e-3, 1e-15);
  EXPECT_NEAR(w.frequency_hz(), 0.6 / (2.0 * kPi * 6e-3), 1e-9);
  EXPECT_NEAR(w.contact_fraction(), 8.0 / 10.0, 1e-15);
}

// ---------------------------------------------------------------------------------------------
// PeakTracker

TEST(MetricsPeak, FirstNonZeroTimeAndPeak) {
  PeakTracker p;
  EXPECT_EQ(p.peak(), 0.0);
  EXPECT_FALSE(p.first_time().has_value());
  EXPECT_FALSE(p.peak_time().has_value());
  const std::vector<double> values{0.0, 0.0, 5.0, 3.0, 9.0, 9.0, 0.0, 2.0};
  for (size_t i = 0; i < values.size(); ++i) p.Add(0.1 * static_cast<double>(i), values[i]);
  ASSERT_TRUE(p.first_time().has_value());
  EXPECT_DOUBLE_EQ(*p.first_time(), 0.2);
  EXPECT_EQ(p.peak(), 9.0);
  ASSERT_TRUE(p.peak_time().has_value());
  EXPECT_DOUBLE_EQ(*p.peak_time(), 0.4);  // first time the peak was reached
}

TEST(MetricsPeak, ThresholdNeverExceededAndNaNIgnored) {
  PeakTracker p(1.0);
  p.Add(0.0, 0.5);
  p.Add(0.1, std::nan(""));
  p.Add(0.2, 1.0);  // not > threshold
  EXPECT_FALSE(p.first_time().has_value());
  EXPECT_EQ(p.peak(), 1.0);
  p.Add(0.3, 1.5);
  EXPECT_DOUBLE_EQ(*p.first_time(), 0.3);
  EXPECT_EQ(p.peak(), 1.5);

  PeakTracker zero;
  for (int i = 0; i < 5; ++i) zero.Add(i, 0.0);
  EXPECT_FALSE(zero.first_time().has_value());  // a component never in contact
  EXPECT_EQ(zero.peak(), 0.0);
}

TEST(WhirlEstimator, ForwardAndBackwardAnglesSplitTheSweep) {
  // Two forward turns, then half a backward turn, 100 samples per turn, all in contact.
  WhirlEstimator w;
  const double pi = std::numbers::pi;
  int k = 0;
  for (int i = 0; i <= 200; ++i, ++k)
    w.Add(k * 1e-3, std::cos(2 * pi * i / 100), std::sin(2 * pi * i / 100), true);
  for (int i = 1; i <= 50; ++i, ++k)
    w.Add(k * 1e-3, std::cos(-2 * pi * i / 100), std::sin(-2 * pi * i / 100), true);
  EXPECT_NEAR(w.forward_angle(), 4 * pi, 1e-9);
  EXPECT_NEAR(w.backward_angle(), pi, 1e-9);
  EXPECT_NEAR(w.whirl_angle(), 3 * pi, 1e-9);
}

}  // namespace
}  // namespace touchdown::sim
