// SimulationSummary: Metric(dotted name) against summary.json, MetricNames, JSON of the new keys.
#include <cmath>
#include <nlohmann/json.hpp>
#include <string>

#include "touchdown/sim/simulator.h"
#include "util/spec_builders.h"
#include "util/test_util.h"

namespace touchdown::sim {
namespace {

// The value at a dotted path of the JSON (the reference: what a study reads from the file).
double JsonAt(const nlohmann::json& j, const std::string& name) {
  const nlohmann::json* node = &j;
  size_t start = 0;
  while (true) {
    const size_t dot = name.find('.', start);
    const std::string part = name.substr(start, dot - start);
    EXPECT_TRUE(node->contains(part)) << name;
    node = &(*node)[part];
    if (dot == std::string::npos) break;
    start = dot + 1;
  }
  return node->is_null() ? std::nan("") : node->get<double>();
}

TEST(SimulationSummary, EveryMetricNameMatchesSummaryJson) {
  // Radial BBs and an ABB, spinning: every kind of metric is present.
  const SimulationSummary s =
      testing::RunDrop(testing::ShortRotorDrop() +
                           "axial_backup_bearings:\n"
                           "  ABB: {at: 0.05, side: +z, radius: 0.08, airgap: 0.2e-3, "
                           "stiffness: 1e8, damping: 2e4, friction: 0.2, pads: 0}\n",
                       {"speed_rpm=3000", "simulation.duration=0.02", "loads.axial_force=2000"});
  ASSERT_TRUE(s.IsSuccess()) << s.message;
  const nlohmann::json j = nlohmann::json::parse(s.ToJson());
  const std::vector<std::string> names = s.MetricNames();
  // drop_time, 2 vval, vval_max, 3 x (first contact, peak, peak time), 2 penetrations,
  // 3 friction energies, 2 x 2 whirl, 4 ABB, 9 run counters and times, 6 energies.
  EXPECT_EQ(names.size(), 41u);
  for (const std::string& name : names) {
    const double ref = JsonAt(j, name), v = s.Metric(name);
    if (std::isnan(ref))
      EXPECT_TRUE(std::isnan(v)) << name;
    else
      EXPECT_EQ(v, ref) << name;
  }
  EXPECT_EQ(s.Metric("abb.ABB.peak_force"), s.peak_force.at("ABB"));
  EXPECT_EQ(j["whirl"]["BB1"]["direction"].get<std::string>(),
            ToString(s.whirl.at("BB1").direction));
  TD_EXPECT_THROW_WITH(s.Metric("vval.BB9"), InputError, "vval.BB9");
  TD_EXPECT_THROW_WITH(s.Metric("whirl.BB1.direction"), InputError, "MetricNames");
  TD_EXPECT_THROW_WITH(s.Metric("vval"), InputError, "vval");
  TD_EXPECT_THROW_WITH(s.Metric("energy.nothing"), InputError, "energy.nothing");
}

// The integrator counters: rejected_steps always, contact_starts only where counted (null, NaN
// as a metric, otherwise; 0 would claim that no contact started).
TEST(SimulationSummary, IntegrationCountersInJson) {
  const std::string drop = testing::ShortRotorDrop();
  const std::vector<std::string> sets = {"simulation.duration=0.03"};
  const SimulationSummary off = testing::RunDrop(drop, sets);
  std::vector<std::string> with_events = sets;
  with_events.push_back("simulation.contact_events=true");
  const SimulationSummary on = testing::RunDrop(drop, with_events);
  ASSERT_TRUE(off.IsSuccess()) << off.message;
  ASSERT_TRUE(on.IsSuccess()) << on.message;
  const nlohmann::json jo = nlohmann::json::parse(off.ToJson());
  const nlohmann::json jn = nlohmann::json::parse(on.ToJson());
  EXPECT_EQ(jo["rejected_steps"].get<long>(), off.integration.rejected_steps);
  EXPECT_GT(off.integration.rejected_steps, 0);  // the contacts reject trials
  EXPECT_TRUE(jo["contact_starts"].is_null());
  EXPECT_TRUE(std::isnan(off.Metric("contact_starts")));
  EXPECT_GT(on.integration.contact_starts, 0);
  EXPECT_EQ(jn["contact_starts"].get<long>(), on.integration.contact_starts);
  EXPECT_EQ(on.Metric("contact_starts"), static_cast<double>(on.integration.contact_starts));
  EXPECT_EQ(on.Metric("rejected_steps"), static_cast<double>(on.integration.rejected_steps));
}

TEST(SimulationSummary, NonFiniteNumbersAreNullInJson) {
  SimulationSummary s;
  s.energy_friction = std::nan("");
  s.energy_change = HUGE_VAL;
  const nlohmann::json j = nlohmann::json::parse(s.ToJson());
  EXPECT_TRUE(j["energy"]["friction"].is_null());
  EXPECT_TRUE(j["energy"]["mechanical_change"].is_null());
  EXPECT_EQ(j["energy"]["input_work"].get<double>(), 0.0);
}

}  // namespace
}  // namespace touchdown::sim
