// The simulator evaluator (optimize/src/evaluator.cc): values varied by the typed schema give the
// same problem as reloading the text with overrides, for every numeric key of the turbo problem;
// cache keys follow the effective problem, not the settings' spelling; best.yaml (ProblemYaml)
// reloads to the spec that was simulated.
#include "touchdown/optimize/evaluator.h"

#include <gtest/gtest.h>

#include <cmath>

#include "touchdown/core/yaml_reader.h"
#include "touchdown/sim/problem_loader.h"
#include "touchdown/sim/problem_schema.h"
#include "util/test_util.h"

namespace touchdown::optimize {
namespace {

std::string Turbo() { return testing::SourcePath("problems/turbo_2400kg.yaml"); }

// For each numeric key: a new value (x 1.03, integers + 1) through the evaluator's typed path,
// written out by ProblemYaml and reloaded, equals the file reloaded with that value as
// `--set`. Values the loader rejects (out of range, crossing another key) are skipped: both
// paths must then fail, which Run reports as a failed simulation.
TEST(SimulatorEvaluator, TypedSettingsEqualTheReloadedTextForEveryNumericKey) {
  const auto ev = MakeSimulatorEvaluator(Turbo(), {{"simulation.duration", "0.2"}});
  const sim::ProblemSpec base = sim::LoadProblem(Turbo(), {{"simulation.duration", "0.2"}});
  int compared = 0;
  for (const std::string& path : sim::NumericPaths(base)) {
    SCOPED_TRACE(path);
    const bool integer = sim::DescribeField(base, path).type == sim::FieldType::kInteger;
    const double v = sim::GetNumber(base, path);
    const std::string text = touchdown::FormatNumber(integer ? v + 1 : (v == 0 ? 0.5 : v * 1.03));
    sim::ProblemSpec expected;
    try {
      expected = sim::LoadProblem(Turbo(), {{"simulation.duration", "0.2"}, {path, text}});
    } catch (const touchdown::InputError&) {
      continue;
    }
    const std::string yaml = ev->ProblemYaml({{path, text}});
    EXPECT_TRUE(sim::LoadProblemFromString(yaml, "best.yaml") == expected);
    ++compared;
  }
  EXPECT_GT(compared, 60);
}

TEST(SimulatorEvaluator, KeysFollowTheEffectiveProblem) {
  const auto ev = MakeSimulatorEvaluator(Turbo());
  const std::string k = ev->Key({{"backup_bearings.BB1.friction", "0.2"}});
  EXPECT_EQ(k.size(), 40u);
  EXPECT_EQ(k, ev->Key({{"backup_bearings.BB1.friction", "2e-1"}}));  // same value, other text
  EXPECT_NE(k, ev->Key({{"backup_bearings.BB1.friction", "0.2000000001"}}));
  // Setting a key to the value it has is the base problem.
  EXPECT_EQ(ev->Key({}), ev->Key({{"backup_bearings.BB1.friction", "0.15"}}));
  // A --set base and a study setting that reach the same problem share the key.
  const auto based = MakeSimulatorEvaluator(Turbo(), {{"backup_bearings.BB1.friction", "0.2"}});
  EXPECT_EQ(based->Key({}), k);
  // A value the problem rejects still has a key (its failure is cached) and fails in Run.
  const std::vector<Setting> bad = {{"backup_bearings.BB1.friction", "-1"}};
  EXPECT_EQ(ev->Key(bad).size(), 40u);
  EXPECT_NE(ev->Key(bad), ev->Key({}));
  const SimulationResult r = ev->Run(bad, nullptr);
  EXPECT_EQ(r.status, "failed");
  EXPECT_NE(r.reason.find("friction"), std::string::npos) << r.reason;
}

}  // namespace
}  // namespace touchdown::optimize
