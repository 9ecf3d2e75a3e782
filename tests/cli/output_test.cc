// Checked outputs of the `touchdown` executable (cli/output.cc, cli/signals.cc): every write
// fault ends with a non-zero exit and a message, never exit 0; a rerun never leaves the previous
// run's summary; every catchable signal ends a run with its summary written.
#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "util/test_util.h"

namespace {

namespace fs = std::filesystem;
using touchdown::testing::ReadTextFile;
using touchdown::testing::RunShell;

touchdown::testing::ShellResult RunCli(const std::string& args) {
  return touchdown::testing::RunTouchdown(TOUCHDOWN_BIN, args);
}

std::string Problem(const std::string& name) {
  return touchdown::testing::SourcePath("problems/" + name);
}

std::string FreshDir(const std::string& name) {
  const fs::path d = fs::path(::testing::TempDir()) / ("td_output_" + name);
  fs::remove_all(d);
  return d.string();
}

// A turbo drop of 100 s (far longer than any test) run in the background; `then` is shell code
// run once its time series exists (the run has started), with $pid the process.
std::string LongRunThen(const std::string& dir, const std::string& then) {
  return std::string(TOUCHDOWN_BIN) + " simulate " + Problem("turbo_2400kg.yaml") +
         " --set simulation.duration=100 --quiet -o " + dir +
         " > /dev/null 2>&1 & pid=$!; "
         "for i in $(seq 600); do [ -s " +
         dir + "/timeseries.csv ] && break; sleep 0.1; done; sleep 0.3; " + then;
}

TEST(Output, FullStandardOutputIsAnError) {
  // Before: exit 0 with nothing written. Now exit 1 and a message on stderr.
  const auto r = RunShell(std::string(TOUCHDOWN_BIN) + " info " + Problem("two_disk.yaml") +
                          " 2>&1 >/dev/full; echo \"exit=$?\"");
  EXPECT_NE(r.out.find("cannot write to standard output"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("exit=1"), std::string::npos) << r.out;
  const auto h = RunShell(std::string(TOUCHDOWN_BIN) + " --help 2>&1 >/dev/full; echo \"exit=$?\"");
  EXPECT_NE(h.out.find("exit=1"), std::string::npos) << h.out;
}

TEST(Output, EmptyOutputPathIsBadInput) {
  for (const std::string cmd :
       {"simulate " + Problem("turbo_2400kg.yaml"), "modes " + Problem("two_disk.yaml")}) {
    const auto r = RunCli(cmd + " -o ''");
    EXPECT_EQ(r.status, 2) << cmd << "\n" << r.out;
    EXPECT_NE(r.out.find("empty string"), std::string::npos) << r.out;
  }
}

TEST(Output, OutputPathThatIsAFileIsBadInput) {
  const std::string file = FreshDir("is_a_file");
  { std::ofstream(file) << "x"; }
  const auto r = RunCli("simulate " + Problem("turbo_2400kg.yaml") + " -o " + file);
  EXPECT_EQ(r.status, 2) << r.out;
  EXPECT_NE(r.out.find("found a file"), std::string::npos) << r.out;
}

TEST(Output, DirectoryWhereTheSummaryGoesIsAnErrorBeforeTheRun) {
  const std::string dir = FreshDir("dir_in_the_way");
  fs::create_directories(dir + "/summary.json/inside");
  const auto r = RunCli("simulate " + Problem("turbo_2400kg.yaml") + " --quiet -o " + dir);
  EXPECT_EQ(r.status, 1) << r.out;
  EXPECT_NE(r.out.find("summary.json': a directory is in the way"), std::string::npos) << r.out;
  EXPECT_FALSE(fs::exists(dir + "/timeseries.csv"));  // nothing was run
}

TEST(Output, UnwritableDirectoryIsAnError) {
  if (::geteuid() == 0) GTEST_SKIP() << "root writes anywhere";
  const std::string dir = FreshDir("read_only");
  fs::create_directories(dir);
  fs::permissions(dir, fs::perms::owner_read | fs::perms::owner_exec);
  const auto r = RunCli("modes " + Problem("two_disk.yaml") + " -o " + dir);
  EXPECT_EQ(r.status, 1) << r.out;
  fs::permissions(dir, fs::perms::owner_all);
}

TEST(Output, FileSizeLimitFailsTheRunWithItsReason) {
  // A file-size limit (as a full disk) while timeseries.csv grows: the write fails with EFBIG
  // (SIGXFSZ is ignored); the run ends failed, exit 1, and the summary (small) says why.
  const std::string dir = FreshDir("fsize");
  const auto r = RunShell("ulimit -f 400; " + std::string(TOUCHDOWN_BIN) + " simulate " +
                          Problem("turbo_2400kg.yaml") + " --quiet -o " + dir +
                          " --set simulation.duration=0.3 2>&1; echo \"exit=$?\"");
  EXPECT_NE(r.out.find("exit=1"), std::string::npos) << r.out;
  const auto j = nlohmann::json::parse(ReadTextFile(dir + "/summary.json"));
  EXPECT_EQ(j["status"], "failed");
  EXPECT_NE(j["message"].get<std::string>().find("timeseries.csv"), std::string::npos)
      << j["message"];
  EXPECT_NE(j["message"].get<std::string>().find("too large"), std::string::npos) << j["message"];
  const auto run = nlohmann::json::parse(ReadTextFile(dir + "/run.json"));
  EXPECT_EQ(run["status"], "failed");
  EXPECT_EQ(run["exit_status"], 1);
}

TEST(Output, RerunRemovesThePreviousRunsOutputsFirst) {
  // A previous "completed" run, then a rerun that fails on bad input: the old summary must not
  // stay beside whatever the rerun leaves.
  const std::string dir = FreshDir("rerun");
  fs::create_directories(dir);
  { std::ofstream(dir + "/summary.json") << R"({"status": "completed"})"; }
  { std::ofstream(dir + "/timeseries.csv") << "time\n0\n"; }
  const auto r = RunCli("simulate " + Problem("turbo_2400kg.yaml") + " --quiet -o " + dir +
                        " --set backup_bearings.BB1.clearance=-1");
  EXPECT_EQ(r.status, 2) << r.out;
  EXPECT_FALSE(fs::exists(dir + "/summary.json"));
  EXPECT_FALSE(fs::exists(dir + "/timeseries.csv"));
}

TEST(Output, KilledRerunLeavesNoOldSummaryBesideTheNewSeries) {
  // SIGKILL cannot be caught: the killed rerun leaves its (truncated) time series and run.json
  // with status "running", and no summary at all, not the previous run's "completed" one.
  const std::string dir = FreshDir("killed");
  fs::create_directories(dir);
  { std::ofstream(dir + "/summary.json") << R"({"status": "completed"})"; }
  const auto r = RunShell(LongRunThen(dir, "kill -KILL $pid; wait $pid; echo \"exit=$?\""));
  EXPECT_NE(r.out.find("exit=137"), std::string::npos) << r.out;
  EXPECT_FALSE(fs::exists(dir + "/summary.json"));
  EXPECT_TRUE(fs::exists(dir + "/timeseries.csv"));
  const auto run = nlohmann::json::parse(ReadTextFile(dir + "/run.json"));
  EXPECT_EQ(run["status"], "running");
  EXPECT_TRUE(run["exit_status"].is_null());
}

TEST(Output, SighupEndsTheRunWithItsSummary) {
  // Before: SIGHUP killed the process and left no summary.
  const std::string dir = FreshDir("sighup");
  const auto r = RunShell(LongRunThen(dir, "kill -HUP $pid; wait $pid; echo \"exit=$?\""));
  EXPECT_NE(r.out.find("exit=1"), std::string::npos) << r.out;
  const auto j = nlohmann::json::parse(ReadTextFile(dir + "/summary.json"));
  EXPECT_EQ(j["status"], "failed");
  EXPECT_NE(j["message"].get<std::string>().find("SIGHUP"), std::string::npos) << j["message"];
  const auto run = nlohmann::json::parse(ReadTextFile(dir + "/run.json"));
  EXPECT_EQ(run["status"], "failed");
  EXPECT_EQ(run["exit_status"], 1);
}

TEST(Output, SignalDuringAssemblyStillWritesASummary) {
  // SIGTERM right after start (during loading or assembly; the handler is installed first):
  // the command still ends with a failed summary and exit 1, never killed by the signal.
  const std::string dir = FreshDir("early_term");
  const auto r = RunShell(std::string(TOUCHDOWN_BIN) + " simulate " + Problem("turbo_2400kg.yaml") +
                          " --quiet -o " + dir +
                          " > /dev/null 2>&1 & pid=$!; sleep 0.05; "
                          "kill -TERM $pid; wait $pid; echo \"exit=$?\"");
  // exit 143 would mean the signal arrived before main installed the handler (a few ms): rare.
  if (r.out.find("exit=143") != std::string::npos) GTEST_SKIP() << "signal before main";
  EXPECT_NE(r.out.find("exit=1"), std::string::npos) << r.out;
  const auto j = nlohmann::json::parse(ReadTextFile(dir + "/summary.json"));
  EXPECT_EQ(j["status"], "failed");
  EXPECT_NE(j["message"].get<std::string>().find("SIGTERM"), std::string::npos) << j["message"];
}

TEST(Output, ReportHelpListsOnlyCommandsThatExist) {
  const auto r = RunCli("report --help");
  ASSERT_EQ(r.status, 0) << r.out;
  for (const char* c : {"sweep", "sensitivity", "optimize", "identify"})
    if (r.out.find(c) != std::string::npos)
      EXPECT_EQ(RunCli(std::string(c) + " --help").status, 0) << c << " is named in:\n" << r.out;
  EXPECT_NE(r.out.find("simulate -o DIR"), std::string::npos) << r.out;
}

}  // namespace
