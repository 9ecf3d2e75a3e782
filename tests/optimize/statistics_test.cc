// Ensemble statistics against hand-computed values.
#include "touchdown/optimize/statistics.h"

#include <gtest/gtest.h>

#include <cmath>

namespace touchdown::optimize {
namespace {

TEST(StatisticsTest, PercentileIsType7) {
  // numpy.percentile([1, 2, 3, 4, 10], [90, 95]) = 7.6, 8.8 (linear interpolation)
  const std::vector<double> x = {10, 1, 3, 2, 4};
  EXPECT_DOUBLE_EQ(Percentile(x, 0.90), 7.6);
  EXPECT_DOUBLE_EQ(Percentile(x, 0.95), 8.8);
  EXPECT_DOUBLE_EQ(Percentile(x, 0.0), 1);
  EXPECT_DOUBLE_EQ(Percentile(x, 1.0), 10);
  EXPECT_DOUBLE_EQ(Percentile({5}, 0.9), 5);
}

TEST(StatisticsTest, MeanStdError) {
  const std::vector<double> x = {1, 2, 3, 4};
  EXPECT_DOUBLE_EQ(Mean(x), 2.5);
  EXPECT_DOUBLE_EQ(StdDev(x), std::sqrt(5.0 / 3.0));
  EXPECT_DOUBLE_EQ(StdError(x), std::sqrt(5.0 / 3.0) / 2.0);
  EXPECT_TRUE(std::isnan(StdError({1})));
  EXPECT_TRUE(std::isnan(AggregateOf({1, std::nan("")}, Aggregate::kMax)));
}

TEST(StatisticsTest, MeanOverBothIsExactFromMemberMeans) {
  // Two scenarios sharing three members: member means 2, 3, 7 -> mean 4, SE sd/sqrt(3).
  const std::vector<std::vector<double>> v = {{1, 2, 6}, {3, 4, 8}};
  const Estimate e = AggregateEstimate(v, Aggregate::kMean, Aggregate::kMean);
  EXPECT_DOUBLE_EQ(e.value, 4);
  EXPECT_DOUBLE_EQ(e.std_error, StdError({2, 3, 7}));
  const Estimate m = AggregateEstimate(v, Aggregate::kMean, Aggregate::kMax);
  EXPECT_DOUBLE_EQ(m.value, 5);  // scenario means 3 and 5
  EXPECT_GT(m.std_error, 0);
  const Estimate x = AggregateEstimate(v, Aggregate::kMax, Aggregate::kMean);
  EXPECT_DOUBLE_EQ(x.value, 7);  // maxima 6 and 8
}

TEST(StatisticsTest, PairedDifferenceRemovesTheSharedNoise) {
  // b = a + 1 exactly on every member: the difference is 1 with zero standard error, although
  // each design's own mean has a large one.
  const std::vector<std::vector<double>> a = {{10, 50, 30, 70}};
  std::vector<std::vector<double>> b = a;
  for (double& v : b[0]) v += 1;
  const Estimate d = PairedDifference(a, b, Aggregate::kMean, Aggregate::kMean);
  EXPECT_DOUBLE_EQ(d.value, 1);
  EXPECT_DOUBLE_EQ(d.std_error, 0);
  EXPECT_GT(AggregateEstimate(a, Aggregate::kMean, Aggregate::kMean).std_error, 5);
  const Estimate p = PairedDifference(a, b, Aggregate::kP90, Aggregate::kMax);  // bootstrap
  EXPECT_DOUBLE_EQ(p.value, 1);
  EXPECT_NEAR(p.std_error, 0, 1e-12);
}

TEST(StatisticsTest, BootstrapIsDeterministic) {
  const std::vector<std::vector<double>> v = {{1, 5, 2, 8, 3}, {2, 2, 9, 1, 4}};
  const Estimate a = AggregateEstimate(v, Aggregate::kP95, Aggregate::kMax);
  const Estimate b = AggregateEstimate(v, Aggregate::kP95, Aggregate::kMax);
  EXPECT_EQ(a.std_error, b.std_error);
  EXPECT_GT(a.std_error, 0);
}

}  // namespace
}  // namespace touchdown::optimize
