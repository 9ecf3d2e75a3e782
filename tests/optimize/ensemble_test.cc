// Ensemble draws: the generator sequence the standard fixes, the transforms, reproducibility.
#include "touchdown/optimize/ensemble.h"

#include <gtest/gtest.h>

#include <boost/math/distributions/normal.hpp>
#include <cmath>

namespace touchdown::optimize {
namespace {

TEST(EnsembleTest, GeneratorIsTheStandardOne) {
  // [rand.predef]: the 10000th output of a default-constructed mt19937_64 is
  // 9981545732273789042. The draws use no std:: distribution, so this pins them.
  std::mt19937_64 rng;
  rng.discard(9999);
  EXPECT_EQ(rng(), 9981545732273789042ull);
  EXPECT_EQ(UnitFromBits(0), 0x1.0p-53);
  EXPECT_EQ(UnitFromBits(~0ull), 1.0 - 0x1.0p-53);  // strictly inside (0, 1)
}

TEST(EnsembleTest, TransformsMatchTheirDefinitions) {
  Distribution u = Distribution::Uniform(10, 20);
  EXPECT_DOUBLE_EQ(Transform(u, 0.25, 0), 12.5);
  Distribution n = Distribution::Normal(3, 2);
  EXPECT_NEAR(Transform(n, 0.5, 0), 3, 1e-15);
  EXPECT_NEAR(Transform(n, boost::math::cdf(boost::math::normal(), 1.0), 0), 5, 1e-12);
  n.truncate_lower = 2;
  n.truncate_upper = 4;
  for (double q : {1e-9, 0.3, 0.999999}) {
    const double v = Transform(n, q, 0);
    EXPECT_GE(v, 2);
    EXPECT_LE(v, 4);
  }
  Distribution l = Distribution::Normal(5e8, 0.3);
  l.kind = Distribution::Kind::kLognormal;
  EXPECT_NEAR(Transform(l, 0.5, 0), 5e8, 1e-3);
  const Distribution v = Distribution::Values({0, 120, 240});
  EXPECT_EQ(Transform(v, 0.9, 4), 120);  // member 4 -> values[4 % 3]
}

TEST(EnsembleTest, DrawsAreReproducibleAndPrefixStable) {
  EnsembleSpec e;
  e.members = 3;
  e.seed = 11;
  e.vary.push_back({"a", Distribution::Uniform(0, 360), {}});
  e.vary.push_back({"b", Distribution::Normal(0, 1), {}});
  const auto d1 = DrawEnsemble(e);
  const auto d2 = DrawEnsemble(e);
  ASSERT_EQ(d1.size(), 3u);
  for (int m = 0; m < 3; ++m)
    for (int j = 0; j < 2; ++j) EXPECT_EQ(d1[m][j].value, d2[m][j].value);
  // Member 0, draw "a" is the first generator output through the uniform transform.
  std::mt19937_64 rng(11);
  EXPECT_EQ(std::stod(d1[0][0].value), 360 * UnitFromBits(rng()));
  e.members = 5;
  const auto d3 = DrawEnsemble(e);
  for (int m = 0; m < 3; ++m)
    for (int j = 0; j < 2; ++j) EXPECT_EQ(d3[m][j].value, d1[m][j].value);
  e.seed = 12;
  EXPECT_NE(DrawEnsemble(e)[0][0].value, d1[0][0].value);
}

}  // namespace
}  // namespace touchdown::optimize
