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
  using abb_law_detail::Penetration;
  int j = 0;
  auto put = [&](const Penetration& e) {
    gap[j] = -e.p;
    gap_rate[j++] = -e.pd;
  };
  for (int side : {+1, -1}) {
    if (!abb_law_detail::HasFace(s, side)) continue;
    if (s.pads > 0) {
      for (int i = 0; i < s.pads; ++i) {  // the pad law's own p_i
        const double a = 2 * kPi * i / s.pads;
        put(abb_law_detail::PadPenetration(s, k, side, std::cos(a), std::sin(a)));
      }
    } else if (s.ring_model == AxialBackupBearingSpec::RingModel::kSeed) {
      put(abb_law_detail::SeedRingPenetration(s, k, side));
    } else {
      // The distributed ring's deepest point: d + R phi (abb_law_detail::DistributedRingFace).
      const double phi = k.tilt.norm(), phid = phi > 0 ? k.tilt.dot(k.tilt_rate) / phi : 0.0;
      put({side * k.z - s.airgap + s.radius * phi, side * k.z_rate + s.radius * phid});
    }
  }
}

}  // namespace touchdown::sim
