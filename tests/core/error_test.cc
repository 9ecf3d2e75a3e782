// The error tiers: InputError's message form (where: key: expected ..., found .... hint) and
// TD_CHECK's loud abort with file, line, condition and message.
#include "touchdown/core/error.h"

#include <gtest/gtest.h>

#include <string>

namespace touchdown::sim {
namespace {

TEST(SourceLocation, OmitsUnknownParts) {
  EXPECT_EQ((SourceLocation{"p.yaml", 12, 7}).ToString(), "p.yaml:12:7");
  EXPECT_EQ((SourceLocation{"p.yaml", 12, 0}).ToString(), "p.yaml:12");
  EXPECT_EQ((SourceLocation{"p.yaml", 0, 7}).ToString(), "p.yaml");  // no column without a line
  EXPECT_EQ(SourceLocation{}.ToString(), "<input>");
}

TEST(InputError, MessageSaysWhereWhatExpectedFoundAndHint) {
  const InputError e(SourceLocation{"rotor.yaml", 3, 5}, "rotor.shaft[0].od", "a diameter > 0 in m",
                     "-0.1", "Diameters are in m.");
  EXPECT_STREQ(e.what(),
               "rotor.yaml:3:5: rotor.shaft[0].od: expected a diameter > 0 in m, found -0.1. "
               "Diameters are in m.");
  const InputError bare(SourceLocation{}, "", "a number", "text");
  EXPECT_STREQ(bare.what(), "<input>: expected a number, found text");
  EXPECT_STREQ(InputError("complete message").what(), "complete message");
}

TEST(TdCheckDeathTest, AbortsWithFileLineConditionAndMessage) {
  GTEST_FLAG_SET(death_test_style, "threadsafe");
  const int size = 3;
  EXPECT_DEATH(TD_CHECK(size == 4, "state size " + std::to_string(size)),
               "touchdown internal error at .*error_test.cc:[0-9]+: check 'size == 4' failed: "
               "state size 3");
}

}  // namespace
}  // namespace touchdown::sim
