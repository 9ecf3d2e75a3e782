// Assembly: mesh, mass properties, node placement errors, modal damping.
#include "touchdown/sim/model.h"

#include <numbers>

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

}  // namespace
}  // namespace touchdown::sim
