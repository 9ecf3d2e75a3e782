// Synthesize: resampling (PCHIP reproduces linear data), channel subset and order, the window,
// Gaussian noise and offsets (statistics over 20 001 samples, seeded), and the input checks.
#include "touchdown/identify/synthesize.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "touchdown/core/error.h"
#include "util/test_util.h"

namespace touchdown::identify {
namespace {

// a = 3 t + 1, b = t^2 at `n` samples over [0, 1].
MeasuredData Record(int n) {
  MeasuredData d;
  d.file = "record.csv";
  d.channels = {"a", "b"};
  d.columns.resize(2);
  for (int i = 0; i < n; ++i) {
    const double t = static_cast<double>(i) / (n - 1);
    d.time.push_back(t);
    d.columns[0].push_back(3 * t + 1);
    d.columns[1].push_back(t * t);
  }
  return d;
}

TEST(Synthesize, ResamplesLinearDataExactly) {
  SynthesizeOptions o;
  o.sample_rate = 250;
  o.channels = {"b", "a"};
  const MeasuredData out = Synthesize(Record(101), o);
  ASSERT_EQ(out.rows(), 251);
  ASSERT_EQ(out.channels, (std::vector<std::string>{"b", "a"}));
  for (int i = 0; i < out.rows(); ++i) {
    EXPECT_EQ(out.time[i], i / 250.0);
    EXPECT_NEAR(out.columns[1][i], 3 * out.time[i] + 1, 1e-12);       // a, PCHIP on a line
    EXPECT_NEAR(out.columns[0][i], out.time[i] * out.time[i], 1e-4);  // b: h^2 / 8 at worst
  }
}

TEST(Synthesize, WindowKeepsTheRecordsOwnSamples) {
  SynthesizeOptions o;
  o.from = 0.2;
  o.to = 0.5;
  const MeasuredData rec = Record(101), out = Synthesize(rec, o);
  ASSERT_EQ(out.rows(), 31);
  EXPECT_EQ(out.time.front(), rec.time[20]);
  EXPECT_EQ(out.columns[0].back(), rec.columns[0][50]);  // bitwise: no noise, no offset
}

TEST(Synthesize, NoiseAndOffsetHaveTheirStatistics) {
  SynthesizeOptions o;
  o.noise = {{"a", 2.0}};
  o.offset = {{"a", 5.0}, {"b", -1.0}};
  o.seed = 7;
  const MeasuredData rec = Record(20001), out = Synthesize(rec, o);
  double sum = 0, sq = 0;
  for (int i = 0; i < out.rows(); ++i) {
    const double e = out.columns[0][i] - rec.columns[0][i];
    sum += e;
    sq += e * e;
  }
  const double n = out.rows(), mean = sum / n, sd = std::sqrt(sq / n - mean * mean);
  EXPECT_NEAR(mean, 5.0, 4 * 2.0 / std::sqrt(n));    // 4 standard errors of the mean
  EXPECT_NEAR(sd, 2.0, 4 * 2.0 / std::sqrt(2 * n));  // 4 standard errors of the sd
  for (int i = 0; i < out.rows(); i += 1000)
    EXPECT_EQ(out.columns[1][i], rec.columns[1][i] - 1.0);   // offset only, no noise
  EXPECT_EQ(Synthesize(rec, o).columns[0], out.columns[0]);  // the seed fixes the draw
  o.seed = 8;
  EXPECT_NE(Synthesize(rec, o).columns[0], out.columns[0]);
}

TEST(Synthesize, BadOptionsAreInputErrors) {
  const MeasuredData rec = Record(11);
  SynthesizeOptions o;
  o.noise = {{"aa", 1.0}};
  TD_EXPECT_THROW_WITH(Synthesize(rec, o), touchdown::InputError, "noise: 'aa' is not a channel",
                       "record.csv");
  o = {};
  o.noise = {{"a", -1.0}};
  TD_EXPECT_THROW_WITH(Synthesize(rec, o), touchdown::InputError,
                       "noise of a must be a number >= 0");
  o = {};
  o.from = 0.5;
  o.to = 0.5;
  TD_EXPECT_THROW_WITH(Synthesize(rec, o), touchdown::InputError, "'to' must be after 'from'");
  o = {};
  o.from = 2;
  o.to = 3;
  TD_EXPECT_THROW_WITH(Synthesize(rec, o), touchdown::InputError, "no sample of record.csv",
                       "0 to 1 s", "window 2 to 3 s");
  TD_EXPECT_THROW_WITH(Synthesize(MeasuredData{}, SynthesizeOptions{}), touchdown::InputError,
                       "has no samples");
  o = {};
  o.sample_rate = 1e300;  // would be 1e300 rows (and a long overflow in the sample index)
  TD_EXPECT_THROW_WITH(Synthesize(rec, o), touchdown::InputError, "sample rate 1e+300 Hz over 1 s",
                       "more than 2e+07 rows");
  o.sample_rate = 2e7;  // exactly at the bound: allowed (checked, not run: 20 million rows)
  EXPECT_TRUE(o.IsValid(rec, nullptr));
}

}  // namespace
}  // namespace touchdown::identify
