// The studies' CSV files: RFC 4180 quoting written and read back, numbers in shortest
// round-trip form, a torn last line (a run killed mid-write) dropped on reading.
#include "csv.h"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <limits>
#include <stdexcept>
#include <string>

#include "fixtures.h"

namespace touchdown::optimize {
namespace {

std::string ReadAll(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

TEST(CsvTest, QuotedCellsRoundTrip) {
  const std::string path = testing::FreshTempDir("csv_roundtrip") + "/t.csv";
  {
    CsvWriter w;
    w.Open(path, {"name", "reason"});
    w.Write({"plain", "a, b"});
    w.Write({"say \"hi\"", "two\nlines"});
    w.Write({"", ""});
  }
  EXPECT_EQ(ReadAll(path), "name,reason\nplain,\"a, b\"\n\"say \"\"hi\"\"\",\"two lines\"\n,\n");
  const CsvTable t = ReadCsvFile(path);
  ASSERT_EQ(t.rows.size(), 3u);
  EXPECT_EQ(t.Column("reason"), 1);
  EXPECT_EQ(t.Column("absent"), -1);
  EXPECT_EQ(t.rows[0][1], "a, b");
  EXPECT_EQ(t.rows[1][0], "say \"hi\"");
  EXPECT_EQ(t.rows[1][1], "two lines");  // a line break in a cell is written as a space
  EXPECT_EQ(t.rows[2][0], "");
}

TEST(CsvTest, TornAndRaggedRowsAreDropped) {
  const std::string path = testing::WriteTextFile(testing::FreshTempDir("csv_torn"), "t.csv",
                                                  "a,b\r\n1,2\r\n1,2,3\n\"open,4\n5,6\n7,");
  const CsvTable t = ReadCsvFile(path);
  ASSERT_EQ(t.header.size(), 2u);
  EXPECT_EQ(t.header[1], "b");  // CRLF line ends are read
  // "1,2,3" has too many cells, "\"open,4" an open quote, "7," no line end (killed mid-write).
  ASSERT_EQ(t.rows.size(), 2u);
  EXPECT_EQ(t.rows[0][1], "2");
  EXPECT_EQ(t.rows[1][0], "5");
}

TEST(CsvTest, NumbersRoundTripAndNanIsEmpty) {
  for (double v : {0.1, 1.0 / 3.0, -2.5e-300, 6.02214076e23, 161.9189292036584}) {
    EXPECT_EQ(CsvToNumber(CsvNumber(v)), v) << CsvNumber(v);
  }
  EXPECT_EQ(CsvNumber(std::nan("")), "");
  EXPECT_TRUE(std::isnan(CsvToNumber("")));
  EXPECT_EQ(CsvToNumber("1e3"), 1000.0);
}

TEST(CsvTest, NonNumbersThrowRuntimeError) {
  for (const char* cell : {"abc", "1.5x", " ", "1e999"})
    EXPECT_THROW(CsvToNumber(cell), std::runtime_error) << cell;
}

TEST(CsvTest, UnreadableOrUnwritablePathThrows) {
  EXPECT_THROW(ReadCsvFile("/nonexistent/dir/t.csv"), touchdown::IoError);
  CsvWriter w;
  EXPECT_THROW(w.Open("/nonexistent/dir/t.csv", {"a"}), touchdown::IoError);
  EXPECT_FALSE(w.is_open());
}

}  // namespace
}  // namespace touchdown::optimize
