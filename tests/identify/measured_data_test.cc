// Measured-data CSV: every kind of bad file gives a message naming file, row and column; PCHIP
// resampling is exact on the data's own grid and exact for linear data anywhere.
#include "touchdown/identify/measured_data.h"

#include <cmath>

#include "touchdown/core/error.h"
#include "touchdown/core/yaml_reader.h"
#include "util/test_util.h"

namespace touchdown::identify {
namespace {

using touchdown::InputError;
const std::vector<std::string> kChannels = {"ABB.z", "ABB.tilt", "ABB.force", "rotor.speed"};

constexpr const char* kGood = R"(time,ABB.z,ABB.force
0,1e-6,10
0.001,2e-6,20
0.002,3e-6,30
0.003,4e-6,40
0.004,5e-6,50
)";

TEST(MeasuredData, ReadsAnySubsetOfChannels) {
  const MeasuredData d = ParseMeasuredData(kGood, "drop.csv", kChannels);
  EXPECT_EQ(d.rows(), 5);
  ASSERT_EQ(d.channels, (std::vector<std::string>{"ABB.z", "ABB.force"}));
  EXPECT_EQ(d.time[3], 0.003);
  EXPECT_EQ(d.Column("ABB.force")[4], 50.0);
  EXPECT_EQ(d.Find("ABB.tilt"), -1);
  // Columns in any order, time not first, comments and blank lines skipped, spaces trimmed.
  const MeasuredData e = ParseMeasuredData(
      "# test bed 2\nABB.force, time\n\n1,0\n2, 0.5\n3,1\n4,1.5\n", "d.csv", kChannels);
  EXPECT_EQ(e.time, (std::vector<double>{0, 0.5, 1, 1.5}));
  EXPECT_EQ(e.Column("ABB.force"), (std::vector<double>{1, 2, 3, 4}));
}

std::string WithCell(int row, int col, const std::string& text) {
  // kGood with the cell at data row `row` (1-based), column `col` (0-based) replaced.
  std::vector<std::string> lines;
  std::string s = kGood, line;
  size_t p = 0;
  while ((p = s.find('\n')) != std::string::npos) {
    lines.push_back(s.substr(0, p));
    s = s.substr(p + 1);
  }
  std::string& l = lines[row];
  std::vector<std::string> cells;
  size_t q;
  while ((q = l.find(',')) != std::string::npos) {
    cells.push_back(l.substr(0, q));
    l = l.substr(q + 1);
  }
  cells.push_back(l);
  cells[col] = text;
  l.clear();
  for (size_t i = 0; i < cells.size(); ++i) l += (i ? "," : "") + cells[i];
  std::string out;
  for (const std::string& x : lines) out += x + "\n";
  return out;
}

TEST(MeasuredData, EveryBadCellNamesFileRowAndColumn) {
  // Line numbers: the header is line 1, data row r is line r + 1.
  TD_EXPECT_THROW_WITH(ParseMeasuredData(WithCell(3, 1, "abc"), "drop.csv", kChannels), InputError,
                       "drop.csv:4:", "row 3, column 'ABB.z'", "expected a number",
                       "found text 'abc'");
  TD_EXPECT_THROW_WITH(ParseMeasuredData(WithCell(2, 2, ""), "drop.csv", kChannels), InputError,
                       "drop.csv:3:", "row 2, column 'ABB.force'", "found an empty cell");
  TD_EXPECT_THROW_WITH(ParseMeasuredData(WithCell(4, 2, "nan"), "drop.csv", kChannels), InputError,
                       "drop.csv:5:", "row 4, column 'ABB.force'", "expected a finite number",
                       "found 'nan'");
  TD_EXPECT_THROW_WITH(ParseMeasuredData(WithCell(4, 2, "inf"), "drop.csv", kChannels), InputError,
                       "row 4, column 'ABB.force'", "found 'inf'");
  TD_EXPECT_THROW_WITH(ParseMeasuredData(WithCell(1, 1, "1e-6x"), "drop.csv", kChannels),
                       InputError, "row 1, column 'ABB.z'", "found text '1e-6x'");
  TD_EXPECT_THROW_WITH(ParseMeasuredData(WithCell(1, 1, "1e999"), "drop.csv", kChannels),
                       InputError, "row 1, column 'ABB.z'", "out of range");
  // Time: duplicated, going back.
  TD_EXPECT_THROW_WITH(ParseMeasuredData(WithCell(3, 0, "0.001"), "drop.csv", kChannels),
                       InputError, "drop.csv:4:1", "row 3, column 'time'",
                       "expected a time after the previous row's 0.001 s", "duplicated time");
  TD_EXPECT_THROW_WITH(ParseMeasuredData(WithCell(3, 0, "0.0005"), "drop.csv", kChannels),
                       InputError, "row 3, column 'time'", "found 5e-04 (time not increasing)");
  // Ragged rows.
  TD_EXPECT_THROW_WITH(ParseMeasuredData(WithCell(2, 2, "20,7"), "drop.csv", kChannels), InputError,
                       "drop.csv:3:1", "row 2", "expected 3 cells", "found 4");
}

TEST(MeasuredData, BadHeaders) {
  TD_EXPECT_THROW_WITH(ParseMeasuredData("t,ABB.z\n0,1\n1,2\n2,3\n3,4\n", "d.csv", kChannels),
                       InputError, "d.csv:1:", "header", "expected a column 'time'");
  TD_EXPECT_THROW_WITH(ParseMeasuredData("time,ABB.zz\n0,1\n1,2\n2,3\n3,4\n", "d.csv", kChannels),
                       InputError, "d.csv:1:6", "header, column 2", "unknown column 'ABB.zz'",
                       "did you mean 'ABB.z'?");
  TD_EXPECT_THROW_WITH(
      ParseMeasuredData("time,ABB.z,ABB.z\n0,1,1\n1,2,2\n2,3,3\n3,4,4\n", "d.csv", kChannels),
      InputError, "header, column 3", "'ABB.z' again (also column 2)");
  TD_EXPECT_THROW_WITH(ParseMeasuredData("time,,ABB.z\n0,1,1\n", "d.csv", kChannels), InputError,
                       "header, column 2", "found an empty name");
  TD_EXPECT_THROW_WITH(ParseMeasuredData("", "d.csv", kChannels), InputError, "d.csv",
                       "found an empty file");
  TD_EXPECT_THROW_WITH(ParseMeasuredData("time,ABB.z\n0,1\n1,2\n", "d.csv", kChannels), InputError,
                       "expected at least 4 data rows", "found 2");
  // A missing column that a fit needs.
  const MeasuredData d = ParseMeasuredData(kGood, "drop.csv", kChannels);
  TD_EXPECT_THROW_WITH(d.Column("ABB.tilt"), InputError, "drop.csv:1", "a column 'ABB.tilt'",
                       "found the columns time, ABB.z, ABB.force");
  TD_EXPECT_THROW_WITH(LoadMeasuredData("/nonexistent/drop.csv"), InputError,
                       "/nonexistent/drop.csv", "no such file");
}

TEST(MeasuredData, FileShorterThanTheWindow) {
  const MeasuredData d = ParseMeasuredData(kGood, "drop.csv", kChannels);
  EXPECT_NO_THROW(CheckCovers(d, 0, 0.004, "id.yaml:3:9: window"));
  TD_EXPECT_THROW_WITH(CheckCovers(d, 0.001, 0.01, "id.yaml:3:9: window"), InputError,
                       "id.yaml:3:9: window", "[0.001, 0.01] s", "drop.csv", "from 0 to 0.004 s",
                       "shorter than the window");
}

TEST(MeasuredData, PchipResampling) {
  // Exact on the data's own grid; exact for linear data between samples (PCHIP reproduces
  // linear functions: every slope estimate equals the common secant slope); non-uniform times.
  std::string csv = "time,ABB.z\n";
  std::vector<double> t = {0, 0.001, 0.0013, 0.002, 0.0031, 0.004};
  for (double x : t)
    csv += touchdown::FormatNumber(x) + "," + touchdown::FormatNumber(3 + 2 * x) + "\n";
  const MeasuredData d = ParseMeasuredData(csv, "lin.csv", kChannels);
  const ChannelInterpolant f(d, "ABB.z");
  for (size_t i = 0; i < t.size(); ++i) EXPECT_EQ(f(t[i]), d.Column("ABB.z")[i]);
  for (double x : {0.0005, 0.00111, 0.0025, 0.0039}) {
    EXPECT_NEAR(f(x), 3 + 2 * x, 1e-14);
    EXPECT_NEAR(f.Prime(x), 2.0, 1e-9);
  }
}

}  // namespace
}  // namespace touchdown::identify
