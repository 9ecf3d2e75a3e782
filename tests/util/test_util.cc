#include "util/test_util.h"

#include <algorithm>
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

std::string SourcePath(const std::string& relative) {
  return std::string(TOUCHDOWN_SOURCE_DIR) + "/" + relative;
}

}  // namespace touchdown::testing
