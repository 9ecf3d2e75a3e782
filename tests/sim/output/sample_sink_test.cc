// Sample sinks of Simulate(): the in-memory recorder (all samples, chosen times, chosen
// channels), the CSV sink, no sink; sinks observe and never change a run.
#include "touchdown/sim/sample_sink.h"
#include "touchdown/core/csv_reader.h"

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>
#include <vector>

#include "touchdown/sim/model.h"
#include "touchdown/sim/simulator.h"
#include "touchdown/sim/timeseries_writer.h"
#include "util/spec_builders.h"
#include "util/test_util.h"

namespace touchdown::sim {
namespace {

using testing::AssembleFromYaml;

// 20 ms of the short-rotor drop at 200 kHz, spinning, drop at 10 ms: about 4000 samples, first
// impacts included.
const std::vector<std::string> kShort = {"speed_rpm=3000", "simulation.duration=0.02"};

// Every double of two summaries that a sink could perturb.
void ExpectSameRun(const SimulationSummary& a, const SimulationSummary& b) {
  EXPECT_EQ(a.status, b.status);
  EXPECT_EQ(a.steps, b.steps);
  EXPECT_EQ(a.samples, b.samples);
  EXPECT_EQ(a.end_time, b.end_time);
  EXPECT_EQ(a.vval_max, b.vval_max);
  EXPECT_EQ(a.vval, b.vval);
  EXPECT_EQ(a.peak_force, b.peak_force);
  EXPECT_EQ(a.speed_final, b.speed_final);
  EXPECT_EQ(a.energy_friction, b.energy_friction);
  EXPECT_EQ(a.energy_balance_error, b.energy_balance_error);
}

TEST(SampleSink, RecorderGetsEveryOutputSampleAndChangesNothing) {
  const auto model = AssembleFromYaml(testing::ShortRotorDrop(), kShort);
  const SimulationSummary none = Simulate(*model);
  EXPECT_EQ(none.output_samples, 0);
  SampleRecorder rec;
  const SimulationSummary with = Simulate(*model, {}, &rec);
  ASSERT_TRUE(with.IsSuccess()) << with.message;
  ExpectSameRun(with, none);
  EXPECT_EQ(rec.channels(), ChannelNames(*model));
  ASSERT_EQ(static_cast<long>(rec.size()), with.samples);
  EXPECT_EQ(with.output_samples, with.samples);
  EXPECT_EQ(rec.time().front(), 0.0);
  EXPECT_EQ(rec.time()[7], 7 / 200000.0);
  EXPECT_EQ(rec.values().size(), rec.size() * rec.channels().size());
  // The recorded peak force is the summary's (the metrics see the same samples).
  const std::vector<double> f = rec.Column("BB1.force");
  EXPECT_EQ(*std::max_element(f.begin(), f.end()), with.peak_force.at("BB1"));
  // Reuse: a second run clears the first one's samples.
  Simulate(*model, {}, &rec);
  EXPECT_EQ(static_cast<long>(rec.size()), with.samples);
}

TEST(SampleSink, CsvSinkWritesWhatTheRecorderRecords) {
  const auto model = AssembleFromYaml(testing::ShortRotorDrop(), kShort);
  const std::string dir = ::testing::TempDir() + "td_csv_sink";
  std::filesystem::remove_all(dir);
  SampleRecorder rec;
  Simulate(*model, {}, &rec);
  {
    CsvSampleSink csv(dir, "run.csv");
    const SimulationSummary s = Simulate(*model, {}, &csv);
    ASSERT_TRUE(s.IsSuccess()) << s.message;
    EXPECT_FALSE(csv.writer().is_open());  // End() closed it
  }
  const CsvReader back(dir + "/run.csv");
  ASSERT_EQ(back.rows().size(), rec.size());
  EXPECT_EQ(back.column_names().size(), rec.channels().size() + 1);
  for (size_t i = 0; i < rec.size(); ++i) {  // every row, every number: bitwise
    EXPECT_EQ(back.rows()[i][0], rec.time()[i]);
    for (size_t c = 0; c < rec.channels().size(); ++c)
      ASSERT_EQ(back.rows()[i][c + 1], rec.value(i, c)) << i << " " << rec.channels()[c];
  }
}

TEST(SampleSink, RecorderAtChosenTimesAndChannels) {
  const auto model = AssembleFromYaml(testing::ShortRotorDrop(), kShort);
  SampleRecorder all;
  const SimulationSummary ref = Simulate(*model, {}, &all);
  // Times on the output grid (k / 200 kHz) give the grid samples bitwise; times between grid
  // points are dense-output values, and beyond the end of the run nothing is recorded.
  SampleRecorder rec;
  const std::vector<long> ks = {0, 1999, 2000, 2001, 3456};
  std::vector<double> times;
  for (const long k : ks) times.push_back(k / 200000.0);
  times.insert(times.begin() + 4, 3000.5 / 200000.0);
  times.push_back(0.5);  // after the 20 ms run
  rec.set_times(times);
  rec.set_channels({"rotor.speed", "BB1.y"});
  const SimulationSummary s = Simulate(*model, {}, &rec);
  ExpectSameRun(s, ref);
  ASSERT_EQ(rec.size(), times.size() - 1);
  EXPECT_EQ(s.output_samples, static_cast<long>(rec.size()));
  const std::vector<std::string> expected = {"rotor.speed", "BB1.y"};
  EXPECT_EQ(rec.channels(), expected);
  const size_t speed = all.ChannelIndex("rotor.speed"), y = all.ChannelIndex("BB1.y");
  size_t i = 0;
  for (const long k : ks) {
    if (i == 4) ++i;  // the off-grid time
    EXPECT_EQ(rec.time()[i], all.time()[k]);
    EXPECT_EQ(rec.value(i, 0), all.value(k, speed)) << k;
    EXPECT_EQ(rec.value(i, 1), all.value(k, y)) << k;
    ++i;
  }
  // Off the grid: between its neighbours' values (the journal falls monotonically there? no:
  // it may bounce) -- so compare with the neighbours to within the motion over one sample.
  const double y_mid = rec.value(4, 1);
  const double y0 = all.value(3000, y), y1 = all.value(3001, y);
  EXPECT_LE(std::abs(y_mid - 0.5 * (y0 + y1)), std::abs(y1 - y0) + 1e-12);
}

// Significant digits of a CSV number's text (sign, point and exponent aside; leading zeros are
// not significant).
int SignificantDigits(const std::string& text) {
  std::string mantissa = text.substr(0, text.find_first_of("eE"));
  int digits = 0;
  bool leading = true;
  for (const char c : mantissa) {
    if (c < '0' || c > '9') continue;
    if (leading && c == '0') continue;
    leading = false;
    ++digits;
  }
  return digits;
}

// simulation.output_digits: every CSV value is the full-precision value to the stated digits,
// and the run (every sample, every metric) is the same whatever the digits.
TEST(SampleSink, OutputDigitsChangeOnlyTheCsvText) {
  const auto ref_model = AssembleFromYaml(testing::ShortRotorDrop(), kShort);
  SampleRecorder ref;
  const SimulationSummary ref_run = Simulate(*ref_model, {}, &ref);
  ASSERT_TRUE(ref_run.IsSuccess()) << ref_run.message;
  auto without_wall_time = [](const SimulationSummary& s) {
    nlohmann::json j = nlohmann::json::parse(s.ToJson());
    j.erase("wall_time");
    return j;
  };
  for (const int digits : {0, 3, 6, 12, 17}) {
    SCOPED_TRACE("output_digits " + std::to_string(digits));
    std::vector<std::string> sets = kShort;
    sets.push_back("simulation.output_digits=" + std::to_string(digits));
    const auto model = AssembleFromYaml(testing::ShortRotorDrop(), sets);
    ASSERT_EQ(model->spec.simulation.output_digits, digits);
    SampleRecorder rec;
    const SimulationSummary run = Simulate(*model, {}, &rec);
    ExpectSameRun(run, ref_run);
    EXPECT_EQ(without_wall_time(run), without_wall_time(ref_run));
    EXPECT_EQ(rec.time(), ref.time());
    ASSERT_EQ(rec.values(), ref.values());  // the trajectory, bitwise
    const std::string dir = ::testing::TempDir() + "td_csv_digits_" + std::to_string(digits);
    std::filesystem::remove_all(dir);
    {
      CsvSampleSink csv(dir, "run.csv", model->spec.simulation.output_digits);
      EXPECT_EQ(csv.writer().significant_digits(), digits);
      EXPECT_EQ(without_wall_time(Simulate(*model, {}, &csv)), without_wall_time(ref_run));
    }
    const CsvReader back(dir + "/run.csv");
    ASSERT_EQ(back.rows().size(), ref.size());
    const size_t nc = ref.channels().size();
    size_t exact = 0;
    for (size_t i = 0; i < ref.size(); ++i) {
      EXPECT_EQ(back.rows()[i][0], ref.time()[i]);  // time: always every digit
      for (size_t c = 0; c < nc; ++c) {
        const double x = ref.value(i, c), v = back.rows()[i][c + 1];
        if (digits == 0 || digits == 17 || x == 0) {
          ASSERT_EQ(v, x) << i << " " << ref.channels()[c];
        } else {
          // Rounded to `digits` significant digits: within half a unit of the last digit.
          const double unit = std::pow(10.0, std::floor(std::log10(std::abs(x))) - digits + 1);
          ASSERT_LE(std::abs(v - x), 0.5 * unit * (1 + 1e-9)) << i << " " << ref.channels()[c];
        }
        exact += v == x;
      }
    }
    if (digits == 3 || digits == 6) {
      EXPECT_LT(exact, ref.size() * nc / 2);  // really rounded
    }
    // The text: at most `digits` significant digits per channel value.
    if (digits > 0) {
      std::ifstream in(dir + "/run.csv");
      std::string line;
      std::getline(in, line);  // header
      int most = 0;
      while (std::getline(in, line)) {
        size_t pos = line.find(',');  // after time
        while (pos != std::string::npos) {
          const size_t next = line.find(',', pos + 1);
          most = std::max(most, SignificantDigits(line.substr(pos + 1, next - pos - 1)));
          pos = next;
        }
      }
      EXPECT_LE(most, digits);
      if (digits <= 12) {
        EXPECT_EQ(most, digits);
      }
    }
  }
}

TEST(SampleSink, SinkAndOptionErrorsAreAFailedSummary) {
  const auto model = AssembleFromYaml(testing::ShortRotorDrop(), kShort);
  SampleRecorder rec;
  rec.set_channels({"BB1.forse"});
  const SimulationSummary bad_channel = Simulate(*model, {}, &rec);
  EXPECT_EQ(bad_channel.status, SimulationStatus::kFailed);
  EXPECT_THAT(bad_channel.message, ::testing::HasSubstr("BB1.forse"));
  EXPECT_THAT(bad_channel.message, ::testing::HasSubstr("BB1.force"));  // did you mean

  SampleRecorder unordered;
  unordered.set_times({0.002, 0.001});
  const SimulationSummary bad_times = Simulate(*model, {}, &unordered);
  EXPECT_EQ(bad_times.status, SimulationStatus::kFailed);
  EXPECT_THAT(bad_times.message, ::testing::HasSubstr("ascending"));

  SimulateOptions o;
  o.progress_interval = 0;
  const SimulationSummary bad_option = Simulate(*model, o);
  EXPECT_EQ(bad_option.status, SimulationStatus::kFailed);
  EXPECT_THAT(bad_option.message, ::testing::HasSubstr("progress_interval"));

  // A sink that fails mid-run (e.g. a full disk) ends the run as failed, with its message.
  struct Failing : SampleSink {
    int n = 0;
    bool ended = false;
    void Begin(const std::vector<std::string>&) override {}
    void Sample(double, const double*, size_t) override {
      if (++n == 100) throw std::runtime_error("disk full");
    }
    void End() override { ended = true; }
  } failing;
  const SimulationSummary broken = Simulate(*model, {}, &failing);
  EXPECT_EQ(broken.status, SimulationStatus::kFailed);
  EXPECT_THAT(broken.message, ::testing::HasSubstr("disk full"));
  EXPECT_EQ(failing.n, 100);
  EXPECT_TRUE(failing.ended);
  EXPECT_LT(broken.end_time, 0.001);
}

}  // namespace
}  // namespace touchdown::sim
