// `touchdown simulate` end to end: an interrupted run (SIGTERM, or SIGINT as from Ctrl-C) keeps
// its output.
#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

#include "util/test_util.h"

namespace {

TEST(SimulateCommand, SigtermEndsTheRunAndKeepsSummaryAndSamples) {
  // A 100 s drop takes far longer than the test; once the run has started (its time series
  // exists, so the handler is installed: before that the signal would kill the process, or be
  // ignored as SIGINT is in a background job of a script), SIGTERM must stop it within a few
  // seconds with exit 1 (failed run) and leave a summary with status failed, "interrupted", and
  // the samples up to the end time. Ctrl-C (SIGINT) takes the same path.
  const std::string dir = ::testing::TempDir() + "td_sigint";
  std::filesystem::remove_all(dir);
  const std::string cmd = std::string(TOUCHDOWN_BIN) + " simulate " +
                          touchdown::testing::SourcePath("problems/turbo_2400kg.yaml") +
                          " --set simulation.duration=100 --quiet -o " + dir +
                          " > /dev/null 2>&1 & pid=$!; "
                          "for i in $(seq 600); do [ -s " +
                          dir +
                          "/timeseries.csv ] && break; sleep 0.1; done; sleep 0.3; "
                          "kill -TERM $pid; "
                          "s=0; for i in $(seq 100); do kill -0 $pid 2>/dev/null || break; "
                          "sleep 0.1; s=$i; done; wait $pid; echo \"exit=$? waited=$s\"";
  const auto r = touchdown::testing::RunShell(cmd);
  EXPECT_NE(r.out.find("exit=1 "), std::string::npos) << r.out;
  const auto j = nlohmann::json::parse(touchdown::testing::ReadTextFile(dir + "/summary.json"));
  EXPECT_EQ(j["status"], "failed");
  EXPECT_NE(j["message"].get<std::string>().find("interrupted"), std::string::npos);
  const double end = j["end_time"].get<double>();
  EXPECT_GT(end, 0.0);
  EXPECT_LT(end, 100.0);
  EXPECT_GT(j["samples"].get<int>(), 0);
  EXPECT_TRUE(std::filesystem::exists(dir + "/timeseries.csv"));
}

}  // namespace
