// The identification's one door to the simulator: channel names, a drop's problem with its
// overrides, parameter values set in place or through the file, and runs sampled at chosen times
// that do not stop when the rotor does.
#include "simulation_adapter.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include "identify_test_util.h"
#include "touchdown/core/error.h"
#include "touchdown/sim/problem_schema.h"
#include "touchdown/sim/sample_sink.h"
#include "util/spec_builders.h"
#include "util/test_util.h"

namespace touchdown::identify::internal {
namespace {

using testing_util::Scratch;
using testing_util::WriteFile;
using ::touchdown::testing::IsNear;

// ShortRotorDrop (BB1, BB2, AMB1, AMB2) as a problem file.
struct ShortRotorFile {
  Scratch scratch{"simulation_adapter"};
  std::string path = scratch.path + "/short.yaml";
  ShortRotorFile() { WriteFile(path, touchdown::testing::ShortRotorDrop()); }
};

TEST(SimulationAdapter, ChannelNamesOfTwoBearingsAndTwoAmbsInSimulatorOrder) {
  const sim::ProblemSpec spec = sim::LoadProblemFromString(touchdown::testing::ShortRotorDrop());
  // Per BB x, y, force; per radial AMB x, y; the spin speed last (docs/outputs.md).
  const std::vector<std::string> expected = {"BB1.x",  "BB1.y",     "BB1.force",  "BB2.x",
                                             "BB2.y",  "BB2.force", "AMB1.x",     "AMB1.y",
                                             "AMB2.x", "AMB2.y",    "rotor.speed"};
  EXPECT_EQ(ChannelNames(spec), expected);
}

TEST(SimulationAdapter, LoadDropProblemAppliesTheDropOverrides) {
  const ShortRotorFile file;
  const sim::ProblemSpec plain = LoadDropProblem(file.path, {});
  EXPECT_EQ(plain.drop.time, 0.01);
  EXPECT_EQ(plain.source_file, file.path);
  const sim::ProblemSpec later = LoadDropProblem(file.path, {{"drop.time", "0.02"}});
  EXPECT_EQ(later.drop.time, 0.02);
  // A bad value is the loader's input error, naming the key.
  TD_EXPECT_THROW_WITH(LoadDropProblem(file.path, {{"drop.time", "-1"}}), touchdown::InputError,
                       "drop.time");
}

TEST(SimulationAdapter, WithValuesFromTheFileSetsTheParametersAfterTheDropOverrides) {
  const ShortRotorFile file;
  const std::vector<touchdown::Override> drop = {{"backup_bearings.BB1.friction", "0.3"},
                                                 {"drop.time", "0.02"}};
  // The parameter's value wins over the drop's for the same key; 1/3 survives the text round
  // trip exactly (shortest round-trip formatting).
  const sim::ProblemSpec s = WithValues(
      file.path, drop, {"backup_bearings.BB1.friction", "magnetic_bearings.AMB1.stiffness"},
      {1.0 / 3.0, 3e6});
  EXPECT_EQ(s.backup_bearings[0].friction, 1.0 / 3.0);
  EXPECT_EQ(s.magnetic_bearings[0].stiffness, 3e6);
  EXPECT_EQ(s.drop.time, 0.02);                      // the drop's other override stays
  EXPECT_EQ(s.backup_bearings[1].friction, 0.1);     // untouched
  EXPECT_EQ(s.magnetic_bearings[1].stiffness, 2e6);  // untouched
}

TEST(SimulationAdapter, WithValuesOnTheLoadedProblemSetsInPlaceAndFallsBackToTheFile) {
  const ShortRotorFile file;
  const std::vector<touchdown::Override> drop = {{"drop.time", "0.02"}};
  sim::ProblemSpec base = LoadDropProblem(file.path, drop);
  // A marker only the in-memory copy has: it survives the in-place path, and a re-read of the
  // file (the fallback) loses it.
  base.name = "in-memory";
  const std::vector<std::string> cheap = {"backup_bearings.BB1.friction"};
  const sim::ProblemSpec in_place = WithValues(base, file.path, drop, cheap, {0.25});
  EXPECT_EQ(in_place.name, "in-memory");
  EXPECT_EQ(in_place.backup_bearings[0].friction, 0.25);
  EXPECT_EQ(in_place.drop.time, 0.02);
  // Apart from the marker, the same problem as through the file.
  sim::ProblemSpec unmarked = in_place;
  unmarked.name = "short-rotor";
  EXPECT_TRUE(unmarked == WithValues(file.path, drop, cheap, {0.25}));

  // A structural key (rotor.*) is set through the file: the marker is gone, the value is set.
  const sim::ProblemSpec rebuilt =
      WithValues(base, file.path, drop, {"rotor.disks.D.mass"}, {25.0});
  EXPECT_EQ(rebuilt.name, "short-rotor");
  EXPECT_EQ(rebuilt.rotor.disks[0].mass, 25.0);
  EXPECT_EQ(rebuilt.drop.time, 0.02);

  // A value valid alone but not across keys (drop.time past the 0.05 s duration) is caught by
  // the validation, falls back, and the file gives the loader's error.
  TD_EXPECT_THROW_WITH(WithValues(base, file.path, drop, {"drop.time"}, {1.0}),
                       touchdown::InputError, "drop.time");
  // A value the schema rejects falls back too, and the file gives the loader's error.
  TD_EXPECT_THROW_WITH(WithValues(base, file.path, drop, cheap, {-1.0}), touchdown::InputError,
                       "backup_bearings.BB1.friction");
}

TEST(SimulationAdapterDeathTest, OneValuePerPath) {
  const ShortRotorFile file;
  const sim::ProblemSpec base = LoadDropProblem(file.path, {});
  EXPECT_DEATH(WithValues(file.path, {}, {"drop.time"}, {}), "one value per path");
  EXPECT_DEATH(WithValues(base, file.path, {}, {"drop.time"}, {0.02, 0.03}), "one value per path");
}

// The spin-down rotor (spec_builders.h): 150 rpm, drive off, lands at t_d = 1 ms on a 3-pad ABB
// (mu 0.2, R 0.03 m) and brakes at mu m g R / Ip until it stops, at
//   t_stop = t_d + Ip Omega0 / (mu m g R) = 0.001 + 0.010958 * 15.708 / (0.2 * 8.0669 * 9.81 *
//   0.03) = 0.3635 s.
const double kOmega0 = 150 * 2 * std::numbers::pi / 60;  // rad/s

double Braking() {  // rad/s^2
  return 0.2 * touchdown::testing::SpinDownMass() * 9.81 * 0.03 / touchdown::testing::SpinDownIp();
}

TEST(SimulationAdapter, SimulateAtSamplesTheChosenTimesPastTheRotorStop) {
  const sim::ProblemSpec spec =
      sim::LoadProblemFromString(touchdown::testing::SpinDownProblemYaml(0.6, 5000));
  // 0.1234 s is off the 0.2 ms output grid; 0.5 and 0.55 s come after the stop (0.3635 s),
  // where a plain Simulate ends the run (status rotor_stopped).
  const std::vector<double> times = {0.1234, 0.2, 0.5, 0.55};
  const SampledRun run = SimulateAt(spec, times, {"rotor.speed", "ABB.force"});
  EXPECT_EQ(run.summary.status, sim::SimulationStatus::kCompleted) << run.summary.message;
  ASSERT_EQ(run.time, times);
  ASSERT_EQ(run.columns.size(), 2u);
  ASSERT_EQ(run.columns[0].size(), 4u);
  ASSERT_EQ(run.columns[1].size(), 4u);
  // Settled on the pads (the bounce, K 1e6 N/m, C 2e3 N s/m on 8.07 kg, decays in ~8 ms), the
  // pads carry m g and the spin falls linearly: Omega(t) = Omega0 - braking (t - t_d).
  //   t = 0.2 s: 15.708 - 43.33 * 0.199 = 7.085 rad/s.
  // 1e-4 of Omega0: the integration (rtol 1e-6) and the residual axial rate of the bounce
  // (e^-25 after 0.2 s); the tanh friction law is saturated (slip 0.2 m/s >> 1 mm/s).
  for (int i : {0, 1}) {
    const double expected = kOmega0 - Braking() * (times[i] - 0.001);
    EXPECT_TRUE(IsNear(run.columns[0][i], expected, 0, 1e-4 * kOmega0)) << times[i];
  }
  // Stopped: below 1e-3 of the drop speed (the stop criterion), at rest on the pads with m g.
  // 1e-4: the integration, the rotor has been at rest for ~0.5 s.
  const double weight = touchdown::testing::SpinDownMass() * 9.81;  // 79.14 N
  for (int i : {2, 3}) {
    EXPECT_LT(std::abs(run.columns[0][i]), 1e-3 * kOmega0) << times[i];
    EXPECT_TRUE(IsNear(run.columns[1][i], weight, 1e-4)) << times[i];
  }
  // The summary still records the stop (0.5 %: sampled every 0.2 ms, the tanh law near 0).
  ASSERT_TRUE(run.summary.stop_time.has_value());
  const double t_stop = 0.001 + kOmega0 / Braking();
  EXPECT_NEAR(*run.summary.stop_time, t_stop, 0.005 * t_stop);
}

TEST(SimulationAdapter, SimulateAllReturnsEveryChannelOnTheOutputGrid) {
  const sim::ProblemSpec spec =
      sim::LoadProblemFromString(touchdown::testing::SpinDownProblemYaml(0.05, 2000));
  std::vector<std::string> channels;
  const SampledRun run = SimulateAll(spec, &channels);
  EXPECT_EQ(channels, ChannelNames(spec));
  ASSERT_EQ(run.columns.size(), channels.size());
  // 0.05 s at 2 kHz: samples 0, 0.5 ms, ..., 50 ms = 101.
  ASSERT_EQ(run.time.size(), 101u);
  EXPECT_DOUBLE_EQ(run.time[1], 0.0005);
  EXPECT_DOUBLE_EQ(run.time.back(), 0.05);
  const size_t speed =
      std::find(channels.begin(), channels.end(), "rotor.speed") - channels.begin();
  ASSERT_LT(speed, channels.size());
  // Before the drop (1 ms) the drive holds 150 rpm exactly.
  EXPECT_EQ(run.columns[speed][0], kOmega0);
  EXPECT_EQ(run.columns[speed][1], kOmega0);
}

TEST(SimulationAdapter, FailedRunHasOneEmptyColumnPerRequestedChannel) {
  const sim::ProblemSpec spec =
      sim::LoadProblemFromString(touchdown::testing::SpinDownProblemYaml(0.05, 2000));
  // An unknown channel: the recorder's Begin throws, the run fails with its message.
  const SampledRun unknown = SimulateAt(spec, {0.01}, {"rotor.speed", "ABB.nonexistent"});
  EXPECT_EQ(unknown.summary.status, sim::SimulationStatus::kFailed);
  EXPECT_THAT(unknown.summary.message, ::testing::HasSubstr("ABB.nonexistent"));
  ASSERT_EQ(unknown.columns.size(), 2u);
  EXPECT_TRUE(unknown.columns[0].empty());
  EXPECT_TRUE(unknown.columns[1].empty());
  // Times not ascending: the run fails before the recorder is begun (it has no channels), and
  // the caller still gets one (empty) column per requested channel.
  const SampledRun unordered = SimulateAt(spec, {0.02, 0.01}, {"rotor.speed", "ABB.force"});
  EXPECT_EQ(unordered.summary.status, sim::SimulationStatus::kFailed);
  EXPECT_THAT(unordered.summary.message, ::testing::HasSubstr("strictly ascending"));
  EXPECT_TRUE(unordered.time.empty());
  ASSERT_EQ(unordered.columns.size(), 2u);
  EXPECT_TRUE(unordered.columns[0].empty());
  EXPECT_TRUE(unordered.columns[1].empty());
}

TEST(SimulationAdapter, RunOnACachedRotorIsBitwiseTheDirectSimulation) {
  // Two frictions on one rotor: the second reuses the cached rotor structure; both must equal
  // Simulate(AssembleModel(spec)) sampled at the same times, bit for bit.
  const std::vector<double> times = {0.05, 0.1};
  for (double mu : {0.2, 0.3}) {
    sim::ProblemSpec spec =
        sim::LoadProblemFromString(touchdown::testing::SpinDownProblemYaml(0.1, 5000));
    sim::SetNumber(&spec, "axial_backup_bearings.ABB.friction", mu);
    const SampledRun run = SimulateAt(spec, times, {"rotor.speed", "ABB.z"});
    sim::SampleRecorder recorder;
    recorder.set_times(times);
    recorder.set_channels({"rotor.speed", "ABB.z"});
    sim::SimulateOptions options;
    options.stop_when_rotor_stopped = false;
    sim::Simulate(*sim::AssembleModel(spec), options, &recorder);
    ASSERT_EQ(run.time, recorder.time()) << mu;
    EXPECT_EQ(run.columns[0], recorder.Column("rotor.speed")) << mu;
    EXPECT_EQ(run.columns[1], recorder.Column("ABB.z")) << mu;
  }
}

}  // namespace
}  // namespace touchdown::identify::internal
