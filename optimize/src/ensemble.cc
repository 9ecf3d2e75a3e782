// Ensemble draws: std::mt19937_64 and documented transforms (ensemble.h), portable.
#include "touchdown/optimize/ensemble.h"

#include <boost/math/distributions/normal.hpp>
#include <cmath>

#include "touchdown/core/yaml_reader.h"

namespace touchdown::optimize {
namespace {

double StandardNormalCdf(double z) { return boost::math::cdf(boost::math::normal(), z); }
double StandardNormalQuantile(double u) { return boost::math::quantile(boost::math::normal(), u); }

// u in (0, 1) mapped into (cdf(lo), cdf(hi)) of the standard normal.
double TruncatedQuantile(double u, std::optional<double> lo, std::optional<double> hi) {
  const double plo = lo ? StandardNormalCdf(*lo) : 0.0;
  const double phi = hi ? StandardNormalCdf(*hi) : 1.0;
  double p = plo + u * (phi - plo);
  // Keep strictly inside (0, 1) for the quantile.
  p = std::min(std::max(p, 1e-300), 1.0 - 1e-16);
  return StandardNormalQuantile(p);
}

}  // namespace

Distribution Distribution::Uniform(double lower, double upper) {
  Distribution d;
  d.kind = Kind::kUniform;
  d.a = lower;
  d.b = upper;
  return d;
}

Distribution Distribution::Normal(double mean, double std) {
  Distribution d;
  d.kind = Kind::kNormal;
  d.a = mean;
  d.b = std;
  return d;
}

Distribution Distribution::Values(std::vector<double> values) {
  Distribution d;
  d.kind = Kind::kValues;
  d.values = std::move(values);
  return d;
}

double UnitFromBits(std::uint64_t r) { return (static_cast<double>(r >> 12) + 0.5) * 0x1.0p-52; }

double Transform(const Distribution& d, double u, int member) {
  switch (d.kind) {
    case Distribution::Kind::kUniform:
      return d.a + (d.b - d.a) * u;
    case Distribution::Kind::kNormal: {
      std::optional<double> lo, hi;
      if (d.truncate_lower) lo = (*d.truncate_lower - d.a) / d.b;
      if (d.truncate_upper) hi = (*d.truncate_upper - d.a) / d.b;
      return d.a + d.b * TruncatedQuantile(u, lo, hi);
    }
    case Distribution::Kind::kLognormal: {
      std::optional<double> lo, hi;
      if (d.truncate_lower && *d.truncate_lower > 0) lo = std::log(*d.truncate_lower / d.a) / d.b;
      if (d.truncate_upper) hi = std::log(*d.truncate_upper / d.a) / d.b;
      return d.a * std::exp(d.b * TruncatedQuantile(u, lo, hi));
    }
    case Distribution::Kind::kValues:
      return d.values[static_cast<std::size_t>(member) % d.values.size()];
  }
  return 0;
}

std::vector<std::vector<Setting>> DrawEnsemble(const EnsembleSpec& ensemble) {
  std::mt19937_64 rng(ensemble.seed);
  std::vector<std::vector<Setting>> members(static_cast<std::size_t>(ensemble.members));
  for (int m = 0; m < ensemble.members; ++m) {
    for (const EnsembleVary& v : ensemble.vary) {
      const double u = UnitFromBits(rng());
      members[m].push_back({v.path, touchdown::FormatNumber(Transform(v.distribution, u, m))});
    }
  }
  return members;
}

}  // namespace touchdown::optimize
