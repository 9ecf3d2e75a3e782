// Model reduction for the time simulation (see ReducedModel in model.h).
#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <numbers>
#include <set>

#include "touchdown/sim/model.h"

namespace touchdown::sim {
namespace {

/// M-orthonormalises the columns of U (dropping numerically dependent ones) and diagonalises K
/// in their span (Rayleigh-Ritz). Returns the new columns, ascending in Ritz frequency.
Eigen::MatrixXd RitzOrthogonalise(const Eigen::MatrixXd& U, const Eigen::MatrixXd& M,
                                  const Eigen::MatrixXd& K) {
  const Eigen::MatrixXd Mu = U.transpose() * M * U;
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> em(Mu);
  const Eigen::VectorXd& d = em.eigenvalues();
  const double tol = 1e-10 * d.maxCoeff();
  std::vector<int> keep;
  for (int i = 0; i < d.size(); ++i)
    if (d(i) > tol) keep.push_back(i);
  Eigen::MatrixXd T(U.cols(), keep.size());
  for (size_t k = 0; k < keep.size(); ++k)
    T.col(k) = em.eigenvectors().col(keep[k]) / std::sqrt(d(keep[k]));
  const Eigen::MatrixXd W = U * T;  // M-orthonormal
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> ek(W.transpose() * K * W);
  return W * ek.eigenvectors();
}

}  // namespace

void BuildReduction(Model* m) {
  const ReductionSpec& rs = m->spec.rotor.reduction;
  const FreeFreeModes& ff = m->free_free;
  const int n_dof = m->n_dof, rigid = ff.rigid, n_flex_all = n_dof - rigid;
  ReducedModel& r = m->reduced;
  r = ReducedModel{};
  r.rigid = rigid;

  int keep = n_flex_all;
  switch (rs.kind) {
    case ReductionSpec::Kind::kFull:
      keep = n_flex_all;
      break;
    case ReductionSpec::Kind::kModes:
      keep = std::min(rs.modes, n_flex_all);
      break;
    case ReductionSpec::Kind::kMaxFrequency: {
      keep = 0;
      const double wmax = 2 * std::numbers::pi * rs.max_frequency;
      while (keep < n_flex_all && ff.omega(rigid + keep) <= wmax) ++keep;
      break;
    }
  }
  r.flexible = keep;

  // Ports: nodes where lateral forces or moments act.
  std::set<int> ports;
  for (const Attachment& a : m->attachments)
    if (a.kind != "disk" && a.kind != "amb_axial") ports.insert(a.node);
  r.port_nodes.assign(ports.begin(), ports.end());

  Eigen::MatrixXd basis = ff.shapes.leftCols(rigid + keep);
  const int residual = n_flex_all - keep;
  if (rs.static_correction && residual > 0 && !ports.empty()) {
    // Residual flexibility of the modes left out: u = sum_{i not kept} phi_i phi_i^T f / w_i^2,
    // for unit forces and moments at every port DOF (exact, from the full free-free basis).
    const Eigen::MatrixXd phi_r = ff.shapes.rightCols(residual);
    const Eigen::VectorXd inv_w2 = ff.omega.tail(residual).cwiseAbs2().cwiseInverse();
    Eigen::MatrixXd U(n_dof, 4 * ports.size());
    int c = 0;
    for (int node : ports)
      for (int k = 0; k < 4; ++k, ++c)
        U.col(c) = phi_r * inv_w2.cwiseProduct(phi_r.row(Model::Dof(node, k)).transpose());
    const Eigen::MatrixXd S = RitzOrthogonalise(U, m->M, m->K);
    r.static_shapes = static_cast<int>(S.cols());
    basis.conservativeResize(Eigen::NoChange, basis.cols() + S.cols());
    basis.rightCols(S.cols()) = S;
  }
  r.basis = std::move(basis);
  r.n = static_cast<int>(r.basis.cols());
  r.omega2 = (r.basis.transpose() * m->K * r.basis).diagonal();
  for (int i = 0; i < rigid; ++i) r.omega2(i) = 0.0;
  r.G = r.basis.transpose() * m->G * r.basis;
  r.C = r.basis.transpose() * m->C * r.basis;
  r.max_frequency_hz = std::sqrt(r.omega2.maxCoeff()) / (2 * std::numbers::pi);
  m->reduced_modes = r.flexible;
  m->reduced_dofs = r.n;
}

}  // namespace touchdown::sim
