// Hand-calculation tests of the radial backup bearing law (bb_contact.h): normal force, its
// damping and clamp, friction direction and regularisation, torques on rotor and race, powers,
// and elastic force = gradient of the elastic energy.
#include "touchdown/sim/bb_contact.h"

#include <cmath>

#include "util/test_util.h"

namespace touchdown::sim {
namespace {

using touchdown::testing::IsNear;

BackupBearingSpec Bush() {
  BackupBearingSpec s;
  s.name = "BB1";
  s.clearance = 0.25e-3;
  s.journal_radius = 0.09;
  s.contact = {ContactSpec::Law::kLinear, 5e8, 5e3};
  s.friction = 0.15;
  s.friction_velocity = 1e-3;
  return s;
}

TEST(BbContact, GapIsMinusThePenetrationWithItsRate) {
  // r = (0.2, -0.2) mm: |r| = 0.28284 mm, gap = c - |r| = -32.84 um (in contact, as the law
  // says); rate = -n . r' with n = r / |r|.
  BbKinematics k;
  k.rel = {0.2e-3, -0.2e-3};
  k.rel_rate = {0.3, 0.1};
  const BbGap g = BbContactGap(Bush(), k);
  EXPECT_NEAR(g.gap, 0.25e-3 - std::sqrt(2) * 0.2e-3, 1e-18);
  EXPECT_NEAR(g.rate, -(0.3 - 0.1) / std::sqrt(2), 1e-15);
  EXPECT_NEAR(EvaluateBb(Bush(), k).penetration, -g.gap, 1e-18);
  EXPECT_TRUE(EvaluateBb(Bush(), k).in_contact);
  k.rel = {0, 0};  // centred: no direction, rate 0
  EXPECT_EQ(BbContactGap(Bush(), k).rate, 0.0);
  EXPECT_EQ(BbContactGap(Bush(), k).gap, 0.25e-3);
}

TEST(BbContact, OutOfContactGivesNothing) {
  BbKinematics k;
  k.rel = {0.1e-3, -0.2e-3};  // |r| = 0.2236 mm < c
  k.rel_rate = {1, 1};
  k.spin = 600;
  const BbLoads l = EvaluateBb(Bush(), k);
  EXPECT_FALSE(l.in_contact);
  EXPECT_EQ(l.normal_force, 0.0);
  EXPECT_EQ(l.force.norm(), 0.0);
  EXPECT_EQ(l.spin_torque, 0.0);
  EXPECT_NEAR(l.penetration, std::hypot(0.1e-3, 0.2e-3) - 0.25e-3, 1e-18);
}

// Journal at the bottom (r = (0, -c - 10 um)), sinking at 0.01 m/s, spinning +z at 600 rad/s:
// delta = 1e-5 m, delta' = 0.01 m/s, F_N = 5e8 * 1e-5 + 5e3 * 0.01 = 5050 N along +y on the
// rotor; n = (0, -1), t = (1, 0); slip = t.r' + Omega R_j = 0 + 54 m/s >> v0, so mu_eff = 0.15
// tanh(54000) = 0.15 and the friction on the rotor is -0.15 * 5050 * t = -757.5 N in x.
TEST(BbContact, LinearLawByHand) {
  const BackupBearingSpec s = Bush();
  BbKinematics k;
  k.rel = {0, -(s.clearance + 1e-5)};
  k.rel_rate = {0, -0.01};
  k.spin = 600;
  const BbLoads l = EvaluateBb(s, k);
  ASSERT_TRUE(l.in_contact);
  EXPECT_TRUE(IsNear(l.penetration, 1e-5, 1e-9));
  EXPECT_TRUE(IsNear(l.normal_force, 5050, 1e-12));
  EXPECT_TRUE(IsNear(l.force(0), -757.5, 1e-12));
  EXPECT_TRUE(IsNear(l.force(1), 5050, 1e-12));
  EXPECT_TRUE(IsNear(l.spin_torque, -0.09 * 757.5, 1e-12));  // brakes +Omega
  EXPECT_TRUE(IsNear(l.race_torque, (0.09 + 0.25e-3) * 757.5, 1e-12));
  EXPECT_TRUE(IsNear(l.friction_power, 757.5 * 54, 1e-12));
  EXPECT_TRUE(IsNear(l.damping_power, 5e3 * 0.01 * 0.01, 1e-9));  // (F_N - F_el) delta'
}

TEST(BbContact, HertzLawAndTensileClamp) {
  BackupBearingSpec s = Bush();
  s.contact = {ContactSpec::Law::kHertz, 5e9, 1e4};
  BbKinematics k;
  k.rel = {s.clearance + 4e-6, 0};  // delta = 4 um: F_el = 5e9 * (4e-6)^1.5 = 40 N
  EXPECT_TRUE(IsNear(EvaluateBb(s, k).normal_force, 40, 1e-9));
  k.rel_rate = {-0.01, 0};  // separating: F_el + C delta' = 40 - 100 < 0, clamped
  const BbLoads l = EvaluateBb(s, k);
  EXPECT_TRUE(l.in_contact);
  EXPECT_EQ(l.normal_force, 0.0);
  EXPECT_EQ(l.force.norm(), 0.0);
  EXPECT_TRUE(IsNear(l.damping_power, -40 * -0.01, 1e-9));  // (0 - F_el) delta'
}

// The slip decides the friction's sign and size: a race spinning with the journal
// (omega_r (R_j + c) = Omega R_j) leaves no slip and no friction; slip of v0 gives tanh(1).
TEST(BbContact, FrictionFollowsTheRegularisedSlip) {
  const BackupBearingSpec s = Bush();
  BbKinematics k;
  k.rel = {0, -(s.clearance + 1e-5)};
  k.spin = 600;
  k.race_speed = 600 * 0.09 / (0.09 + 0.25e-3);
  BbLoads l = EvaluateBb(s, k);
  EXPECT_NEAR(l.force(0), 0.0, 1e-9);
  EXPECT_NEAR(l.friction_power, 0.0, 1e-9);
  k.race_speed = 0;
  k.spin = -1e-3 / 0.09;  // slip -v0: friction pushes the rotor surface along +t
  l = EvaluateBb(s, k);
  EXPECT_TRUE(IsNear(l.force(0), 0.15 * std::tanh(1.0) * 5000, 1e-12));
  EXPECT_GT(l.friction_power, 0.0);
  EXPECT_GT(l.spin_torque, 0.0);  // opposes the negative spin
}

// F_el is the derivative of the elastic energy (central differences), for both laws.
TEST(BbContact, ElasticForceIsTheEnergyGradient) {
  for (ContactSpec::Law law : {ContactSpec::Law::kLinear, ContactSpec::Law::kHertz}) {
    const ContactSpec c{law, 3e9, 0};
    for (double delta : {1e-7, 3e-6, 2e-5}) {
      const double h = 1e-4 * delta;
      const double grad = (BbElasticEnergy(c, delta + h) - BbElasticEnergy(c, delta - h)) / (2 * h);
      EXPECT_TRUE(IsNear(grad, BbElasticForce(c, delta), 1e-7)) << delta;
    }
    EXPECT_EQ(BbElasticEnergy(c, -1e-6), 0.0);
    EXPECT_EQ(BbElasticForce(c, -1e-6), 0.0);
  }
}

}  // namespace
}  // namespace touchdown::sim
