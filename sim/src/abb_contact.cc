#include "touchdown/sim/abb_contact.h"

#include <algorithm>
#include <cmath>
#include <deque>
#include <numbers>
#include <vector>

namespace touchdown::sim {

namespace {

constexpr double kPi = std::numbers::pi;

// One contact element of the pad law at r (radius R, angle of the element) on face `side`:
// stiffness kp and damping cp, penetration p >= 0 and its rate pd. Adds the axial force, its
// moment, the friction against the local slip and the energy rates; returns the element's F_N.
double AddElement(const AxialBackupBearingSpec& s, const AbbKinematics& k, int side,
                  const Eigen::Vector2d& rp, double kp, double cp, double p, double pd,
                  AbbLoads* out) {
  const double fn = std::max(0.0, kp * p + cp * pd);
  const double fz = -side * fn;
  out->axial_force += fz;
  out->lateral(2) += rp(1) * fz;   // (r x F)_x = r_y F_z
  out->lateral(3) += -rp(0) * fz;  // (r x F)_y = -r_x F_z
  // Friction against the slip of the collar surface at the element (spin + lateral motion).
  const Eigen::Vector2d v = k.lateral_rate + k.spin * Eigen::Vector2d(-rp(1), rp(0));
  const double vn = v.norm();
  if (vn > 0 && fn > 0) {
    const Eigen::Vector2d ff = -s.friction * fn * std::tanh(vn / s.friction_velocity) * v / vn;
    out->lateral.head<2>() += ff;
    out->spin_torque += rp(0) * ff(1) - rp(1) * ff(0);
    out->friction_power -= ff.dot(v);
  }
  out->damping_power += (fn - kp * p) * pd;
  out->elastic_energy += 0.5 * kp * p * p;
  out->normal_force += fn;
  return fn;
}

// The seed's concentrated ring, eqs. (1)-(5), on one face.
void SeedRingFace(const AxialBackupBearingSpec& s, const AbbKinematics& k, int side,
                  AbbLoads* out) {
  const Eigen::Vector2d& th = k.tilt;
  const double phi = th.norm();
  const double R = s.radius;
  const double omega = k.spin;
  const double zr = side * k.z, zrd = side * k.z_rate;  // toward this face
  // Eq. (1) dZ_ag = R sin(phi), eq. (2) on p = Z_r - (R_ag - dZ_ag).
  const double phid = phi > 0 ? th.dot(k.tilt_rate) / phi : 0.0;
  const double p = zr - (s.airgap - R * std::sin(phi));
  if (p < 0) return;
  const double pd = zrd + R * std::cos(phi) * phid;
  const double fn = std::max(0.0, s.stiffness * p + s.damping * pd);
  const double reg = std::hypot(phi, kAbbTiltRegularisation);
  out->axial_force -= side * fn;
  // Eq. (5): M_ABB = F_N R about the axis perpendicular to the tilt, restoring.
  out->lateral.tail<2>() -= fn * R * th / reg;
  // Eqs. (3)-(4) with the friction located where the contact is: a tilted ring touches at
  // one point r_P (radius R, for side +z at direction (-thy, thx) / phi), an untilted one all
  // round. Weight w = phi / hypot(phi, phi_0) of the point part: friction against the full
  // slip u' + Omega z x r_P there (lateral force and its moment about the axis); the rest
  // (1 - w) is a uniform ring: braking torque only. For pure spin the torque is exactly
  // -mu F_N R (eq. (4)); every part dissipates.
  const double w = phi / reg;
  Eigen::Vector2d dir = Eigen::Vector2d::Zero();  // unit vector to the contact point
  if (phi > 0) dir = side * Eigen::Vector2d(-th(1), th(0)) / phi;
  const Eigen::Vector2d rp = R * dir;
  const Eigen::Vector2d v = k.lateral_rate + omega * Eigen::Vector2d(-rp(1), rp(0));
  const double vn = v.norm();
  if (w > 0 && vn > 0) {
    const Eigen::Vector2d ff = -s.friction * fn * w * std::tanh(vn / s.friction_velocity) * v / vn;
    out->lateral.head<2>() += ff;
    out->spin_torque += rp(0) * ff(1) - rp(1) * ff(0);
    out->friction_power -= ff.dot(v);
  }
  const double mu_u = s.friction * (1 - w) * std::tanh(omega * R / s.friction_velocity);
  out->spin_torque -= mu_u * fn * R;
  out->friction_power += mu_u * fn * R * omega;
  out->damping_power += (fn - s.stiffness * p) * pd;
  out->elastic_energy += 0.5 * s.stiffness * p * p;
  out->normal_force += fn;
}

// Distributed ring on one face: the pad law with K/(2 pi), C/(2 pi) per radian, integrated over
// the seated arc |psi| <= psi0 around the deepest point by Gauss-Legendre quadrature.
void DistributedRingFace(const AxialBackupBearingSpec& s, const AbbKinematics& k, int side,
                         AbbLoads* out) {
  const double R = s.radius;
  const double d = side * k.z - s.airgap;  // mean penetration of the face
  // p(theta) = d + R e.n(theta), n = (cos, sin): e = side (-thy, thx), |e| = phi.
  const Eigen::Vector2d e = side * Eigen::Vector2d(-k.tilt(1), k.tilt(0));
  const Eigen::Vector2d ed = side * Eigen::Vector2d(-k.tilt_rate(1), k.tilt_rate(0));
  const double a = R * e.norm();  // amplitude of the tilt part of p
  double psi0;                    // half-angle of the seated arc
  Eigen::Vector2d nc(1, 0);       // direction of the deepest point (any, if untilted)
  if (a > 0) nc = e / e.norm();
  if (d >= a) {
    if (d == 0) return;  // untilted and just touching
    psi0 = kPi;          // seated all round
  } else if (d <= -a) {
    return;  // at most one point touches with p = 0
  } else {
    psi0 = std::acos(std::clamp(-d / a, -1.0, 1.0));
  }
  const Eigen::Vector2d tc(-nc(1), nc(0));
  const GaussLegendreRule& rule = GaussLegendre(s.ring_points);
  const double k_rad = s.stiffness / (2 * kPi), c_rad = s.damping / (2 * kPi);
  const double zrd = side * k.z_rate;
  for (int i = 0; i < rule.n; ++i) {
    const double psi = psi0 * rule.x[i], wi = psi0 * rule.w[i];
    const Eigen::Vector2d n = std::cos(psi) * nc + std::sin(psi) * tc;
    const double p = std::max(0.0, d + R * e.dot(n));  // > 0 inside the arc (round-off)
    const double pd = zrd + R * ed.dot(n);
    AddElement(s, k, side, R * n, k_rad * wi, c_rad * wi, p, pd, out);
  }
}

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
  AbbLoads out;
  const Eigen::Vector2d& th = k.tilt;
  const Eigen::Vector2d& thd = k.tilt_rate;
  const double R = s.radius;
  out.tilt = th.norm();
  if (pad_forces) std::fill(pad_forces, pad_forces + s.pads, 0.0);
  for (int side : {+1, -1}) {
    if ((side > 0 && s.side == AxialBackupBearingSpec::Side::kMinus) ||
        (side < 0 && s.side == AxialBackupBearingSpec::Side::kPlus))
      continue;
    if (s.pads == 0) {
      if (s.ring_model == AxialBackupBearingSpec::RingModel::kDistributed)
        DistributedRingFace(s, k, side, &out);
      else
        SeedRingFace(s, k, side, &out);
      continue;
    }
    const double zr = side * k.z, zrd = side * k.z_rate;  // toward this face
    const double kp = s.stiffness / s.pads, cp = s.damping / s.pads;
    for (int i = 0; i < s.pads; ++i) {
      const double a = 2 * kPi * i / s.pads, ca = std::cos(a), sa = std::sin(a);
      // Axial displacement of the collar face at angle a from the tilt (small rotations).
      const double dz = R * (th(0) * sa - th(1) * ca), dzd = R * (thd(0) * sa - thd(1) * ca);
      const double p = zr + side * dz - s.airgap;
      if (p < 0) continue;
      const double pd = zrd + side * dzd;
      const double fn =
          AddElement(s, k, side, Eigen::Vector2d(R * ca, R * sa), kp, cp, p, pd, &out);
      if (pad_forces) pad_forces[i] += fn;
    }
  }
  return out;
}

}  // namespace touchdown::sim
