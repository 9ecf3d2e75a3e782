// Hand-calculation tests of the ABB law (seed eqs. (1)-(5)).
#include "touchdown/sim/abb_contact.h"

#include <cmath>
#include <numbers>

#include "util/test_util.h"

namespace touchdown::sim {
namespace {

AxialBackupBearingSpec Ring() {
  AxialBackupBearingSpec s;
  s.name = "ABB";
  s.side = AxialBackupBearingSpec::Side::kPlus;
  s.radius = 0.12;
  s.airgap = 0.3e-3;
  s.stiffness = 2e8;
  s.damping = 5e3;
  s.friction = 0.1;
  s.friction_velocity = 1e-3;
  return s;
}

TEST(AbbContact, NoForceOutOfContact) {
  AbbKinematics k;
  k.z = 0.29e-3;  // 10 um short of the face, untilted
  k.z_rate = 0.5;
  k.spin = 600;
  const AbbLoads l = EvaluateAbb(Ring(), k);
  EXPECT_EQ(l.normal_force, 0.0);
  EXPECT_EQ(l.axial_force, 0.0);
  EXPECT_EQ(l.spin_torque, 0.0);
  EXPECT_EQ(l.lateral.norm(), 0.0);
}

TEST(AbbContact, TiltedCollarGapByHand) {
  // phi = 1e-3 rad about x: dZ_ag = 0.12 sin(1e-3) = 1.19999998e-4 m; Z_eff = 0.3e-3 - dZ_ag.
  // At Z_r = 0.2e-3 the collar edge penetrates p = 0.2e-3 - 1.80000002e-4 = 1.99999998e-5 m:
  // F_N = 2e8 p = 3999.99996 N (static, no rates).
  AbbKinematics k;
  k.z = 0.2e-3;
  k.tilt = {1e-3, 0};
  const AbbLoads l = EvaluateAbb(Ring(), k);
  const double p = 0.2e-3 - (0.3e-3 - 0.12 * std::sin(1e-3));
  EXPECT_TRUE(testing::IsNear(l.normal_force, 2e8 * p, 1e-12));
  EXPECT_TRUE(testing::IsNear(l.axial_force, -2e8 * p, 1e-12));  // pushes the rotor back (-z)
  // Eq. (5): |M| = F_N R (times phi / hypot(phi, 1e-7): the documented regularisation, 5e-9
  // here), restoring (opposes the tilt).
  const double reg = 1e-3 / std::hypot(1e-3, kAbbTiltRegularisation);
  EXPECT_TRUE(testing::IsNear(l.lateral.tail<2>().norm(), 2e8 * p * 0.12 * reg, 1e-12));
  EXPECT_GT(reg, 1 - 1e-8);
  EXPECT_LT(l.lateral.tail<2>().dot(k.tilt), 0.0);
  // Untilted, the same Z_r is 0.1 mm short of the face: no contact.
  k.tilt = {0, 0};
  EXPECT_EQ(EvaluateAbb(Ring(), k).normal_force, 0.0);
}

TEST(AbbContact, DampingTermUsesRateOfPenetration) {
  // d/dt(Z_r - Z_eff) = z' + R cos(phi) phi'.
  AbbKinematics k;
  k.z = 0.25e-3;
  k.tilt = {0, 1e-3};
  k.tilt_rate = {0, 0.01};
  k.z_rate = 0.002;
  const AbbLoads l = EvaluateAbb(Ring(), k);
  const double p = 0.25e-3 - (0.3e-3 - 0.12 * std::sin(1e-3));
  const double pd = 0.002 + 0.12 * std::cos(1e-3) * 0.01;
  EXPECT_TRUE(testing::IsNear(l.normal_force, 2e8 * p + 5e3 * pd, 1e-12));
  EXPECT_TRUE(testing::IsNear(l.damping_power, 5e3 * pd * pd, 1e-12));
}

TEST(AbbContact, NeverTensile) {
  // Separating fast: elastic + damping < 0 -> clamped at 0.
  AbbKinematics k;
  k.z = 0.301e-3;
  k.z_rate = -10;
  EXPECT_EQ(EvaluateAbb(Ring(), k).normal_force, 0.0);
}

TEST(AbbContact, BrakingTorqueAndFriction) {
  // Eqs. (3)-(4): M_break = mu F_N R opposing the spin (tanh(Omega R / v0) = 1 here).
  AbbKinematics k;
  k.z = 0.31e-3;  // 10 um penetration, untilted
  k.spin = 600;
  const AbbLoads l = EvaluateAbb(Ring(), k);
  const double fn = 2e8 * 1e-5;
  EXPECT_TRUE(testing::IsNear(l.normal_force, fn, 1e-12));
  EXPECT_TRUE(testing::IsNear(l.spin_torque, -0.1 * fn * 0.12, 1e-12));
  EXPECT_TRUE(testing::IsNear(l.friction_power, 0.1 * fn * 0.12 * 600, 1e-12));
  k.spin = -600;
  EXPECT_TRUE(testing::IsNear(EvaluateAbb(Ring(), k).spin_torque, 0.1 * fn * 0.12, 1e-12));
  // Untilted ring: resultant on the axis, no moment and no net lateral friction.
  EXPECT_LT(l.lateral.norm(), 1e-9 * fn);
}

TEST(AbbContact, RingFrictionDissipatesForAnyMotion) {
  // Friction power >= 0 for tilted and untilted rings under lateral sliding in every direction,
  // both spin senses and both faces; and eq. (4) holds exactly for pure spin when tilted.
  AxialBackupBearingSpec s = Ring();
  s.side = AxialBackupBearingSpec::Side::kBoth;
  for (double tilt : {0.0, 1e-8, 1e-4}) {
    for (double z : {0.31e-3, -0.31e-3}) {
      for (double spin : {600.0, -50.0, 0.0}) {
        for (int a = 0; a < 12; ++a) {
          AbbKinematics k;
          k.z = z;
          k.tilt = {tilt * std::cos(0.3), tilt * std::sin(0.3)};
          k.spin = spin;
          k.lateral_rate = 5.0 * Eigen::Vector2d(std::cos(a * 0.5236), std::sin(a * 0.5236));
          const AbbLoads l = EvaluateAbb(s, k);
          ASSERT_GT(l.normal_force, 0.0);
          EXPECT_GE(l.friction_power, -1e-9 * l.normal_force) << tilt << " " << z << " " << spin;
        }
      }
    }
  }
  AbbKinematics k;
  k.z = 0.31e-3;
  k.tilt = {0, 1e-4};
  k.spin = 600;
  const AbbLoads l = EvaluateAbb(s, k);
  EXPECT_TRUE(testing::IsNear(l.spin_torque, -0.1 * l.normal_force * 0.12, 1e-9));
}

TEST(AbbContact, TwoSidedCentres) {
  AxialBackupBearingSpec s = Ring();
  s.side = AxialBackupBearingSpec::Side::kBoth;
  AbbKinematics k;
  k.z = 0.31e-3;
  EXPECT_TRUE(testing::IsNear(EvaluateAbb(s, k).axial_force, -2e8 * 1e-5, 1e-12));
  k.z = -0.31e-3;
  EXPECT_TRUE(testing::IsNear(EvaluateAbb(s, k).axial_force, 2e8 * 1e-5, 1e-12));
  k.z = 0;
  EXPECT_EQ(EvaluateAbb(s, k).normal_force, 0.0);
  // A -z-only bearing ignores a +z excursion.
  s.side = AxialBackupBearingSpec::Side::kMinus;
  k.z = 0.31e-3;
  EXPECT_EQ(EvaluateAbb(s, k).normal_force, 0.0);
}

TEST(AbbContact, PadsShareLoadAndFollowTilt) {
  AxialBackupBearingSpec s = Ring();
  s.pads = 4;  // at 0, 90, 180, 270 deg
  AbbKinematics k;
  k.z = 0.31e-3;
  double pads[4];
  AbbLoads l = EvaluateAbb(s, k, pads);
  for (double f : pads) EXPECT_TRUE(testing::IsNear(f, 2e8 / 4 * 1e-5, 1e-12));
  EXPECT_TRUE(testing::IsNear(l.normal_force, 2e8 * 1e-5, 1e-12));
  EXPECT_LT(l.lateral.tail<2>().norm(), 1e-9);
  // Tilt thy = 5e-5 rad: the face point at angle a moves by R (thx sin a - thy cos a), so the pad
  // at 180 deg closes by R thy = 6 um, the one at 0 deg opens by 6 um.
  k.tilt = {0, 5e-5};
  l = EvaluateAbb(s, k, pads);
  const double kp = 2e8 / 4;
  EXPECT_TRUE(testing::IsNear(pads[0], kp * (1e-5 - 6e-6), 1e-9));
  EXPECT_TRUE(testing::IsNear(pads[1], kp * 1e-5, 1e-9));
  EXPECT_TRUE(testing::IsNear(pads[2], kp * (1e-5 + 6e-6), 1e-9));
  EXPECT_TRUE(testing::IsNear(pads[3], kp * 1e-5, 1e-9));
  // Restoring moment about y: -(pad2 - pad0) R = -kp 12e-6 0.12.
  EXPECT_TRUE(testing::IsNear(l.lateral(3), -kp * 12e-6 * 0.12, 1e-9));
  EXPECT_LT(l.lateral.tail<2>().dot(k.tilt), 0.0);
}

TEST(AbbContact, PadFrictionBrakesSpin) {
  AxialBackupBearingSpec s = Ring();
  s.pads = 6;
  AbbKinematics k;
  k.z = 0.31e-3;
  k.spin = 600;
  const AbbLoads l = EvaluateAbb(s, k);
  // Each pad: friction mu F_i along -tangent at radius R: total torque -mu F_N R; lateral sums to
  // 0.
  EXPECT_TRUE(testing::IsNear(l.spin_torque, -0.1 * 2e8 * 1e-5 * 0.12, 1e-9));
  EXPECT_LT(l.lateral.head<2>().norm(), 1e-9 * 2e3);
}

}  // namespace
}  // namespace touchdown::sim
