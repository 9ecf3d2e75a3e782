// Model reduction for the time simulation (see ReducedModel in model.h).
#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <numbers>
#include <optional>
#include <set>
#include <utility>
#include <vector>

#include "model/model_assembly.h"
#include "touchdown/sim/model.h"

namespace touchdown::sim {
namespace {

/// Largest cross-plane entry of C, relative to max|C|, that still counts as plane-decoupled:
/// far above round-off (~1e-13), far below any physical cross-coupling.
constexpr double kDampingCrossTolerance = 1e-9;

/// M-orthonormal columns spanning those of U, dropping numerically dependent directions
/// (eigenvalues of U^T M U below 1e-10 of the largest).
Eigen::MatrixXd MOrthonormalise(const Eigen::MatrixXd& U, const Eigen::MatrixXd& M) {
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
  return U * T;
}

/// M-orthonormalises the columns of U (MOrthonormalise) and diagonalises K in their span
/// (Rayleigh-Ritz). Returns the new columns, ascending in Ritz frequency.
Eigen::MatrixXd RitzOrthogonalise(const Eigen::MatrixXd& U, const Eigen::MatrixXd& M,
                                  const Eigen::MatrixXd& K) {
  const Eigen::MatrixXd W = MOrthonormalise(U, M);
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> ek(W.transpose() * K * W);
  return W * ek.eigenvectors();
}

/// Rows of the bending plane that a DOF belongs to, for the pairing (x, theta_p) / (y, theta_q):
/// `pair_thy` true pairs x with theta_y (DOF 3) and y with theta_x (DOF 2).
std::vector<int> PlaneDofs(int n_nodes, bool plane_a, bool pair_thy) {
  std::vector<int> d;
  for (int k = 0; k < n_nodes; ++k) {
    d.push_back(Model::Dof(k, plane_a ? 0 : 1));
    d.push_back(Model::Dof(k, plane_a == pair_thy ? 3 : 2));
  }
  return d;
}

double CrossNorm(const Eigen::MatrixXd& A, const std::vector<int>& a, const std::vector<int>& b) {
  double s = 0;
  for (int i : a)
    for (int j : b) s = std::max(s, std::abs(A(i, j)));
  return s;
}

/// The two bending planes of an axisymmetric rotor, if M, K, C and G decouple them as planes
/// A = {x, theta_a} and B = {y, theta_b} (G couples A with B only). Empty if not.
std::optional<std::pair<std::vector<int>, std::vector<int>>> BendingPlanes(const Rotor& m) {
  for (bool pair_thy : {true, false}) {
    auto a = PlaneDofs(m.n_nodes, true, pair_thy), b = PlaneDofs(m.n_nodes, false, pair_thy);
    // M and K of an axisymmetric rotor decouple the planes exactly (their cross terms are 0);
    // modal damping is built from free-free pairs that are degenerate only to round-off, which
    // leaves cross terms of ~1e-13 of max|C| (they are dropped after the split, BuildReduction).
    bool ok = true;
    for (const Eigen::MatrixXd* A : {&m.M, &m.K}) {
      const double scale = A->cwiseAbs().maxCoeff();
      if (CrossNorm(*A, a, b) > 1e-13 * scale) ok = false;
    }
    if (CrossNorm(m.C, a, b) > kDampingCrossTolerance * m.C.cwiseAbs().maxCoeff()) ok = false;
    const double g = m.G.cwiseAbs().maxCoeff();
    if (CrossNorm(m.G, a, a) > 1e-13 * g || CrossNorm(m.G, b, b) > 1e-13 * g) ok = false;
    if (ok) return std::make_pair(a, b);
  }
  return std::nullopt;
}

/// The rigid-body pair of one plane, independent of round-off: the unit translation (M-
/// normalised) and the rotation, the part of the plane's rigid span M-orthogonal to it, signed
/// so that its rotation DOF at node 0 is positive. `g`: the rigid modes projected on the plane;
/// `rows`: the plane's DOFs as (translation, rotation) per node. Empty if the translation is not
/// in the span (then the caller keeps the Ritz vectors).
std::optional<Eigen::MatrixXd> RigidPlanePair(const Eigen::MatrixXd& g,
                                              const std::vector<int>& rows,
                                              const Eigen::MatrixXd& M) {
  const Eigen::MatrixXd W = MOrthonormalise(g, M);
  if (W.cols() != 2) return std::nullopt;
  auto project_out = [&](const Eigen::VectorXd& v, const Eigen::MatrixXd& B) {
    return Eigen::VectorXd(v - B * (B.transpose() * (M * v)));
  };
  Eigen::VectorXd t = Eigen::VectorXd::Zero(M.rows());
  for (size_t i = 0; i < rows.size(); i += 2) t(rows[i]) = 1.0;
  t /= std::sqrt(t.dot(M * t));
  if (std::sqrt(project_out(t, W).dot(M * project_out(t, W))) > 1e-8) return std::nullopt;
  Eigen::MatrixXd out(M.rows(), 2);
  out.col(0) = t;
  Eigen::VectorXd r = project_out(W.col(0), out.leftCols(1));
  const Eigen::VectorXd r1 = project_out(W.col(1), out.leftCols(1));
  if (r1.dot(M * r1) > r.dot(M * r)) r = r1;
  r /= std::sqrt(r.dot(M * r));
  if (r(rows[1]) < 0) r = -r;
  out.col(1) = r;
  return out;
}

/// Splits the columns of `group` (a span that is closed under the plane projections) into
/// Ritz vectors of plane A and of plane B (for the rigid group, RigidPlanePair). Empty if the
/// projections need more columns than `group` has (the span is not plane-closed, e.g. a
/// degenerate pair cut by the mode cut-off).
std::optional<std::pair<Eigen::MatrixXd, Eigen::MatrixXd>> SplitGroup(
    const Eigen::MatrixXd& group, const std::vector<int>& a_rows, const std::vector<int>& b_rows,
    const Rotor& m, bool rigid) {
  if (group.cols() == 0) return std::make_pair(group, group);
  Eigen::MatrixXd ga = group, gb = group;
  for (int i : b_rows) ga.row(i).setZero();
  for (int i : a_rows) gb.row(i).setZero();
  Eigen::MatrixXd sa = RitzOrthogonalise(ga, m.M, m.K), sb = RitzOrthogonalise(gb, m.M, m.K);
  if (sa.cols() + sb.cols() != group.cols()) return std::nullopt;
  if (rigid) {
    auto pa = RigidPlanePair(ga, a_rows, m.M), pb = RigidPlanePair(gb, b_rows, m.M);
    if (pa && pb && pa->cols() == sa.cols() && pb->cols() == sb.cols()) {
      sa = std::move(*pa);
      sb = std::move(*pb);
    }
  }
  return std::make_pair(std::move(sa), std::move(sb));
}

}  // namespace

void BuildReduction(Rotor* m) {
  const ReductionSpec& rs = m->spec.reduction;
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
  const std::vector<int>& ports = m->port_nodes;  // sorted, unique
  r.port_nodes = ports;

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
  // Split into the two bending planes where the rotor allows it (same span, so the same model):
  // coordinates [0, plane_a) move only plane A, the rest only plane B, each in the order rigid,
  // flexible, static, so that G couples the two halves only and each port row touches one.
  std::vector<bool> rigid_col(basis.cols(), false);
  for (int i = 0; i < rigid; ++i) rigid_col[i] = true;
  r.static_blocks = {{rigid + keep, r.static_shapes}};
  if (auto planes = rs.split_planes ? BendingPlanes(*m) : std::nullopt) {
    const auto& [a_rows, b_rows] = *planes;
    const int groups[3][2] = {{0, rigid}, {rigid, keep}, {rigid + keep, r.static_shapes}};
    std::vector<std::pair<Eigen::MatrixXd, Eigen::MatrixXd>> split;
    for (const auto& g : groups) {
      auto s = SplitGroup(basis.middleCols(g[0], g[1]), a_rows, b_rows, *m, &g == &groups[0]);
      if (!s) break;
      split.push_back(std::move(*s));
    }
    if (split.size() == 3) {
      Eigen::MatrixXd b2(basis.rows(), basis.cols());
      std::vector<bool> rc;
      r.static_blocks.clear();
      int c = 0;
      for (int plane = 0; plane < 2; ++plane) {
        for (int g = 0; g < 3; ++g) {
          const Eigen::MatrixXd& part = plane == 0 ? split[g].first : split[g].second;
          b2.middleCols(c, part.cols()) = part;
          rc.insert(rc.end(), part.cols(), g == 0);
          if (g == 2 && part.cols() > 0) r.static_blocks.push_back({c, int(part.cols())});
          c += static_cast<int>(part.cols());
        }
        if (plane == 0) r.plane_a = c;
      }
      basis = std::move(b2);
      rigid_col = std::move(rc);
    }
  }
  r.basis = std::move(basis);
  r.n = static_cast<int>(r.basis.cols());
  r.omega2 = (r.basis.transpose() * m->K * r.basis).diagonal();
  for (int i = 0; i < r.n; ++i)
    if (rigid_col[i]) r.omega2(i) = 0.0;
  // Modal force of a unit acceleration field in x and in y (gravity): basis^T M r.
  Eigen::MatrixXd rxy = Eigen::MatrixXd::Zero(n_dof, 2);
  for (int k = 0; k < m->n_nodes; ++k) {
    rxy(Model::Dof(k, 0), 0) = 1.0;
    rxy(Model::Dof(k, 1), 1) = 1.0;
  }
  r.translation_force = r.basis.transpose() * (m->M * rxy);
  r.G = r.basis.transpose() * m->G * r.basis;
  r.C = r.basis.transpose() * m->C * r.basis;
  if (r.plane_a > 0) {
    // Drop the round-off coupling of the planes in modal damping (BendingPlanes bounds it).
    r.C.topRightCorner(r.plane_a, r.n - r.plane_a).setZero();
    r.C.bottomLeftCorner(r.n - r.plane_a, r.plane_a).setZero();
  }
  r.max_frequency_hz = std::sqrt(r.omega2.maxCoeff()) / (2 * std::numbers::pi);
}

}  // namespace touchdown::sim
