// AnalyzeFit on a straight-line fit y = a x + b, whose covariance is known in closed form:
// cov = (A^T A)^-1 with A = [x 1] (residuals in sigmas), whatever the parameter scaling.
// x = 0..4: A^T A = [[30, 10], [10, 5]], var(a) = 1/10, var(b) = 30/50, corr = -2/sqrt(6),
// cond(A) = sqrt(eigenvalue ratio) = sqrt((35 + sqrt(1025)) / (35 - sqrt(1025))).
#include "fit_analysis.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "util/test_util.h"

namespace touchdown::identify::internal {
namespace {

// r = a x + b - y with a = scale_a x_a, b = scale_b x_b (the scaled blocks of the fit).
struct LineResidual {
  double x, y, scale_a, scale_b;
  template <typename T>
  bool operator()(const T* xa, const T* xb, T* r) const {
    r[0] = scale_a * xa[0] * x + scale_b * xb[0] - y;
    return true;
  }
};

struct LineFit {
  double xa, xb;
  std::vector<double> scale;
  ceres::Problem problem;
  FitResult result;
  LineFit(const std::vector<double>& x, double scale_a, double scale_b, bool use_b = true)
      : xa(2.0 / scale_a), xb(1.0 / scale_b), scale{scale_a, scale_b} {
    for (double xi : x) {
      const double y = 2 * xi + 1;
      const double sb = use_b ? scale_b : 0.0;  // 0: the residuals do not depend on b
      problem.AddResidualBlock(new ceres::AutoDiffCostFunction<LineResidual, 1, 1, 1>(
                                   new LineResidual{xi, y - (use_b ? 0 : 1), scale_a, sb}),
                               nullptr, &xa, &xb);
    }
    for (const char* p : {"a", "b"}) {
      ParameterEstimate e;
      e.path = p;
      e.value = e.initial = std::string(p) == "a" ? 2 : 1;
      e.lower = -10;
      e.upper = 10;
      result.parameters.push_back(e);
    }
  }
  void Analyze(double max_condition = 1e8, double max_relative_std_error = 10) {
    AnalyzeFit(&problem, {&xa, &xb}, scale, max_condition, max_relative_std_error, &result);
  }
};

const std::vector<double> kX = {0, 1, 2, 3, 4};

TEST(FitAnalysis, LineFitCovarianceIsClosedForm) {
  for (const auto& [sa, sb] : {std::pair{1.0, 1.0}, std::pair{1e3, 1e-2}}) {
    LineFit f(kX, sa, sb);
    f.Analyze();
    EXPECT_TRUE(f.result.identifiable) << f.result.identifiable_reason;
    EXPECT_TRUE(testing::IsNear(f.result.parameters[0].std_error, std::sqrt(0.1), 1e-12));
    EXPECT_TRUE(testing::IsNear(f.result.parameters[1].std_error, std::sqrt(0.6), 1e-12));
    EXPECT_TRUE(testing::IsNear(f.result.correlation[0][1], -2 / std::sqrt(6.0), 1e-12));
    EXPECT_EQ(f.result.correlation[0][0], 1);
    EXPECT_FALSE(f.result.parameters[0].at_bound);
  }
  // The condition number is that of the Jacobian in the scaled parameters (scale 1 here).
  LineFit f(kX, 1, 1);
  f.Analyze();
  const double root = std::sqrt(1025.0);
  EXPECT_TRUE(
      testing::IsNear(f.result.condition_number, std::sqrt((35 + root) / (35 - root)), 1e-12));
}

TEST(FitAnalysis, ConstantBlockIsLeftOut) {
  LineFit f(kX, 1, 1);
  f.problem.SetParameterBlockConstant(&f.xb);
  f.Analyze();
  EXPECT_TRUE(f.result.identifiable) << f.result.identifiable_reason;
  EXPECT_TRUE(testing::IsNear(f.result.parameters[0].std_error, 1 / std::sqrt(30.0), 1e-12));
  EXPECT_TRUE(std::isnan(f.result.parameters[1].std_error));
  EXPECT_TRUE(std::isnan(f.result.correlation[0][1]));
}

TEST(FitAnalysis, ParameterAtABoundIsNotIdentifiable) {
  LineFit f(kX, 1, 1);
  f.result.parameters[1].lower = 1;  // b = 1 sits on its lower bound
  f.Analyze();
  EXPECT_TRUE(f.result.parameters[1].at_bound);
  EXPECT_FALSE(f.result.identifiable);
  EXPECT_NE(f.result.identifiable_reason.find("b is at its lower bound 1"), std::string::npos)
      << f.result.identifiable_reason;
}

TEST(FitAnalysis, ParameterTheDataDoNotSeeIsNamed) {
  LineFit f(kX, 1, 1, /*use_b=*/false);
  f.Analyze();
  EXPECT_FALSE(f.result.identifiable);
  EXPECT_NE(f.result.identifiable_reason.find("do not depend on b (zero Jacobian column)"),
            std::string::npos)
      << f.result.identifiable_reason;
}

TEST(FitAnalysis, IllConditionedFitNamesTheWeakCombination) {
  // All samples at x = 1: only a + b is fixed; the weak direction is a - b (scaled, 1/sqrt(2)).
  LineFit f({1, 1 + 1e-7, 1 - 1e-7}, 1, 1);
  f.Analyze(/*max_condition=*/1e4);
  EXPECT_FALSE(f.result.identifiable);
  EXPECT_GT(f.result.condition_number, 1e4);
  EXPECT_NE(f.result.identifiable_reason.find("ill-conditioned Jacobian"), std::string::npos)
      << f.result.identifiable_reason;
  const std::string& why = f.result.identifiable_reason;  // the singular vector's sign is free
  EXPECT_TRUE(why.find(" 0.707 a - 0.707 b)") != std::string::npos ||
              why.find("- 0.707 a + 0.707 b)") != std::string::npos)
      << why;
}

TEST(FitAnalysis, LooseStandardErrorIsReported) {
  LineFit f(kX, 1, 1);
  f.Analyze(1e8, /*max_relative_std_error=*/0.2);  // se(b) = 0.77 is 77 % of b = 1
  EXPECT_FALSE(f.result.identifiable);
  EXPECT_NE(f.result.identifiable_reason.find("the data fix b only to +-77 %"), std::string::npos)
      << f.result.identifiable_reason;
  EXPECT_EQ(f.result.identifiable_reason.find("fix a only"), std::string::npos);  // 16 %
}

}  // namespace
}  // namespace touchdown::identify::internal
