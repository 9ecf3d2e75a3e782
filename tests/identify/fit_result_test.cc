// FitResult: result.json against its documented form (docs/identify.md), NaN as null, the reason
// only when not identifiable; BriefReport's lines; Parameter() by path.
#include "touchdown/identify/fit_result.h"

#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace touchdown::identify {
namespace {

FitResult TwoParameterFit() {
  FitResult r;
  r.method = "output_error";
  ParameterEstimate k{"axial_backup_bearings.ABB.stiffness", 2e8, 1.5e6, 1e8, 1e6, 1e10, false};
  ParameterEstimate mu{"axial_backup_bearings.ABB.friction", 0.1, std::nan(""), 0.3, 0, 1, true};
  r.parameters = {k, mu};
  r.correlation = {{1, -0.25}, {-0.25, 1}};
  r.cost = 60.5;
  r.initial_cost = 1.2e6;
  r.residuals = 131;
  r.reduced_chi2 = 0.9453125;
  r.rms = {{"ABB.z", 2.1e-7}, {"ABB.force", 48}};
  r.termination = "CONVERGENCE";
  r.message = "Function tolerance reached.";
  r.identifiable = false;
  r.identifiable_reason = "axial_backup_bearings.ABB.friction is at its lower bound 0.1";
  r.condition_number = 12.5;
  r.iterations = 7;
  r.simulations = 42;
  r.wall_time = 1.2345;
  return r;
}

TEST(FitResult, JsonHasTheDocumentedKeysInOrder) {
  const nlohmann::ordered_json j = nlohmann::ordered_json::parse(TwoParameterFit().ToJson());
  std::vector<std::string> keys;
  for (const auto& [k, v] : j.items()) keys.push_back(k);
  const std::vector<std::string> documented = {
      "method",           "parameters", "correlation",  "cost",
      "initial_cost",     "residuals",  "reduced_chi2", "rms",
      "termination",      "message",    "identifiable", "identifiable_reason",
      "condition_number", "iterations", "simulations",  "wall_time"};
  EXPECT_EQ(keys, documented);
  const auto& k = j["parameters"]["axial_backup_bearings.ABB.stiffness"];
  EXPECT_EQ(k["value"].get<double>(), 2e8);
  EXPECT_EQ(k["std_error"].get<double>(), 1.5e6);
  EXPECT_EQ(k["lower"].get<double>(), 1e6);
  EXPECT_FALSE(k["at_bound"].get<bool>());
  const auto& mu = j["parameters"]["axial_backup_bearings.ABB.friction"];
  EXPECT_TRUE(mu["std_error"].is_null());  // NaN: no standard error at a bound
  EXPECT_TRUE(mu["at_bound"].get<bool>());
  EXPECT_EQ(j["correlation"][0][1].get<double>(), -0.25);
  EXPECT_EQ(j["rms"]["ABB.force"].get<double>(), 48);
  EXPECT_EQ(j["simulations"].get<long>(), 42);
}

TEST(FitResult, ReasonOnlyWhenNotIdentifiable) {
  FitResult r = TwoParameterFit();
  r.identifiable = true;
  r.identifiable_reason.clear();
  r.condition_number = HUGE_VAL;
  const nlohmann::json j = nlohmann::json::parse(r.ToJson());
  EXPECT_FALSE(j.contains("identifiable_reason"));
  EXPECT_TRUE(j["condition_number"].is_null());  // JSON has no infinity
}

TEST(FitResult, BriefReportLines) {
  const std::string s = TwoParameterFit().BriefReport();
  EXPECT_NE(s.find("output_error: CONVERGENCE after 7 iterations, 42 simulations"),
            std::string::npos)
      << s;
  EXPECT_NE(s.find("axial_backup_bearings.ABB.stiffness = 2e+08 +- 1500000  (initial 1e+08)"),
            std::string::npos)
      << s;
  EXPECT_NE(s.find("axial_backup_bearings.ABB.friction = 0.1 (at a bound)"), std::string::npos)
      << s;
  EXPECT_NE(s.find("identifiable: false (axial_backup_bearings.ABB.friction is at its lower"),
            std::string::npos)
      << s;
  EXPECT_EQ(TwoParameterFit().Parameter("axial_backup_bearings.ABB.friction").value, 0.1);
}

}  // namespace
}  // namespace touchdown::identify
