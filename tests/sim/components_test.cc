// Known-answer tests of the drop simulator's component models (docs/validation.md, drop
// simulator section): the current-stiffness AMB with PID, the rolling backup bearing's inner
// race, the Hertz and linear contact laws with and without a flexible housing, and the
// pure-rolling backward whirl in a sliding backup bearing.
#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>
#include <vector>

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
double At(const TimeseriesReader& csv, const std::string& column, double t) {
  const size_t it = csv.ColumnIndex("time"), ic = csv.ColumnIndex(column);
  double v = NAN;
  for (const auto& row : csv.rows())
    if (row[it] <= t + 1e-12) v = row[ic];
  return v;
}

/// Least-squares slope of `column` against time over [t0, t1].
double Slope(const TimeseriesReader& csv, const std::string& column, double t0, double t1) {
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
  const TimeseriesReader csv(dir + "/timeseries.csv");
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
  const TimeseriesReader csv(dir + "/timeseries.csv");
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
  const TimeseriesReader csv(dir + "/timeseries.csv");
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
  const TimeseriesReader csv(dir + "/timeseries.csv");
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
  const TimeseriesReader csv(dir + "/timeseries.csv");
  for (const char* c : {"AMB1.x", "AMB1.y", "AMB2.x", "AMB2.y"})
    for (double v : csv.Column(c)) ASSERT_LT(std::abs(v), 1e-12) << c;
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
  const TimeseriesReader csv(dir + "/timeseries.csv");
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
  const TimeseriesReader csv(dir + "/timeseries.csv");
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
  const TimeseriesReader csv(dir + "/timeseries.csv");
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
  const TimeseriesReader csv(dir + "/timeseries.csv");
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

}  // namespace
}  // namespace touchdown::sim
