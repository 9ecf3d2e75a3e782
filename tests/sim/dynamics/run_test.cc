// The public run API (touchdown/sim/run.h): a run stepped to its end by hand is bitwise
// Simulate (summary and every sample), with or without contact events and however it is
// stepped; channels read mid-run have their units and change nothing; a run finished early or
// started with invalid options reports it in its status.
#include "touchdown/sim/run.h"

#include <cmath>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "util/spec_builders.h"
#include "util/test_util.h"

namespace touchdown::sim {
namespace {

// summary.json without the wall times.
nlohmann::json Comparable(const SimulationSummary& s) {
  nlohmann::json j = nlohmann::json::parse(s.ToJson());
  for (auto it = j.begin(); it != j.end();)
    it = it.key().find("wall") != std::string::npos ? j.erase(it) : std::next(it);
  return j;
}

std::vector<std::string> Cases(int i) {
  if (i == 0) return {"speed_rpm=3000", "simulation.duration=0.03"};
  return {"speed_rpm=3000", "simulation.duration=0.03", "simulation.contact_events=true"};
}

TEST(DropRun, SteppedToTheEndIsBitwiseSimulate) {
  for (int c = 0; c < 2; ++c) {
    SCOPED_TRACE(c);
    const auto model = testing::AssembleFromYaml(testing::ShortRotorDrop(), Cases(c));
    SampleRecorder ref_samples;
    const SimulationSummary ref = Simulate(*model, {}, &ref_samples);
    ASSERT_TRUE(ref.IsSuccess()) << ref.message;
    ASSERT_GT(ref.steps, 100);
    for (long chunk : {1L, 7L, 1000000L}) {
      SCOPED_TRACE(chunk);
      SampleRecorder samples;
      DropRun run(*model, {}, &samples);
      long taken = 0;
      while (!run.done()) taken += run.Step(chunk);
      EXPECT_EQ(taken, ref.steps);
      EXPECT_EQ(run.Step(), 0);  // nothing left
      const SimulationSummary s = run.Finish();
      EXPECT_EQ(Comparable(s), Comparable(ref));
      EXPECT_EQ(samples.time(), ref_samples.time());
      EXPECT_EQ(samples.values(), ref_samples.values());
      EXPECT_EQ(run.time(), ref.end_time);
    }
  }
}

TEST(DropRun, ChannelsReadMidRunHaveUnitsAndChangeNothing) {
  const auto model = testing::AssembleFromYaml(testing::ShortRotorDrop(), Cases(0));
  const SimulationSummary ref = Simulate(*model);
  DropRun run(*model);
  const std::vector<ChannelInfo>& ch = run.channels();
  ASSERT_EQ(ch.size(), ChannelNames(*model).size());
  ASSERT_EQ(ch.back().name, "rotor.speed");
  EXPECT_EQ(ch.back().unit, "rad/s");
  EXPECT_EQ(ch[2].name, "BB1.force");
  EXPECT_EQ(ch[2].unit, "N");
  std::vector<double> v(ch.size());
  // Levitated before the drop at 10 ms: no BB force, the speed of the problem.
  EXPECT_TRUE(run.AdvanceTo(0.005));
  EXPECT_GE(run.time(), 0.005);
  run.ChannelValues(v.data());
  EXPECT_EQ(v[2], 0.0);
  const double y_levitated = v[1];
  EXPECT_EQ(v.back(), 3000 * 2 * M_PI / 60);
  EXPECT_EQ(v.back(), run.state()[2 * model->reduced.n + 1]);  // Omega in the state
  // After the drop the rotor has fallen onto the bearings (gravity -y).
  EXPECT_TRUE(run.AdvanceTo(0.025));
  run.ChannelValues(v.data());
  EXPECT_LT(v[1], y_levitated - 1e-5);  // BB1.y, m: fallen (a free fall of 15 ms is 1.1 mm)
  EXPECT_GE(v[2], 0.0);                 // BB1.force, N
  EXPECT_EQ(v.back(), run.state()[2 * model->reduced.n + 1]);
  EXPECT_FALSE(run.AdvanceTo(1.0));  // past the end: done
  EXPECT_TRUE(run.done());
  EXPECT_EQ(Comparable(run.Finish()), Comparable(ref));
}

TEST(DropRun, FinishedBeforeItsEndSaysSo) {
  const auto model = testing::AssembleFromYaml(testing::ShortRotorDrop(), Cases(0));
  DropRun run(*model);
  EXPECT_EQ(run.Step(50), 50);
  const double t = run.time();
  const SimulationSummary s = run.Finish();
  EXPECT_EQ(s.status, SimulationStatus::kFailed);
  EXPECT_NE(s.message.find("finished by the caller"), std::string::npos) << s.message;
  EXPECT_EQ(s.steps, 50);
  EXPECT_EQ(s.end_time, t);
  EXPECT_TRUE(run.done());
  EXPECT_EQ(run.Finish().message, s.message);  // later calls: the same summary
}

TEST(DropRun, InvalidOptionsGiveAFailedRunNotAnException) {
  const auto model = testing::AssembleFromYaml(testing::ShortRotorDrop(), Cases(0));
  SimulateOptions o;
  o.progress_interval = -1;
  DropRun run(*model, o);
  EXPECT_TRUE(run.done());
  EXPECT_EQ(run.Step(), 0);
  std::vector<double> v(run.channels().size(), 0.0);
  run.ChannelValues(v.data());  // no state: NaN
  for (double c : v) EXPECT_TRUE(std::isnan(c));
  const SimulationSummary s = run.Finish();
  EXPECT_EQ(s.status, SimulationStatus::kFailed);
  EXPECT_NE(s.message.find("invalid SimulateOptions"), std::string::npos) << s.message;
}

// The example of run.h and docs/run-api.md, as written there.
TEST(DropRun, DocumentedExampleRuns) {
  const auto model = testing::AssembleFromYaml(testing::ShortRotorDrop(), Cases(0));
  touchdown::sim::DropRun run(*model);
  run.AdvanceTo(0.05);  // s
  std::vector<double> v(run.channels().size());
  run.ChannelValues(v.data());  // units: run.channels()[i].unit
  while (!run.done()) run.Step(100);
  const touchdown::sim::SimulationSummary s = run.Finish();
  EXPECT_TRUE(s.IsSuccess()) << s.message;
  EXPECT_EQ(Channels(*model).size(), v.size());
}

}  // namespace
}  // namespace touchdown::sim
