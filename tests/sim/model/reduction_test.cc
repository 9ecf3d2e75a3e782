// Model reduction for the time simulation (sim/src/model/reduction.cc): free-free modes plus static
// correction, and the split of the basis into the two bending planes.
#include <gtest/gtest.h>

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <utility>
#include <vector>

#include "touchdown/sim/model.h"
#include "touchdown/sim/problem_loader.h"
#include "touchdown/sim/simulator.h"
#include "util/spec_builders.h"
#include "util/test_util.h"

namespace touchdown::sim {
namespace {

using testing::AssembleFromYaml;

// The drop-test rotor with its ports (BB1, BB2, AMB1, AMB2).
std::shared_ptr<const Model> ShortRotor(const std::vector<std::string>& sets = {}) {
  return AssembleFromYaml(testing::ShortRotorDrop(), sets);
}

TEST(Reduction, BasisIsMassOrthonormalAndStiffnessDiagonal) {
  const auto m = ShortRotor();
  const ReducedModel& r = m->reduced;
  const Eigen::MatrixXd Mr = r.basis.transpose() * m->M * r.basis;
  const Eigen::MatrixXd Kr = r.basis.transpose() * m->K * r.basis;
  EXPECT_TRUE(testing::MatrixNear(Mr, Eigen::MatrixXd::Identity(r.n, r.n), 1e-9, 1e-9));
  // K off the diagonal relative to the largest stiffness (Ritz vectors are exact to round-off).
  Eigen::MatrixXd off = Kr;
  off.diagonal().setZero();
  EXPECT_LT(off.cwiseAbs().maxCoeff(), 1e-9 * Kr.diagonal().maxCoeff());
  for (int i = 0; i < r.n; ++i)
    if (r.omega2(i) != 0) {
      EXPECT_TRUE(testing::IsNear(r.omega2(i), Kr(i, i), 1e-12)) << i;
    }
  // 4 rigid + 6 flexible + 4 DOFs at each of the 4 port nodes.
  EXPECT_EQ(r.n, 4 + 6 + 16);
  EXPECT_EQ(r.static_shapes, 16);
}

TEST(Reduction, AxisymmetricRotorSplitsIntoTwoBendingPlanes) {
  const auto m = ShortRotor();
  const ReducedModel& r = m->reduced;
  ASSERT_EQ(r.plane_a, r.n / 2);
  const int nb = r.n - r.plane_a;
  // Every FE row lies in one plane: x and one rotation in A, y and the other in B.
  for (int node = 0; node < m->n_nodes; ++node)
    for (int d = 0; d < 4; ++d) {
      const auto row = r.basis.row(Model::Dof(node, d));
      const double a = row.head(r.plane_a).cwiseAbs().maxCoeff();
      const double b = row.tail(nb).cwiseAbs().maxCoeff();
      EXPECT_TRUE(a == 0 || b == 0) << "node " << node << " dof " << d;
    }
  // x is in plane A, y in B (at a node away from the ends, where both move).
  EXPECT_GT(r.basis.row(Model::Dof(5, 0)).head(r.plane_a).cwiseAbs().maxCoeff(), 0);
  EXPECT_GT(r.basis.row(Model::Dof(5, 1)).tail(nb).cwiseAbs().maxCoeff(), 0);
  // The gyroscopic matrix couples the planes only; damping does not couple them.
  const double g = r.G.cwiseAbs().maxCoeff();
  ASSERT_GT(g, 0);
  EXPECT_LT(r.G.topLeftCorner(r.plane_a, r.plane_a).cwiseAbs().maxCoeff(), 1e-12 * g);
  EXPECT_LT(r.G.bottomRightCorner(nb, nb).cwiseAbs().maxCoeff(), 1e-12 * g);
  const double c = r.C.cwiseAbs().maxCoeff();
  ASSERT_GT(c, 0);
  EXPECT_LT(r.C.topRightCorner(r.plane_a, nb).cwiseAbs().maxCoeff(), 1e-12 * c);
  // One static block per plane.
  ASSERT_EQ(r.static_blocks.size(), 2u);
  EXPECT_EQ(r.static_blocks[0].second + r.static_blocks[1].second, r.static_shapes);
}

TEST(Reduction, SplitBasisSpansTheKeptModesAndHasTheirFrequencies) {
  const auto m = ShortRotor();
  const ReducedModel& r = m->reduced;
  const FreeFreeModes& ff = m->free_free;
  ASSERT_GT(r.plane_a, 0);
  // Each kept free-free mode (rigid and flexible) lies in the span of the split basis:
  // residual of its M-projection, relative to the mode (M-normalised, so norm 1 in M).
  for (int k = 0; k < ff.rigid + r.flexible; ++k) {
    const Eigen::VectorXd phi = ff.shapes.col(k);
    const Eigen::VectorXd res = phi - r.basis * (r.basis.transpose() * (m->M * phi));
    EXPECT_LT(std::sqrt(res.dot(m->M * res)), 1e-8) << "mode " << k;
  }
  // The flexible Ritz frequencies of each plane are the free-free pairs' frequencies, which
  // are the lowest non-zero omega2 of the plane (the static shapes lie above them).
  std::vector<double> expected, a, b;
  for (int k = ff.rigid; k < ff.rigid + r.flexible; k += 2) expected.push_back(ff.omega(k));
  auto plane_freqs = [&](int first, int count) {
    std::vector<double> w;
    for (int i = first; i < first + count; ++i)
      if (r.omega2(i) > 0) w.push_back(std::sqrt(r.omega2(i)));
    std::sort(w.begin(), w.end());
    w.resize(expected.size());
    return w;
  };
  a = plane_freqs(0, r.plane_a);
  b = plane_freqs(r.plane_a, r.n - r.plane_a);
  for (size_t i = 0; i < expected.size(); ++i) {
    std::printf("mode pair %zu: plane A %.2e, plane B %.2e\n", i,
                testing::RelErr(a[i], expected[i]), testing::RelErr(b[i], expected[i]));
    EXPECT_TRUE(testing::IsNear(a[i], expected[i], 1e-9)) << i;
    EXPECT_TRUE(testing::IsNear(b[i], expected[i], 1e-9)) << i;
  }
}

TEST(Reduction, ProblemFilesSplitWhateverTheRoundOff) {
  // Modal damping leaves ~1e-13 cross-plane terms in C (round-off of degenerate pairs); the
  // split must not hinge on them (it did with a 1e-13 threshold: two_disk with modal damping
  // and the 235/497-node turbo fell back).
  for (const auto& [file, sets] : std::vector<std::pair<std::string, std::vector<Override>>>{
           {"problems/turbo_2400kg.yaml", {}},
           {"problems/vertical_flywheel.yaml", {}},
           {"problems/two_disk.yaml", {}},
           {"problems/two_disk.yaml", {ParseOverride("rotor.damping={modal_ratio: 0.01}")}}}) {
    const auto m = AssembleModel(LoadProblem(testing::SourcePath(file), sets));
    EXPECT_EQ(m->reduced.plane_a, m->reduced.n / 2) << file;
  }
}

TEST(Reduction, RigidCoordinatesAreTranslationAndRotationPerPlane) {
  // Deterministic rigid coordinates (not a round-off rotation of the rigid span): in each
  // plane, first the uniform translation, then the rotation about the point where it does not
  // move the M-weighted mean, with a positive rotation DOF.
  const auto m = ShortRotor();
  const ReducedModel& r = m->reduced;
  ASSERT_GT(r.plane_a, 0);
  for (int first : {0, r.plane_a}) {
    const Eigen::VectorXd t = r.basis.col(first), rot = r.basis.col(first + 1);
    const int trans_dof = first == 0 ? 0 : 1;
    double theta0 = 0;
    for (int k = 0; k < m->n_nodes; ++k) {
      EXPECT_NEAR(t(Model::Dof(k, trans_dof)), t(Model::Dof(0, trans_dof)), 1e-12);
      for (int d = 0; d < 4; ++d)
        if (d != trans_dof) {
          EXPECT_EQ(t(Model::Dof(k, d)), 0.0);
        }
      // The rotation: equal rotation DOFs at every node, translation linear in z.
      double th = 0;
      for (int d = 2; d < 4; ++d) th += rot(Model::Dof(k, d));
      if (k == 0) theta0 = th;
      EXPECT_NEAR(th, theta0, 1e-9 * std::abs(theta0));
    }
    EXPECT_GT(theta0, 0);
    EXPECT_EQ(r.omega2(first), 0.0);
    EXPECT_EQ(r.omega2(first + 1), 0.0);
  }
}

TEST(Reduction, StaticCorrectionGivesTheFullPortCompliance) {
  // Flexible compliance at the port DOFs, sum over the non-rigid basis coordinates of
  // b_i b_i^T / omega_i^2, equals that of the full free-free FE model (the static shapes span
  // the residual flexibility exactly). Without static correction the ports are too stiff.
  auto compliance = [](const Model& m, const Eigen::MatrixXd& B, const Eigen::VectorXd& w2) {
    std::vector<int> dofs;
    for (int node : m.reduced.port_nodes)
      for (int d = 0; d < 4; ++d) dofs.push_back(Model::Dof(node, d));
    Eigen::MatrixXd F = Eigen::MatrixXd::Zero(dofs.size(), dofs.size());
    for (int i = 0; i < B.cols(); ++i) {
      if (w2(i) <= 0) continue;
      Eigen::VectorXd b(dofs.size());
      for (size_t k = 0; k < dofs.size(); ++k) b(k) = B(dofs[k], i);
      F += b * b.transpose() / w2(i);
    }
    return F;
  };
  const auto m = ShortRotor();
  const FreeFreeModes& ff = m->free_free;
  Eigen::VectorXd w2_full = ff.omega.cwiseAbs2();
  w2_full.head(ff.rigid).setZero();
  const Eigen::MatrixXd full = compliance(*m, ff.shapes, w2_full);
  const Eigen::MatrixXd red = compliance(*m, m->reduced.basis, m->reduced.omega2);
  const double scale = full.cwiseAbs().maxCoeff();
  std::printf("port compliance: reduced vs full %.2e of max\n",
              (red - full).cwiseAbs().maxCoeff() / scale);
  EXPECT_LT((red - full).cwiseAbs().maxCoeff(), 1e-8 * scale);
  const auto no_sc = ShortRotor({"rotor.reduction={modes: 6, static_correction: false}"});
  const Eigen::MatrixXd modes_only =
      compliance(*no_sc, no_sc->reduced.basis, no_sc->reduced.omega2);
  EXPECT_GT((modes_only - full).cwiseAbs().maxCoeff(), 1e-3 * scale);
}

TEST(Reduction, SplitIsTheSameModelAsTheUnsplitBasis) {
  // split_planes: false keeps one block. The two bases span the same space, so a drop agrees
  // over the first impacts (before the chaotic phase) to the integrator's tolerance; the two
  // bases weight the error control differently, so the step sequences differ and the agreement
  // follows rtol (measured: 9.6e-8 at rtol 1e-10, 3.9e-10 at 1e-12 on the peak force). Short-
  // rotor drop with unbalance at 3000 rpm, 20 ms after the drop, rtol 1e-12: peak forces and
  // Vval to 1e-8, contact times to the sample.
  const std::vector<std::string> base = {"speed_rpm=3000", "simulation.duration=0.03",
                                         "simulation.rtol=1e-12", "simulation.atol=1e-16",
                                         "loads.unbalance={U: {at: 0.25, amount: 1e-4}}"};
  auto run = [&](const char* split) {
    auto sets = base;
    sets.push_back(std::string("rotor.reduction={modes: 6, split_planes: ") + split + "}");
    const auto m = AssembleFromYaml(testing::ShortRotorDrop(), sets);
    EXPECT_EQ(m->reduced.plane_a > 0, std::string(split) == "true");
    return testing::RunDrop(*m);
  };
  const SimulationSummary a = run("true"), b = run("false");
  for (const char* bb : {"BB1", "BB2"}) {
    std::printf("%s split vs unsplit: peak %.2e, vval %.2e\n", bb,
                testing::RelErr(a.peak_force.at(bb), b.peak_force.at(bb)),
                testing::RelErr(a.vval.at(bb), b.vval.at(bb)));
    EXPECT_TRUE(testing::IsNear(a.peak_force.at(bb), b.peak_force.at(bb), 1e-8)) << bb;
    EXPECT_NEAR(*a.first_contact_time.at(bb), *b.first_contact_time.at(bb), 1e-12) << bb;
    EXPECT_TRUE(testing::IsNear(a.vval.at(bb), b.vval.at(bb), 1e-8)) << bb;
  }
}

TEST(Reduction, ModeCutOffThroughAPairKeepsTheUnsplitBasis) {
  // 5 flexible modes cut the third pair: the span is not closed under the plane projections,
  // so the basis stays as built (one block) instead of gaining a sixth mode.
  const auto m = ShortRotor({"rotor.reduction={modes: 5}"});
  const ReducedModel& r = m->reduced;
  EXPECT_EQ(r.plane_a, 0);
  EXPECT_EQ(r.n, 4 + 5 + 16);
  ASSERT_EQ(r.static_blocks.size(), 1u);
  EXPECT_EQ(r.static_blocks[0].first, 4 + 5);
}

}  // namespace
}  // namespace touchdown::sim
