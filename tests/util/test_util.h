#pragma once
/// Shared test helpers: near-equality with relative/absolute tolerance, Eigen comparison,
/// expect-throw-with-message, repository paths.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <Eigen/Core>
#include <cmath>
#include <string>

namespace touchdown::testing {

/// |a - b| <= max(abs_tol, rel_tol * |b|)  (b is the reference value).
::testing::AssertionResult IsNear(double actual, double reference, double rel_tol,
                                  double abs_tol = 0.0);

/// Element-wise IsNear on two equally sized matrices.
::testing::AssertionResult MatrixNear(const Eigen::MatrixXd& actual,
                                      const Eigen::MatrixXd& reference, double rel_tol,
                                      double abs_tol = 0.0);

/// Relative error |a - b| / |b|.
inline double RelErr(double actual, double reference) {
  return std::abs(actual - reference) / std::abs(reference);
}

/// Exit status and combined output of a shell command.
struct ShellResult {
  int status = -1;
  std::string out;  ///< stdout (and stderr if the command redirects it)
};

/// Runs `command` through /bin/sh and captures its stdout.
ShellResult RunShell(const std::string& command);

/// Runs the `touchdown` executable given by `binary` with `args`, stderr merged into stdout.
ShellResult RunTouchdown(const std::string& binary, const std::string& args);

/// Whole file as a string ("" if it cannot be read).
std::string ReadTextFile(const std::string& path);

/// Absolute path of a file in the source tree (e.g. "problems/two_disk.yaml").
std::string SourcePath(const std::string& relative);

}  // namespace touchdown::testing

#define TD_EXPECT_NEAR_REL(actual, reference, rel) \
  EXPECT_TRUE(::touchdown::testing::IsNear((actual), (reference), (rel)))

/// Expects `statement` to throw `exception_type` whose what() contains every substring given.
#define TD_EXPECT_THROW_WITH(statement, exception_type, ...)                     \
  do {                                                                           \
    bool td_thrown_ = false;                                                     \
    try {                                                                        \
      statement;                                                                 \
    } catch (const exception_type& td_e_) {                                      \
      td_thrown_ = true;                                                         \
      for (const char* td_s_ : {__VA_ARGS__})                                    \
        EXPECT_THAT(std::string(td_e_.what()), ::testing::HasSubstr(td_s_));     \
    }                                                                            \
    EXPECT_TRUE(td_thrown_) << "expected " #exception_type " from: " #statement; \
  } while (0)
