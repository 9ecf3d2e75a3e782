// Known-answer tests of the drop simulator (docs/validation.md).
#include "touchdown/sim/simulator.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <filesystem>
#include <numbers>
#include <string>
#include <vector>

#include "touchdown/sim/model.h"
#include "touchdown/sim/timeseries_writer.h"
#include "util/spec_builders.h"
#include "util/test_util.h"

namespace touchdown::sim {
namespace {

constexpr double kPi = std::numbers::pi;

using testing::AssembleFromYaml;
using testing::RunDrop;

// The short, stiff rotor (0.5 m, 0.1 m shaft, 50.67 kg) on two equivalent AMBs with a sliding
// backup bearing next to each (tests/util/spec_builders.h). Overrides select the case.
const std::string kShortRotor = testing::ShortRotorDrop();

TEST(Simulator, FreeFallTimeToContact) {
  // Instant total AMB failure of a non-spinning rotor: contact after sqrt(2 c / g). Resolution
  // is one sample (5 us = 7e-4 of 7.14 ms); the static sag at the BBs (< 1e-8 m for this stiff
  // shaft) shifts it by < 1e-4.
  const SimulationSummary s = RunDrop(kShortRotor, {});
  ASSERT_EQ(s.status, SimulationStatus::kCompleted) << s.message;
  const double expected = 0.01 + std::sqrt(2 * 0.25e-3 / 9.81);
  for (const char* bb : {"BB1", "BB2"}) {
    ASSERT_TRUE(s.first_contact_time.at(bb).has_value());
    EXPECT_NEAR(*s.first_contact_time.at(bb), expected, 1.5 / 200000) << bb;
  }
}

TEST(Simulator, PenetrationBeyondClearanceFailsTheRun) {
  // A contact 1e4 times too soft lets the journal sink deeper than the clearance: the penalty
  // model is then meaningless, and the run must say so instead of reporting numbers.
  const SimulationSummary s = RunDrop(
      kShortRotor, {"backup_bearings.BB1.contact.stiffness=1e4",
                    "backup_bearings.BB2.contact.stiffness=1e4", "simulation.duration=0.2"});
  EXPECT_EQ(s.status, SimulationStatus::kFailed);
  EXPECT_THAT(s.message, ::testing::HasSubstr("simulation.max_penetration"));
  EXPECT_THAT(s.message, ::testing::HasSubstr("BB1"));
  // The check can be switched off.
  const SimulationSummary off =
      RunDrop(kShortRotor, {"backup_bearings.BB1.contact.stiffness=1e4",
                            "backup_bearings.BB2.contact.stiffness=1e4", "simulation.duration=0.05",
                            "simulation.max_penetration=0"});
  EXPECT_TRUE(off.IsSuccess()) << off.message;
}

TEST(Simulator, EnergyBalanceCloses) {
  // Drop while spinning at 3000 rpm with friction, contact damping and material damping: the
  // change of mechanical energy equals input work minus dissipation. The accounts are
  // integrated with the state, so the residual is integration error (rtol 1e-8).
  const SimulationSummary s = RunDrop(kShortRotor, {"speed_rpm=3000", "simulation.duration=0.1"});
  ASSERT_TRUE(s.IsSuccess()) << s.message;
  const double dissipated = s.energy_friction + s.energy_contact_damping + s.energy_other_damping;
  EXPECT_GT(s.energy_friction, 1.0);  // the drop really rubbed (J)
  EXPECT_GT(s.energy_contact_damping, 0.0);
  EXPECT_LT(std::abs(s.energy_balance_error), 1e-6 * dissipated)
      << "dE " << s.energy_change << " input " << s.energy_input << " dissipated " << dissipated;
}

TEST(Simulator, FrictionOnlyDissipates) {
  // Friction always opposes slip: the friction account never decreases and the spin slows.
  const SimulationSummary s = RunDrop(kShortRotor, {"speed_rpm=3000", "simulation.duration=0.1"});
  ASSERT_TRUE(s.IsSuccess());
  EXPECT_GT(s.energy_friction, 0.0);
  EXPECT_LT(s.speed_final, 3000 * 2 * kPi / 60);
}

TEST(Simulator, ResultsIndependentOfToleranceOnceTight) {
  // Peak forces and first contact over the first impacts agree to 1e-3 between rtol 1e-7 and
  // 1e-9 (a drop is chaotic over many impacts; see docs/validation.md for long records).
  const std::vector<std::string> base = {"speed_rpm=3000", "simulation.duration=0.03"};
  auto with = [&](const char* rtol, const char* atol) {
    auto v = base;
    v.push_back(std::string("simulation.rtol=") + rtol);
    v.push_back(std::string("simulation.atol=") + atol);
    return RunDrop(kShortRotor, v);
  };
  const SimulationSummary a = with("1e-7", "1e-11"), b = with("1e-9", "1e-13");
  for (const char* bb : {"BB1", "BB2"}) {
    EXPECT_TRUE(testing::IsNear(a.peak_force.at(bb), b.peak_force.at(bb), 1e-3)) << bb;
    EXPECT_NEAR(*a.first_contact_time.at(bb), *b.first_contact_time.at(bb), 1e-9) << bb;
    EXPECT_TRUE(testing::IsNear(a.vval.at(bb), b.vval.at(bb), 1e-3)) << bb;
  }
}

TEST(Simulator, RateToleranceSchemesAgreeOnTheFirstImpacts) {
  // `modal` loosens the rate tolerance of the high coordinates (atol * omega_i instead of
  // atol in m/s); it takes fewer steps and must converge to the same first impacts. At rtol 1e-8
  // the turbo ensemble (docs/performance.md) agrees with the strict scheme to < 1e-6 over the
  // first impact; here 1e-4 on peak forces and Vval, 1e-9 s on the contact times, and the modal
  // scheme must take fewer steps.
  const std::vector<std::string> base = {"speed_rpm=3000", "simulation.duration=0.03",
                                         "simulation.rtol=1e-8", "simulation.atol=1e-12"};
  auto with = [&](const char* scheme) {
    auto v = base;
    v.push_back(std::string("simulation.rate_tolerance=") + scheme);
    return RunDrop(kShortRotor, v);
  };
  const SimulationSummary m = with("modal"), u = with("uniform");
  ASSERT_EQ(m.status, SimulationStatus::kCompleted) << m.message;
  ASSERT_EQ(u.status, SimulationStatus::kCompleted) << u.message;
  for (const char* bb : {"BB1", "BB2"}) {
    EXPECT_TRUE(testing::IsNear(m.peak_force.at(bb), u.peak_force.at(bb), 1e-4)) << bb;
    EXPECT_NEAR(*m.first_contact_time.at(bb), *u.first_contact_time.at(bb), 1e-9) << bb;
    EXPECT_TRUE(testing::IsNear(m.vval.at(bb), u.vval.at(bb), 1e-4)) << bb;
  }
  EXPECT_LT(m.steps, u.steps);
}

TEST(Simulator, InterruptEndsTheRunWithWhatItHas) {
  // The interrupt flag is raised from the progress callback once t > 20 ms; the run must stop
  // within the next step, as a failed run whose summary and time series cover [0, t].
  const std::string dir = ::testing::TempDir() + "td_interrupt";
  std::filesystem::remove_all(dir);
  const auto model = AssembleFromYaml(kShortRotor);
  std::atomic<bool> stop{false};
  SimulateOptions o;
  o.output_dir = dir;
  o.interrupt = &stop;
  o.progress_interval = 1e-9;  // called every 256 steps
  o.progress = [&](double t, double) {
    if (t > 0.02) stop = true;
  };
  const SimulationSummary s = Simulate(*model, o);
  ASSERT_EQ(s.status, SimulationStatus::kFailed);
  EXPECT_NE(s.message.find("interrupted"), std::string::npos) << s.message;
  EXPECT_GT(s.end_time, 0.02);
  EXPECT_LT(s.end_time, 0.03);  // the full run is 50 ms
  const std::string summary = testing::ReadTextFile(dir + "/summary.json");
  EXPECT_NE(summary.find("interrupted"), std::string::npos);
  // Samples at 200 kHz up to the interrupt, none after it.
  const std::string csv = testing::ReadTextFile(dir + "/timeseries.csv");
  const size_t rows = static_cast<size_t>(std::count(csv.begin(), csv.end(), '\n')) - 1;
  EXPECT_EQ(rows, static_cast<size_t>(s.samples));
  EXPECT_NEAR(static_cast<double>(s.samples), s.end_time * 200000 + 1, 2.0);
}

// Axial: a rotor spinning at 3000 rpm pushed by a constant axial force onto a ring ABB after
// the axial AMB fails; radial AMBs keep working. The friction torque mu F_N R_ABB decelerates
// the spin; momentum balance gives int F_N dt = F_ax (t - t_c) + m v_c, so the stop time is
//   t_stop = t_c + (Ip Omega0 / (mu R) - m v_c) / F_ax,  v_c = sqrt(2 F_ax R_ag / m).
// The same rotor without damping, its axial DOF on an AMB (radial AMBs as above).
const std::string kAxialRotor = testing::ShortRotorYaml() + R"(magnetic_bearings:
  AMB1: {type: radial, at: 0.1, stiffness: 2e6, damping: 2e3}
  AMB2: {type: radial, at: 0.4, stiffness: 2e6, damping: 2e3}
  AAMB: {type: axial, at: 0.4, stiffness: 1e6, damping: 2e3}
axial_backup_bearings:
  ABB: {at: 0.05, side: +z, radius: 0.08, airgap: 0.2e-3, stiffness: 1e8, damping: 2e4,
        friction: 0.2, pads: 0}
loads:
  gravity: [0, 0, 0]
  axial_force: 2000
speed_rpm: 3000
drop: {time: 0.01, fail: [AAMB], decay: 0, drive: off}
simulation: {duration: 3.0, sample_rate: 2000, rtol: 1e-7, atol: 1e-11}
metrics: {window: all}
)";

TEST(Simulator, SpinDownUnderConstantAbbFrictionTorque) {
  const auto model = AssembleFromYaml(kAxialRotor);
  const SimulationSummary s = Simulate(*model);
  ASSERT_EQ(s.status, SimulationStatus::kRotorStopped) << s.message;
  const double m = model->rotor.mass, Ip = model->rotor.Ip;
  const double F = 2000, mu = 0.2, R = 0.08, Rag = 0.2e-3, W0 = 3000 * kPi / 30;
  const double vc = std::sqrt(2 * F * Rag / m);
  const double tc = 0.01 + std::sqrt(2 * Rag * m / F);
  const double t_stop = tc + (Ip * W0 / (mu * R) - m * vc) / F;
  ASSERT_TRUE(s.stop_time.has_value());
  // Sampling (0.5 ms) and the 1e-3 speed threshold (1e-3 of the spin-down time) bound the error.
  EXPECT_TRUE(testing::IsNear(*s.stop_time, t_stop, 2e-3)) << "expected " << t_stop;
  EXPECT_NEAR(*s.first_contact_time.at("ABB"), tc, 1e-3);
  // The impact at v_c overshoots the static load (the static value is checked with pads below).
  EXPECT_GT(s.peak_force.at("ABB"), F);
}

// Restitution of the clamped Kelvin-Voigt contact (never tensile: separation when
// k d + c d' = 0), on the rigid axial DOF: the rotor is pushed by a small constant force F across
// a large airgap onto the ABB and rebounds; e^2 = rebound height / approach height. Reference:
// the exact solution of m d'' + c d' + k d = F from d = 0, d' = v0 = sqrt(2 F R_ag / m), with the
// separation time found by bisection. The textbook exp(-pi z / sqrt(1 - z^2)) assumes separation
// at d = 0 and is lower (longer damped contact); the test checks we are not there.
/// Returns {restitution, penetration at separation (m)}.
std::pair<double, double> ClampedRestitution(double m, double k, double c, double F, double v0) {
  const double wn = std::sqrt(k / m), z = c / (2 * std::sqrt(k * m));
  const double s = z * wn, wd = wn * std::sqrt(1 - z * z);
  const double A = -F / k, B = (v0 + s * A) / wd;
  auto d = [&](double t) {
    return F / k + std::exp(-s * t) * (A * std::cos(wd * t) + B * std::sin(wd * t));
  };
  auto dd = [&](double t) {
    return std::exp(-s * t) *
           ((-s * A + wd * B) * std::cos(wd * t) + (-s * B - wd * A) * std::sin(wd * t));
  };
  auto force = [&](double t) { return k * d(t) + c * dd(t); };
  double lo = 0.5 * kPi / wd, hi = kPi / wd;  // force > 0 at lo, < 0 at hi
  for (int i = 0; i < 200; ++i) {
    const double mid = 0.5 * (lo + hi);
    (force(mid) > 0 ? lo : hi) = mid;
  }
  // After separation the constant force F decelerates the rotor: rebound height v_s^2 m / 2F.
  return {std::abs(dd(lo)) / v0, d(lo)};
}

TEST(Simulator, RestitutionOfClampedKelvinVoigtContact) {
  const double F = 10, Rag = 0.05, k = 1e8, zeta = 0.1;
  const auto probe = AssembleFromYaml(kAxialRotor);
  const double m = probe->rotor.mass, c = 2 * zeta * std::sqrt(k * m);
  const std::string dir = ::testing::TempDir() + "/td_restitution";
  const SimulationSummary s =
      RunDrop(kAxialRotor,
              {"speed_rpm=0", "loads.axial_force=10", "axial_backup_bearings.ABB.airgap=0.05",
               "axial_backup_bearings.ABB.stiffness=1e8",
               "axial_backup_bearings.ABB.damping=" + std::to_string(c), "simulation.duration=1.45",
               "simulation.sample_rate=20000", "simulation.rtol=1e-9", "simulation.atol=1e-13"},
              dir);
  ASSERT_TRUE(s.IsSuccess()) << s.message;
  const TimeseriesReader csv(dir + "/timeseries.csv");
  const size_t iz = csv.ColumnIndex("ABB.z"), it = csv.ColumnIndex("time");
  // Lowest z after the first contact = apex of the rebound.
  const double tc = *s.first_contact_time.at("ABB");
  double zmin = 1e9;
  for (const auto& row : csv.rows())
    if (row[it] > tc + 0.01) zmin = std::min(zmin, row[iz]);
  // The rebound starts at the separation penetration d_s (about c v_s / k), not at the face.
  // e^2 R_ag = rebound height from the separation point, so R_ag - zmin = e^2 R_ag - d_s.
  const auto [e_ref, d_s] = ClampedRestitution(m, k, c, F, std::sqrt(2 * F * Rag / m));
  const double e = std::sqrt((Rag - zmin + d_s) / Rag);
  const double e_textbook = std::exp(-kPi * zeta / std::sqrt(1 - zeta * zeta));
  // Apex sampling: z is flat there (error ~ (v/2 * dt)^2 terms, < 1e-9 m of 0.05 m); the
  // impact itself is resolved by the integrator at rtol 1e-9: tolerance 1e-4.
  EXPECT_TRUE(testing::IsNear(e, e_ref, 1e-4)) << "textbook " << e_textbook;
  EXPECT_GT(e_ref - e_textbook, 0.01);  // the clamp matters at zeta = 0.1 (earlier separation)
}

TEST(Simulator, StaticAbbLoadSharedByPads) {
  // No spin, AAMB failed: at rest the pad forces sum to F_ax and, untilted, are equal.
  const std::string dir = ::testing::TempDir() + "/td_pads";
  const SimulationSummary s =
      RunDrop(kAxialRotor,
              {"speed_rpm=0", "axial_backup_bearings.ABB.pads=4", "simulation.duration=0.5"}, dir);
  ASSERT_TRUE(s.IsSuccess()) << s.message;
  const TimeseriesReader csv(dir + "/timeseries.csv");
  const auto& names = csv.column_names();
  auto col = [&](const std::string& n) {
    return static_cast<size_t>(std::find(names.begin(), names.end(), n) - names.begin());
  };
  const std::vector<double>& last = csv.rows().back();
  double sum = 0;
  for (int i = 1; i <= 4; ++i) sum += last[col("ABB.pad" + std::to_string(i) + ".force")];
  EXPECT_TRUE(testing::IsNear(last[col("ABB.force")], 2000, 1e-4));
  EXPECT_TRUE(testing::IsNear(sum, 2000, 1e-4));
  for (int i = 1; i <= 4; ++i)
    EXPECT_TRUE(testing::IsNear(last[col("ABB.pad" + std::to_string(i) + ".force")], 500, 1e-3));
}

TEST(Simulator, NoForceOutOfContactAndCsvHasSpecChannels) {
  const std::string dir = ::testing::TempDir() + "/td_nofail";
  const SimulationSummary s =
      RunDrop(kShortRotor, {"drop.fail=[]", "simulation.duration=0.02"}, dir);
  ASSERT_EQ(s.status, SimulationStatus::kCompleted);
  EXPECT_FALSE(s.first_contact_time.at("BB1").has_value());
  EXPECT_EQ(s.peak_force.at("BB1"), 0.0);
  const TimeseriesReader csv(dir + "/timeseries.csv");
  const std::vector<std::string> expected = {"time",   "BB1.x",  "BB1.y",     "BB1.force",
                                             "BB2.x",  "BB2.y",  "BB2.force", "AMB1.x",
                                             "AMB1.y", "AMB2.x", "AMB2.y",    "rotor.speed"};
  EXPECT_EQ(csv.column_names(), expected);
  EXPECT_EQ(csv.rows().size(), 0.02 * 200000 + 1);
  EXPECT_TRUE(std::filesystem::exists(dir + "/summary.json"));
}

TEST(Simulator, ReductionConvergesToFullModel) {
  // Peak BB force and first-window Vval over the first impacts: 2 and 6 modes with static
  // correction against the full model.
  const std::vector<std::string> base = {"speed_rpm=3000", "simulation.duration=0.025"};
  auto with = [&](const std::string& reduction) {
    auto v = base;
    v.push_back("rotor.reduction=" + reduction);
    return RunDrop(kShortRotor, v);
  };
  const SimulationSummary full = with("full"), m6 = with("{modes: 6}"), m2 = with("{modes: 2}");
  const SimulationSummary m2_plain = with("{modes: 2, static_correction: false}");
  const double e6 = testing::RelErr(m6.peak_force.at("BB1"), full.peak_force.at("BB1"));
  const double e2 = testing::RelErr(m2.peak_force.at("BB1"), full.peak_force.at("BB1"));
  const double e2_plain = testing::RelErr(m2_plain.peak_force.at("BB1"), full.peak_force.at("BB1"));
  std::printf("peak-force error vs full: 6 modes %.3g, 2 modes %.3g, 2 modes w/o static %.3g\n", e6,
              e2, e2_plain);
  EXPECT_LT(e6, 1e-4);
  EXPECT_LT(e2, 1e-4);
  EXPECT_GT(e2_plain, 10 * e2);  // the static correction is what makes few modes enough
  EXPECT_TRUE(testing::IsNear(m6.vval.at("BB1"), full.vval.at("BB1"), 1e-3));
}

}  // namespace
}  // namespace touchdown::sim
