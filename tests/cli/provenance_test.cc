// Provenance of output directories (cli/provenance.cc): the resolved problem and the run record,
// the same problem hash in every file of a run, and `report` refusing a directory whose files
// come from different problems.
#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

#include "touchdown/sim/problem_loader.h"
#include "touchdown/sim/problem_spec.h"
#include "util/test_util.h"

namespace {

namespace fs = std::filesystem;
using touchdown::testing::ReadTextFile;

touchdown::testing::ShellResult RunCli(const std::string& args) {
  return touchdown::testing::RunTouchdown(TOUCHDOWN_BIN, args);
}

std::string Problem(const std::string& name) {
  return touchdown::testing::SourcePath("problems/" + name);
}

std::string FreshDir(const std::string& name) {
  const fs::path d = fs::path(::testing::TempDir()) / ("td_provenance_" + name);
  fs::remove_all(d);
  return d.string();
}

nlohmann::json Json(const std::string& path) { return nlohmann::json::parse(ReadTextFile(path)); }

TEST(Provenance, SimulateWritesTheRunRecordAndTheResolvedProblem) {
  const std::string dir = FreshDir("simulate");
  const auto r =
      RunCli("simulate " + Problem("turbo_2400kg.yaml") + " --quiet -o " + dir +
             " --set simulation.duration=0.06 --set backup_bearings.BB1.contact.stiffness=2e8");
  ASSERT_EQ(r.status, 0) << r.out;
  const auto run = Json(dir + "/run.json");
  EXPECT_EQ(run["command"], "simulate");
  EXPECT_EQ(run["status"], "completed");
  EXPECT_EQ(run["exit_status"], 0);
  EXPECT_EQ(run["overrides"].size(), 2u);
  EXPECT_EQ(run["overrides"][1], "backup_bearings.BB1.contact.stiffness=2e8");
  EXPECT_FALSE(run["version"].get<std::string>().empty());
  EXPECT_FALSE(run["commit"].get<std::string>().empty());
  EXPECT_GT(run["wall_time"].get<double>(), 0.0);
  EXPECT_EQ(run["start_time"].get<std::string>().size(), 20u);  // 2026-01-01T00:00:00Z
  EXPECT_GE(run["command_line"].size(), 6u);
  const std::string hash = run["problem_hash"];
  EXPECT_EQ(hash.rfind("fnv1a64:", 0), 0u);
  for (const char* f : {"summary.json", "model.json", "timeseries.units.json"}) {
    const auto j = Json(dir + "/" + f);
    EXPECT_EQ(j["provenance"]["problem_hash"], hash) << f;
    EXPECT_EQ(j["provenance"]["run_id"], run["run_id"]) << f;
  }
  const std::string yaml = ReadTextFile(dir + "/problem.yaml");
  EXPECT_NE(yaml.find("backup_bearings.BB1.contact.stiffness=2e8"), std::string::npos);
  // The resolved problem is a loadable problem.
  EXPECT_EQ(RunCli("info " + dir + "/problem.yaml").status, 0);
  // A changed override is a different problem.
  const std::string dir2 = FreshDir("simulate2");
  ASSERT_EQ(
      RunCli("simulate " + Problem("turbo_2400kg.yaml") + " --quiet -o " + dir2 +
             " --set simulation.duration=0.06 --set backup_bearings.BB1.contact.stiffness=3e8")
          .status,
      0);
  EXPECT_NE(Json(dir2 + "/run.json")["problem_hash"], hash);
}

// problem.yaml is the resolved spec written out (sim::WriteProblemYaml): it reloads to a spec
// equal to the problem file with the overrides, and a rerun from it gives the same summary.
TEST(Provenance, ResolvedProblemReloadsToAnEqualSpecAndRerunsIdentically) {
  const std::string dir = FreshDir("resolved");
  const std::string sets =
      " --set simulation.duration=0.06 --set loads.unbalance.U1.phase_deg=0.30000000000000004"
      " --set backup_bearings.BB2.friction=1e-1";
  ASSERT_EQ(RunCli("simulate " + Problem("turbo_2400kg.yaml") + " --quiet -o " + dir + sets).status,
            0);
  const touchdown::sim::ProblemSpec expected = touchdown::sim::LoadProblem(
      Problem("turbo_2400kg.yaml"), {{"simulation.duration", "0.06"},
                                     {"loads.unbalance.U1.phase_deg", "0.30000000000000004"},
                                     {"backup_bearings.BB2.friction", "1e-1"}});
  const touchdown::sim::ProblemSpec reloaded = touchdown::sim::LoadProblem(dir + "/problem.yaml");
  EXPECT_TRUE(reloaded == expected);
  const std::string yaml = ReadTextFile(dir + "/problem.yaml");
  EXPECT_NE(yaml.find("friction: 0.1"), std::string::npos);  // numbers in shortest form

  const std::string dir2 = FreshDir("resolved_rerun");
  ASSERT_EQ(RunCli("simulate " + dir + "/problem.yaml --quiet -o " + dir2).status, 0);
  auto a = Json(dir + "/summary.json"), b = Json(dir2 + "/summary.json");
  EXPECT_EQ(a["provenance"]["problem_hash"], b["provenance"]["problem_hash"]);
  for (auto* j : {&a, &b}) {
    j->erase("provenance");
    j->erase("wall_time");
  }
  EXPECT_EQ(a, b);
  EXPECT_EQ(ReadTextFile(dir + "/timeseries.csv"), ReadTextFile(dir2 + "/timeseries.csv"));
}

TEST(Provenance, TimeseriesUnitsSidecarNamesEveryColumn) {
  const std::string dir = FreshDir("units");
  ASSERT_EQ(RunCli("simulate " + Problem("turbo_2400kg.yaml") + " --quiet -o " + dir +
                   " --set simulation.duration=0.06")
                .status,
            0);
  const auto units = Json(dir + "/timeseries.units.json");
  const std::string header = ReadTextFile(dir + "/timeseries.csv").substr(0, 400);
  size_t n = 0;
  for (const auto& c : units["columns"]) {
    EXPECT_FALSE(c["unit"].get<std::string>().empty()) << c["name"];
    EXPECT_NE(header.find(c["name"].get<std::string>()), std::string::npos);
    ++n;
  }
  EXPECT_GT(n, 10u);
  EXPECT_EQ(units["columns"][0]["name"], "time");
  EXPECT_EQ(units["columns"][0]["unit"], "s");
}

TEST(Provenance, ReportRefusesADirectoryMixingProblems) {
  // A turbo modes.json beside a two_disk simulation (issue: it was silently combined).
  const std::string dir = FreshDir("mixed");
  ASSERT_EQ(RunCli("simulate " + Problem("two_disk.yaml") + " --quiet -o " + dir).status, 0);
  ASSERT_EQ(RunCli("modes " + Problem("turbo_2400kg.yaml") + " --quiet -o " + dir).status, 0);
  const auto r = RunCli("report " + dir);
  EXPECT_EQ(r.status, 2) << r.out;
  EXPECT_NE(r.out.find("different problems"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("modes.json"), std::string::npos) << r.out;
  const auto a = RunCli("report " + dir + " --allow-mixed");
  EXPECT_EQ(a.status, 0) << a.out;
  EXPECT_NE(a.out.find("warning:"), std::string::npos) << a.out;
  // The same problem's modes beside its simulation is fine.
  ASSERT_EQ(RunCli("modes " + Problem("two_disk.yaml") + " --quiet -o " + dir).status, 0);
  EXPECT_EQ(RunCli("report " + dir).status, 0);
}

}  // namespace
