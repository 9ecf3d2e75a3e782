// Element-level checks of the Timoshenko beam matrices: symmetry, rigid-body null space,
// total mass, skew gyroscopic matrix, Euler-Bernoulli limit.
#include "model/timoshenko_element.h"

#include <Eigen/Cholesky>
#include <numbers>

#include "util/test_util.h"

namespace touchdown::sim {
namespace {

using Vec8 = Eigen::Matrix<double, 8, 1>;

BeamSection Section(double L, double od, double id = 0) {
  return BeamSection{L, od, id, 211e9, 81.2e9, 7810, 0};
}

TEST(TimoshenkoElement, SymmetricAndSkew) {
  const auto e = TimoshenkoElementMatrices(Section(0.25, 0.05, 0.01));
  EXPECT_TRUE(testing::MatrixNear(e.K, e.K.transpose(), 1e-14, 1e-6));
  EXPECT_TRUE(testing::MatrixNear(e.M, e.M.transpose(), 1e-14, 1e-14));
  EXPECT_TRUE(testing::MatrixNear(e.G, -e.G.transpose(), 1e-14, 1e-14));
  EXPECT_GT(e.M.ldlt().vectorD().minCoeff(), 0.0);  // positive definite
}

TEST(TimoshenkoElement, RigidBodyMotionsHaveNoStrainEnergy) {
  const double L = 0.3;
  const auto e = TimoshenkoElementMatrices(Section(L, 0.08));
  Vec8 tx, ty, ry, rx;
  tx << 1, 0, 0, 0, 1, 0, 0, 0;   // translation x
  ty << 0, 1, 0, 0, 0, 1, 0, 0;   // translation y
  ry << 0, 0, 0, 1, L, 0, 0, 1;   // rotation about y: x = z * thy
  rx << 0, 0, 1, 0, 0, -L, 1, 0;  // rotation about x: y = -z * thx
  const double scale = e.K.norm();
  for (const Vec8& v : {tx, ty, ry, rx}) EXPECT_LT((e.K * v).norm(), 1e-12 * scale);
}

TEST(TimoshenkoElement, TranslationalKineticEnergyGivesElementMass) {
  const double L = 0.3, od = 0.08, id = 0.03;
  const auto e = TimoshenkoElementMatrices(Section(L, od, id));
  Vec8 tx;
  tx << 1, 0, 0, 0, 1, 0, 0, 0;
  const double mass = 7810 * std::numbers::pi / 4 * (od * od - id * id) * L;
  EXPECT_TRUE(testing::IsNear(tx.dot(e.M * tx), mass, 1e-13));
}

TEST(TimoshenkoElement, RigidRotationGivesPolarAndDiametralInertia) {
  // Rigid tilt about the element centre: rotary inertia rho*I*L plus the translational part
  // m*L^2/12 = Id of a cylinder about its centre; the gyroscopic coupling is Ip = rho*J*L.
  const double L = 0.2, od = 0.1;
  const auto e = TimoshenkoElementMatrices(Section(L, od));
  Vec8 ry, rx;
  ry << -L / 2, 0, 0, 1, L / 2, 0, 0, 1;
  rx << 0, L / 2, 1, 0, 0, -L / 2, 1, 0;
  const double m = 7810 * std::numbers::pi / 4 * od * od * L;
  const double Id = m * (od * od / 16 + L * L / 12), Ip = m * od * od / 8;
  EXPECT_TRUE(testing::IsNear(ry.dot(e.M * ry), Id, 1e-12));
  EXPECT_TRUE(testing::IsNear(rx.dot(e.G * ry), Ip, 1e-12));  // thx-equation driven by thy-rate
}

TEST(TimoshenkoElement, ShearParameterVanishesForSlenderBeam) {
  const auto slender = TimoshenkoPlaneMatrices(Section(1.0, 0.001));
  const auto stubby = TimoshenkoPlaneMatrices(Section(0.05, 0.1));
  EXPECT_LT(slender.phi, 1e-5);
  EXPECT_GT(stubby.phi, 1.0);
}

TEST(TimoshenkoElement, CowperShearFactorKnownValues) {
  // Solid circle: 6(1+nu)/(7+6nu); thin-walled tube limit (m -> 1): 2(1+nu)/(4+3nu).
  const double nu = 0.3;
  EXPECT_TRUE(testing::IsNear(CowperShearFactor(1, 0, nu), 6 * 1.3 / (7 + 1.8), 1e-15));
  EXPECT_TRUE(testing::IsNear(CowperShearFactor(1, 0.999999, nu), 2 * 1.3 / (4 + 0.9), 1e-5));
}

}  // namespace
}  // namespace touchdown::sim
