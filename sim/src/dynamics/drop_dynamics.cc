#include "dynamics/drop_dynamics.h"

#include "touchdown/sim/abb_contact.h"
#include "touchdown/sim/amb_law.h"
#include "touchdown/sim/bb_contact.h"

#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <Eigen/QR>
#include <algorithm>
#include <cmath>
#include <map>
#include <numbers>

namespace touchdown::sim {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kRaceDragSpeed = 1.0;  // rad/s: regularisation of the race drag torque

enum Account { kFriction = 0, kContactDamping = 1, kOtherDamping = 2, kInputWork = 3 };

}  // namespace

DropDynamics::DropDynamics(const Model& model) : model_(model), red_(model.reduced) {
  const ProblemSpec& spec = model.spec;
  n_ = red_.n;
  i_q_ = 0;
  i_qd_ = n_;
  i_phi_ = 2 * n_;
  i_omega_ = i_phi_ + 1;
  i_z_ = i_omega_ + 1;
  i_zd_ = i_z_ + 1;
  int next = i_zd_ + 1;
  auto rows2 = [&](int node) {
    return Eigen::Matrix<double, 2, Eigen::Dynamic>(red_.NodeRows(node).topRows(2));
  };

  for (const SupportSpec& s : spec.supports)
    supports_.push_back({&s, rows2(model.Find(s.name)->node), model.Find(s.name)->node});
  for (const MagneticBearingSpec& a : spec.magnetic_bearings) {
    Amb amb;
    amb.spec = &a;
    amb.fails = AmbFails(spec.drop, a.name);
    amb.bias.setZero();
    const bool radial = a.type == MagneticBearingSpec::Type::kRadial;
    if (radial) {
      amb.node = model.Find(a.name)->node;
      amb.rows = rows2(amb.node);
    }
    if (a.model == MagneticBearingSpec::Model::kCurrentStiffness) {
      amb.pid_state = next;
      next += radial ? 4 : 2;
    }
    (radial ? radial_ambs_ : axial_ambs_).push_back(amb);
  }
  for (const BackupBearingSpec& b : spec.backup_bearings) {
    Bb bb;
    bb.spec = &b;
    bb.node = model.Find(b.name)->node;
    bb.rows = rows2(bb.node);
    if (b.housing.present) {
      bb.housing_state = next;
      next += 4;
    }
    if (b.type == BackupBearingSpec::Type::kRolling) bb.race_state = next++;
    bbs_.push_back(bb);
  }
  contacts_ = static_cast<int>(bbs_.size());  // contact elements: each BB, then the ABBs
  for (const AxialBackupBearingSpec& b : spec.axial_backup_bearings) {
    Abb abb{&b, red_.NodeRows(model.Find(b.name)->node), model.Find(b.name)->node};
    for (const Bb& bb : bbs_) {
      if (bb.node != abb.node || bb.housing_state < 0) continue;
      if (abb.housing_state >= 0)
        throw InputError(SourceLocation{spec.source_file}, "axial_backup_bearings." + b.name,
                         "at most one radial backup bearing with a housing at the ABB's node "
                         "(the combined bearing's housing)",
                         "two or more at node " + std::to_string(abb.node),
                         "give the housing to one of them only");
      abb.housing_state = bb.housing_state;
      abb.housing_mass = bb.spec->housing.mass;
    }
    abb.contact = contacts_;
    contacts_ += AbbContactCount(b);
    abbs_.push_back(abb);
  }
  for (const UnbalanceSpec& u : spec.loads.unbalance) {
    const int node = model.Find(u.name)->node;
    unbalances_.push_back({u.amount, u.phase_deg * kPi / 180, node});
  }
  BuildPorts();
  i_energy_ = next;
  // The four energy accounts, then the friction energy of each BB and ABB (J).
  size_ = next + 4 + static_cast<int>(bbs_.size() + abbs_.size());
  // Block structure of the reduced damping: modal/Rayleigh damping is diagonal on the kept
  // free-free modes and couples them to nothing (the static shapes are made of the other modes);
  // checked here, dense otherwise.
  {
    Eigen::MatrixXd rest = red_.C;
    c_diag_ = red_.C.diagonal();
    for (const auto& [first, count] : red_.static_blocks) {
      c_blocks_.push_back({first, red_.C.block(first, first, count, count)});
      rest.block(first, first, count, count).setZero();
      c_diag_.segment(first, count).setZero();
    }
    rest.diagonal() -= c_diag_;
    const double scale = red_.C.cwiseAbs().maxCoeff();
    // Off-block entries below 1e-9 of max|C| are round-off of nearly degenerate modal pairs
    // (~1e-13 measured) and are dropped; anything larger keeps the dense product.
    c_dense_ = scale > 0 && rest.cwiseAbs().maxCoeff() > 1e-9 * scale;
  }
  // Gyroscopic: only the plane-A / plane-B blocks are non-zero when the basis is split.
  if (red_.plane_a > 0) {
    const int nb = n_ - n_a_;
    const double g = red_.G.cwiseAbs().maxCoeff();
    const double diag_blocks = std::max(red_.G.topLeftCorner(n_a_, n_a_).cwiseAbs().maxCoeff(),
                                        red_.G.bottomRightCorner(nb, nb).cwiseAbs().maxCoeff());
    TD_CHECK(diag_blocks <= 1e-10 * g, "gyroscopic matrix couples a bending plane to itself");
    G_ab_ = red_.G.topRightCorner(n_a_, nb);
    G_ba_ = red_.G.bottomLeftCorner(nb, n_a_);
  } else {
    G_ab_ = red_.G;
  }
  for (const Abb& b : abbs_) max_pads_ = std::max(max_pads_, static_cast<size_t>(b.spec->pads));

  // Gravity as modal force: basis^T M (r_x g_x + r_y g_y), precomputed per model.
  gravity_modal_ = red_.translation_force.col(0) * spec.loads.gravity[0] +
                   red_.translation_force.col(1) * spec.loads.gravity[1];

  // Static equilibrium before the drop: the radial AMBs hold their nodes centred (Lagrange
  // multipliers = bias forces), supports deflect: Kr q + R^T lambda = g, R q = 0 (R: the AMB
  // rows). Solved in the null space N of R, q = N y with (N^T Kr N) y = N^T g, then
  // R^T lambda = g - Kr q, so that each rank test sees one unit: the KKT matrix [Kr R^T; R 0]
  // mixes modal stiffness (up to omega_max^2 ~ 1e10 1/s^2) with the dimensionless AMB rows, and
  // once a support stiffens the rigid-body coordinates its constraint pivots (~ R^2 / k) fall
  // ~1e-17 below the largest: a relative threshold then took a supported rotor for unsupported.
  Eigen::MatrixXd Kr = red_.omega2.asDiagonal();
  for (const Support& s : supports_) {
    Eigen::Matrix2d ks;
    ks << s.spec->kxx, s.spec->kxy, s.spec->kyx, s.spec->kyy;
    Kr += s.rows.transpose() * ks * s.rows;
  }
  const int nc = 2 * static_cast<int>(radial_ambs_.size());
  Eigen::MatrixXd R(nc, n_);
  for (size_t a = 0; a < radial_ambs_.size(); ++a) R.middleRows(2 * a, 2) = radial_ambs_[a].rows;
  q0_ = Eigen::VectorXd::Zero(n_);
  if (gravity_modal_.norm() > 0) {
    const std::string found = std::to_string(radial_ambs_.size()) + " radial AMBs and " +
                              std::to_string(supports_.size()) + " supports";
    Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(n_, nc);
    Eigen::MatrixXd N = Eigen::MatrixXd::Identity(n_, n_);
    if (nc > 0) {
      qr.setThreshold(1e-12);
      qr.compute(R.transpose());
      // Independent centring constraints: two AMBs at one node, or more AMB directions than
      // reduced coordinates, cannot all be held.
      if (qr.rank() < nc)
        throw InputError(SourceLocation{spec.source_file}, "magnetic_bearings",
                         "radial AMBs that constrain independent directions (at distinct nodes, "
                         "no more AMB directions than the " +
                             std::to_string(n_) + " reduced coordinates)",
                         found + ": the AMB constraints are dependent",
                         "move AMBs that share a node, or keep more modes in rotor.reduction");
      N = (qr.householderQ() * Eigen::MatrixXd::Identity(n_, n_)).rightCols(n_ - nc);
    }
    Eigen::FullPivLU<Eigen::MatrixXd> lu(N.transpose() * Kr * N);
    lu.setThreshold(1e-12);
    if (lu.rank() < n_ - nc)
      throw InputError(SourceLocation{spec.source_file}, "magnetic_bearings / supports",
                       "a rotor statically supported before the drop (two or more radial AMBs or "
                       "supports)",
                       found,
                       "add a second radial magnetic bearing or a support, or set gravity to 0");
    q0_ = N * lu.solve(N.transpose() * gravity_modal_);
    if (nc > 0) {
      // Exact (the residual lies in the range of R^T); QR gives the least-squares solution.
      const Eigen::VectorXd lambda = qr.solve(Eigen::VectorXd(gravity_modal_ - Kr * q0_));
      for (size_t a = 0; a < radial_ambs_.size(); ++a)
        radial_ambs_[a].bias = -lambda.segment(2 * a, 2);
    }
  }
  // Axial: the axial AMBs share the axial force and axial gravity.
  const double axial_load = AxialForce(0.0) + model.rotor.mass * spec.loads.gravity[2];
  for (Amb& a : axial_ambs_) a.bias(0) = -axial_load / static_cast<double>(axial_ambs_.size());
  omega0_ = spec.speed_rpm * 2 * kPi / 60;
}

void DropDynamics::BuildPorts() {
  n_a_ = red_.plane_a > 0 ? red_.plane_a : n_;
  // Rows needed per node: x, y for radial components, also thx, thy where an ABB acts.
  std::map<int, int> need;
  auto want = [&](int node, int r) { need[node] = std::max(need[node], r); };
  for (const Support& s : supports_) want(s.node, 2);
  for (const Amb& a : radial_ambs_) want(a.node, 2);
  for (const Bb& b : bbs_) want(b.node, 2);
  for (const Abb& b : abbs_) want(b.node, 4);
  for (const Unbalance& u : unbalances_) want(u.node, 2);
  // Each basis row goes to plane A or B (by where it is non-zero), or to A if not split.
  const int nb = n_ - n_a_;
  std::vector<std::pair<int, int>> rows_a, rows_b;  // (node, dof)
  auto in_b = [&](int node, int dof) {
    if (red_.plane_a == 0) return false;
    const auto row = red_.basis.row(Model::Dof(node, dof));
    const double a = row.head(n_a_).cwiseAbs().maxCoeff(), b = row.tail(nb).cwiseAbs().maxCoeff();
    TD_CHECK(a == 0 || b == 0, "a basis row spans both bending planes");
    return b > 0;
  };
  for (const auto& [node, r] : need)
    for (int d = 0; d < r; ++d) (in_b(node, d) ? rows_b : rows_a).push_back({node, d});
  np_a_ = static_cast<int>(rows_a.size());
  const int np = np_a_ + static_cast<int>(rows_b.size());
  P_a_.resize(np_a_, n_a_);
  P_b_.resize(np - np_a_, nb);
  std::map<std::pair<int, int>, int> index;
  for (int i = 0; i < np_a_; ++i) {
    P_a_.row(i) = red_.basis.row(Model::Dof(rows_a[i].first, rows_a[i].second)).head(n_a_);
    index[rows_a[i]] = i;
  }
  for (int i = 0; i < np - np_a_; ++i) {
    P_b_.row(i) = red_.basis.row(Model::Dof(rows_b[i].first, rows_b[i].second)).tail(nb);
    index[rows_b[i]] = np_a_ + i;
  }
  auto ports = [&](int node, int r) {
    std::array<int, 4> p{};
    for (int d = 0; d < r; ++d) p[d] = index.at({node, d});
    return p;
  };
  for (Support& s : supports_) s.port = ports(s.node, 2);
  for (Amb& a : radial_ambs_) a.port = ports(a.node, 2);
  for (Bb& b : bbs_) b.port = ports(b.node, 2);
  for (Abb& b : abbs_) b.port = ports(b.node, 4);
  for (Unbalance& u : unbalances_) u.port = ports(u.node, 2);
  np_ = np;
}

DropWorkspace DropDynamics::NewWorkspace() const {
  DropWorkspace ws;
  ws.f.setZero(n_);
  ws.work.setZero(n_);
  ws.u.setZero(np_);
  ws.ud.setZero(np_);
  ws.fp.setZero(np_);
  ws.pad_force.assign(max_pads_, 0.0);
  ws.scratch.assign(size_, 0.0);
  return ws;
}

std::vector<double> DropDynamics::InitialState() const {
  std::vector<double> x(size_, 0.0);
  for (int i = 0; i < n_; ++i) x[i_q_ + i] = q0_(i);
  x[i_omega_] = omega0_;
  return x;
}

double DropDynamics::AxialForce(double t) const {
  const auto& table = model_.spec.loads.axial_force_table;
  if (table.empty()) return model_.spec.loads.axial_force;
  if (t <= table.front()[0]) return table.front()[1];
  if (t >= table.back()[0]) return table.back()[1];
  auto it = std::upper_bound(table.begin(), table.end(), t,
                             [](double v, const std::array<double, 2>& e) { return v < e[0]; });
  const auto& b = *it;
  const auto& a = *(it - 1);
  return a[1] + (b[1] - a[1]) * (t - a[0]) / (b[0] - a[0]);
}

void DropDynamics::Rhs(const double* x, double* dxdt, double t, bool failed, DropWorkspace& ws,
                       DropOutputs* out) const {
  const ProblemSpec& spec = model_.spec;
  const Eigen::Map<const Eigen::VectorXd> q(x + i_q_, n_), qd(x + i_qd_, n_);
  Eigen::Map<Eigen::VectorXd> dq(dxdt + i_q_, n_), dqd(dxdt + i_qd_, n_);
  const double omega = x[i_omega_];
  const double z = x[i_z_], zd = x[i_zd_];
  for (int i = i_zd_ + 1; i < size_; ++i) dxdt[i] = 0.0;

  Eigen::VectorXd& f = ws.f;  // modal force
  Eigen::VectorXd &pu = ws.u, &pud = ws.ud, &pf = ws.fp, &work = ws.work;
  f = gravity_modal_;
  // All port motions at once; components add their forces to pf (the same rows).
  const int nb = n_ - n_a_, npb = static_cast<int>(pu.size()) - np_a_;
  pu.head(np_a_).noalias() = P_a_ * q.head(n_a_);
  pud.head(np_a_).noalias() = P_a_ * qd.head(n_a_);
  if (npb > 0) {
    pu.tail(npb).noalias() = P_b_ * q.tail(nb);
    pud.tail(npb).noalias() = P_b_ * qd.tail(nb);
  }
  pf.setZero();
  auto u2 = [&](const std::array<int, 4>& p) { return Eigen::Vector2d(pu[p[0]], pu[p[1]]); };
  auto ud2 = [&](const std::array<int, 4>& p) { return Eigen::Vector2d(pud[p[0]], pud[p[1]]); };
  auto add2 = [&](const std::array<int, 4>& p, const Eigen::Vector2d& v) {
    pf[p[0]] += v(0);
    pf[p[1]] += v(1);
  };
  double p_in = qd.dot(gravity_modal_), p_friction = 0, p_contact = 0, p_other = 0;
  double torque = 0;                                                      // on the spin, N m
  double fz = AxialForce(t) + model_.rotor.mass * spec.loads.gravity[2];  // axial, N
  p_in += fz * zd;

  // Linear supports.
  for (const Support& s : supports_) {
    const Eigen::Vector2d u = u2(s.port), ud = ud2(s.port);
    Eigen::Matrix2d k, c;
    k << s.spec->kxx, s.spec->kxy, s.spec->kyx, s.spec->kyy;
    c << s.spec->cxx, s.spec->cxy, s.spec->cyx, s.spec->cyy;
    const Eigen::Vector2d fs = -k * u, fd = -c * ud;
    add2(s.port, fs + fd);
    p_in += fs.dot(ud);
    p_other -= fd.dot(ud);
  }

  // Magnetic bearings.
  auto amb_axis = [&](const Amb& a, int axis, double u, double ud, double bias, double s) {
    AmbAxisState state;
    const int iI = a.pid_state + 2 * axis, iD = iI + 1;
    if (a.pid_state >= 0) state = {x[iI], x[iD]};
    const AmbAxisLoads l = EvaluateAmbAxis(*a.spec, u, ud, bias, state, s);
    if (a.pid_state >= 0) {
      dxdt[iI] = l.integral_rate;
      dxdt[iD] = l.filtered_rate;
    }
    return l.force;
  };
  for (const Amb& a : radial_ambs_) {
    const double s = AmbFailureFactor(spec.drop, t, failed, a.fails);
    const Eigen::Vector2d u = u2(a.port), ud = ud2(a.port);
    const Eigen::Vector2d fa(amb_axis(a, 0, u(0), ud(0), a.bias(0), s),
                             amb_axis(a, 1, u(1), ud(1), a.bias(1), s));
    add2(a.port, fa);
    p_in += fa.dot(ud);
  }
  for (const Amb& a : axial_ambs_) {
    const double fa =
        amb_axis(a, 0, z, zd, a.bias(0), AmbFailureFactor(spec.drop, t, failed, a.fails));
    fz += fa;
    p_in += fa * zd;
  }

  // Radial backup bearings.
  if (out) out->bb.assign(bbs_.size(), {});
  for (size_t b = 0; b < bbs_.size(); ++b) {
    const Bb& bb = bbs_[b];
    const BackupBearingSpec& s = *bb.spec;
    const Eigen::Vector2d u = u2(bb.port), ud = ud2(bb.port);
    Eigen::Vector2d h = Eigen::Vector2d::Zero(), hd = Eigen::Vector2d::Zero();
    if (bb.housing_state >= 0) {
      h << x[bb.housing_state], x[bb.housing_state + 1];
      hd << x[bb.housing_state + 2], x[bb.housing_state + 3];
    }
    BbKinematics k;
    k.rel = u - h;
    k.rel_rate = ud - hd;
    k.spin = omega;
    const double race = bb.race_state >= 0 ? x[bb.race_state] : 0.0;
    k.race_speed = race;
    // A contact held open (simulation.contact_events) carries no load.
    const BbLoads l = !ws.open.empty() && ws.open[b] ? BbLoads{} : EvaluateBb(s, k);
    const Eigen::Vector2d f_rotor = l.force;
    const double fn = l.normal_force, race_torque = l.race_torque;
    if (l.in_contact) {
      torque += l.spin_torque;
      p_friction += l.friction_power;
      dxdt[i_energy_ + 4 + b] = l.friction_power;
      p_contact += l.damping_power;
    }
    add2(bb.port, f_rotor);
    if (bb.housing_state >= 0) {
      const int ih = bb.housing_state;
      const HousingSpec& hs = s.housing;
      const Eigen::Vector2d fd = -hs.damping * hd;
      const Eigen::Vector2d acc = (-hs.stiffness * h + fd - f_rotor) / hs.mass;
      dxdt[ih] = hd(0);
      dxdt[ih + 1] = hd(1);
      dxdt[ih + 2] = acc(0);
      dxdt[ih + 3] = acc(1);
      p_other -= fd.dot(hd);
    }
    if (bb.race_state >= 0) {
      const double drag = s.inner_race.drag_torque * std::tanh(race / kRaceDragSpeed);
      dxdt[bb.race_state] = (race_torque - drag) / s.inner_race.inertia;
      p_other += drag * race;
    }
    if (out) out->bb[b] = {fn, k.rel(0), k.rel(1), l.in_contact};
  }

  // Axial backup bearings (seed eqs. (1)-(5)).
  if (out) {
    out->abb_force.assign(abbs_.size(), 0.0);
    out->abb_z.assign(abbs_.size(), 0.0);
    out->abb_tilt.assign(abbs_.size(), 0.0);
    out->abb_pad_force.assign(abbs_.size(), {});
  }
  for (size_t b = 0; b < abbs_.size(); ++b) {
    const AxialBackupBearingSpec& s = *abbs_[b].spec;
    const std::array<int, 4>& port = abbs_[b].port;
    const Eigen::Vector4d u(pu[port[0]], pu[port[1]], pu[port[2]], pu[port[3]]);
    const Eigen::Vector4d ud(pud[port[0]], pud[port[1]], pud[port[2]], pud[port[3]]);
    AbbKinematics k;
    k.z = z;
    k.z_rate = zd;
    k.tilt = u.tail<2>();
    k.tilt_rate = ud.tail<2>();
    k.lateral_rate = ud.head<2>();
    const int ih = abbs_[b].housing_state;
    if (ih >= 0) k.lateral_rate -= Eigen::Vector2d(x[ih + 2], x[ih + 3]);  // slip on the face
    k.spin = omega;
    const AbbLoads l = EvaluateAbb(s, k, ws.pad_force.data(),
                                   ws.open.empty() ? nullptr : ws.open.data() + abbs_[b].contact);
    fz += l.axial_force;
    torque += l.spin_torque;
    for (int d = 0; d < 4; ++d) pf[port[d]] += l.lateral(d);
    if (ih >= 0) {  // reaction of the lateral friction on the shared housing (BB loop set acc)
      dxdt[ih + 2] -= l.lateral(0) / abbs_[b].housing_mass;
      dxdt[ih + 3] -= l.lateral(1) / abbs_[b].housing_mass;
    }
    p_friction += l.friction_power;
    dxdt[i_energy_ + 4 + bbs_.size() + b] = l.friction_power;
    p_contact += l.damping_power;
    if (out) {
      out->abb_force[b] = l.normal_force;
      out->abb_z[b] = s.side == AxialBackupBearingSpec::Side::kMinus ? -z : z;
      out->abb_tilt[b] = l.tilt;
      out->abb_pad_force[b].assign(ws.pad_force.begin(), ws.pad_force.begin() + s.pads);
    }
  }

  // Unbalance (the angular-acceleration term is neglected, docs/physics.md).
  for (const Unbalance& ub : unbalances_) {
    const double a = x[i_phi_] + ub.phase;
    const Eigen::Vector2d fu =
        ub.amount * omega * omega * Eigen::Vector2d(std::cos(a), std::sin(a));
    add2(ub.port, fu);
    p_in += fu.dot(ud2(ub.port));
  }
  f.head(n_a_).noalias() += P_a_.transpose() * pf.head(np_a_);
  if (npb > 0) f.tail(nb).noalias() += P_b_.transpose() * pf.tail(npb);

  // Lateral equations (mass-normalised basis).
  dq = qd;
  if (c_dense_) {
    work.noalias() = red_.C * qd;
  } else {
    // Material damping is diagonal on the modes and dense only among the static shapes.
    work = c_diag_.cwiseProduct(qd);
    for (const auto& [first, block] : c_blocks_)
      work.segment(first, block.rows()).noalias() += block * qd.segment(first, block.rows());
  }
  p_other += qd.dot(work);
  dqd = f - red_.omega2.cwiseProduct(q) - work;
  if (nb > 0 && red_.plane_a > 0) {
    work.head(n_a_).noalias() = G_ab_ * qd.tail(nb);
    work.tail(nb).noalias() = G_ba_ * qd.head(n_a_);
  } else {
    work.noalias() = G_ab_ * qd;
  }
  dqd -= omega * work;

  // Spin and axial.
  dxdt[i_phi_] = omega;
  const bool driven = !failed || spec.drop.drive == DropSpec::Drive::kHold;
  if (driven) {
    dxdt[i_omega_] = 0.0;
    p_in -= torque * omega;  // the drive supplies what friction takes
  } else {
    dxdt[i_omega_] = torque / model_.rotor.Ip;
  }
  dxdt[i_z_] = zd;
  dxdt[i_zd_] = fz / model_.rotor.mass;

  dxdt[i_energy_ + kFriction] = p_friction;
  dxdt[i_energy_ + kContactDamping] = p_contact;
  dxdt[i_energy_ + kOtherDamping] = p_other;
  dxdt[i_energy_ + kInputWork] = p_in;
}

double DropDynamics::MechanicalEnergy(const double* x) const {
  const Eigen::Map<const Eigen::VectorXd> q(x + i_q_, n_), qd(x + i_qd_, n_);
  double e = 0.5 * qd.squaredNorm() + 0.5 * q.dot(red_.omega2.cwiseProduct(q));
  e += 0.5 * model_.rotor.Ip * x[i_omega_] * x[i_omega_];
  e += 0.5 * model_.rotor.mass * x[i_zd_] * x[i_zd_];
  for (const Bb& bb : bbs_) {
    const BackupBearingSpec& s = *bb.spec;
    Eigen::Vector2d h = Eigen::Vector2d::Zero();
    if (bb.housing_state >= 0) {
      const int ih = bb.housing_state;
      h << x[ih], x[ih + 1];
      e += 0.5 * s.housing.mass * (x[ih + 2] * x[ih + 2] + x[ih + 3] * x[ih + 3]);
      e += 0.5 * s.housing.stiffness * h.squaredNorm();
    }
    if (bb.race_state >= 0) e += 0.5 * s.inner_race.inertia * x[bb.race_state] * x[bb.race_state];
    e += BbElasticEnergy(s.contact, (bb.rows * q - h).norm() - s.clearance);
  }
  // ABB contact springs.
  for (const Abb& ab : abbs_) {
    const Eigen::Vector4d u = ab.rows * q;
    AbbKinematics k;
    k.z = x[i_z_];
    k.tilt = u.tail<2>();
    e += EvaluateAbb(*ab.spec, k).elastic_energy;
  }
  return e;
}

DropDynamics::Levitation DropDynamics::LevitatedStability() const {
  Levitation result{std::complex<double>(std::nan(""), 0.0), 0.0};
  const std::vector<int> idx = FeedbackStates(/*without_failed_controllers=*/false);
  const int m = static_cast<int>(idx.size());
  DropWorkspace ws = NewWorkspace();
  std::vector<double> x = InitialState(), fp(size_), fm(size_);
  Eigen::MatrixXd J(m, m);
  for (int c = 0; c < m; ++c) {
    const int j = idx[c];
    const double x0 = x[j];
    // The levitated right-hand side is linear: the step only trades rounding for nothing.
    const double h = 1e-9 * (1.0 + std::abs(x0));
    x[j] = x0 + h;
    Rhs(x.data(), fp.data(), 0.0, false, ws);
    x[j] = x0 - h;
    Rhs(x.data(), fm.data(), 0.0, false, ws);
    x[j] = x0;
    for (int r = 0; r < m; ++r) J(r, c) = (fp[idx[r]] - fm[idx[r]]) / (2 * h);
  }
  if (m == 0 || !J.allFinite()) return result;
  Eigen::EigenSolver<Eigen::MatrixXd> eig(J, false);
  if (eig.info() != Eigen::Success) return result;
  const Eigen::VectorXcd& ev = eig.eigenvalues();
  result.least_stable = ev(0);
  for (Eigen::Index i = 0; i < ev.size(); ++i) {
    if (ev(i).real() > result.least_stable.real()) result.least_stable = ev(i);
    result.spectral_radius = std::max(result.spectral_radius, std::abs(ev(i)));
  }
  return result;
}

std::vector<int> DropDynamics::DroppedFeedbackStates() const {
  return FeedbackStates(/*without_failed_controllers=*/true);
}

std::vector<int> DropDynamics::FeedbackStates(bool without_failed_controllers) const {
  std::vector<bool> excluded(size_, false);
  excluded[i_phi_] = excluded[i_omega_] = true;
  for (const Bb& bb : bbs_)
    if (bb.race_state >= 0) excluded[bb.race_state] = true;
  for (const auto* group : {&radial_ambs_, &axial_ambs_})
    for (const Amb& a : *group)
      if (without_failed_controllers && a.fails && a.pid_state >= 0)
        for (int k = 0; k < (a.spec->type == MagneticBearingSpec::Type::kRadial ? 4 : 2); ++k)
          excluded[a.pid_state + k] = true;
  std::vector<int> idx;
  for (int i = 0; i < i_energy_; ++i)
    if (!excluded[i]) idx.push_back(i);
  return idx;
}

std::vector<double> DropDynamics::AbsoluteTolerances(double atol) const {
  std::vector<double> a(size_, atol);
  // Rates: a rate error e_v on a coordinate oscillating at omega_i moves its displacement by
  // about e_v / omega_i, so `modal` gives the rate atol * omega_i (floored at the first flexible
  // frequency, for the rigid-body coordinates); `uniform` gives atol in m/s.
  const bool modal = model_.spec.simulation.rate_tolerance == SimulationSpec::RateTolerance::kModal;
  double omega_floor = 0;
  for (int i = 0; i < n_; ++i) {
    const double w = std::sqrt(std::max(red_.omega2(i), 0.0));
    if (w > 1e-3 && (omega_floor == 0 || w < omega_floor)) omega_floor = w;
  }
  if (omega_floor == 0) omega_floor = 1.0;
  // A reduced coordinate's scale: its largest displacement at a force port (rotations weighted
  // by 0.1 m, a typical collar radius).
  for (int i = 0; i < n_; ++i) {
    double s = 0;
    for (int node : red_.port_nodes) {
      const auto rows = red_.NodeRows(node);
      s = std::max({s, std::abs(rows(0, i)), std::abs(rows(1, i)), 0.1 * std::abs(rows(2, i)),
                    0.1 * std::abs(rows(3, i))});
    }
    if (s > 0) {
      a[i_q_ + i] = atol / s;
      const double w = std::max(std::sqrt(std::max(red_.omega2(i), 0.0)), omega_floor);
      a[i_qd_ + i] = modal ? atol / s * w : atol / s;
    }
  }
  a[i_phi_] = a[i_omega_] = 1e3 * atol;  // rad, rad/s: the relative tolerance governs
  for (int i = i_energy_; i < size_; ++i) a[i] = 1e300;  // energy accounts: not controlled
  return a;
}

const std::string& DropDynamics::ContactOwner(int j) const {
  TD_CHECK(j >= 0 && j < contacts_, "contact element index out of range");
  if (j < static_cast<int>(bbs_.size())) return bbs_[j].spec->name;
  for (size_t b = abbs_.size(); b-- > 0;)
    if (j >= abbs_[b].contact) return abbs_[b].spec->name;
  TD_CHECK(false, "contact element without an owner");
  return bbs_.front().spec->name;
}

void DropDynamics::ContactGaps(const double* x, double* gap, double* gap_rate) const {
  const Eigen::Map<const Eigen::VectorXd> q(x + i_q_, n_), qd(x + i_qd_, n_);
  for (size_t b = 0; b < bbs_.size(); ++b) {
    const Bb& bb = bbs_[b];
    BbKinematics k;
    k.rel.noalias() = bb.rows * q;
    k.rel_rate.noalias() = bb.rows * qd;
    if (bb.housing_state >= 0) {
      k.rel -= Eigen::Vector2d(x[bb.housing_state], x[bb.housing_state + 1]);
      k.rel_rate -= Eigen::Vector2d(x[bb.housing_state + 2], x[bb.housing_state + 3]);
    }
    const BbGap g = BbContactGap(*bb.spec, k);
    gap[b] = g.gap;
    gap_rate[b] = g.rate;
  }
  for (const Abb& ab : abbs_) {
    AbbKinematics k;
    k.z = x[i_z_];
    k.z_rate = x[i_zd_];
    k.tilt.noalias() = ab.rows.bottomRows<2>() * q;
    k.tilt_rate.noalias() = ab.rows.bottomRows<2>() * qd;
    AbbContactGaps(*ab.spec, k, gap + ab.contact, gap_rate + ab.contact);
  }
}

Eigen::Vector4d DropDynamics::EnergyAccounts(const double* x) const {
  return Eigen::Map<const Eigen::Vector4d>(x + i_energy_);
}

std::vector<double> DropDynamics::FrictionEnergies(const double* x) const {
  return std::vector<double>(x + i_energy_ + 4, x + size_);
}

std::vector<std::string> DropDynamics::ChannelNames() const {
  std::vector<std::string> c;
  for (const Bb& bb : bbs_) {
    const std::string& n = bb.spec->name;
    c.insert(c.end(), {n + ".x", n + ".y", n + ".force"});
    if (bb.race_state >= 0) c.push_back(n + ".inner_race_speed");
  }
  for (const Amb& a : radial_ambs_) c.insert(c.end(), {a.spec->name + ".x", a.spec->name + ".y"});
  for (const Amb& a : axial_ambs_) c.push_back(a.spec->name + ".z");
  for (const Abb& b : abbs_) {
    const std::string& n = b.spec->name;
    c.insert(c.end(), {n + ".z", n + ".tilt", n + ".force"});
    for (int i = 1; i <= b.spec->pads; ++i) c.push_back(n + ".pad" + std::to_string(i) + ".force");
  }
  c.push_back("rotor.speed");
  return c;
}

void DropDynamics::Channels(const double* x, double t, bool failed, DropWorkspace& ws,
                            double* values) const {
  DropOutputs& out = ws.out;
  Rhs(x, ws.scratch.data(), t, failed, ws, &out);
  int k = 0;
  for (size_t b = 0; b < bbs_.size(); ++b) {
    values[k++] = out.bb[b].rel_x;
    values[k++] = out.bb[b].rel_y;
    values[k++] = out.bb[b].force;
    if (bbs_[b].race_state >= 0) values[k++] = x[bbs_[b].race_state];
  }
  for (const Amb& a : radial_ambs_) {  // port motions of x, left in ws.u by the Rhs call above
    values[k++] = ws.u[a.port[0]];
    values[k++] = ws.u[a.port[1]];
  }
  for (size_t a = 0; a < axial_ambs_.size(); ++a) values[k++] = x[i_z_];
  for (size_t b = 0; b < abbs_.size(); ++b) {
    values[k++] = out.abb_z[b];
    values[k++] = out.abb_tilt[b];
    values[k++] = out.abb_force[b];
    for (double p : out.abb_pad_force[b]) values[k++] = p;
  }
  values[k++] = x[i_omega_];
}

}  // namespace touchdown::sim
