#include "touchdown/sim/abb_contact.h"

#include "touchdown/sim/abb_contact_law.h"

#include <algorithm>
#include <cmath>
#include <deque>
#include <numbers>
#include <vector>

namespace touchdown::sim {

namespace {
constexpr double kPi = std::numbers::pi;
}  // namespace

const GaussLegendreRule& GaussLegendre(int n) {
  // Cached per thread and n (the simulator asks for the same n on every right-hand side).
  thread_local std::deque<GaussLegendreRule> cache;  // stable references
  for (const GaussLegendreRule& r : cache)
    if (r.n == n) return r;
  GaussLegendreRule rule;
  rule.n = n;
  rule.x.assign(n, 0.0);
  rule.w.assign(n, 0.0);
  // Roots of P_n by Newton's method from the usual first guess, symmetric pairs.
  for (int i = 0; i < (n + 1) / 2; ++i) {
    double x = std::cos(kPi * (i + 0.75) / (n + 0.5)), dp = 1;
    for (int it = 0; it < 100; ++it) {
      double p0 = 1, p1 = x;  // P_{j-1}, P_j
      for (int j = 2; j <= n; ++j) {
        const double p2 = ((2 * j - 1) * x * p1 - (j - 1) * p0) / j;
        p0 = p1;
        p1 = p2;
      }
      dp = n * (x * p1 - p0) / (x * x - 1);  // P_n'(x)
      const double dx = p1 / dp;
      x -= dx;
      if (std::abs(dx) < 1e-16) break;
    }
    rule.x[i] = -x;
    rule.x[n - 1 - i] = x;
    rule.w[i] = rule.w[n - 1 - i] = 2 / ((1 - x * x) * dp * dp);
  }
  cache.push_back(std::move(rule));
  return cache.back();
}

AbbLoads EvaluateAbb(const AxialBackupBearingSpec& s, const AbbKinematics& k, double* pad_forces) {
  return EvaluateAbbLaw<double>(s, {s.stiffness, s.damping, s.friction}, k, pad_forces);
}

}  // namespace touchdown::sim
