// Contact starts as integration events (simulation.contact_events,
// sim/src/dynamics/contact_events.cc): known answers, convergence and agreement with the default
// scheme (docs/validation.md).
#include "dynamics/contact_events.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "touchdown/sim/model.h"
#include "touchdown/sim/problem_loader.h"
#include "touchdown/sim/simulator.h"
#include "util/spec_builders.h"
#include "util/test_util.h"

namespace touchdown::sim {
namespace {

using testing::AssembleFromYaml;

SimulationSummary Tracked(const std::string& yaml, std::vector<std::string> sets, bool events) {
  sets.push_back(std::string("simulation.contact_events=") + (events ? "true" : "false"));
  SimulateOptions o;
  o.track_contact_starts = true;
  return Simulate(*AssembleFromYaml(yaml, sets), o);
}

std::string Num(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.17g", v);
  return b;
}

// The short rotor (tests/util/spec_builders.h) pushed axially by a constant force F across the
// airgap onto an ABB once the axial AMB fails (instantly, no gravity, no spin): the rigid axial
// coordinate starts at z = 0 (the AMB's bias holds F) and moves as F t^2 / (2 m), so the ring
// touches exactly at t_d + sqrt(2 R_ag m / F). AxialShortRotorYaml without spin, 20 ms at 20 kHz.
const std::string kAxialPush = testing::AxialShortRotorYaml();
const std::vector<std::string> kAxialPushSets = {"speed_rpm=0", "simulation.duration=0.02",
                                                 "simulation.sample_rate=20000"};

TEST(ContactEvents, AxialFreeFlightTouchesAtTheClosedFormTime) {
  const double m = AssembleFromYaml(kAxialPush, kAxialPushSets)->rotor.mass;
  const double expected = 0.01 + std::sqrt(2 * 0.2e-3 * m / 2000);
  const SimulationSummary on = Tracked(kAxialPush, kAxialPushSets, true);
  const SimulationSummary off = Tracked(kAxialPush, kAxialPushSets, false);
  ASSERT_EQ(on.status, SimulationStatus::kCompleted) << on.message;
  ASSERT_EQ(off.status, SimulationStatus::kCompleted) << off.message;
  const double t_on = on.integration.first_contact_start.at("ABB");
  const double t_off = off.integration.first_contact_start.at("ABB");
  std::printf("ABB: events %.3e s, no events %.3e s (located), sampled %.3e s\n", t_on - expected,
              t_off - expected, *on.first_contact_time.at("ABB") - expected);
  // dopri5 and its dense output are exact on the quadratic flight (round-off only) and the
  // root is found to 4 ulp of t (~1e-17 s): 1e-14 s leaves room for the round-off of the state.
  EXPECT_NEAR(t_on, expected, 1e-14);
  EXPECT_GE(on.integration.contact_starts, 1);
}

// Spinning drop (3000 rpm) of the flexible short rotor, cut 3 ms after the first contact
// (~17.1 ms): the first impact only.
const std::vector<std::string> kFirstImpact = {"speed_rpm=3000", "simulation.duration=0.02"};

SimulationSummary FirstImpact(double rtol, bool events) {
  std::vector<std::string> sets = kFirstImpact;
  sets.push_back("simulation.rtol=" + Num(rtol));
  sets.push_back("simulation.atol=" + Num(rtol * 1e-4));
  return Tracked(testing::ShortRotorDrop(), sets, events);
}

TEST(ContactEvents, FirstImpactConvergesWithTolerance) {
  // Reference: events at rtol 1e-11. With events the BB1 peak force of the first impact converges
  // by about 10x per decade of rtol (measured 2.5e-5, 3.8e-6, 3.6e-7, 1.9e-8 at 1e-6 .. 1e-9;
  // without events 8.9e-5, 5.5e-6, 7.3e-6, 4.5e-7: the luck of where a step falls) and the
  // located contact start to ~1e-12 s once rtol <= 1e-8.
  const SimulationSummary ref = FirstImpact(1e-11, true);
  ASSERT_TRUE(ref.IsSuccess()) << ref.message;
  const double tc_ref = ref.integration.first_contact_start.at("BB1");
  const double peak_ref = ref.peak_force.at("BB1");
  double last = 1;
  for (double rtol : {1e-6, 1e-7, 1e-8, 1e-9}) {
    const SimulationSummary s = FirstImpact(rtol, true);
    ASSERT_TRUE(s.IsSuccess()) << s.message;
    const double e_peak = testing::RelErr(s.peak_force.at("BB1"), peak_ref);
    EXPECT_LT(e_peak, 0.5 * last) << rtol;  // falls with every decade
    EXPECT_LT(e_peak, 100 * rtol) << rtol;
    last = e_peak;
    if (rtol <= 1e-8) {
      EXPECT_NEAR(s.integration.first_contact_start.at("BB1"), tc_ref, 1e-11) << rtol;
    }
  }
  // Without events at rtol 1e-9 the same first impact to its own error (4.5e-7 measured).
  const SimulationSummary off = FirstImpact(1e-9, false);
  ASSERT_TRUE(off.IsSuccess()) << off.message;
  EXPECT_TRUE(testing::IsNear(off.peak_force.at("BB1"), peak_ref, 2e-6));
  EXPECT_NEAR(off.integration.first_contact_start.at("BB1"), tc_ref, 1e-11);
}

// A contact element held open carries no load however deep it is, and its gap is what the law
// tests: the mode-frozen right-hand side of the events.
TEST(ContactEvents, HeldOpenContactCarriesNoLoad) {
  const auto model = AssembleFromYaml(testing::ShortRotorDrop());
  const DropDynamics& dyn = *model->dynamics;
  ASSERT_EQ(dyn.contacts(), 2);
  DropWorkspace ws = dyn.NewWorkspace();
  std::vector<double> x = dyn.InitialState(), dx(x.size()), gap(2), rate(2);
  // Push the rotor 10 um into both BBs (rigid translation along -y through the BB rows).
  const ReducedModel& red = model->reduced;
  int iy = -1;  // the reduced coordinate that moves BB1 most in y
  double best = 0;
  for (int i = 0; i < red.n; ++i)
    for (const char* bb : {"BB1"}) {
      const double v = std::abs(red.NodeRows(model->Find(bb)->node)(1, i));
      if (v > best) best = v, iy = i;
    }
  ASSERT_GE(iy, 0);
  const double sign = red.NodeRows(model->Find("BB1")->node)(1, iy) > 0 ? -1 : 1;
  for (double step = 1e-5; gap[0] > -1e-5; step *= 1.5) {
    x[iy] += sign * step;
    dyn.ContactGaps(x.data(), gap.data(), rate.data());
  }
  DropOutputs law, open;
  dyn.Rhs(x.data(), dx.data(), 0.02, true, ws, &law);
  EXPECT_TRUE(law.bb[0].in_contact);
  EXPECT_GT(law.bb[0].force, 0.0);
  ws.open.assign(2, 1);
  dyn.Rhs(x.data(), dx.data(), 0.02, true, ws, &open);
  EXPECT_EQ(open.bb[0].force, 0.0);
  EXPECT_FALSE(open.bb[0].in_contact);
  ws.open[0] = 0;  // BB1 closed again: its law
  dyn.Rhs(x.data(), dx.data(), 0.02, true, ws, &open);
  EXPECT_EQ(open.bb[0].force, law.bb[0].force);
  EXPECT_NEAR(gap[0], -law.bb[0].force / 1e8, 1e-9);  // F = K delta at rest (no rate)
}

// The turbo drop (problems/turbo_2400kg.yaml, first BB contacts at ~0.059 s, ABB at ~0.068 s)
// on 8 unbalance phases with and without events at the file tolerances.
TEST(ContactEvents, TurboDropAgreesWithTheDefaultScheme) {
  const std::string file = testing::SourcePath("problems/turbo_2400kg.yaml");
  constexpr int kMembers = 8;
  const std::shared_ptr<const Rotor> rotor = AssembleModel(LoadProblem(file))->structure;
  std::vector<double> d_win;  // paired window-1 Vval differences, 1/s
  double worst_peak = 0, worst_tc = 0;
  for (int m = 0; m < kMembers; ++m) {
    const std::string phase = Num(360.0 * m / kMembers);
    SimulationSummary early[2], win[2];
    for (int e = 0; e < 2; ++e) {
      auto run = [&](const char* duration) {
        const std::vector<Override> o = {{"loads.unbalance.U1.phase_deg", phase},
                                         {"simulation.duration", duration},
                                         {"simulation.contact_events", e ? "true" : "false"}};
        SimulateOptions opt;
        opt.track_contact_starts = true;
        return Simulate(*AssembleModel(LoadProblem(file, o), rotor), opt);
      };
      early[e] = run("0.07");
      win[e] = run("0.15");
      ASSERT_TRUE(early[e].IsSuccess() && win[e].IsSuccess()) << early[e].message << win[e].message;
    }
    // First impacts up to 0.07 s. Each scheme's BB peaks are within 4.2e-7 of the rtol 1e-8
    // reference (docs/performance.md) and the two differ by <= 2.3e-8 (measured): 1e-6. The
    // ABB force at 0.07 s (its contact is 2 ms old, still rising) is each scheme's own
    // tolerance-bound number: 1.5e-4 .. 4.5e-4 off the rtol 1e-10 run for either: 1e-3. The
    // located contact starts differ by <= 1e-10 s (BBs) and 2e-9 s (ABB).
    for (const char* c : {"BB1", "BB2", "ABB"}) {
      const bool abb = std::string(c) == "ABB";
      EXPECT_TRUE(
          testing::IsNear(early[1].peak_force.at(c), early[0].peak_force.at(c), abb ? 1e-3 : 1e-6))
          << c << " phase " << phase;
      EXPECT_NEAR(early[1].integration.first_contact_start.at(c),
                  early[0].integration.first_contact_start.at(c), abb ? 1e-8 : 1e-9)
          << c << " phase " << phase;
      EXPECT_EQ(*early[1].first_contact_time.at(c), *early[0].first_contact_time.at(c)) << c;
      worst_peak = std::max(worst_peak,
                            testing::RelErr(early[1].peak_force.at(c), early[0].peak_force.at(c)));
      worst_tc = std::max(worst_tc, std::abs(early[1].integration.first_contact_start.at(c) -
                                             early[0].integration.first_contact_start.at(c)));
    }
    d_win.push_back(win[1].vval_windows.at("BB1")[0].vval - win[0].vval_windows.at("BB1")[0].vval);
  }
  double mean = 0, var = 0;
  for (double d : d_win) mean += d / kMembers;
  for (double d : d_win) var += (d - mean) * (d - mean) / (kMembers - 1);
  const double se = std::sqrt(var / kMembers);
  std::printf("worst peak %.2e, worst t_c %.2e s, paired win1 %.4f +- %.4f\n", worst_peak, worst_tc,
              mean, se);
  // Window-1 Vval (0.05-0.15 s, ~110 1/s): the paired mean difference within 3 standard errors
  // (measured -0.017 +- 0.012), and each difference within twice the scheme's own error (the
  // window is within 1.1e-3, 0.13 1/s, of the reference for the default scheme,
  // docs/performance.md; measured up to 0.098): 0.3.
  EXPECT_LT(std::abs(mean), 3 * se + 1e-12);
  for (double d : d_win) EXPECT_LT(std::abs(d), 0.3);
}

}  // namespace
}  // namespace touchdown::sim
