// The studies' side files: JSON and text written through a temporary file and a rename (the
// final name never holds a torn file), nothing for an empty directory, NaN / infinity as JSON
// null, the scenario names in order.
#include "study_output.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include "fixtures.h"
#include "util/test_util.h"

namespace touchdown::optimize {
namespace {

namespace fs = std::filesystem;

std::string ReadAll(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

TEST(StudyOutput, JsonIsIndentedByTwoSpacesWithATrailingNewline) {
  const std::string dir = testing::FreshTempDir("study_output_json");
  WriteJsonAtomically(dir, "s.json", nlohmann::json{{"a", 1}, {"b", {true, nullptr}}});
  // nlohmann's dump(2) of {"a": 1, "b": [true, null]} (keys sorted), then "\n".
  EXPECT_EQ(ReadAll(dir + "/s.json"), "{\n  \"a\": 1,\n  \"b\": [\n    true,\n    null\n  ]\n}\n");
  EXPECT_FALSE(fs::exists(dir + "/s.json.tmp"));  // renamed, not left behind
}

TEST(StudyOutput, TextReplacesAnOlderFileAndCreatesMissingDirectories) {
  const std::string dir = testing::FreshTempDir("study_output_text") + "/a/b";
  WriteTextAtomically(dir, "t.txt", "a longer first version\n");
  WriteTextAtomically(dir, "t.txt", "v2");  // shorter: nothing of the first may remain
  EXPECT_EQ(ReadAll(dir + "/t.txt"), "v2");
  EXPECT_FALSE(fs::exists(dir + "/t.txt.tmp"));
  WriteTextAtomically(dir, "empty.txt", "");
  EXPECT_TRUE(fs::exists(dir + "/empty.txt"));
  EXPECT_EQ(fs::file_size(dir + "/empty.txt"), 0u);
}

TEST(StudyOutput, EmptyDirectoryWritesNothing) {
  // dir "" means "no output directory": nothing in the working directory either.
  const std::string name = "touchdown_study_output_test_never_written.json";
  fs::remove(name);
  WriteJsonAtomically("", name, nlohmann::json{{"a", 1}});
  WriteTextAtomically("", name, "x");
  EXPECT_FALSE(fs::exists(name));
  EXPECT_FALSE(fs::exists(name + ".tmp"));
}

TEST(StudyOutput, UnwritableTemporaryFileThrowsAndKeepsTheOldFile) {
  // A directory in the way of the temporary file: it cannot be opened for writing (also as
  // root), so the write throws and the final name keeps its old content.
  const std::string dir = testing::FreshTempDir("study_output_unwritable");
  testing::WriteTextFile(dir, "s.json", "old\n");
  fs::create_directory(dir + "/s.json.tmp");
  // The stream's own check names the temporary file (not the rename that would fail next).
  TD_EXPECT_THROW_WITH(WriteJsonAtomically(dir, "s.json", nlohmann::json{{"a", 1}}),
                       touchdown::IoError, "cannot write ", "s.json.tmp");
  EXPECT_EQ(ReadAll(dir + "/s.json"), "old\n");
}

TEST(StudyOutput, NonFiniteNumbersAreJsonNull) {
  EXPECT_TRUE(JsonNumber(std::numeric_limits<double>::quiet_NaN()).is_null());
  EXPECT_TRUE(JsonNumber(std::numeric_limits<double>::infinity()).is_null());
  EXPECT_TRUE(JsonNumber(-std::numeric_limits<double>::infinity()).is_null());
  // Finite values are kept exactly, the extremes included.
  for (double v : {0.0, -2.5, 1.0 / 3.0, std::numeric_limits<double>::max(),
                   std::numeric_limits<double>::denorm_min()}) {
    const nlohmann::json j = JsonNumber(v);
    ASSERT_TRUE(j.is_number_float()) << v;
    EXPECT_EQ(j.get<double>(), v);
  }
  EXPECT_EQ(nlohmann::json({{"x", JsonNumber(std::nan(""))}}).dump(), "{\"x\":null}");
}

TEST(StudyOutput, ScenarioNamesInStudyOrder) {
  StudySpec s;
  EXPECT_TRUE(ScenarioNames(s).empty());
  s.scenarios = {{"hot", {}, {}}, {"cold", {}, {}}, {"base", {}, {}}};
  EXPECT_EQ(ScenarioNames(s), (std::vector<std::string>{"hot", "cold", "base"}));  // not sorted
}

}  // namespace
}  // namespace touchdown::optimize
