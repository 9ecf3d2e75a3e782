// Sensitivity studies: Morris on an analytic function with known effects (a variable without
// effect gets mu* = 0 exactly), Morris trajectory structure, OAT derivatives against closed
// forms (analytic and the spin-down on the ABB).
#include "touchdown/optimize/sensitivity.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "optimize/fixtures.h"
#include "util/test_util.h"

namespace touchdown::optimize {
namespace {

// f = 8 a + 2 b^2 + 0 c on [0, 1]^3 (c has no effect), g = a b.
std::shared_ptr<const Evaluator> Known() {
  return MakeFunctionEvaluator({{"a", 0}, {"b", 0}, {"c", 0}}, {"f", "g"}, [](const auto& v) {
    return std::map<std::string, double>{{"f", 8 * v.at("a") + 2 * v.at("b") * v.at("b")},
                                         {"g", v.at("a") * v.at("b")}};
  });
}

StudySpec Cube() {
  StudySpec s;
  s.scenarios = {{"default", {}, {}}};
  for (const char* p : {"a", "b", "c"}) s.variables.push_back({p, 0, 1, 0.5, false, {}});
  s.sensitivity = SensitivitySpec{};
  s.sensitivity->metrics = {"f", "g"};
  return s;
}

TEST(SensitivityTest, MorrisTrajectoriesMoveOneVariableByTheJump) {
  const auto t = MorrisTrajectories(3, 5, 4, 7);
  ASSERT_EQ(t.size(), 20u);
  for (int r = 0; r < 5; ++r) {
    std::vector<int> moved(3, 0);
    for (int i = 0; i < 3; ++i) {
      const auto& a = t[r * 4 + i];
      const auto& b = t[r * 4 + i + 1];
      int changes = 0;
      for (int j = 0; j < 3; ++j) {
        EXPECT_GE(b[j], 0);
        EXPECT_LE(b[j], 1);
        if (a[j] != b[j]) {
          ++changes;
          ++moved[j];
          EXPECT_NEAR(std::abs(b[j] - a[j]), 4.0 / 6.0, 1e-15);  // p / (2 (p - 1))
        }
      }
      EXPECT_EQ(changes, 1);
    }
    EXPECT_EQ(moved, (std::vector<int>{1, 1, 1}));  // each variable once per trajectory
  }
}

TEST(SensitivityTest, MorrisRanksKnownEffectsAndZeroForNoEffect) {
  StudySpec s = Cube();
  s.sensitivity->method = SensitivitySpec::Method::kMorris;
  s.sensitivity->trajectories = 20;
  s.sensitivity->levels = 4;
  const std::string dir = testing::FreshTempDir("morris");
  EngineOptions o;
  o.output_dir = dir;
  const SensitivitySummary r = RunSensitivity(s, Known(), o);
  const auto& f = r.metrics.at("f");
  EXPECT_EQ(f.at("c").mu_star, 0.0);  // exactly
  EXPECT_EQ(f.at("c").sigma, 0.0);
  EXPECT_DOUBLE_EQ(f.at("a").mu_star, 8);  // linear: every effect is 8
  EXPECT_NEAR(f.at("a").sigma, 0, 1e-12);
  // b: effect of b^2 over a jump of 2/3 from b0 in {0, 1/3}: 2 (2 b0 + 2/3): 4/3 or 8/3.
  EXPECT_GT(f.at("b").mu_star, 4.0 / 3.0 - 1e-12);
  EXPECT_LT(f.at("b").mu_star, 8.0 / 3.0 + 1e-12);
  EXPECT_GT(f.at("b").sigma, 0);
  EXPECT_GT(f.at("a").mu_star, f.at("b").mu_star);
  EXPECT_EQ(r.points, 20 * 4);
  const std::string json = testing::ReadTextFile(dir + "/sensitivity.json");
  EXPECT_NE(json.find("\"mu_star\""), std::string::npos);
  EXPECT_NE(json.find("\"method\": \"morris\""), std::string::npos);
}

TEST(SensitivityTest, OatDerivativeAndElasticityMatchClosedForms) {
  StudySpec s = Cube();
  s.variables[0].initial = 0.4;
  s.variables[1].initial = 0.6;
  s.sensitivity->step = 0.01;
  const SensitivitySummary r = RunSensitivity(s, Known(), {});
  const auto& f = r.metrics.at("f");
  EXPECT_NEAR(f.at("a").derivative, 8, 1e-12);
  EXPECT_NEAR(f.at("b").derivative, 4 * 0.6, 1e-12);  // central difference of b^2 is exact
  EXPECT_EQ(f.at("c").derivative, 0);
  const double f0 = 8 * 0.4 + 2 * 0.36;
  EXPECT_NEAR(f.at("b").elasticity, 0.6 / f0 * 2.4, 1e-12);
  EXPECT_NEAR(r.metrics.at("g").at("a").derivative, 0.6, 1e-12);
  EXPECT_EQ(r.points, 1 + 2 * 3);
}

TEST(SensitivityTest, OatAutoStepGrowsAboveTheNoise) {
  // f = 0.1 x + noise(member) on [0, 1]: with CRN the noise cancels in f(x+h) - f(x-h) only if
  // it does not depend on x. Here it does (a rough term), so the step must grow.
  const auto ev = MakeFunctionEvaluator({{"x", 0}, {"n", 0}}, {"f"}, [](const auto& v) {
    const double rough = 0.02 * std::sin(1e3 * v.at("x") + v.at("n"));
    return std::map<std::string, double>{{"f", 0.1 * v.at("x") + rough}};
  });
  StudySpec s;
  s.scenarios = {{"default", {}, {}}};
  s.ensemble.members = 8;
  s.ensemble.vary.push_back({"n", Distribution::Uniform(0, 6.283), {}});
  s.variables.push_back({"x", 0, 1, 0.5, false, {}});
  s.sensitivity = SensitivitySpec{};
  s.sensitivity->metrics = {"f"};
  s.sensitivity->auto_step = true;
  const SensitivitySummary r = RunSensitivity(s, ev, {});
  const SensitivityEntry& e = r.metrics.at("f").at("x");
  EXPECT_GT(e.step, 0.01);
  EXPECT_LE(e.step, 0.25);
  EXPECT_GT(std::abs(e.derivative * 2 * e.step), 2 * e.derivative_std_error * 2 * e.step);
  EXPECT_NEAR(e.derivative, 0.1, 4 * e.derivative_std_error);
}

TEST(SensitivityTest, SpinDownDerivativeMatchesTheClosedForm) {
  // d t_stop / d mu = -Ip Omega0 / (mu^2 m g R). Step 0.05 of the range (mu 0.28 and 0.32): the
  // difference spans about 160 samples of 0.2 ms (stop_time is sampled), and the central
  // difference of 1/mu is off by (0.02/0.3)^2 = 0.4 %.
  const std::string dir = testing::FreshTempDir("oat_spin");
  testing::WriteTextFile(dir, "rotor.yaml", testing::SpinDownProblemYaml());
  const StudySpec s = LoadStudyFromString(
      "problem: rotor.yaml\n"
      "variables: {axial_backup_bearings.ABB.friction: {lower: 0.1, upper: 0.5, initial: 0.3}}\n"
      "sensitivity: {method: oat, step: 0.05, metrics: [stop_time]}\n",
      "study.yaml", StudyKind::kSensitivity, dir);
  const SensitivitySummary r = RunSensitivity(s, MakeSimulatorEvaluator(s.problem), {});
  const double omega0 = 150 * 2 * M_PI / 60;
  const double expected =
      -testing::SpinDownIp() * omega0 / (0.09 * testing::SpinDownMass() * 9.81 * 0.03);
  const SensitivityEntry& e = r.metrics.at("stop_time").at("axial_backup_bearings.ABB.friction");
  EXPECT_NEAR(e.derivative, expected, 0.03 * std::abs(expected));
  // t = t_d + k / mu: elasticity -(k / mu) / t = -0.995 at mu = 0.3.
  const double k = -expected * 0.09;
  EXPECT_NEAR(e.elasticity, -(k / 0.3) / (0.001 + k / 0.3), 0.01);
}

}  // namespace
}  // namespace touchdown::optimize

namespace touchdown::optimize {
namespace {

// Computing and writing apart: Sensitivity keeps the running records but writes no
// sensitivity.json; WriteSensitivityResult writes SensitivityResultJson, as RunSensitivity does.
TEST(SensitivityTest, ComputeAndWriteAreSeparate) {
  const StudySpec s = Cube();
  EngineOptions o;
  o.output_dir = testing::FreshTempDir("sensitivity_split");
  const SensitivitySummary r = Sensitivity(s, Known(), o);
  EXPECT_TRUE(std::filesystem::exists(o.output_dir + "/history.csv"));
  EXPECT_FALSE(std::filesystem::exists(o.output_dir + "/sensitivity.json"));
  WriteSensitivityResult(s, r, o.output_dir);
  const std::string json = testing::ReadTextFile(o.output_dir + "/sensitivity.json");
  EXPECT_EQ(json, SensitivityResultJson(s, r));
  EngineOptions o2;
  o2.output_dir = testing::FreshTempDir("sensitivity_split_run");
  RunSensitivity(s, Known(), o2);
  EXPECT_EQ(testing::ReadTextFile(o2.output_dir + "/sensitivity.json"), json);
}

}  // namespace
}  // namespace touchdown::optimize
