// Rotor statics (rotor_statics.h) against Euler-Bernoulli closed forms on a slender uniform
// beam: simply supported and propped-cantilever under its own weight.
#include "touchdown/sim/rotor_statics.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "touchdown/sim/model.h"
#include "touchdown/sim/problem_loader.h"

namespace touchdown::sim {
namespace {

// L = 1 m, d = 10 mm: the shear parameter 12 EI / (kappa G A L^2) is about 2e-4, so the
// Euler-Bernoulli closed forms hold to about that (the Timoshenko elements add the shear
// flexibility); the tolerances below are 5e-4 relative.
constexpr double kL = 1.0, kD = 0.01, kE = 211e9, kRho = 7810, kG = 9.81;

std::shared_ptr<const Rotor> Beam() {
  return AssembleRotor(LoadProblemFromString(R"(
name: beam
rotor:
  material: {E: 211e9, G: 81.2e9, rho: 7810}
  shaft:
    - {length: 1.0, od: 0.01, elements: 20}
speed_rpm: 0
)",
                                             "beam.yaml"));
}

double WeightPerLength() { return kRho * M_PI * kD * kD / 4 * kG; }  // N/m
double EI() { return kE * M_PI * std::pow(kD, 4) / 64; }             // N m^2

TEST(RotorStatics, SimplySupportedBeamUnderItsWeight) {
  const auto rotor = Beam();
  const int a = rotor->NodeAt(0), b = rotor->NodeAt(kL), mid = rotor->NodeAt(kL / 2);
  const double k = 1e12;  // N/m: support deflection w L / 2 / k ~ 3e-12 m, negligible
  const RotorStaticsResult r = SolveRotorStatics(*rotor, {{a, k}, {b, k}}, {}, {0, -kG});
  const double w = WeightPerLength();
  // Each support carries half the weight, upward.
  EXPECT_NEAR(r.reaction[0].y(), w * kL / 2, 1e-9 * w * kL);
  EXPECT_NEAR(r.reaction[1].y(), w * kL / 2, 1e-9 * w * kL);
  EXPECT_NEAR(r.reaction[0].x(), 0, 1e-12);
  // Mid-span deflection 5 w L^4 / (384 EI), downward.
  const double expected = -5 * w * std::pow(kL, 4) / (384 * EI());
  EXPECT_NEAR(r.q(4 * mid + 1), expected, 5e-4 * std::abs(expected));
  std::printf("mid-span deflection: relative error %.2e\n", r.q(4 * mid + 1) / expected - 1);
}

TEST(RotorStatics, ProppedCantileverHoldingMoment) {
  const auto rotor = Beam();
  const int a = rotor->NodeAt(0), b = rotor->NodeAt(kL);
  const double k = 1e12;
  // Tilt held at zero at z = 0 (with a support there): the holding moment is w L^2 / 8, the
  // prop at z = L carries 3 w L / 8, the clamped end 5 w L / 8.
  const RotorStaticsResult r = SolveRotorStatics(*rotor, {{a, k}, {b, k}}, {a}, {0, -kG});
  const double w = WeightPerLength();
  ASSERT_EQ(r.holding.size(), 1u);
  EXPECT_NEAR(r.holding[0].norm(), w * kL * kL / 8, 5e-4 * w * kL * kL / 8);
  std::printf("holding moment: relative error %.2e\n", r.holding[0].norm() / (w * kL * kL / 8) - 1);
  EXPECT_NEAR(r.reaction[1].y(), 3 * w * kL / 8, 5e-4 * w * kL);
  EXPECT_NEAR(r.reaction[0].y(), 5 * w * kL / 8, 5e-4 * w * kL);
  EXPECT_NEAR(r.q(4 * a + 2), 0, 1e-15);  // the clamp holds
  EXPECT_NEAR(r.q(4 * a + 3), 0, 1e-15);
  // Without the clamp the end tilts by w L^3 / (24 EI) and nothing holds it.
  const RotorStaticsResult f = SolveRotorStatics(*rotor, {{a, k}, {b, k}}, {}, {0, -kG});
  const double tilt = std::hypot(f.q(4 * a + 2), f.q(4 * a + 3));
  EXPECT_NEAR(tilt, w * std::pow(kL, 3) / (24 * EI()), 5e-4 * w * std::pow(kL, 3) / (24 * EI()));
  std::printf("free end tilt: relative error %.2e\n",
              tilt / (w * std::pow(kL, 3) / (24 * EI())) - 1);
}

}  // namespace
}  // namespace touchdown::sim
