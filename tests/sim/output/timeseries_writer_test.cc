#include "touchdown/sim/timeseries_writer.h"
#include "touchdown/core/csv_reader.h"

#include <bit>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <limits>
#include <numbers>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "touchdown/core/error.h"
#include "util/test_util.h"

namespace touchdown::sim {
namespace {

namespace fs = std::filesystem;

// A fresh directory per test (tests run in parallel processes under ctest).
fs::path TestDir() {
  const ::testing::TestInfo* info = ::testing::UnitTest::GetInstance()->current_test_info();
  const fs::path dir = fs::path(::testing::TempDir()) / "touchdown_timeseries_test" /
                       (std::string(info->test_suite_name()) + "." + info->name());
  fs::remove_all(dir);
  return dir;
}

std::string ReadText(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

void WriteText(const fs::path& p, const std::string& text) {
  fs::create_directories(p.parent_path());
  std::ofstream out(p, std::ios::binary);
  out << text;
}

bool SameBits(double a, double b) {
  return std::bit_cast<uint64_t>(a) == std::bit_cast<uint64_t>(b);
}

TEST(TimeseriesWriter, WritesHeaderAndRowsAndCreatesDirectory) {
  const fs::path dir = TestDir() / "nested" / "out";
  {
    TimeseriesWriter w(dir.string());
    EXPECT_EQ(w.path(), (dir / "timeseries.csv").string());
    w.SetColumns({"BB1.x", "BB1.y", "rotor.speed"});
    const double row1[] = {1e-5, -2.5e-5, 1000.0};
    w.WriteRow(0.0, row1, 3);
    w.WriteRow(0.001, std::vector<double>{0.25, 0.5, 999.5});
    EXPECT_EQ(w.rows_written(), 2);
  }  // destructor closes
  EXPECT_EQ(ReadText(dir / "timeseries.csv"),
            "time,BB1.x,BB1.y,rotor.speed\n"
            "0,1e-05,-2.5e-05,1000\n"
            "0.001,0.25,0.5,999.5\n");
}

TEST(TimeseriesWriter, StatedSignificantDigitsForChannelsNotTime) {
  const fs::path dir = TestDir();
  {
    TimeseriesWriter w(dir.string(), "timeseries.csv", 4);
    EXPECT_EQ(w.significant_digits(), 4);
    w.SetColumns({"a", "b", "c", "d"});
    w.WriteRow(0.30000000000000004,
               std::vector<double>{1234.5678, -0.000123456, 6.0, std::nan("")});
    w.WriteRow(100.0001, std::vector<double>{99999.9, 1e-300, -0.0, 1.0 / 3.0});
  }
  // time keeps every digit; the channels are %.4g.
  EXPECT_EQ(ReadText(dir / "timeseries.csv"),
            "time,a,b,c,d\n"
            "0.30000000000000004,1235,-0.0001235,6,nan\n"
            "100.0001,1e+05,1e-300,-0,0.3333\n");
}

TEST(TimeseriesWriterDeathTest, DigitsOutOfRangeAreAnInternalError) {
  const fs::path dir = TestDir();
  EXPECT_DEATH(TimeseriesWriter(dir.string(), "x.csv", 18), "significant digits 18");
  EXPECT_DEATH(TimeseriesWriter(dir.string(), "x.csv", -1), "significant digits -1");
}

TEST(TimeseriesWriter, RoundTripIsBitwiseExact) {
  const fs::path dir = TestDir();
  std::vector<double> specials{0.1,
                               1.0 / 3.0,
                               std::numbers::pi,
                               -0.0,
                               0.0,
                               1e-300,
                               std::numeric_limits<double>::denorm_min(),
                               std::numeric_limits<double>::min(),
                               std::numeric_limits<double>::max(),
                               -std::numeric_limits<double>::max(),
                               -1.2345678901234567e-7,
                               9007199254740993.0,
                               std::numeric_limits<double>::infinity(),
                               -std::numeric_limits<double>::infinity()};
  // Random finite bit patterns cover every exponent.
  std::mt19937_64 rng(12345);
  std::vector<std::vector<double>> rows;
  for (int r = 0; r < 2000; ++r) {
    std::vector<double> row(4);
    for (double& v : row) {
      do {
        v = std::bit_cast<double>(rng());
      } while (!std::isfinite(v));
    }
    rows.push_back(row);
  }
  for (size_t i = 0; i < specials.size(); i += 4) {
    std::vector<double> row(4, 0.0);
    for (size_t j = 0; j < 4 && i + j < specials.size(); ++j) row[j] = specials[i + j];
    rows.push_back(row);
  }
  std::vector<double> times;
  {
    TimeseriesWriter w(dir.string());
    w.SetColumns({"a", "b", "c", "d"});
    for (size_t r = 0; r < rows.size(); ++r) {
      times.push_back(static_cast<double>(r) / 3.0e4 + 0.1);
      w.WriteRow(times.back(), rows[r]);
    }
    w.WriteRow(1.0, std::vector<double>{std::nan(""), 1.0, 2.0, 3.0});
    w.Close();
    w.Close();  // idempotent
    EXPECT_FALSE(w.is_open());
  }
  const CsvReader reader((dir / "timeseries.csv").string());
  ASSERT_EQ(reader.column_names(), (std::vector<std::string>{"time", "a", "b", "c", "d"}));
  ASSERT_EQ(reader.rows().size(), rows.size() + 1);
  for (size_t r = 0; r < rows.size(); ++r) {
    ASSERT_EQ(reader.rows()[r].size(), 5u);
    EXPECT_TRUE(SameBits(reader.rows()[r][0], times[r])) << "row " << r;
    for (size_t c = 0; c < 4; ++c)
      EXPECT_TRUE(SameBits(reader.rows()[r][c + 1], rows[r][c]))
          << "row " << r << " col " << c << ": " << rows[r][c] << " read "
          << reader.rows()[r][c + 1];
  }
  EXPECT_TRUE(std::isnan(reader.rows().back()[1]));
  EXPECT_EQ(reader.Column("b").size(), rows.size() + 1);
  EXPECT_TRUE(SameBits(reader.Column("b")[7], rows[7][1]));
}

TEST(TimeseriesWriter, BuffersRowsAndFlushesInLargeBlocks) {
  const fs::path dir = TestDir();
  const fs::path file = dir / "timeseries.csv";
  TimeseriesWriter w(dir.string());
  w.SetColumns({"x", "y"});
  for (int i = 0; i < 100; ++i) w.WriteRow(i * 1e-4, std::vector<double>{0.1 * i, -0.2 * i});
  EXPECT_EQ(fs::file_size(file), 0u);  // still in the buffer: no write per row
  w.Flush();                           // an interrupted run keeps what was flushed
  EXPECT_EQ(CsvReader(file.string()).rows().size(), 100u);
  // Enough rows to pass the ~1 MiB buffer several times.
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-1e-3, 1e-3);
  for (int i = 100; i < 150000; ++i) w.WriteRow(i * 1e-4, std::vector<double>{u(rng), u(rng)});
  EXPECT_GT(fs::file_size(file), 1u << 20);  // blocks were written before Close
  w.Close();
  const CsvReader reader(file.string());
  ASSERT_EQ(reader.rows().size(), 150000u);
  EXPECT_TRUE(SameBits(reader.rows()[149999][0], 149999 * 1e-4));
}

TEST(TimeseriesWriter, OpenFailureNamesPathAndReason) {
  const fs::path dir = TestDir();
  WriteText(dir / "plainfile", "not a directory");
  const std::string bad = (dir / "plainfile" / "out").string();
  TD_EXPECT_THROW_WITH(TimeseriesWriter w(bad), std::runtime_error, "plainfile",
                       "cannot create output directory");
  // The directory exists but timeseries.csv cannot be created (it is a directory).
  fs::create_directories(dir / "blocked" / "timeseries.csv");
  TD_EXPECT_THROW_WITH(TimeseriesWriter w((dir / "blocked").string()), std::runtime_error,
                       "blocked/timeseries.csv", "Is a directory");
}

TEST(TimeseriesWriter, RejectsChannelNamesThatWouldCorruptTheCsv) {
  const fs::path dir = TestDir();
  TimeseriesWriter w(dir.string());
  TD_EXPECT_THROW_WITH(w.SetColumns({"BB1.x", "BB,2"}), InputError, "'BB,2'", "comma");
  TD_EXPECT_THROW_WITH(w.SetColumns({"BB1.x", "BB1.x"}), InputError, "'BB1.x'", "twice");
  TD_EXPECT_THROW_WITH(w.SetColumns({"time"}), InputError, "'time'");
  TD_EXPECT_THROW_WITH(w.SetColumns({""}), InputError, "empty");
  w.SetColumns({"ok"});  // nothing was written by the failed calls
  w.WriteRow(0.5, std::vector<double>{1.0});
  w.Close();
  EXPECT_EQ(ReadText(dir / "timeseries.csv"), "time,ok\n0.5,1\n");
}

void WriteThreeValuesToTwoColumns(const std::string& dir) {
  TimeseriesWriter w(dir);
  w.SetColumns(std::vector<std::string>{"a", "b"});
  const double v[] = {1.0, 2.0, 3.0};
  w.WriteRow(0.0, v, 3);
}

void WriteBeforeSetColumns(const std::string& dir) {
  TimeseriesWriter w(dir);
  const double v[] = {1.0};
  w.WriteRow(0.0, v, 1);
}

void WriteAfterClose(const std::string& dir) {
  TimeseriesWriter w(dir);
  w.SetColumns(std::vector<std::string>(1, "a"));
  w.Close();
  const double v[] = {1.0};
  w.WriteRow(0.0, v, 1);
}

TEST(TimeseriesWriterDeathTest, MisuseIsAnInternalError) {
  const std::string dir = TestDir().string();
  EXPECT_DEATH(WriteThreeValuesToTwoColumns(dir), "3 values for 2 columns");
  EXPECT_DEATH(WriteBeforeSetColumns(dir), "before SetColumns");
  EXPECT_DEATH(WriteAfterClose(dir), "after Close");
}

// ---------------------------------------------------------------------------------------------
// Reader

TEST(TimeseriesWriterReader, RaggedRowNamesFileAndLine) {
  const fs::path file = TestDir() / "drop.csv";
  // The macro keeps char pointers: build the expected "file:line:" strings first.
  const std::string at3 = file.string() + ":3:", at4 = file.string() + ":4:";
  WriteText(file, "time,a,b\n0,1,2\n0.1,3\n0.2,4,5\n");
  TD_EXPECT_THROW_WITH(CsvReader r(file.string()), InputError, at3.c_str(), "expected 3 values",
                       "found 2", "missing value for column 'b'");
  WriteText(file, "time,a,b\n0,1,2\n\n0.1,3,4,5\n");
  TD_EXPECT_THROW_WITH(CsvReader r(file.string()), InputError, at4.c_str(), "found 4",
                       "extra value");
}

TEST(TimeseriesWriterReader, MalformedNumberNamesLineColumnAndChannel) {
  const fs::path file = TestDir() / "drop.csv";
  const std::string at3_14 = file.string() + ":3:14", at2 = file.string() + ":2:";
  WriteText(file, "time,ABB.z,ABB.force\n0,1e-6,10\n0.001, 2e-6 ,1O.5\n");
  // "1O.5" (letter O) starts at character 14 of line 3.
  TD_EXPECT_THROW_WITH(CsvReader r(file.string()), InputError, at3_14.c_str(), "column 'ABB.force'",
                       "a number", "'1O.5'");
  WriteText(file, "time,a\n0,\n");
  TD_EXPECT_THROW_WITH(CsvReader r(file.string()), InputError, at2.c_str(), "column 'a'",
                       "an empty field");
  WriteText(file, "time,a\n0,1e999\n");
  TD_EXPECT_THROW_WITH(CsvReader r(file.string()), InputError, "column 'a'", "double range",
                       "'1e999'");
  WriteText(file, "time,a\n0,1.5.2\n");
  TD_EXPECT_THROW_WITH(CsvReader r(file.string()), InputError, "'1.5.2'");
}

TEST(TimeseriesWriterReader, HeaderErrorsAndMissingFile) {
  const fs::path dir = TestDir();
  WriteText(dir / "empty.csv", "\n\n");
  TD_EXPECT_THROW_WITH(CsvReader r((dir / "empty.csv").string()), InputError, "empty.csv", "header",
                       "an empty file");
  WriteText(dir / "dup.csv", "time,a,a\n0,1,2\n");
  TD_EXPECT_THROW_WITH(CsvReader r((dir / "dup.csv").string()), InputError, "dup.csv:1:8",
                       "'a' twice");
  WriteText(dir / "blank.csv", "time,,b\n");
  TD_EXPECT_THROW_WITH(CsvReader r((dir / "blank.csv").string()), InputError, "blank.csv:1:6",
                       "a column name");
  TD_EXPECT_THROW_WITH(CsvReader r((dir / "missing.csv").string()), InputError, "missing.csv",
                       "No such file");
}

TEST(TimeseriesWriterReader, AcceptsCommonMeasuredDataVariants) {
  const fs::path file = TestDir() / "measured.csv";
  // UTF-8 BOM, CRLF, blanks around fields, leading '+', blank lines, header only values later.
  WriteText(file, "\xEF\xBB\xBFtime, ABB.z ,rotor.speed\r\n0, +1.5e-6,\t-3\r\n\r\n1e-3,2,inf\r\n");
  const CsvReader r(file.string());
  EXPECT_EQ(r.column_names(), (std::vector<std::string>{"time", "ABB.z", "rotor.speed"}));
  ASSERT_EQ(r.rows().size(), 2u);
  EXPECT_EQ(r.rows()[0], (std::vector<double>{0.0, 1.5e-6, -3.0}));
  EXPECT_EQ(r.rows()[1][0], 1e-3);
  EXPECT_TRUE(std::isinf(r.rows()[1][2]));
  EXPECT_TRUE(r.HasColumn("ABB.z"));
  EXPECT_FALSE(r.HasColumn("ABB.x"));
  EXPECT_EQ(r.ColumnIndex("rotor.speed"), 2u);
  TD_EXPECT_THROW_WITH(r.Column("ABB.Z"), InputError, "measured.csv", "'ABB.Z'",
                       "did you mean 'ABB.z'?");

  WriteText(file, "time,a\n");  // header only: no rows
  EXPECT_TRUE(CsvReader(file.string()).rows().empty());
}

}  // namespace
}  // namespace touchdown::sim
