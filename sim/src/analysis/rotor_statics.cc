// Linear statics of the lateral FE model with point springs and tilt clamps (rotor_statics.h).
#include "touchdown/sim/rotor_statics.h"

#include <Eigen/Cholesky>

#include "touchdown/core/error.h"
#include "touchdown/sim/model.h"

namespace touchdown::sim {

RotorStaticsResult SolveRotorStatics(const Rotor& rotor, const std::vector<StaticSpring>& springs,
                                     const std::vector<int>& clamped_tilt_nodes,
                                     const Eigen::Vector2d& acceleration,
                                     const std::vector<StaticPointForce>& point_forces) {
  const int n = rotor.n_dof;
  Eigen::MatrixXd K = rotor.K;
  for (const StaticSpring& s : springs) {
    TD_CHECK(s.node >= 0 && s.node < rotor.n_nodes, "static spring on a node outside the rotor");
    K(4 * s.node, 4 * s.node) += s.stiffness;
    K(4 * s.node + 1, 4 * s.node + 1) += s.stiffness;
  }
  // The clamped DOFs are eliminated (theta = 0); the others are solved, SPD once the supports
  // hold every rigid-body mode.
  std::vector<bool> clamped(n, false);
  for (int node : clamped_tilt_nodes) {
    TD_CHECK(node >= 0 && node < rotor.n_nodes, "tilt clamp on a node outside the rotor");
    clamped[4 * node + 2] = clamped[4 * node + 3] = true;
  }
  std::vector<int> free;
  for (int i = 0; i < n; ++i)
    if (!clamped[i]) free.push_back(i);
  Eigen::VectorXd r = Eigen::VectorXd::Zero(n);  // rigid translation by the acceleration
  for (int i = 0; i < rotor.n_nodes; ++i) {
    r(4 * i) = acceleration.x();
    r(4 * i + 1) = acceleration.y();
  }
  Eigen::VectorXd f = rotor.M * r;  // N and N m (n_dof)
  for (const StaticPointForce& p : point_forces) {
    TD_CHECK(p.node >= 0 && p.node < rotor.n_nodes, "point force on a node outside the rotor");
    f.segment<2>(4 * p.node) += p.force;
  }
  const int nf = static_cast<int>(free.size());
  Eigen::MatrixXd Kff(nf, nf);
  Eigen::VectorXd ff(nf);
  for (int i = 0; i < nf; ++i) {
    ff(i) = f(free[i]);
    for (int j = 0; j < nf; ++j) Kff(i, j) = K(free[i], free[j]);
  }
  const Eigen::LLT<Eigen::MatrixXd> llt(Kff);
  TD_CHECK(llt.info() == Eigen::Success,
           "rotor statics: the springs and clamps leave a rigid-body mode free");
  RotorStaticsResult out;
  out.q = Eigen::VectorXd::Zero(n);
  const Eigen::VectorXd qf = llt.solve(ff);
  for (int i = 0; i < nf; ++i) out.q(free[i]) = qf(i);
  for (const StaticSpring& s : springs)
    out.reaction.push_back(-s.stiffness * out.q.segment<2>(4 * s.node));
  // K q = f + h: the clamp's moment on the rotor is the residual at the clamped DOFs.
  const Eigen::VectorXd residual = rotor.K * out.q - f;
  for (int node : clamped_tilt_nodes) out.holding.push_back(residual.segment<2>(4 * node + 2));
  return out;
}

}  // namespace touchdown::sim
