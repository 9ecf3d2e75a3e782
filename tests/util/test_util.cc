#include "util/test_util.h"

#include <sys/wait.h>
#include <algorithm>
#include <array>
#include <cstdio>
#include <fstream>
#include <iterator>
#include <sstream>

#ifndef TOUCHDOWN_SOURCE_DIR
#define TOUCHDOWN_SOURCE_DIR "."
#endif

namespace touchdown::testing {

::testing::AssertionResult IsNear(double actual, double reference, double rel_tol, double abs_tol) {
  const double err = std::abs(actual - reference);
  const double tol = std::max(abs_tol, rel_tol * std::abs(reference));
  if (err <= tol && std::isfinite(actual)) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure()
         << "actual " << actual << " vs reference " << reference << ": error " << err << " (rel "
         << (reference != 0 ? err / std::abs(reference) : err) << ") > tol " << tol;
}

::testing::AssertionResult MatrixNear(const Eigen::MatrixXd& actual,
                                      const Eigen::MatrixXd& reference, double rel_tol,
                                      double abs_tol) {
  if (actual.rows() != reference.rows() || actual.cols() != reference.cols())
    return ::testing::AssertionFailure() << "size " << actual.rows() << "x" << actual.cols()
                                         << " vs " << reference.rows() << "x" << reference.cols();
  for (Eigen::Index i = 0; i < actual.rows(); ++i)
    for (Eigen::Index j = 0; j < actual.cols(); ++j) {
      auto r = IsNear(actual(i, j), reference(i, j), rel_tol, abs_tol);
      if (!r) return r << " at (" << i << "," << j << ")";
    }
  return ::testing::AssertionSuccess();
}

ShellResult RunShell(const std::string& command) {
  ShellResult r;
  FILE* p = popen(command.c_str(), "r");
  if (p == nullptr) return r;
  std::array<char, 65536> buf;
  size_t n;
  while ((n = fread(buf.data(), 1, buf.size(), p)) > 0) r.out.append(buf.data(), n);
  const int raw = pclose(p);
  r.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
  return r;
}

ShellResult RunTouchdown(const std::string& binary, const std::string& args) {
  return RunShell(binary + " " + args + " 2>&1");
}

std::string ReadTextFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

std::string SourcePath(const std::string& relative) {
  return std::string(TOUCHDOWN_SOURCE_DIR) + "/" + relative;
}

}  // namespace touchdown::testing
