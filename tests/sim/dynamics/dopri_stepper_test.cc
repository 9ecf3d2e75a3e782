// The Boost.Odeint dopri5 SegmentStepper (sim/src/dynamics/dopri_stepper.cc): dense output, and its
// count of rejected trial steps, which the contact-event benchmarks rely on (docs/performance.md).
#include <cmath>
#include <vector>

#include "dynamics/segment_stepper.h"
#include "util/test_util.h"

namespace touchdown::sim {
namespace {

StepperSettings Settings(double rtol) {
  StepperSettings s;
  s.atol = {1e-12};
  s.rtol = rtol;
  s.max_step = 0.1;
  s.first_step = 1e-3;
  return s;
}

TEST(DopriStepper, SmoothProblemDenseOutputAndFewRejections) {
  // x' = -x from 1: x = exp(-t); the dense output inside the last step agrees to the tolerance.
  long evaluations = 0;
  auto st = MakeDopriStepper(
      [&](const double* x, double* dx, double) {
        ++evaluations;
        dx[0] = -x[0];
      },
      Settings(1e-10), {1.0}, 0.0);
  long accepted = 0;
  while (st->time() < 2) {
    st->Step();
    ++accepted;
  }
  std::vector<double> x(1);
  const double t = 0.5 * (st->previous_time() + st->time());
  st->StateAt(t, &x);
  EXPECT_NEAR(x[0], std::exp(-t), 1e-9);
  // Every trial costs 6 evaluations after the first derivative (FSAL).
  EXPECT_EQ((evaluations - 1) % 6, 0);
  EXPECT_EQ(st->rejected_steps(), (evaluations - 1) / 6 - accepted);
  EXPECT_LE(st->rejected_steps(), 2);
}

TEST(DopriStepper, JumpInTheRightHandSideIsRejectedUntilResolved) {
  // x' = 0 before t = 0.3, 1e3 after: the step across the jump fails the error test until it
  // is small; the count sees those rejections.
  long evaluations = 0;
  auto st = MakeDopriStepper(
      [&](const double*, double* dx, double t) {
        ++evaluations;
        dx[0] = t < 0.3 ? 0.0 : 1e3;
      },
      Settings(1e-8), {0.0}, 0.0);
  long accepted = 0;
  while (st->time() < 1) {
    st->Step();
    ++accepted;
  }
  EXPECT_EQ(st->rejected_steps(), (evaluations - 1) / 6 - accepted);
  EXPECT_GE(st->rejected_steps(), 3);
  EXPECT_NEAR(st->state()[0], 1e3 * (st->time() - 0.3), 1e-4);
}

}  // namespace
}  // namespace touchdown::sim
