// Assembly: mesh, mass properties, node placement errors, modal damping.
#include "touchdown/sim/model.h"

#include <algorithm>
#include <cstdio>
#include <numbers>

#include "dynamics/drop_dynamics.h"

#include "touchdown/sim/modal_analysis.h"
#include "touchdown/sim/problem_loader.h"
#include "touchdown/sim/simulator.h"
#include "util/spec_builders.h"
#include "util/test_util.h"

namespace touchdown::sim {
namespace {

constexpr double kPi = std::numbers::pi;

TEST(Model, MeshNodesAndDofs) {
  ProblemSpec p = testing::UniformShaft(1.0, 0.05, 4);
  ShaftSectionSpec s2 = p.rotor.shaft[0];
  s2.length = 0.5;
  s2.elements = 2;
  p.rotor.shaft.push_back(s2);
  const auto m = AssembleModel(p);
  EXPECT_EQ(m->n_nodes, 7);
  EXPECT_EQ(m->n_elements, 6);
  EXPECT_EQ(m->n_dof, 28);
  EXPECT_DOUBLE_EQ(m->node_z.back(), 1.5);
  EXPECT_EQ(m->NodeAt(1.25), 5);
  EXPECT_EQ(m->NodeAt(1.2), -1);
}

TEST(Model, MassPropertiesOfHollowShaftAndDisk) {
  const double L = 2.0, od = 0.1, id = 0.04, rho = 7810;
  ProblemSpec p = testing::UniformShaft(L, od, 8, testing::Steel(), id);
  testing::AddDisk(&p, "D", 0.5, 20.0, 0.4, 0.25);
  const auto m = AssembleModel(p);
  const double ms = rho * kPi / 4 * (od * od - id * id) * L;
  const double mass = ms + 20.0;
  const double cg = (ms * 1.0 + 20.0 * 0.5) / mass;
  const double id_shaft =
      ms * ((od * od + id * id) / 16 + L * L / 12) + ms * (1.0 - cg) * (1.0 - cg);
  const double id_disk = 0.25 + 20.0 * (0.5 - cg) * (0.5 - cg);
  EXPECT_TRUE(testing::IsNear(m->rotor.mass, mass, 1e-14));
  EXPECT_TRUE(testing::IsNear(m->rotor.cg, cg, 1e-14));
  EXPECT_TRUE(testing::IsNear(m->rotor.Ip, ms * (od * od + id * id) / 8 + 0.4, 1e-14));
  EXPECT_TRUE(testing::IsNear(m->rotor.Id_cg, id_shaft + id_disk, 1e-13));
  // The assembled mass matrix carries the same total mass for a rigid x translation.
  Eigen::VectorXd tx = Eigen::VectorXd::Zero(m->n_dof);
  for (int k = 0; k < m->n_nodes; ++k) tx(Model::Dof(k, 0)) = 1;
  EXPECT_TRUE(testing::IsNear(tx.dot(m->M * tx), mass, 1e-13));
}

TEST(Model, ComponentOffNodeNamesNearestNodes) {
  ProblemSpec p = testing::UniformShaft(1.0, 0.05, 4);
  testing::AddSupport(&p, "S1", 0.3, 1e6);
  p.supports[0].where = SourceLocation{"rotor.yaml", 12, 7};
  TD_EXPECT_THROW_WITH(AssembleModel(p), InputError, "rotor.yaml:12:7", "supports.S1.at",
                       "node 1 at z = 0.25 m", "node 2 at z = 0.5 m", "found 0.3 m");
}

TEST(Model, FreeFreeModesHaveFourRigidBodyModes) {
  const auto m = AssembleModel(testing::UniformShaft(1.0, 0.05, 10));
  const Eigen::VectorXd& w = m->free_free.omega;
  EXPECT_EQ(m->free_free.rigid, 4);
  for (int k = 0; k < 4; ++k) EXPECT_EQ(w(k), 0.0);
  EXPECT_GT(w(4), 100.0);
  // Mass normalisation.
  const Eigen::MatrixXd& phi = m->free_free.shapes;
  EXPECT_TRUE(testing::MatrixNear(phi.transpose() * m->M * phi,
                                  Eigen::MatrixXd::Identity(m->n_dof, m->n_dof), 0, 1e-9));
}

TEST(Model, ModalDampingGivesRequestedRatioOnEveryFlexibleMode) {
  ProblemSpec p = testing::UniformShaft(1.0, 0.05, 10);
  p.rotor.damping.kind = DampingSpec::Kind::kModal;
  p.rotor.damping.modal_ratio = 0.02;
  const auto m = AssembleModel(p);
  ModalOptions o;
  o.max_modes = 8;
  for (const Mode& mode : ComputeModes(*m, 0.0, o)) {
    EXPECT_TRUE(testing::IsNear(mode.damping_ratio, 0.02, 1e-8));
    // log decrement 2 pi zeta / sqrt(1 - zeta^2)
    EXPECT_TRUE(testing::IsNear(mode.log_dec, 2 * kPi * 0.02 / std::sqrt(1 - 0.0004), 1e-8));
  }
}

TEST(Model, RayleighDampingRatioFollowsAlphaBeta) {
  // zeta_n = alpha / (2 w_n) + beta w_n / 2 for each free-free flexible mode.
  ProblemSpec p = testing::UniformShaft(1.0, 0.05, 10);
  p.rotor.damping.kind = DampingSpec::Kind::kRayleigh;
  p.rotor.damping.alpha = 2.0;
  p.rotor.damping.beta = 1e-5;
  const auto m = AssembleModel(p);
  ModalOptions o;
  o.max_modes = 6;
  for (const Mode& mode : ComputeModes(*m, 0.0, o)) {
    const double wn = 2 * kPi * mode.natural_frequency_hz;
    EXPECT_TRUE(testing::IsNear(mode.damping_ratio, 2.0 / (2 * wn) + 1e-5 * wn / 2, 1e-8));
  }
}

// Rotor structure apart from parameters: a spec that changes only cheap keys reuses the rotor,
// and the model built on it is bitwise the one a full rebuild gives.
ProblemSpec ShortDrop(const std::vector<std::string>& extra) {
  std::vector<Override> o = {ParseOverride("speed_rpm=3000"),
                             ParseOverride("simulation.duration=0.02")};
  for (const std::string& s : extra) o.push_back(ParseOverride(s));
  return LoadProblemFromString(testing::ShortRotorDrop(), "<inline>", o);
}

TEST(Model, CheapKeysReuseTheRotorAndGiveTheFullRebuildBitwise) {
  const ProblemSpec a = ShortDrop({});
  const std::shared_ptr<const Rotor> rotor = AssembleRotor(a);
  // Cheap: contact stiffness, friction, drop time, tolerances, an AMB's stiffness, a BB moved
  // onto a node that already is a port (AMB1's).
  const ProblemSpec b = ShortDrop({"backup_bearings.BB1.contact.stiffness=2e8",
                                   "backup_bearings.BB2.friction=0.2", "drop.time=0.008",
                                   "simulation.rtol=1e-7", "magnetic_bearings.AMB1.stiffness=3e6"});
  EXPECT_TRUE(RotorFits(*rotor, b));
  EXPECT_TRUE(SameRotorStructure(a, b));
  const auto reused = AssembleModel(b, rotor);
  EXPECT_EQ(reused->structure, rotor);  // the same object: no FE, eigenproblem or reduction
  const auto rebuilt = AssembleModel(b);
  EXPECT_NE(rebuilt->structure, rotor);
  EXPECT_EQ(rebuilt->reduced.basis, reused->reduced.basis);
  SampleRecorder r1, r2;
  const SimulationSummary s1 = Simulate(*reused, {}, &r1), s2 = Simulate(*rebuilt, {}, &r2);
  ASSERT_TRUE(s1.IsSuccess()) << s1.message;
  EXPECT_EQ(s1.steps, s2.steps);
  EXPECT_EQ(s1.vval_max, s2.vval_max);
  EXPECT_EQ(s1.peak_force, s2.peak_force);
  EXPECT_EQ(s1.energy_friction, s2.energy_friction);
  EXPECT_EQ(r1.values(), r2.values());  // every sample of every channel, bitwise
  // The cheap change did change the run (the comparison above is not vacuous).
  EXPECT_NE(s1.peak_force.at("BB1"), Simulate(*AssembleModel(a, rotor)).peak_force.at("BB1"));
}

TEST(Model, RotorKeysAndNewPortNodesRebuild) {
  const ProblemSpec a = ShortDrop({});
  const std::shared_ptr<const Rotor> rotor = AssembleRotor(a);
  for (const char* change :
       {"rotor.shaft[0].od=0.11", "rotor.damping={modal_ratio: 0.02}", "rotor.reduction={modes: 4}",
        "rotor.disks.D.mass=25", "backup_bearings.BB1.at=0.1", "rotor.material.E=200e9"}) {
    SCOPED_TRACE(change);
    ProblemSpec b;
    try {
      b = ShortDrop({change});
    } catch (const InputError& e) {
      ADD_FAILURE() << e.what();
      continue;
    }
    EXPECT_FALSE(RotorFits(*rotor, b));
    EXPECT_FALSE(SameRotorStructure(a, b));
    EXPECT_NE(AssembleModel(b, rotor)->structure, rotor);
  }
  // Moving BB1 onto AMB1's node (z = 0.1, already a port) removes the port at 0.05: rebuild;
  // an axial load or a gravity change does not.
  EXPECT_TRUE(RotorFits(*rotor, ShortDrop({"loads.gravity=[0, -5, 0]", "loads.axial_force=10"})));
}

/// The short rotor (50.67 kg, symmetric about its centre of mass at z = 0.25 m) on two equal
/// current-stiffness AMBs at z = 0.1 and 0.4 m: ki 100 N/A, ks -2e5 N/m, PID kp (A/m), kd 60
/// A s/m, tf 1e-4 s; gravity -y, dropped at 10 ms.
std::string PidRotor(double kp) {
  const std::string amb =
      ", ki: 100, ks: -2e5, pid: {kp: " + std::to_string(kp) + ", kd: 60, tf: 1e-4}}\n";
  return testing::ShortRotorYaml("  damping: {modal_ratio: 0.05}\n") +
         "magnetic_bearings:\n  AMB1: {type: radial, at: 0.1" + amb +
         "  AMB2: {type: radial, at: 0.4" + amb +
         "loads:\n  gravity: [0, -9.81, 0]\nspeed_rpm: 0\ndrop: {time: 0.01}\n"
         "simulation: {duration: 0.02, sample_rate: 10000}\n";
}

bool HasWarning(const std::vector<std::string>& warnings, const std::string& part) {
  return std::any_of(warnings.begin(), warnings.end(),
                     [&](const std::string& w) { return w.find(part) != std::string::npos; });
}

TEST(ModelWarnings, UnstableAmbLoopIsAWarningWithTheRightGrowthRate) {
  // Rigid rotor on the two AMBs (a = 0.15 m either side of the centre of mass): translation
  // (mass m, stiffness 2k, damping 2c) and tilt (Id_cg, 2k a^2, 2c a^2) decouple, each with
  //   M s^2 + K(s) = 0,  K(s) = K + C s / (1 + tf s)  (k = ki kp + ks, c = ki kd), i.e.
  //   M tf s^3 + M s^2 + (C + K tf) s + K = 0.
  // kp = 1e3 leaves k = -1e5 N/m: each has one real root s > 0 (translation 15.66 1/s, tilt
  // 15.96 1/s); the check must find the larger. The flexible shaft (first bending mode near
  // 2 kHz) moves it by less than 1e-3.
  const auto model = testing::AssembleFromYaml(PidRotor(1e3));
  const double ki = 100, kd = 60, tf = 1e-4, k = ki * 1e3 - 2e5, c = ki * kd, a = 0.15;
  const auto root = [&](double mass, double stiffness, double damping) {
    const auto cubic = [&](double s) {
      return mass * tf * s * s * s + mass * s * s + (damping + stiffness * tf) * s + stiffness;
    };
    double lo = 0, hi = 1000;  // cubic(0) = stiffness < 0 < cubic(1000)
    for (int i = 0; i < 200; ++i) (cubic(0.5 * (lo + hi)) < 0 ? lo : hi) = 0.5 * (lo + hi);
    return lo;
  };
  const double s_trans = root(model->rotor.mass, 2 * k, 2 * c);
  const double s_tilt = root(model->rotor.Id_cg, 2 * k * a * a, 2 * c * a * a);
  const double expected = std::max(s_trans, s_tilt);
  const DropDynamics::Levitation lev = model->dynamics->LevitatedStability();
  std::printf("unstable PID: growth rate %.9g 1/s; rigid translation %.9g, tilt %.9g (rel %.2g)\n",
              lev.least_stable.real(), s_trans, s_tilt,
              testing::RelErr(lev.least_stable.real(), expected));
  EXPECT_GT(s_tilt, s_trans);
  EXPECT_TRUE(testing::IsNear(lev.least_stable.real(), expected, 1e-3));
  const double lo = expected;
  EXPECT_LT(std::abs(lev.least_stable.imag()), 1e-6 * lo);  // a real (divergent) mode
  EXPECT_TRUE(HasWarning(model->warnings, "the levitated rotor is unstable before the drop"));
  EXPECT_TRUE(HasWarning(model->warnings, "growth rate 15.96 1/s"));
  // The same loop with kp = 1e4 (k = +8e5 N/m) holds the rotor: every eigenvalue decays.
  const auto stable = testing::AssembleFromYaml(PidRotor(1e4));
  // (The least stable eigenvalue is then the free axial motion's 0, to rounding.)
  const DropDynamics::Levitation held = stable->dynamics->LevitatedStability();
  EXPECT_LT(held.least_stable.real(), 1e-12 * held.spectral_radius);
  EXPECT_FALSE(HasWarning(stable->warnings, "unstable"));
  // The warning reaches the run summary.
  const SimulationSummary s = Simulate(*model);
  EXPECT_TRUE(HasWarning(s.warnings, "the levitated rotor is unstable before the drop"));
}

TEST(ModelWarnings, LooseToleranceAndImplausibleValuesAreWarnings) {
  const std::string drop = testing::ShortRotorDrop();
  EXPECT_TRUE(testing::AssembleFromYaml(drop)->warnings.empty());
  // rtol 1e-2 (the threshold is 1e-5, docs/performance.md's tolerance study).
  const auto loose = testing::AssembleFromYaml(drop, {"simulation.rtol=1e-2"});
  ASSERT_EQ(loose->warnings.size(), 1u);
  EXPECT_THAT(loose->warnings[0], ::testing::HasSubstr("simulation.rtol = 0.01 is outside the "
                                                       "usual range [0, 1e-05]: the first-impact "
                                                       "numbers"));
  EXPECT_TRUE(testing::AssembleFromYaml(drop, {"simulation.rtol=1e-5"})->warnings.empty());
  // An implausible AMB damping is a warning (with the levitated system's fastest rate far
  // above the structure's); an absurd one, whose run would need more explicit steps than
  // simulation.max_steps (1e12 N s/m: a rate of ~4e11 1/s, 6e9 steps for 50 ms), an error.
  const auto damped = testing::AssembleFromYaml(drop, {"magnetic_bearings.AMB1.damping=1e9"});
  EXPECT_TRUE(HasWarning(damped->warnings,
                         "magnetic_bearings.AMB1.damping = 1e+09 N s/m is "
                         "outside the usual range [0, 1e+08] N s/m"));
  EXPECT_TRUE(HasWarning(damped->warnings, "more than 100 times the rotor structure's fastest"));
  TD_EXPECT_THROW_WITH(testing::AssembleFromYaml(drop, {"magnetic_bearings.AMB1.damping=1e12"}),
                       InputError, "simulation.duration",
                       "a run that can finish within simulation.max_steps = 200000000 steps",
                       "explicit steps below", "check units and magnitudes");
  const SimulationSummary s = Simulate(*loose);
  EXPECT_TRUE(HasWarning(s.warnings, "first-impact numbers"));
}

}  // namespace
}  // namespace touchdown::sim
