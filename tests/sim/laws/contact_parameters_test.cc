// Known-answer tests of the contact-parameter helpers (docs/validation.md, contact parameters).
#include "touchdown/sim/contact_parameters.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>

#include "touchdown/core/error.h"
#include "touchdown/sim/model.h"
#include "touchdown/sim/problem_loader.h"
#include "util/test_util.h"

namespace touchdown::sim {
namespace {

using testing::IsNear;
using testing::SourcePath;
constexpr double kPi = std::numbers::pi;

// Steel journal in a steel bore: E 200 GPa, nu 0.3, R1 = 50 mm, 0.1 mm radial clearance,
// L = 50 mm.
JournalInBore SteelPair() {
  JournalInBore c;
  c.journal_radius = 0.05;
  c.bore_radius = 0.0501;
  c.length = 0.05;
  c.journal = {200e9, 0.3};
  c.bore = {200e9, 0.3};
  return c;
}

TEST(ContactParameters, LineContactDeflectionMatchesHandCalculation) {
  // By hand, F = 10 kN:
  //   E*  = 200e9 / (2 (1 - 0.09))                    = 1.0989e11 Pa
  //   R'  = 0.05 * 0.0501 / 1e-4                      = 25.05 m
  //   b   = sqrt(4 * 1e4 * 25.05 / (pi * 0.05 * 1.0989e11)) = sqrt(5.8048e-5) = 7.6189e-3 m
  //   journal: 2 ln(4 * 0.05 / b) - 1   = 2 ln(26.250) - 1 = 5.5354
  //   bore:    2 ln(4 * 0.0501 / b) - 1 = 2 ln(26.303) - 1 = 5.5394
  //   delta = 1e4 / (pi * 0.05) * 0.91 / 200e9 * (5.5354 + 5.5394)
  //         = 63662 * 4.55e-12 * 11.0748 = 3.2079e-6 m
  // Five significant digits by hand: tolerance 5e-5.
  const JournalInBore c = SteelPair();
  EXPECT_TRUE(IsNear(ContactModulus(c.journal, c.bore), 1.0989e11, 5e-5));
  EXPECT_TRUE(IsNear(RelativeRadius(c), 25.05, 1e-12));
  EXPECT_TRUE(IsNear(LineContactHalfWidth(c, 1e4), 7.6189e-3, 5e-5));
  EXPECT_TRUE(IsNear(LineContactDeflection(c, 1e4), 3.2079e-6, 5e-5));
  // Secant stiffness 1e4 / 3.2079e-6 = 3.1173e9 N/m.
  EXPECT_TRUE(IsNear(LineContactSecantStiffness(c, 1e4), 3.1173e9, 5e-5));
}

TEST(ContactParameters, EqualMaterialsReduceToTheInternalContactForm) {
  // Pereira, Ramalho, Ambrosio (2011), "Johnson" internal contact, equal materials:
  // delta = F / (pi L E*) (ln(4 pi L E* (R2 - R1) / F) - 1). Algebraically identical to the
  // two-body sum (16 R' (R2 - R1) / b^2 = 16 R1 R2 / b^2), so only round-off separates them.
  const JournalInBore c = SteelPair();
  const double es = ContactModulus(c.journal, c.bore);
  for (double f : {1e2, 1e3, 1e4, 1e5}) {
    const double ref =
        f / (kPi * c.length * es) *
        (std::log(4 * kPi * c.length * es * (c.bore_radius - c.journal_radius) / f) - 1);
    EXPECT_TRUE(IsNear(LineContactDeflection(c, f), ref, 1e-12)) << f;
  }
}

TEST(ContactParameters, ForceInvertsDeflectionAndTangentIsTheSlope) {
  JournalInBore c = SteelPair();
  c.bore = {110e9, 0.34};  // bronze bush: the two bodies' terms differ
  for (double f : {5e2, 1e4, 5e4}) {
    const double d = LineContactDeflection(c, f);
    EXPECT_TRUE(IsNear(LineContactForce(c, d), f, 1e-10)) << f;
    // Central difference of delta(F) over +-1e-4 F: truncation ~ (1e-4)^2 relative.
    const double h = 1e-4 * f;
    const double slope =
        2 * h / (LineContactDeflection(c, f + h) - LineContactDeflection(c, f - h));
    EXPECT_TRUE(IsNear(LineContactTangentStiffness(c, f), slope, 1e-6)) << f;
    // The law stiffens: the tangent exceeds the secant (local exponent d ln F / d ln delta > 1).
    EXPECT_GT(LineContactTangentStiffness(c, f), LineContactSecantStiffness(c, f));
  }
  EXPECT_EQ(LineContactDeflection(c, 0), 0.0);
  EXPECT_EQ(LineContactForce(c, 0), 0.0);
}

TEST(ContactParameters, RefusesWhatTheFormulaDoesNotCover) {
  JournalInBore c = SteelPair();
  EXPECT_THROW(LineContactDeflection(c, -1), InputError);
  // b > R1 / 2: F > pi L E* R1^2 / (16 R') = pi 0.05 1.0989e11 0.0025 / (16 25.05) = 1.077e5 N.
  EXPECT_NO_THROW(LineContactDeflection(c, 1.07e5));
  EXPECT_THROW(LineContactDeflection(c, 1.09e5), InputError);
  EXPECT_THROW(LineContactForce(c, 1.0), InputError);  // 1 m of approach
  c.bore_radius = c.journal_radius;
  EXPECT_THROW(RelativeRadius(c), InputError);
  c = SteelPair();
  c.journal.poisson_ratio = 0.5;
  EXPECT_THROW(ContactModulus(c.journal, c.bore), InputError);
  EXPECT_THROW(DampingRatioFromRestitution(0), InputError);
  EXPECT_THROW(DampingRatioFromClampedRestitution(1.01), InputError);
  EXPECT_THROW(SeriesStiffness({1e9, 0}), InputError);
}

TEST(ContactParameters, SeriesStiffnessAndEffectiveMass) {
  constexpr double kInf = std::numeric_limits<double>::infinity();
  EXPECT_DOUBLE_EQ(SeriesStiffness({2e9, 2e9}), 1e9);
  EXPECT_DOUBLE_EQ(SeriesStiffness({1e9, 2e9, 2e9}), 5e8);
  EXPECT_DOUBLE_EQ(SeriesStiffness({3e9, 6e9}), 2e9);  // 1/(1/3 + 1/6) = 2
  EXPECT_DOUBLE_EQ(SeriesStiffness({1e9, kInf}), 1e9);
  EXPECT_DOUBLE_EQ(LayerStiffness(110e9, 0.01, 0.01), 110e9);
  EXPECT_DOUBLE_EQ(EffectiveMass(30, 30), 15);
  EXPECT_DOUBLE_EQ(EffectiveMass(2389, kInf), 2389);
}

TEST(ContactParameters, TextbookRestitutionRoundTrip) {
  for (double e : {0.3, 0.5, 0.7, 0.9, 0.99}) {
    const double z = DampingRatioFromRestitution(e);
    EXPECT_TRUE(IsNear(std::exp(-kPi * z / std::sqrt(1 - z * z)), e, 1e-13)) << e;
  }
  EXPECT_TRUE(IsNear(DampingRatioFromRestitution(0.7), 0.11281, 1e-4));  // as turbo_2400kg_stiff
  EXPECT_DOUBLE_EQ(ContactDamping(0.1, 1e8, 100), 2 * 0.1 * 1e5);
}

// Independent reference: RK4 of d'' + 2 z d' + d = 0 (w_n = 1), d(0) = 0, d'(0) = 1, until the
// clamped force d + 2 z d' reaches 0 (linear interpolation in the last step); e = |d'|.
double Rk4ClampedRestitution(double z) {
  const double h = 1e-5;
  double d = 0, v = 1;
  auto acc = [z](double dd, double vv) { return -2 * z * vv - dd; };
  for (int i = 0; i < 1000000; ++i) {
    const double k1d = v, k1v = acc(d, v);
    const double k2d = v + 0.5 * h * k1v, k2v = acc(d + 0.5 * h * k1d, v + 0.5 * h * k1v);
    const double k3d = v + 0.5 * h * k2v, k3v = acc(d + 0.5 * h * k2d, v + 0.5 * h * k2v);
    const double k4d = v + h * k3v, k4v = acc(d + h * k3d, v + h * k3v);
    const double dn = d + h / 6 * (k1d + 2 * k2d + 2 * k3d + k4d);
    const double vn = v + h / 6 * (k1v + 2 * k2v + 2 * k3v + k4v);
    const double f0 = d + 2 * z * v, f1 = dn + 2 * z * vn;
    if (i > 0 && f0 > 0 && f1 <= 0) {
      const double s = f0 / (f0 - f1);
      return std::abs(v + s * (vn - v));
    }
    d = dn;
    v = vn;
  }
  return -1;
}

TEST(ContactParameters, ClampedRestitutionMatchesIntegrationAndInverts) {
  for (double z : {0.0, 0.05, 0.1128, 0.2, 0.4, 0.6, 0.8}) {
    // RK4 at h = 1e-5: error ~1e-12; linear interpolation of the crossing: ~h^2 = 1e-10.
    EXPECT_NEAR(ClampedRestitution(z), Rk4ClampedRestitution(z), 1e-8) << z;
  }
  // The clamped contact lets go earlier: e = 0.718 at the textbook zeta for 0.7.
  EXPECT_NEAR(ClampedRestitution(0.1128), 0.718, 5e-4);
  for (double e : {0.5, 0.7, 0.8, 0.95}) {
    const double z = DampingRatioFromClampedRestitution(e);
    EXPECT_NEAR(ClampedRestitution(z), e, 1e-12) << e;
    EXPECT_GT(z, DampingRatioFromRestitution(e)) << e;
  }
}

// problems/turbo_2400kg_hertz.yaml quotes its contact values rounded to two digits; they must
// be the derivation of its header (docs/physics.md), within that rounding (1.5 %).
TEST(ContactParameters, TurboHertzProblemMatchesDerivation) {
  const ProblemSpec p = LoadProblem(SourcePath("problems/turbo_2400kg_hertz.yaml"));
  const auto rotor = AssembleRotor(p);
  const double steel_nu = 211e9 / (2 * 81.2e9) - 1;
  const double zeta = DampingRatioFromClampedRestitution(0.7);
  ASSERT_EQ(p.backup_bearings.size(), 2u);
  const double span = p.backup_bearings[1].at - p.backup_bearings[0].at;
  for (int i = 0; i < 2; ++i) {
    const BackupBearingSpec& bb = p.backup_bearings[i];
    JournalInBore c;
    c.journal_radius = bb.journal_radius;
    c.bore_radius = bb.journal_radius + bb.clearance;
    c.length = 0.09;
    c.journal = {211e9, steel_nu};
    c.bore = {110e9, 0.34};
    const double k = LineContactSecantStiffness(c, 5e4);
    EXPECT_TRUE(IsNear(bb.contact.stiffness, k, 0.015)) << bb.name << " " << k;
    // The BB's static share of the rotor mass (lever rule about the other BB).
    const double other = p.backup_bearings[1 - i].at;
    const double share = rotor->mass.mass * std::abs(other - rotor->mass.cg) / span;
    const double m = EffectiveMass(bb.housing.mass, share);
    EXPECT_TRUE(IsNear(bb.contact.damping, ContactDamping(zeta, k, m), 0.015)) << bb.name;
  }
  ASSERT_EQ(p.axial_backup_bearings.size(), 1u);
  const AxialBackupBearingSpec& abb = p.axial_backup_bearings[0];
  const double ring = LayerStiffness(110e9, 2 * kPi * abb.radius * 0.02, 0.01);
  const double k_abb = SeriesStiffness({ring, 2e9});
  EXPECT_TRUE(IsNear(abb.stiffness, k_abb, 0.015)) << k_abb;
  EXPECT_TRUE(IsNear(abb.damping, ContactDamping(zeta, k_abb, rotor->mass.mass), 0.015));
}

}  // namespace
}  // namespace touchdown::sim
