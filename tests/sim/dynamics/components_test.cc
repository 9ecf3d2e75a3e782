// Known-answer tests of the drop simulator's component models (docs/validation.md, drop
// simulator section): the current-stiffness AMB with PID (axial and radial), the rolling backup
// bearing's inner race (quasi-static, and in high-speed drops with impacts and whirl), the Hertz
// and linear contact laws with and without a flexible housing, and the pure-rolling backward
// whirl in a sliding backup bearing.
#include <algorithm>
#include <cmath>
#include <complex>
#include <numbers>
#include <string>
#include <vector>

#include "touchdown/core/csv_reader.h"
#include "touchdown/sim/modal_analysis.h"
#include "touchdown/sim/simulator.h"
#include "touchdown/sim/timeseries_writer.h"
#include "util/spec_builders.h"
#include "util/test_util.h"

namespace touchdown::sim {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kG = 9.81;

using testing::AssembleFromYaml;
using testing::RunDrop;
using testing::ShortRotorYaml;

// The tests use the short, stiff rotor of simulator_test.cc (ShortRotorYaml: 0.5 m, 0.1 m
// shaft, 20 kg disk at mid-span, 50.67 kg in all), symmetric about z = 0.25 m, and append the
// components per test.

/// Value of `column` at the last sample with time <= t.
double At(const CsvReader& csv, const std::string& column, double t) {
  const size_t it = csv.ColumnIndex("time"), ic = csv.ColumnIndex(column);
  double v = NAN;
  for (const auto& row : csv.rows())
    if (row[it] <= t + 1e-12) v = row[ic];
  return v;
}

/// Least-squares slope of `column` against time over [t0, t1].
double Slope(const CsvReader& csv, const std::string& column, double t0, double t1) {
  const size_t it = csv.ColumnIndex("time"), ic = csv.ColumnIndex(column);
  double n = 0, st = 0, sv = 0, stt = 0, stv = 0;
  for (const auto& row : csv.rows()) {
    if (row[it] < t0 || row[it] > t1) continue;
    n += 1;
    st += row[it];
    sv += row[ic];
    stt += row[it] * row[it];
    stv += row[it] * row[ic];
  }
  return (n * stv - st * sv) / (n * stt - st * st);
}

// ---------------------------------------------------------------------------------------------
// 1. Current-stiffness AMB with PID on the rigid axial DOF. Radial equivalent AMBs hold the
// rotor laterally; nothing fails (drop.fail: []), the rotor does not spin. Per axis
//   F = ki i - ks z,  i = b/ki - (kp z + kI Int z + kd z_f'),  ks < 0,
// so with kI = 0 the static stiffness is k_eq = ki kp + ks = 100 * 1e4 - 2e5 = 8e5 N/m (the
// former sign error, F = ki i + ks z, physics.md §14, would give 1.2e6 N/m: 33 % stiffer).
// The bias b = -F_ax(0) carries the axial force at t = 0, so only a later change deflects.
constexpr double kAmbKi = 100, kAmbKs = -2e5, kAmbKp = 1e4;
constexpr double kAmbKeq = kAmbKi * kAmbKp + kAmbKs;

std::string AxialAmbRotor(const std::string& pid, const std::string& axial_force,
                          double current_max = 0) {
  return ShortRotorYaml() + R"(magnetic_bearings:
  AMB1: {type: radial, at: 0.1, stiffness: 2e6, damping: 2e3}
  AMB2: {type: radial, at: 0.4, stiffness: 2e6, damping: 2e3}
  AAMB: {type: axial, at: 0.25, ki: 100, ks: -2e5, pid: )" +
         pid + ", current_max: " + std::to_string(current_max) + R"(}
loads:
  gravity: [0, -9.81, 0]
  axial_force: )" +
         axial_force + R"(
speed_rpm: 0
drop: {time: 0.001, fail: []}
simulation: {duration: 0.3, sample_rate: 10000, rtol: 1e-9, atol: 1e-14}
metrics: {window: all}
)";
}

TEST(ComponentsPidAmb, StaticDeflectionIsLoadStepOverKiKpPlusKs) {
  // 500 N from t = 0 (carried by the bias), +100 N ramped in over 1 ms at t = 10 ms.
  // kd = 60: c_eq = ki kd = 6000 N s/m, zeta = 0.47 at 20 Hz, so the transient has decayed to
  // exp(-17) ~ 4e-8 by t = 0.3 s; tolerance 1e-5 (the sign error would be off by 33 %).
  const std::string dir = ::testing::TempDir() + "/td_comp_pid_static";
  const auto model = AssembleFromYaml(AxialAmbRotor(
      "{kp: 1e4, ki: 0, kd: 60, tf: 1e-4}", "{table: [[0, 500], [0.01, 500], [0.011, 600]]}"));
  const SimulationSummary s = RunDrop(*model, dir);
  ASSERT_EQ(s.status, SimulationStatus::kCompleted) << s.message;
  const CsvReader csv(dir + "/timeseries.csv");
  // Before the step the bias carries the 500 N exactly.
  EXPECT_LT(std::abs(At(csv, "AAMB.z", 0.0099)), 1e-12);
  const double z = At(csv, "AAMB.z", 0.3);
  const double expected = 100 / kAmbKeq;  // 1.25e-4 m
  std::printf("PID static: z = %.9g m, expected %.9g m, rel err %.2g\n", z, expected,
              testing::RelErr(z, expected));
  EXPECT_TRUE(testing::IsNear(z, expected, 1e-5));
}

TEST(ComponentsPidAmb, IntegralActionRemovesSteadyDeflection) {
  // Same step with kI = 2e5 A/(m s): ki kI = 2e7 N/(m s), the slow closed-loop pole is near
  // -ki kI / k_eq = -25 1/s (Routh: c k = 4.8e9 > m ki kI = 1.0e9, stable), so after 0.6 s the
  // deflection is ~exp(-14) of the proportional one. Limit 1e-3 of 100 N / k_eq; the rotor must
  // first have deflected by a good part of it.
  const std::string dir = ::testing::TempDir() + "/td_comp_pid_integral";
  const auto model =
      AssembleFromYaml(AxialAmbRotor("{kp: 1e4, ki: 2e5, kd: 60, tf: 1e-4}",
                                     "{table: [[0, 500], [0.01, 500], [0.011, 600]]}"),
                       {"simulation.duration=0.6"});
  const SimulationSummary s = RunDrop(*model, dir);
  ASSERT_EQ(s.status, SimulationStatus::kCompleted) << s.message;
  const CsvReader csv(dir + "/timeseries.csv");
  const std::vector<double> z = csv.Column("AAMB.z");
  const double z_peak = *std::max_element(z.begin(), z.end());
  const double z_prop = 100 / kAmbKeq;
  std::printf("PID integral: peak %.4g m (%.3g of dF/k_eq), final %.3g m\n", z_peak,
              z_peak / z_prop, z.back());
  EXPECT_GT(z_peak, 0.3 * z_prop);
  EXPECT_LT(std::abs(z.back()), 1e-3 * z_prop);
}

TEST(ComponentsPidAmb, AxialModeOfModalAnalysisMatchesSimulatedFreeOscillation) {
  // A 1 ms, 200 N triangular axial pulse, then free oscillation (kd = 5: zeta = 0.04). The
  // damped frequency from the zero crossings (linearly interpolated, equally spaced for a
  // damped sinusoid) against `modes`' axial mode, which uses k_eq = ki kp + ks and
  // c_eq = ki kd and ignores the derivative filter: tolerance 1e-3 (the sign error: +22 %).
  // To first order in tf the filtered derivative kd s / (1 + tf s) adds the mass -c_eq tf
  // (-0.05 kg), which raises the frequency by c_eq tf / 2m = 4.9e-4: corrected for it, the
  // simulated frequency must agree to 2e-5 (the next filter term is (omega tf)^2 ~ 2e-4 of the
  // damping, and the interpolated crossings are exact to ~1e-6 at 1000 samples per period).
  const std::string dir = ::testing::TempDir() + "/td_comp_pid_mode";
  const auto model =
      AssembleFromYaml(AxialAmbRotor("{kp: 1e4, ki: 0, kd: 5, tf: 1e-4}",
                                     "{table: [[0, 0], [0.005, 0], [0.006, 200], [0.007, 0]]}"),
                       {"simulation.duration=0.6", "simulation.sample_rate=20000"});
  const std::vector<Mode> modes = ComputeModes(*model, 0);
  const auto axial = std::find_if(modes.begin(), modes.end(),
                                  [](const Mode& m) { return m.kind == ModeKind::kAxial; });
  ASSERT_NE(axial, modes.end());
  // Closed form: sqrt(k_eq / m) with the damping c_eq = ki kd.
  const double m = model->rotor.mass, c = kAmbKi * 5;
  const double f_closed = std::sqrt(kAmbKeq / m - c * c / (4 * m * m)) / (2 * kPi);
  EXPECT_TRUE(testing::IsNear(axial->frequency_hz, f_closed, 1e-9));

  const SimulationSummary s = RunDrop(*model, dir);
  ASSERT_EQ(s.status, SimulationStatus::kCompleted) << s.message;
  const CsvReader csv(dir + "/timeseries.csv");
  const std::vector<double> t = csv.Column("time"), z = csv.Column("AAMB.z");
  std::vector<double> crossings;
  for (size_t i = 1; i < t.size(); ++i)
    if (t[i - 1] > 0.01 && (z[i - 1] < 0) != (z[i] < 0))
      crossings.push_back(t[i - 1] + (t[i] - t[i - 1]) * z[i - 1] / (z[i - 1] - z[i]));
  ASSERT_GE(crossings.size(), 20u);
  const double f_sim = (crossings.size() - 1) / (2 * (crossings.back() - crossings.front()));
  std::printf("axial mode: modes %.6f Hz, simulated %.6f Hz (%zu crossings), rel err %.2g\n",
              axial->frequency_hz, f_sim, crossings.size(),
              testing::RelErr(f_sim, axial->frequency_hz));
  EXPECT_TRUE(testing::IsNear(f_sim, axial->frequency_hz, 1e-3));
  const double m_f = m - c * 1e-4;  // filter mass
  const double f_filter = std::sqrt(kAmbKeq / m_f - c * c / (4 * m_f * m_f)) / (2 * kPi);
  std::printf("  with the filter mass: %.6f Hz, rel err %.2g\n", f_filter,
              testing::RelErr(f_sim, f_filter));
  EXPECT_TRUE(testing::IsNear(f_sim, f_filter, 2e-5));
}

TEST(ComponentsPidAmb, CurrentLimitSaturatesForceAtKiTimesCurrentMax) {
  // F_ax(0) = 200 N needs the bias current -2 A; the step to 400 N needs -4 A, beyond
  // current_max = 3 A (total current, bias included). Saturated, m z'' = F_ax - ki i_max - ks z:
  // an unstable linear ODE (ks < 0) about z* = -(F_ax - ki i_max) / |ks| = -5e-4 m, whose exact
  // solution satisfies y(t-h) + y(t+h) = 2 cosh(lambda h) y(t), y = z - z*, lambda^2 = |ks|/m.
  // Three samples give the measured z*, hence the saturated AMB force F_sat = -|ks| z* - F_ax
  // (expected -ki i_max = -300 N). A limit on the control part only (-5 A) or no limit would
  // hold the rotor at 200 N / k_eq = 2.5e-4 m. Tolerance 1e-5 (integration at rtol 1e-9).
  const std::string dir = ::testing::TempDir() + "/td_comp_pid_limit";
  const auto model =
      AssembleFromYaml(AxialAmbRotor("{kp: 1e4, ki: 0, kd: 60, tf: 1e-4}",
                                     "{table: [[0, 200], [0.005, 200], [0.006, 400]]}", 3),
                       {"simulation.duration=0.08"});
  const SimulationSummary s = RunDrop(*model, dir);
  ASSERT_EQ(s.status, SimulationStatus::kCompleted) << s.message;
  const CsvReader csv(dir + "/timeseries.csv");
  const double t1 = 0.03, h = 0.02;
  const double z1 = At(csv, "AAMB.z", t1), z2 = At(csv, "AAMB.z", t1 + h),
               z3 = At(csv, "AAMB.z", t1 + 2 * h);
  EXPECT_GT(z3, 10 * 200 / kAmbKeq);  // ran away: the AMB cannot hold 400 N
  const double lambda = std::sqrt(-kAmbKs / model->rotor.mass), C = std::cosh(lambda * h);
  const double z_star = (z1 + z3 - 2 * C * z2) / (2 - 2 * C);
  const double f_sat = kAmbKs * z_star - 400;  // -|ks| z* - F_ax
  std::printf("current limit: z* = %.9g m, F_sat = %.9g N (expected -300)\n", z_star, f_sat);
  EXPECT_TRUE(testing::IsNear(f_sat, -kAmbKi * 3, 1e-5));
}

TEST(ComponentsPidAmb, RadialBiasCurrentHoldsRotorCentredUnderGravity) {
  // Radial current-stiffness AMBs: the bias current b/ki from the static equilibrium carries
  // gravity, so the AMB nodes stay centred (ks u = 0) for all time while nothing fails.
  const std::string dir = ::testing::TempDir() + "/td_comp_pid_radial";
  const auto model = AssembleFromYaml(ShortRotorYaml() + R"(magnetic_bearings:
  AMB1: {type: radial, at: 0.1, ki: 100, ks: -2e5, pid: {kp: 1e4, ki: 1e5, kd: 30, tf: 1e-4}}
  AMB2: {type: radial, at: 0.4, ki: 100, ks: -2e5, pid: {kp: 1e4, ki: 1e5, kd: 30, tf: 1e-4}}
loads:
  gravity: [0, -9.81, 0]
speed_rpm: 0
drop: {time: 0.001, fail: []}
simulation: {duration: 0.05, sample_rate: 10000, rtol: 1e-9, atol: 1e-14}
metrics: {window: all}
)");
  const SimulationSummary s = RunDrop(*model, dir);
  ASSERT_EQ(s.status, SimulationStatus::kCompleted) << s.message;
  const CsvReader csv(dir + "/timeseries.csv");
  for (const char* c : {"AMB1.x", "AMB1.y", "AMB2.x", "AMB2.y"})
    for (double v : csv.Column(c)) ASSERT_LT(std::abs(v), 1e-12) << c;
}

// Radial current-stiffness AMBs (PID, kI = 0) at z = 0.1 and 0.4 m, symmetric about the centre
// of mass: a load at the disk (z = 0.25 m) is shared equally, the rotor translates without
// tilting (so gyroscopics do not act) and each AMB node moves as the rigid rotor. The flexible
// modes get 5 % modal damping (it leaves the rigid-body modes undamped) so that the bending
// transients die out. Bias: the static equilibrium carries gravity, b = W/2 per AMB in y.
std::string RadialPidRotor(double current_max, const std::string& loads, double speed_rpm,
                           double duration, double k_int = 0) {
  const std::string amb =
      ", ki: 100, ks: -2e5, pid: {kp: 1e4, ki: " + std::to_string(k_int) + ", kd: 60, tf: 1e-4}" +
      (current_max > 0 ? ", current_max: " + std::to_string(current_max) : std::string()) + "}\n";
  return ShortRotorYaml("  damping: {modal_ratio: 0.05}\n") +
         "magnetic_bearings:\n  AMB1: {type: radial, at: 0.1" + amb +
         "  AMB2: {type: radial, at: 0.4" + amb + "loads:\n  gravity: [0, -9.81, 0]\n" + loads +
         "speed_rpm: " + std::to_string(speed_rpm) +
         "\ndrop: {time: 0.001, fail: []}\nsimulation: {duration: " + std::to_string(duration) +
         ", sample_rate: 10000, rtol: 1e-9, atol: 1e-14}\nmetrics: {window: all}\n";
}

/// Orbits of the AMB nodes over t >= t0 against the rigid-rotor harmonic response
/// z = F e^{iOt} / (2 K(iO) - m O^2) to the unbalance me at the disk (F = me O^2), with
/// K(s) = ki (kp + kI / s + kd s / (1 + tf s)) + ks: the reference, the last radius, and the
/// largest relative radius error and phase error (rad) per AMB.
struct OrbitCheck {
  std::complex<double> z_ref;
  double r_last[2], r_err[2], lag_err[2];
};
OrbitCheck CheckRadialOrbit(const Model& model, const CsvReader& csv, double me, double omega,
                            double k_int, double t0) {
  using C = std::complex<double>;
  const C s_i(0, omega);
  const C k_dyn = kAmbKi * (kAmbKp + k_int / s_i + 60.0 * s_i / (1.0 + 1e-4 * s_i)) + kAmbKs;
  OrbitCheck r{me * omega * omega / (2.0 * k_dyn - model.rotor.mass * omega * omega), {}, {}, {}};
  const size_t it = csv.ColumnIndex("time");
  for (int k = 0; k < 2; ++k) {
    const std::string a = k == 0 ? "AMB1" : "AMB2";
    const size_t ix = csv.ColumnIndex(a + ".x"), iy = csv.ColumnIndex(a + ".y");
    for (const auto& row : csv.rows()) {
      if (row[it] < t0) continue;
      // z e^{-iOt}: the orbit in the frame turning with the force.
      const C z = C(row[ix], row[iy]) * std::exp(C(0, -omega * row[it]));
      r.r_last[k] = std::abs(z);
      r.r_err[k] = std::max(r.r_err[k], testing::RelErr(std::abs(z), std::abs(r.z_ref)));
      r.lag_err[k] = std::max(r.lag_err[k], std::abs(std::arg(z / r.z_ref)));
    }
  }
  return r;
}

TEST(ComponentsPidAmb, RadialStiffnessUnderSlowRotatingLoadIsKiKpPlusKs) {
  // The only time-varying lateral load is an unbalance (gravity is carried by the bias from
  // t = 0): me = 2.5 kg m at the disk at 60 rpm, F = me Omega^2 = 98.7 N rotating with the spin.
  // The rigid rotor (m = 50.67 kg) on two identical PID AMBs, z = x + i y, forced by F e^{iOt}:
  //   m z'' = F e^{iOt} - 2 K(s) z,  K(s) = ki (kp + kd s / (1 + tf s)) + ks,
  // so the steady orbit of each AMB node is the circle z = F e^{iOt} / (2 K(iO) - m O^2):
  // radius 6.16918e-5 m, lagging the force by 0.04715 rad. At 60 rpm this is the static
  // deflection (F/2) / (ki kp + ks) = 6.16850e-5 m to 1.1e-4 (the inertia and damping terms
  // nearly cancel). Tolerance 1e-5 on the radius and 1e-5 rad on the lag (shaft bending under
  // the inertia load changes the AMB-node motion by ~7e-7; the transient, zeta = 0.67 at
  // 28 Hz, has decayed to e^-24 by t = 0.2 s). The wrong sign F = ki i + ks u would be 33 %
  // off; x and y mixed up in the controller states would distort the circle.
  const std::string dir = ::testing::TempDir() + "/td_comp_pid_radial_stiffness";
  const auto model =
      AssembleFromYaml(RadialPidRotor(0, "  unbalance: {U: {at: 0.25, amount: 2.5}}\n", 60, 0.3));
  const SimulationSummary s = RunDrop(*model, dir);
  ASSERT_EQ(s.status, SimulationStatus::kCompleted) << s.message;
  const CsvReader csv(dir + "/timeseries.csv");
  const double omega = 2 * kPi, f = 2.5 * omega * omega;
  const OrbitCheck o = CheckRadialOrbit(*model, csv, 2.5, omega, 0, 0.2);
  const double r_static = f / 2 / kAmbKeq;
  for (int k = 0; k < 2; ++k) {
    std::printf(
        "AMB%d radial PID: r = %.9g m, harmonic %.9g m (max rel err %.2g), static F/2k_eq %.9g m "
        "(%.2g); lag %.6f rad, max err %.2g rad\n",
        k + 1, o.r_last[k], std::abs(o.z_ref), o.r_err[k], r_static,
        testing::RelErr(o.r_last[k], r_static), -std::arg(o.z_ref), o.lag_err[k]);
    EXPECT_LT(o.r_err[k], 1e-5) << k;
    EXPECT_LT(o.lag_err[k], 1e-5) << k;
    EXPECT_TRUE(testing::IsNear(o.r_last[k], r_static, 5e-4)) << k;
  }
}

TEST(ComponentsPidAmb, RadialIntegralActionUnderSlowRotatingLoadAddsKiKIOverS) {
  // The same load with kI = 4e5 A/(m s): the integral adds ki kI / (i Omega) = -6.4e6 i N/m at
  // 60 rpm, 8x the proportional stiffness, so the orbit shrinks 8-fold (7.7363e-6 m) and leads
  // the force by 1.4452 rad (the integral is a phase lag of the controller). Slow closed-loop pole
  // ~ -ki kI / k_eq = -50 1/s (Routh: c k_eq = 4.8e9 > (m/2) ki kI = 1.0e9, stable), so the orbit
  // is checked over [0.3, 0.4] s (transient e^-15), to the same 1e-5 in radius and 1e-5 rad in
  // phase. Without the integral state (or with the axes sharing it) the orbit would be 8x larger or
  // not circular.
  const std::string dir = ::testing::TempDir() + "/td_comp_pid_radial_integral";
  const auto model = AssembleFromYaml(
      RadialPidRotor(0, "  unbalance: {U: {at: 0.25, amount: 2.5}}\n", 60, 0.4, 4e5));
  const SimulationSummary s = RunDrop(*model, dir);
  ASSERT_EQ(s.status, SimulationStatus::kCompleted) << s.message;
  const CsvReader csv(dir + "/timeseries.csv");
  const double omega = 2 * kPi;
  const OrbitCheck o = CheckRadialOrbit(*model, csv, 2.5, omega, 4e5, 0.3);
  const double r_prop = std::abs(CheckRadialOrbit(*model, csv, 2.5, omega, 0, 0.3).z_ref);
  for (int k = 0; k < 2; ++k) {
    std::printf(
        "AMB%d radial PID with kI: r = %.9g m, harmonic %.9g m (max rel err %.2g; "
        "kI = 0: %.4g m); lag %.6f rad, max err %.2g rad\n",
        k + 1, o.r_last[k], std::abs(o.z_ref), o.r_err[k], r_prop, -std::arg(o.z_ref),
        o.lag_err[k]);
    EXPECT_LT(o.r_err[k], 1e-5) << k;
    EXPECT_LT(o.lag_err[k], 1e-5) << k;
    EXPECT_LT(o.r_last[k], 0.2 * r_prop) << k;
  }
}

TEST(ComponentsPidAmb, RadialCurrentLimitBelowBiasLetsRotorRunAwayAtKiTimesCurrentMax) {
  // The bias needs W/2 / ki = 2.485 A per AMB in y, but current_max = 2 A (the limit is on the
  // total current): from t = 0 each AMB gives at most ki i_max - ks y = 200 N + |ks| y, and the
  // rotor runs away downward. With both AMBs saturated the motion is linear,
  //   m y'' = 2 (ki i_max + |ks| y) - W,  y = y* + A e^{lt} + B e^{-lt},  l^2 = 2|ks|/m,
  // about the unstable equilibrium y* where, by statics, each saturated AMB carries W/2:
  //   ki i_max = W/2 - |ks| y*   (exact also for the flexible rotor).
  // Four equally spaced samples give cosh(l h) from the differences, three of them y*; the
  // identified saturated force is compared with ki i_max = 200 N (tolerance 1e-6: integration at
  // rtol 1e-9, bending transients under 5 % modal damping; achieved 4e-9), and l with
  // sqrt(2|ks|/m) (1e-3: the flexible shaft moves it by 3.7e-5). Without a limit, or a limit on the
  // control part only (bias 2.485 A + control), the rotor would stay levitated. x carries no
  // load and must stay at 0 although y runs away by millimetres (axes independent).
  const std::string dir = ::testing::TempDir() + "/td_comp_pid_radial_limit";
  const auto model = AssembleFromYaml(RadialPidRotor(2, "", 0, 0.06));
  const SimulationSummary s = RunDrop(*model, dir);
  ASSERT_EQ(s.status, SimulationStatus::kCompleted) << s.message;
  const CsvReader csv(dir + "/timeseries.csv");
  const double m = model->rotor.mass, half_w = m * kG / 2, h = 0.01;
  for (const char* amb : {"AMB1", "AMB2"}) {
    const std::string a = amb;
    std::vector<double> y;
    for (int k = 0; k < 4; ++k) y.push_back(At(csv, a + ".y", 0.02 + k * h));
    EXPECT_LT(y[3], -10 * half_w / kAmbKeq) << amb;                      // ran away downward, ~1 cm
    const double c = (y[1] - y[0] + y[3] - y[2]) / (2 * (y[2] - y[1]));  // cosh(l h)
    const double lambda = std::acosh(c) / h, lambda_rigid = std::sqrt(-2 * kAmbKs / m);
    const double y_star = (y[0] + y[2] - 2 * c * y[1]) / (2 - 2 * c);
    const double f_sat = half_w + kAmbKs * y_star;  // W/2 - |ks| y*
    std::printf(
        "%s radial current limit: y* = %.9g m, F_sat = %.12g N (expected 200, rel %.2g), "
        "l = %.7g 1/s (rigid %.7g)\n",
        amb, y_star, f_sat, testing::RelErr(f_sat, 200), lambda, lambda_rigid);
    EXPECT_TRUE(testing::IsNear(f_sat, kAmbKi * 2, 1e-6)) << amb;
    EXPECT_TRUE(testing::IsNear(lambda, lambda_rigid, 1e-3)) << amb;
    for (double v : csv.Column(a + ".x")) ASSERT_LT(std::abs(v), 1e-12) << amb;
  }
}

// ---------------------------------------------------------------------------------------------
// 2.-5. Backup bearings. The rotor drops (AMBs fail at 2 ms) into two identical BBs at
// z = 0.05 and 0.45 m, symmetric about the centre of mass: each carries W/2 = m g / 2 at rest.
// Rayleigh alpha = 300 1/s damps the rigid-body motion (the rotor rocking in the race and the
// bounce on the contact), so the static states are reached within the test time.
std::string BbRotor(const std::string& bb_extra, const std::string& law, double stiffness,
                    double friction, double speed_rpm) {
  auto bb = [&](const char* name, double at) {
    return std::string("  ") + name + ": {at: " + std::to_string(at) +
           ", clearance: 0.25e-3, journal_radius: 0.05, contact: {law: " + law +
           ", stiffness: " + std::to_string(stiffness) +
           ", damping: 2e4}, friction: " + std::to_string(friction) + bb_extra + "}\n";
  };
  return ShortRotorYaml("  damping: {rayleigh: {alpha: 300, beta: 1e-5}}\n") + R"(magnetic_bearings:
  AMB1: {type: radial, at: 0.05, stiffness: 2e6, damping: 2e3}
  AMB2: {type: radial, at: 0.45, stiffness: 2e6, damping: 2e3}
backup_bearings:
)" + bb("BB1", 0.05) +
         bb("BB2", 0.45) + R"(loads:
  gravity: [0, -9.81, 0]
speed_rpm: )" +
         std::to_string(speed_rpm) + R"(
drop: {time: 0.002, fail: [AMB1, AMB2], decay: 0, drive: hold}
simulation: {duration: 0.1, sample_rate: 10000, rtol: 1e-8, atol: 1e-12}
metrics: {window: all}
)";
}

constexpr double kC = 0.25e-3, kRj = 0.05, kRr = kRj + kC;  // clearance, journal, race radius

// 2. Rolling BB. Contact at the race bore: slip v_s = t.(u' - h') + Omega R_j - omega_r R_r.
// At rest in the race (u' = 0) rolling without slip is omega_r = Omega R_j / (R_j + c).
// While the race is fully sliding (v_s >> v0 = 1e-3 m/s, tanh = 1) the friction force
// mu F_N pushes the journal up the race wall until tan(alpha) = mu: then F_N sqrt(1 + mu^2)
// = W/2, and the race spins up at J domega/dt = mu F_N R_r - T_d.
constexpr double kRaceJ = 5e-3, kMu = 0.2, kRpm = 600;

std::string RollingRotor(double drag) {
  return BbRotor(
      ", type: rolling, inner_race: {inertia: 5e-3, drag_torque: " + std::to_string(drag) + "}",
      "linear", 1e8, kMu, kRpm);
}

TEST(ComponentsRollingBb, InnerRaceSpinsUpAtMuFnRrOverJThenRollsWithoutSlip) {
  // Spin-up ~0.13 s: the slope is fitted over [0.04, 0.12] s (after the impact), where the
  // residual rocking of the journal on the race wall modulates F_N by < 1e-4; tolerance 1e-3
  // (the 1/sqrt(1+mu^2) load reduction is 2 %). After the catch-up, slip relaxes at
  // R_r^2 mu F_N / (J v0) = 2.5e4 1/s: the final race speed is the no-slip speed to 1e-6
  // (Omega R_j / R_j, i.e. ignoring the clearance in the race radius, would be off by 5e-3).
  const std::string dir = ::testing::TempDir() + "/td_comp_rolling";
  const auto model = AssembleFromYaml(RollingRotor(0), {"simulation.duration=0.25"});
  const SimulationSummary s = RunDrop(*model, dir);
  ASSERT_EQ(s.status, SimulationStatus::kCompleted) << s.message;
  const CsvReader csv(dir + "/timeseries.csv");
  const double half_w = model->rotor.mass * kG / 2, omega = kRpm * kPi / 30;
  const double fn_sliding = half_w / std::sqrt(1 + kMu * kMu);
  const double rate = kMu * fn_sliding * kRr / kRaceJ;
  for (const char* bb : {"BB1", "BB2"}) {
    const std::string b = bb;
    const double slope = Slope(csv, b + ".inner_race_speed", 0.04, 0.12);
    std::printf("%s spin-up %.7g rad/s^2, expected %.7g (rel %.2g); F_N %.6g N, expected %.6g\n",
                bb, slope, rate, testing::RelErr(slope, rate), At(csv, b + ".force", 0.1),
                fn_sliding);
    EXPECT_TRUE(testing::IsNear(slope, rate, 1e-3)) << bb;
    // The journal sits atan(mu) from the bottom, on the side the friction pushes it (-x).
    const double angle = std::atan2(At(csv, b + ".y", 0.1), At(csv, b + ".x", 0.1));
    EXPECT_NEAR(angle, -kPi / 2 - std::atan(kMu), 1e-3) << bb;
    EXPECT_TRUE(testing::IsNear(At(csv, b + ".force", 0.1), fn_sliding, 1e-3)) << bb;
    const double race = At(csv, b + ".inner_race_speed", 0.25);
    const double no_slip = omega * kRj / kRr;
    std::printf("%s final race speed %.10g rad/s, no-slip %.10g (rel %.2g)\n", bb, race, no_slip,
                testing::RelErr(race, no_slip));
    EXPECT_TRUE(testing::IsNear(race, no_slip, 1e-6)) << bb;
    EXPECT_TRUE(testing::IsNear(At(csv, b + ".force", 0.25), half_w, 1e-6)) << bb;
  }
}

TEST(ComponentsRollingBb, SteadySlipBalancesRaceDragTorque) {
  // Drag T_d = 1 N m (drive: hold keeps Omega). Spin-up at (mu F_N R_r - T_d)/J, then a steady
  // slip where the race torque R_r mu tanh(v_s/v0) F_N equals T_d tanh(omega_r / 1 rad/s) = T_d.
  // The journal then needs the tangential force T_d / R_r, so F_N^2 + (T_d/R_r)^2 = (W/2)^2 and
  //   v_s = v0 atanh(T_d / (mu R_r F_N)) = 4.256e-4 m/s.
  // The slip is measured as Omega R_j - omega_r R_r (journal at rest); it is 1.4e-4 of the
  // surface speed, resolved to ~1e-8 at rtol 1e-8: tolerance 1e-3 on the slip.
  const double drag = 1.0, v0 = 1e-3;
  const std::string dir = ::testing::TempDir() + "/td_comp_rolling_drag";
  const auto model = AssembleFromYaml(RollingRotor(drag), {"simulation.duration=0.35"});
  const SimulationSummary s = RunDrop(*model, dir);
  ASSERT_EQ(s.status, SimulationStatus::kCompleted) << s.message;
  const CsvReader csv(dir + "/timeseries.csv");
  const double half_w = model->rotor.mass * kG / 2, omega = kRpm * kPi / 30;
  const double rate = (kMu * half_w / std::sqrt(1 + kMu * kMu) * kRr - drag) / kRaceJ;
  const double fn = std::sqrt(half_w * half_w - std::pow(drag / kRr, 2));
  const double slip_ref = v0 * std::atanh(drag / (kMu * kRr * fn));
  for (const char* bb : {"BB1", "BB2"}) {
    const std::string b = bb;
    const double slope = Slope(csv, b + ".inner_race_speed", 0.04, 0.2);
    EXPECT_TRUE(testing::IsNear(slope, rate, 1e-3)) << bb << " spin-up " << slope << " vs " << rate;
    const double slip = omega * kRj - At(csv, b + ".inner_race_speed", 0.35) * kRr;
    std::printf("%s steady slip %.7g m/s, expected %.7g (rel %.2g); spin-up %.7g vs %.7g\n", bb,
                slip, slip_ref, testing::RelErr(slip, slip_ref), slope, rate);
    EXPECT_TRUE(testing::IsNear(slip, slip_ref, 1e-3)) << bb;
    EXPECT_TRUE(testing::IsNear(At(csv, b + ".force", 0.35), fn, 1e-5)) << bb;
  }
}

// 3. and 5. Static penetration of the non-spinning rotor resting in the BBs.
/// Penetration |<BB>.x,y| - c and force at the end of the run, per BB.
struct Rest {
  double delta, force, ground;  // ground: |<AMB>.x,y| - c, the AMB sits at the BB node
};
std::vector<Rest> RestingState(const std::string& yaml, const std::string& dir) {
  const auto model = AssembleFromYaml(yaml);
  const SimulationSummary s = RunDrop(*model, dir);
  EXPECT_EQ(s.status, SimulationStatus::kCompleted) << s.message;
  const CsvReader csv(dir + "/timeseries.csv");
  const std::vector<double>& last = csv.rows().back();
  std::vector<Rest> r;
  for (const char* k : {"1", "2"}) {
    auto v = [&](const std::string& c) { return last[csv.ColumnIndex(c)]; };
    const std::string bb = std::string("BB") + k, amb = std::string("AMB") + k;
    r.push_back({std::hypot(v(bb + ".x"), v(bb + ".y")) - kC, v(bb + ".force"),
                 std::hypot(v(amb + ".x"), v(amb + ".y")) - kC});
  }
  return r;
}

double HalfWeight(const std::string& yaml) { return AssembleFromYaml(yaml)->rotor.mass * kG / 2; }

TEST(ComponentsContact, HertzStaticPenetrationUnderGravity) {
  // K delta^1.5 = W/2 with K = 5e9 N/m^1.5: delta = (W / 2K)^(2/3) = 13.5 um (a linear law
  // with the same K would give 0.05 um). Contact damping 2e4 N s/m (zeta ~ 0.4 on the
  // linearised contact) settles the bounce within 0.1 s to < 1e-8; tolerance 1e-6.
  const std::string yaml = BbRotor("", "hertz", 5e9, kMu, 0);
  const double half_w = HalfWeight(yaml), expected = std::pow(half_w / 5e9, 2.0 / 3.0);
  for (const Rest& r : RestingState(yaml, ::testing::TempDir() + "/td_comp_hertz")) {
    std::printf("Hertz: delta %.9g m, expected %.9g m (rel %.2g); F_N %.9g N vs W/2 %.9g\n",
                r.delta, expected, testing::RelErr(r.delta, expected), r.force, half_w);
    EXPECT_TRUE(testing::IsNear(r.delta, expected, 1e-6));
    EXPECT_TRUE(testing::IsNear(r.force, half_w, 1e-6));
  }
}

TEST(ComponentsContact, LinearStaticPenetrationUnderGravity) {
  // K delta = W/2, K = 1e8 N/m: delta = 2.49 um; tolerance 1e-6 (settled to < 1e-9).
  const std::string yaml = BbRotor("", "linear", 1e8, kMu, 0);
  const double half_w = HalfWeight(yaml), expected = half_w / 1e8;
  for (const Rest& r : RestingState(yaml, ::testing::TempDir() + "/td_comp_linear")) {
    std::printf("linear: delta %.9g m, expected %.9g m (rel %.2g)\n", r.delta, expected,
                testing::RelErr(r.delta, expected));
    EXPECT_TRUE(testing::IsNear(r.delta, expected, 1e-6));
    EXPECT_TRUE(testing::IsNear(r.ground, expected, 1e-6));  // rigid housing: same as relative
  }
}

TEST(ComponentsContact, HousingAddsSeriesCompliance) {
  // Housing k_h = 5e7 N/m (mass 5 kg, damping 2e4 N s/m) in series with the contact
  // k_c = 1e8 N/m: the BB channels (journal relative to the housing) show W / 2k_c, the rotor
  // centre relative to ground (AMB channel at the same node) W/2 (1/k_c + 1/k_h), three times
  // as much. Settled to < 1e-11 by 0.1 s; tolerance 1e-6.
  const std::string yaml =
      BbRotor(", housing: {mass: 5, stiffness: 5e7, damping: 2e4}", "linear", 1e8, kMu, 0);
  const double half_w = HalfWeight(yaml);
  for (const Rest& r : RestingState(yaml, ::testing::TempDir() + "/td_comp_housing")) {
    std::printf("housing: contact %.9g m (ref %.9g), ground %.9g m (ref %.9g)\n", r.delta,
                half_w / 1e8, r.ground, half_w * (1 / 1e8 + 1 / 5e7));
    EXPECT_TRUE(testing::IsNear(r.delta, half_w / 1e8, 1e-6));
    EXPECT_TRUE(testing::IsNear(r.ground, half_w * (1 / 1e8 + 1 / 5e7), 1e-6));
    EXPECT_TRUE(testing::IsNear(r.force, half_w, 1e-6));
  }
}

// ---------------------------------------------------------------------------------------------
// 4. Pure-rolling backward whirl (dry whirl) in a rigid sliding BB. At 50 rpm (drive: hold)
// with mu = 0.5 the rotor dropped into the BBs rolls round the bore within ~30 ms. Rolling
// without slip (v_s = t.u' + Omega R_j = 0 with |u| = r = c + delta) gives the whirl speed
//   omega_w = -Omega R_j / r,
// which tends to -Omega R_j / c = -166.7 Hz as delta / c -> 0. The centrifugal load
// (~7.2 kN per BB) compresses the stiff contact (K = 1e10 N/m) by delta = 0.72 um = 2.9e-3 c.
TEST(ComponentsWhirl, DryBackwardWhirlRollsAtMinusOmegaRjOverClearance) {
  // The drop of simulator_test.cc with a stiffer contact, more friction and a slow spin.
  const std::string dir = ::testing::TempDir() + "/td_comp_whirl";
  const auto model = AssembleFromYaml(
      testing::ShortRotorDrop(),
      {"backup_bearings.BB1.contact.stiffness=1e10", "backup_bearings.BB2.contact.stiffness=1e10",
       "backup_bearings.BB1.friction=0.5", "backup_bearings.BB2.friction=0.5", "speed_rpm=50",
       "drop.time=0.002", "drop.drive=hold", "simulation.duration=0.2",
       "simulation.sample_rate=20000", "simulation.rtol=1e-7", "simulation.atol=1e-11",
       "metrics.window=all"});
  const SimulationSummary s = RunDrop(*model, dir);
  ASSERT_EQ(s.status, SimulationStatus::kCompleted) << s.message;
  const CsvReader csv(dir + "/timeseries.csv");
  const double omega = 50 * kPi / 30;
  const double f_kin = -omega * kRj / kC / (2 * kPi);  // -166.67 Hz
  for (const char* bb : {"BB1", "BB2"}) {
    const std::string b = bb;
    // Steady whirl over [0.1, 0.2] s: angle swept and mean orbit radius from the samples.
    const size_t it = csv.ColumnIndex("time"), ix = csv.ColumnIndex(b + ".x"),
                 iy = csv.ColumnIndex(b + ".y");
    double angle = 0, r_sum = 0, t0 = -1, t1 = 0, n = 0, r_min = 1, r_max = 0;
    const std::vector<double>* prev = nullptr;
    for (const auto& row : csv.rows()) {
      if (row[it] < 0.1) continue;
      if (prev)
        angle += std::atan2((*prev)[ix] * row[iy] - (*prev)[iy] * row[ix],
                            (*prev)[ix] * row[ix] + (*prev)[iy] * row[iy]);
      else
        t0 = row[it];
      const double r = std::hypot(row[ix], row[iy]);
      r_sum += r;
      r_min = std::min(r_min, r);
      r_max = std::max(r_max, r);
      n += 1;
      t1 = row[it];
      prev = &row;
    }
    const double w_steady = angle / (t1 - t0), r_mean = r_sum / n;
    const double w_rolling = -omega * kRj / r_mean;
    std::printf(
        "%s whirl: summary %.5f Hz (contact %.3f), steady %.5f Hz, rolling -Omega Rj/r "
        "%.5f Hz, -Omega Rj/c %.5f Hz; (r - c)/c = %.3g (min %.3g, max %.3g)\n",
        bb, s.whirl.at(b).frequency_hz, s.whirl.at(b).contact_fraction, w_steady / (2 * kPi),
        w_rolling / (2 * kPi), f_kin, r_mean / kC - 1, r_min / kC - 1, r_max / kC - 1);
    // Full contact during the steady whirl, the orbit within 1 % of the clearance circle.
    EXPECT_GT(r_min, kC) << bb;
    EXPECT_LT(r_max, 1.01 * kC) << bb;
    // Pure rolling: the measured whirl equals -Omega R_j / r (slip ~ 1e-5 of Omega R_j); 1e-4.
    EXPECT_TRUE(testing::IsNear(w_steady, w_rolling, 1e-4)) << bb;
    // Against -Omega R_j / c: off by delta / c = 2.9e-3; tolerance 5e-3.
    EXPECT_TRUE(testing::IsNear(w_steady / (2 * kPi), f_kin, 5e-3)) << bb;
    // The summary whirl estimator averages over the whole post-drop contact, including the
    // ~30 ms onset (bounces, partial whirl): ~1 % low in magnitude; tolerance 2 %.
    EXPECT_TRUE(testing::IsNear(s.whirl.at(b).frequency_hz, f_kin, 2e-2)) << bb;
    EXPECT_GT(s.whirl.at(b).contact_fraction, 0.8) << bb;
  }
}

// 6. Rolling BBs at high speed: the short rotor of ShortRotorDrop (modal damping 0.01, contact
// 1e8 N/m, 1e3 N s/m) with rolling BBs dropped at 3000 rpm, drive off, so the spin decays
// freely. On the rotor spin the BBs act with -R_j mu_eff F_N, on each race with +R_r mu_eff F_N
// (the same friction force), so with no race drag (and nothing else acting on the spin)
//   I_p (Omega0 - Omega) / R_j = J (omega_r1 + omega_r2) / R_r     at all times,
// whatever the impacts and whirl do: the friction impulse taken from the journal surface goes
// to the race surfaces.
std::string HighSpeedRollingDrop(double mu, double unbalance, double drag) {
  auto bb = [&](const char* name, double at) {
    return std::string("  ") + name + ": {type: rolling, at: " + std::to_string(at) +
           ", clearance: 0.25e-3, journal_radius: 0.05, contact: {law: linear, stiffness: 1e8, "
           "damping: 1e3}, friction: " +
           std::to_string(mu) +
           ", inner_race: {inertia: 1e-3, drag_torque: " + std::to_string(drag) + "}}\n";
  };
  return ShortRotorYaml("  damping: {modal_ratio: 0.01}\n") + R"(magnetic_bearings:
  AMB1: {type: radial, at: 0.1, stiffness: 2e6, damping: 2e3}
  AMB2: {type: radial, at: 0.4, stiffness: 2e6, damping: 2e3}
backup_bearings:
)" + bb("BB1", 0.05) +
         bb("BB2", 0.45) +
         "loads:\n  gravity: [0, -9.81, 0]\n  unbalance: {U: {at: 0.25, amount: " +
         std::to_string(unbalance) + R"(}}
speed_rpm: 3000
drop: {time: 0.002, fail: [AMB1, AMB2], decay: 0, drive: off}
simulation: {duration: 0.15, sample_rate: 20000, rtol: 1e-8, atol: 1e-12}
metrics: {window: all}
)";
}

constexpr double kRaceJHigh = 1e-3;

/// A HighSpeedRollingDrop run written to TempDir()/name: model, summary, time series, and the
/// time, spin and race-speed columns.
struct RollingRun {
  RollingRun(const std::string& name, const std::string& yaml,
             const std::vector<std::string>& sets = {})
      : dir(::testing::TempDir() + "/" + name),
        model(AssembleFromYaml(yaml, sets)),
        s(RunDrop(*model, dir)),
        csv(dir + "/timeseries.csv"),
        t(csv.Column("time")),
        spin(csv.Column("rotor.speed")),
        w1(csv.Column("BB1.inner_race_speed")),
        w2(csv.Column("BB2.inner_race_speed")) {}
  std::string dir;
  std::shared_ptr<const Model> model;
  SimulationSummary s;
  CsvReader csv;
  std::vector<double> t, spin, w1, w2;
};

/// |balance_error| over the dissipated energy (friction + contact damping + other damping).
double BalanceRatio(const SimulationSummary& s) {
  return std::abs(s.energy_balance_error) /
         (s.energy_friction + s.energy_contact_damping + s.energy_other_damping);
}

TEST(ComponentsRollingBb, HighSpeedWhirlingDropSharesSpinMomentumWithRacesAndRollsWithWhirl) {
  // mu = 0.4, unbalance 1e-3 kg m (9.9 N at 3000 rpm): after the first bounces (~20 ms) the
  // rotor locks into a steady backward whirl at about -111 Hz on r = 1.145 c (F_N 3-4.5 kN)
  // while the races spin up to ~306 rad/s within 20 ms. Checks:
  // (a) the momentum exchange above at every sample, to 1e-9 of the exchanged momentum (both
  //     sides are integrated from the same friction force, so only round-off and the spin's
  //     absolute tolerance remain: achieved 5e-12);
  // (b) in the steady whirl ([0.05, 0.15] s) the race rolls on the whirling journal: with no
  //     drag its mean torque, hence the mean slip v_s = t.u' + Omega R_j - omega_r R_r, is 0,
  //     and t.u' = omega_w r for a circular whirl, so omega_r R_r = Omega R_j + omega_w r
  //     (window means; omega_w from the swept angle, r the mean orbit radius). Tolerance 1e-4
  //     of Omega R_j (the orbit ripples by +-3 % about its mean and the window is not a whole
  //     number of ripple periods; the sample-wise slip stays within 6e-4); a race at the
  //     journal surface speed (omega_r R_r = Omega R_j) would be 1.3e-2 off;
  // (c) the energy balance, to 1e-6 of the dissipated energy (accounts integrated with the
  //     state at rtol 1e-8).
  const RollingRun run("td_comp_rolling_whirl", HighSpeedRollingDrop(0.4, 1e-3, 0));
  const SimulationSummary& s = run.s;
  ASSERT_EQ(s.status, SimulationStatus::kCompleted) << s.message;
  const CsvReader& csv = run.csv;
  const double ip = run.model->rotor.Ip, omega0 = 3000 * kPi / 30;
  const std::vector<double>&t = run.t, &spin = run.spin, &w1 = run.w1, &w2 = run.w2;
  const double exchanged = ip * (omega0 - spin.back()) / kRj;
  double momentum_err = 0;
  for (size_t k = 0; k < t.size(); ++k)
    momentum_err = std::max(
        momentum_err, std::abs(ip * (omega0 - spin[k]) / kRj - kRaceJHigh * (w1[k] + w2[k]) / kRr));
  std::printf(
      "rolling whirl: exchanged momentum %.6g N s, max error %.2g (rel %.2g); spin %.6g "
      "-> %.6g rad/s, races %.6g, %.6g rad/s\n",
      exchanged, momentum_err, momentum_err / exchanged, omega0, spin.back(), w1.back(), w2.back());
  EXPECT_GT(spin.back(), 0.98 * omega0);
  EXPECT_LT(momentum_err, 1e-9 * exchanged);

  for (const char* bb : {"BB1", "BB2"}) {
    const std::string b = bb;
    const std::vector<double> x = csv.Column(b + ".x"), y = csv.Column(b + ".y"),
                              race = csv.Column(b + ".inner_race_speed");
    double angle = 0, r_sum = 0, spin_sum = 0, race_sum = 0, n = 0, t0 = -1, t1 = 0;
    for (size_t k = 1; k < t.size(); ++k) {
      if (t[k - 1] < 0.05) continue;
      if (t0 < 0) t0 = t[k - 1];
      angle += std::atan2(x[k - 1] * y[k] - y[k - 1] * x[k], x[k - 1] * x[k] + y[k - 1] * y[k]);
      t1 = t[k];
      r_sum += std::hypot(x[k], y[k]);
      spin_sum += spin[k];
      race_sum += race[k];
      n += 1;
    }
    const double w_whirl = angle / (t1 - t0), r = r_sum / n, v_j = spin_sum / n * kRj;
    const double v_race = race_sum / n * kRr, v_rolling = v_j + w_whirl * r;
    std::printf(
        "%s: whirl %.4f Hz (summary %.4f Hz, contact %.3f), r/c %.4f; race surface %.7g m/s, "
        "journal %.7g, journal + whirl %.7g: rel %.2g (vs journal %.2g); balance %.2g of "
        "dissipated\n",
        bb, w_whirl / (2 * kPi), s.whirl.at(b).frequency_hz, s.whirl.at(b).contact_fraction, r / kC,
        v_race, v_j, v_rolling, std::abs(v_race - v_rolling) / v_j, std::abs(v_race - v_j) / v_j,
        BalanceRatio(s));
    EXPECT_GT(s.whirl.at(b).contact_fraction, 0.9) << bb;
    EXPECT_LT(w_whirl / (2 * kPi), -50) << bb;  // backward whirl
    EXPECT_LT(std::abs(v_race - v_rolling), 1e-4 * v_j) << bb;
    EXPECT_GT(std::abs(v_race - v_j), 5e-3 * v_j) << bb;
  }
  EXPECT_LT(BalanceRatio(s), 1e-6);
}

TEST(ComponentsRollingBb, HighSpeedDropWithRaceDragClosesMomentumAndEnergyBalances) {
  // mu = 0.2, unbalance 1e-4 kg m, race drag T_d = 0.5 N m: the rotor bounces in the BBs
  // (contact ~1/3 of the time) while the races spin up. The drag takes momentum out of the
  // races: I_p (Omega0 - Omega) / R_j = J (omega_r1 + omega_r2) / R_r + D / R_r with
  // D = int sum T_d tanh(omega_r / 1 rad/s) dt, integrated here from the 20 kHz samples by the
  // trapezoidal rule (its error comes from the few samples in which a race passes through the
  // tanh ramp near 0; achieved 2e-6 of the exchanged momentum): tolerance 1e-5. The drag work
  // enters the 'other damping' account: the balance must close to 1e-6 of the dissipated energy.
  const double drag = 0.5;
  const RollingRun run("td_comp_rolling_drag_fast", HighSpeedRollingDrop(0.2, 1e-4, drag),
                       {"simulation.duration=0.1"});
  const SimulationSummary& s = run.s;
  ASSERT_EQ(s.status, SimulationStatus::kCompleted) << s.message;
  const double ip = run.model->rotor.Ip, omega0 = 3000 * kPi / 30;
  const std::vector<double>&t = run.t, &spin = run.spin, &w1 = run.w1, &w2 = run.w2;
  auto drag_torque = [&](size_t k) { return drag * (std::tanh(w1[k]) + std::tanh(w2[k])); };
  double impulse = 0, err = 0;
  for (size_t k = 0; k < t.size(); ++k) {
    if (k > 0) impulse += 0.5 * (t[k] - t[k - 1]) * (drag_torque(k) + drag_torque(k - 1));
    err = std::max(err, std::abs(ip * (omega0 - spin[k]) / kRj -
                                 (kRaceJHigh * (w1[k] + w2[k]) + impulse) / kRr));
  }
  const double exchanged = ip * (omega0 - spin.back()) / kRj;
  std::printf(
      "rolling drag: exchanged %.6g N s (drag impulse %.6g N s), max error %.2g (rel "
      "%.2g); races %.6g, %.6g rad/s; other damping %.6g J; balance %.2g of dissipated "
      "(%.6g J)\n",
      exchanged, impulse / kRr, err, err / exchanged, w1.back(), w2.back(), s.energy_other_damping,
      BalanceRatio(s), s.energy_friction + s.energy_contact_damping + s.energy_other_damping);
  EXPECT_GT(impulse / kRr, 0.1 * exchanged);  // the drag matters
  EXPECT_LT(err, 1e-5 * exchanged);
  EXPECT_LT(BalanceRatio(s), 1e-6);
}

TEST(ComponentsRollingBb, FrictionlessHighSpeedDropLeavesRacesAtRestAndSpinUnchanged) {
  // mu = 0: no tangential force, so no torque on the spin or on the races: omega_r stays 0 and
  // Omega = Omega0 exactly through the impacts (drive off), and friction does no work. The
  // rotor bounces (peak force > 1 kN); the race drag (0.5 N m) does nothing on a race at rest.
  // Energy balance: only 0.04 J is dissipated (contact and material damping) while E carries the
  // spin energy I_p Omega0^2 / 2 = 1.2e4 J, so the absolute residual (~2e-7 J, 2e-11 of E at
  // rtol 1e-8) is 6e-6 of the dissipated energy: tolerance 1e-4 of it.
  const std::string dir = ::testing::TempDir() + "/td_comp_rolling_frictionless";
  const auto model =
      AssembleFromYaml(HighSpeedRollingDrop(0, 1e-4, 0.5), {"simulation.duration=0.1"});
  const SimulationSummary s = RunDrop(*model, dir);
  ASSERT_EQ(s.status, SimulationStatus::kCompleted) << s.message;
  const CsvReader csv(dir + "/timeseries.csv");
  for (const char* c : {"BB1.inner_race_speed", "BB2.inner_race_speed"})
    for (double v : csv.Column(c)) ASSERT_EQ(v, 0.0) << c;
  for (double v : csv.Column("rotor.speed")) ASSERT_EQ(v, 3000 * kPi / 30);
  std::printf("frictionless: peak force %.6g N, friction work %.3g J, balance %.2g of %.6g J\n",
              s.peak_force.at("BB1"), s.energy_friction, BalanceRatio(s),
              s.energy_contact_damping + s.energy_other_damping);
  EXPECT_GT(s.peak_force.at("BB1"), 1e3);
  EXPECT_EQ(s.energy_friction, 0.0);
  EXPECT_LT(BalanceRatio(s), 1e-4);
}

// 7. Combined axial-radial BB with a housing: BB1 with a housing and a 3-pad ABB at the same
// node share it (the ABB face moves with the housing). The rotor drops at 3000 rpm (drive off)
// under gravity, unbalance and an axial force onto the ABB, so the housing is knocked about by
// the radial impacts while the pads rub. The ABB friction acts on the slip relative to the
// housing and its reaction on the housing; only that pairing makes the friction power
// -F_mu . (u' - h') the whole work of the pair, so the energy balance closes (to 1e-6 of the
// dissipated energy at rtol 1e-8, as the other balance tests) only if both are right.
TEST(ComponentsCombinedBb, AbbOnTheRadialBbHousingClosesTheEnergyBalance) {
  const std::string yaml =
      ShortRotorYaml("  damping: {modal_ratio: 0.01}\n") + R"(magnetic_bearings:
  AMB1: {type: radial, at: 0.1, stiffness: 2e6, damping: 2e3}
  AMB2: {type: radial, at: 0.4, stiffness: 2e6, damping: 2e3}
  AAMB: {type: axial, at: 0.4, stiffness: 1e6, damping: 2e3}
backup_bearings:
  BB1: {type: sliding, at: 0.05, clearance: 0.25e-3, journal_radius: 0.05,
        contact: {law: linear, stiffness: 1e8, damping: 1e3}, friction: 0.1,
        housing: {mass: 2, stiffness: 2e7, damping: 1e3}}
  BB2: {type: sliding, at: 0.45, clearance: 0.25e-3, journal_radius: 0.05,
        contact: {law: linear, stiffness: 1e8, damping: 1e3}, friction: 0.1}
axial_backup_bearings:
  ABB: {at: 0.05, side: +z, radius: 0.06, airgap: 0.2e-3, stiffness: 1e8, damping: 1e4,
        friction: 0.3, pads: 3}
loads:
  gravity: [0, -9.81, 0]
  axial_force: 2000
  unbalance: {U: {at: 0.25, amount: 1e-4}}
speed_rpm: 3000
drop: {time: 0.005, decay: 0, drive: off}
simulation: {duration: 0.06, sample_rate: 20000, rtol: 1e-8, atol: 1e-12}
metrics: {window: all}
)";
  const auto model = AssembleFromYaml(yaml);
  const SimulationSummary s = RunDrop(*model);
  ASSERT_EQ(s.status, SimulationStatus::kCompleted) << s.message;
  ASSERT_TRUE(s.first_contact_time.at("ABB").has_value());
  ASSERT_TRUE(s.first_contact_time.at("BB1").has_value());
  std::printf("combined BB: ABB peak %.4g N, BB1 peak %.4g N, friction %.4g J, balance %.2e\n",
              s.peak_force.at("ABB"), s.peak_force.at("BB1"), s.energy_friction, BalanceRatio(s));
  EXPECT_LT(BalanceRatio(s), 1e-6);
  // Two housed radial BBs at the ABB's node: which housing carries the face is ambiguous.
  const std::string two = std::string(yaml).replace(
      yaml.find("  BB2:"), 0,
      "  BB3: {type: sliding, at: 0.05, clearance: 0.3e-3, journal_radius: 0.05,\n"
      "        contact: {stiffness: 1e8}, friction: 0.1, housing: {mass: 1, stiffness: 1e7}}\n");
  TD_EXPECT_THROW_WITH(RunDrop(*AssembleFromYaml(two)), InputError, "axial_backup_bearings.ABB",
                       "at most one radial backup bearing with a housing");
}

}  // namespace
}  // namespace touchdown::sim
