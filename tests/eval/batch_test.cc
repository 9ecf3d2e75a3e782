// Keyed batches and executors (eval/batch.h, eval/executor.h): every task once, results in input
// order whatever the scheduling, each key run once, thrown errors and interruptions as results.
#include "touchdown/eval/batch.h"

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

namespace touchdown::eval {
namespace {

Result Completed(double value) {
  Result r;
  r.status = "completed";
  r.metrics["value"] = value;
  return r;
}

TEST(Executor, RunsEveryTaskOnce) {
  for (int threads : {1, 2, 4}) {
    const auto executor = MakeThreadExecutor(threads);
    EXPECT_EQ(executor->concurrency(), threads);
    std::vector<std::atomic<int>> count(100), delivered(100);
    executor->Run(
        count.size(),
        [&](std::size_t i) {
          ++count[i];
          return Completed(static_cast<double>(i));
        },
        [&](std::size_t i, Result r) {
          EXPECT_EQ(r.metrics.at("value"), i);
          ++delivered[i];
        });
    for (std::size_t i = 0; i < count.size(); ++i) {
      EXPECT_EQ(count[i].load(), 1);
      EXPECT_EQ(delivered[i].load(), 1);
    }
  }
  EXPECT_GE(MakeThreadExecutor(0)->concurrency(), 1);  // all hardware threads
  std::vector<std::size_t> order;
  MakeSerialExecutor()->Run(
      3, [&](std::size_t i) { return Completed(static_cast<double>(i)); },
      [&](std::size_t i, Result) { order.push_back(i); });
  EXPECT_EQ(order, (std::vector<std::size_t>{0, 1, 2}));
}

TEST(RunKeyed, ResultsInInputOrderWhateverFinishesFirst) {
  const std::vector<std::string> keys = {"a", "b", "c", "d"};
  const auto executor = MakeThreadExecutor(4);
  std::vector<std::size_t> ready;
  BatchOptions o;
  o.on_ready = [&](std::size_t i, const Result&, Origin) { ready.push_back(i); };
  // The first item is the slowest: the others finish first, the results keep the input order.
  const std::vector<Result> r = RunKeyed(
      *executor, keys,
      [&](std::size_t i) {
        if (i == 0) std::this_thread::sleep_for(std::chrono::milliseconds(50));
        return Completed(static_cast<double>(i));
      },
      nullptr, o);
  ASSERT_EQ(r.size(), keys.size());
  for (std::size_t i = 0; i < r.size(); ++i) EXPECT_EQ(r[i].metrics.at("value"), i);
  EXPECT_EQ(ready, (std::vector<std::size_t>{0, 1, 2, 3}));
}

TEST(RunKeyed, EachKeyRunsOnceAndTheCacheAnswersRepeats) {
  const auto executor = MakeThreadExecutor(2);
  ResultCache cache;
  std::atomic<int> runs{0};
  const auto run = [&](std::size_t i) {
    ++runs;
    return Completed(static_cast<double>(i));
  };
  std::vector<Origin> origin;
  BatchOptions o;
  o.on_ready = [&](std::size_t, const Result&, Origin g) { origin.push_back(g); };
  const std::vector<Result> r = RunKeyed(*executor, {"x", "y", "x"}, run, &cache, o);
  EXPECT_EQ(runs.load(), 2);
  EXPECT_EQ(r[2].metrics, r[0].metrics);  // the copy of item 0
  EXPECT_EQ(origin, (std::vector<Origin>{Origin::kRun, Origin::kRun, Origin::kCopy}));
  origin.clear();
  RunKeyed(*executor, {"y", "z"}, run, &cache, o);
  EXPECT_EQ(runs.load(), 3);
  EXPECT_EQ(origin, (std::vector<Origin>{Origin::kCache, Origin::kRun}));
}

TEST(RunKeyed, WhatARunThrowsIsAFailedResult) {
  const auto executor = MakeThreadExecutor(2);
  const std::vector<Result> r = RunKeyed(
      *executor, {"ok", "bad"},
      [](std::size_t i) -> Result {
        if (i == 1) throw std::runtime_error("no convergence");
        return Completed(1);
      },
      nullptr);
  EXPECT_TRUE(r[0].IsSuccess());
  EXPECT_EQ(r[1].status, "failed");
  EXPECT_EQ(r[1].reason, "no convergence");
}

TEST(RunKeyed, InterruptedItemsAreReportedAndNeverCached) {
  const auto executor = MakeSerialExecutor();
  ResultCache cache;
  std::atomic<bool> interrupt{false};
  BatchOptions o;
  o.interrupt = &interrupt;
  // Item 0 fails while the flag is raised (interrupted), item 1 does not start.
  const std::vector<Result> r = RunKeyed(
      *executor, {"a", "b"},
      [&](std::size_t) {
        interrupt = true;
        return Result();  // failed
      },
      &cache, o);
  EXPECT_EQ(r[0].status, "interrupted");
  EXPECT_EQ(r[1].status, "interrupted");
  EXPECT_EQ(cache.size(), 0u);
}

TEST(ResultCache, ABoundedCacheStartsOverWhenFull) {
  ResultCache cache(2);
  cache.Store("a", Completed(1));
  cache.Store("b", Completed(2));
  cache.Store("c", Completed(3));  // holds 2, not more than 2: kept
  EXPECT_EQ(cache.size(), 3u);
  cache.Store("d", Completed(4));  // more than 2: emptied first
  EXPECT_EQ(cache.size(), 1u);
  EXPECT_TRUE(cache.Contains("d"));
  EXPECT_FALSE(cache.Find("a").has_value());
}

}  // namespace
}  // namespace touchdown::eval
