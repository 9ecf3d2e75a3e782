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

AbbLoads EvaluateAbb(const AxialBackupBearingSpec& s, const AbbKinematics& k, double* pad_forces,
                     const unsigned char* open) {
  return EvaluateAbbLaw<double>(s, {s.stiffness, s.damping, s.friction}, k, pad_forces, open);
}

int AbbContactCount(const AxialBackupBearingSpec& s) {
  const int faces = s.side == AxialBackupBearingSpec::Side::kBoth ? 2 : 1;
  return faces * (s.pads > 0 ? s.pads : 1);
}

void AbbContactGaps(const AxialBackupBearingSpec& s, const AbbKinematics& k, double* gap,
                    double* gap_rate) {
  const Eigen::Vector2d& th = k.tilt;
  const Eigen::Vector2d& thd = k.tilt_rate;
  const double R = s.radius, phi = th.norm();
  const double phid = phi > 0 ? th.dot(thd) / phi : 0.0;
  int j = 0;
  for (int side : {+1, -1}) {
    if ((side > 0 && s.side == AxialBackupBearingSpec::Side::kMinus) ||
        (side < 0 && s.side == AxialBackupBearingSpec::Side::kPlus))
      continue;
    const double zr = side * k.z, zrd = side * k.z_rate;  // toward this face
    if (s.pads == 0) {
      // The penetration of the ring's first point to touch, as each ring law tests it.
      const bool seed = s.ring_model == AxialBackupBearingSpec::RingModel::kSeed;
      const double p = seed ? zr - (s.airgap - R * std::sin(phi)) : zr - s.airgap + R * phi;
      const double pd = seed ? zrd + R * std::cos(phi) * phid : zrd + R * phid;
      gap[j] = -p;
      gap_rate[j++] = -pd;
      continue;
    }
    for (int i = 0; i < s.pads; ++i) {  // the pad law's own p_i (abb_contact_law.h)
      const double a = 2 * kPi * i / s.pads, ca = std::cos(a), sa = std::sin(a);
      const double dz = R * (th(0) * sa - th(1) * ca), dzd = R * (thd(0) * sa - thd(1) * ca);
      gap[j] = -(zr + side * dz - s.airgap);
      gap_rate[j++] = -(zrd + side * dzd);
    }
  }
}

}  // namespace touchdown::sim
