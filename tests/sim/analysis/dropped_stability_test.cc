// The dropped equilibrium and its linear stability (dropped_stability.h) on a rotor whose
// post-drop equations are linear (linear supports, no contact within reach): the equilibrium
// is the linear static deflection (rotor_statics.h) and the eigenvalues are the damped modes
// of the modal analysis (modal_analysis.h).
#include "touchdown/sim/dropped_stability.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "touchdown/core/error.h"
#include "touchdown/sim/modal_analysis.h"
#include "touchdown/sim/model.h"
#include "touchdown/sim/problem_loader.h"
#include "touchdown/sim/rotor_statics.h"
#include "util/test_util.h"

namespace touchdown::sim {
namespace {

// A shaft on two damped linear supports; its radial AMB fails at the drop and the BB clearance
// (5 mm) is never reached, so after the drop only the supports carry it laterally (the axial AMB
// stays on: a free axial position would be a zero eigenvalue).
constexpr const char* kLinearRotor = R"(
name: linear
rotor:
  material: {E: 211e9, G: 81.2e9, rho: 7810}
  shaft:
    - {length: 1.0, od: 0.05, elements: 8}
  disks:
    D1: {at: 0.5, od: 0.25, id: 0.05, width: 0.05}
  reduction: full
supports:
  S1: {at: 0.0, kxx: 2e6, kyy: 2e6, cxx: 300, cyy: 300}
  S2: {at: 1.0, kxx: 2e6, kyy: 2e6, cxx: 300, cyy: 300}
magnetic_bearings:
  AMB1: {type: radial, at: 0.25, stiffness: 1e6, damping: 1e3}
  AAMB: {type: axial, at: 0.0, stiffness: 1e7, damping: 1e3}
backup_bearings:
  BB1: {type: sliding, at: 0.75, clearance: 5e-3, journal_radius: 0.025,
        contact: {law: linear, stiffness: 1e8, damping: 1e3}, friction: 0.1}
loads:
  gravity: [0, -9.81, 0]
speed_rpm: 3000
drop: {time: 0.01, fail: [AMB1]}
)";

TEST(DroppedStability, LinearRotorMatchesStaticsAndModes) {
  const auto model = AssembleModel(LoadProblemFromString(kLinearRotor, "linear.yaml"));
  const DroppedStabilitySummary d = AnalyzeDroppedStability(*model);
  ASSERT_TRUE(d.converged) << d.termination;
  EXPECT_EQ(d.termination, "converged");
  // Equilibrium: the static deflection on the two supports.
  const RotorStaticsResult s = SolveRotorStatics(
      *model->structure, {{model->NodeAt(0.0), 2e6}, {model->NodeAt(1.0), 2e6}}, {}, {0, -9.81});
  const int mid = model->NodeAt(0.5);
  ASSERT_GT(std::abs(s.q(4 * mid + 1)), 1e-5);  // about 0.1 mm
  const Eigen::MatrixXd rows = model->reduced.NodeRows(mid);
  const int n = model->reduced_dofs;
  Eigen::VectorXd q(n);
  for (int i = 0; i < n; ++i) q(i) = d.state[i];
  const double y = (rows * q)(1);
  EXPECT_NEAR(y, s.q(4 * mid + 1), 1e-6 * std::abs(s.q(4 * mid + 1)));
  EXPECT_EQ(d.bb_force.at(0), 0.0);  // the BB is not touched
  // Eigenvalues: the least stable is the least damped lateral mode of the modal analysis.
  ModalOptions mo;
  mo.include_amb = false;
  mo.max_modes = 40;
  const std::vector<Mode> modes = ComputeModes(*model, 3000, mo);
  double best = -1e300, best_wd = 0;
  for (const Mode& m : modes) {
    if (m.kind != ModeKind::kLateral) continue;
    const double wn = 2 * M_PI * m.natural_frequency_hz;
    if (-m.damping_ratio * wn > best) {
      best = -m.damping_ratio * wn;
      best_wd = 2 * M_PI * m.frequency_hz;
    }
  }
  EXPECT_LT(d.least_stable.real(), 0);
  // The Jacobian is a central difference (relative step 1e-7): its rounding perturbs every
  // eigenvalue by about 1e-7 of its modulus, which is 100 times the real part here.
  const double modulus = std::hypot(best, best_wd);
  EXPECT_NEAR(d.least_stable.real(), best, 1e-6 * modulus);
  EXPECT_NEAR(std::abs(d.least_stable.imag()), best_wd, 1e-6 * modulus);
  std::printf(
      "least stable: %.8g %+.8gi (modal analysis %.8g, %.8g); equilibrium y %.6e m "
      "(statics %.6e)\n",
      d.least_stable.real(), d.least_stable.imag(), best, best_wd, y, s.q(4 * mid + 1));
}

TEST(DroppedStability, UnbalanceIsAnInputError) {
  std::string yaml = kLinearRotor;
  yaml.replace(yaml.find("loads:\n"), 7,
               "loads:\n  unbalance:\n    U1: {at: 0.5, amount: 1e-4, phase_deg: 0}\n");
  const auto model = AssembleModel(LoadProblemFromString(yaml, "linear.yaml"));
  TD_EXPECT_THROW_WITH(AnalyzeDroppedStability(*model), InputError, "loads.unbalance.U1",
                       "periodic, not static", "Set it to 0");
}

TEST(DroppedStability, OptionsValidity) {
  std::string why;
  EXPECT_TRUE(DroppedStabilityOptions{}.IsValid(&why));
  DroppedStabilityOptions o;
  o.tolerance = 0;
  EXPECT_FALSE(o.IsValid(&why));
  EXPECT_NE(why.find("tolerance"), std::string::npos);
}

}  // namespace
}  // namespace touchdown::sim
