#include "touchdown/sim/abb_contact.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace touchdown::sim {

AbbLoads EvaluateAbb(const AxialBackupBearingSpec& s, const AbbKinematics& k, double* pad_forces) {
  AbbLoads out;
  const Eigen::Vector2d& th = k.tilt;
  const Eigen::Vector2d& thd = k.tilt_rate;
  const double phi = th.norm();
  const double R = s.radius;
  const double omega = k.spin;
  out.tilt = phi;
  if (pad_forces) std::fill(pad_forces, pad_forces + s.pads, 0.0);
  for (int side : {+1, -1}) {
    if ((side > 0 && s.side == AxialBackupBearingSpec::Side::kMinus) ||
        (side < 0 && s.side == AxialBackupBearingSpec::Side::kPlus))
      continue;
    const double zr = side * k.z, zrd = side * k.z_rate;  // toward this face
    if (s.pads == 0) {
      // Ring: eq. (1) dZ_ag = R sin(phi), eq. (2) on p = Z_r - (R_ag - dZ_ag).
      const double phid = phi > 0 ? th.dot(thd) / phi : 0.0;
      const double p = zr - (s.airgap - R * std::sin(phi));
      if (p < 0) continue;
      const double pd = zrd + R * std::cos(phi) * phid;
      const double fn = std::max(0.0, s.stiffness * p + s.damping * pd);
      const double reg = std::hypot(phi, kAbbTiltRegularisation);
      out.axial_force -= side * fn;
      // Eq. (5): M_ABB = F_N R about the axis perpendicular to the tilt, restoring.
      out.lateral.tail<2>() -= fn * R * th / reg;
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
        const Eigen::Vector2d ff =
            -s.friction * fn * w * std::tanh(vn / s.friction_velocity) * v / vn;
        out.lateral.head<2>() += ff;
        out.spin_torque += rp(0) * ff(1) - rp(1) * ff(0);
        out.friction_power -= ff.dot(v);
      }
      const double mu_u = s.friction * (1 - w) * std::tanh(omega * R / s.friction_velocity);
      out.spin_torque -= mu_u * fn * R;
      out.friction_power += mu_u * fn * R * omega;
      out.damping_power += (fn - s.stiffness * p) * pd;
      out.elastic_energy += 0.5 * s.stiffness * p * p;
      out.normal_force += fn;
      continue;
    }
    const double kp = s.stiffness / s.pads, cp = s.damping / s.pads;
    for (int i = 0; i < s.pads; ++i) {
      const double a = 2 * std::numbers::pi * i / s.pads, ca = std::cos(a), sa = std::sin(a);
      // Axial displacement of the collar face at angle a from the tilt (small rotations).
      const double dz = R * (th(0) * sa - th(1) * ca), dzd = R * (thd(0) * sa - thd(1) * ca);
      const double p = zr + side * dz - s.airgap;
      if (p < 0) continue;
      const double pd = zrd + side * dzd;
      const double fn = std::max(0.0, kp * p + cp * pd);
      const Eigen::Vector2d rp(R * ca, R * sa);
      const double fz = -side * fn;
      out.axial_force += fz;
      out.lateral(2) += rp(1) * fz;   // (r x F)_x = r_y F_z
      out.lateral(3) += -rp(0) * fz;  // (r x F)_y = -r_x F_z
      // Friction against the slip of the collar surface at the pad (spin + lateral motion).
      const Eigen::Vector2d v = k.lateral_rate + omega * Eigen::Vector2d(-rp(1), rp(0));
      const double vn = v.norm();
      if (vn > 0) {
        const Eigen::Vector2d ff = -s.friction * fn * std::tanh(vn / s.friction_velocity) * v / vn;
        out.lateral.head<2>() += ff;
        out.spin_torque += rp(0) * ff(1) - rp(1) * ff(0);
        out.friction_power -= ff.dot(v);
      }
      out.damping_power += (fn - kp * p) * pd;
      out.elastic_energy += 0.5 * kp * p * p;
      out.normal_force += fn;
      if (pad_forces) pad_forces[i] += fn;
    }
  }
  return out;
}

}  // namespace touchdown::sim
