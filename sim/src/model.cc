#include "touchdown/sim/model.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <numbers>
#include <sstream>

#include "touchdown/sim/timoshenko_element.h"

namespace touchdown::sim {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kNodeTolerance = 1e-6;  // m: an `at` within 1 um of a node is on that node

std::string FormatLength(double z) {
  std::ostringstream s;
  s.precision(6);
  s << z;
  return s.str();
}

void BuildMesh(const RotorSpec& rotor, Model* m) {
  m->node_z.push_back(0.0);
  for (const ShaftSectionSpec& sec : rotor.shaft) {
    const double z0 = m->node_z.back();
    for (int e = 1; e <= sec.elements; ++e) m->node_z.push_back(z0 + sec.length * e / sec.elements);
  }
  m->n_nodes = static_cast<int>(m->node_z.size());
  m->n_elements = m->n_nodes - 1;
  m->n_dof = 4 * m->n_nodes;
}

/// A rigid inertia piece for the mass properties: own diametral inertia, mass, axial position.
struct InertiaPart {
  double id_own, mass, z;
};

void AssembleShaft(const RotorSpec& rotor, Model* m, std::vector<InertiaPart>* parts, double* ip) {
  m->M.setZero(m->n_dof, m->n_dof);
  m->K.setZero(m->n_dof, m->n_dof);
  m->G.setZero(m->n_dof, m->n_dof);
  int node = 0;
  for (const ShaftSectionSpec& sec : rotor.shaft) {
    BeamSection b;
    b.length = sec.length / sec.elements;
    b.od = sec.od;
    b.id = sec.id;
    b.E = sec.material.E;
    b.G = sec.material.G;
    b.rho = sec.material.rho;
    b.shear_factor = rotor.shear_factor;
    const BeamElementMatrices e = TimoshenkoElementMatrices(b);
    const double area = kPi / 4 * (b.od * b.od - b.id * b.id);
    const double me = b.rho * area * b.length;
    for (int k = 0; k < sec.elements; ++k, ++node) {
      const int d = Model::Dof(node, 0);
      m->M.block<8, 8>(d, d) += e.M;
      m->K.block<8, 8>(d, d) += e.K;
      m->G.block<8, 8>(d, d) += e.G;
      const double zc = 0.5 * (m->node_z[node] + m->node_z[node + 1]);
      *ip += me * (b.od * b.od + b.id * b.id) / 8;
      // hollow cylinder: own diametral inertia about its centre
      parts->push_back(
          {me * ((b.od * b.od + b.id * b.id) / 16 + b.length * b.length / 12), me, zc});
    }
  }
}

}  // namespace

int Model::NodeAt(double z) const {
  auto it = std::lower_bound(node_z.begin(), node_z.end(), z - kNodeTolerance);
  if (it != node_z.end() && std::abs(*it - z) <= kNodeTolerance)
    return static_cast<int>(it - node_z.begin());
  return -1;
}

const Attachment* Model::Find(const std::string& name) const {
  for (const Attachment& a : attachments)
    if (a.name == name) return &a;
  return nullptr;
}

namespace {

int RequireNode(const Model& m, const std::string& key_path, double at,
                const SourceLocation& where) {
  const int node = m.NodeAt(at);
  if (node >= 0) return node;
  auto it = std::lower_bound(m.node_z.begin(), m.node_z.end(), at);
  std::string nearest;
  if (it != m.node_z.begin())
    nearest += "node " + std::to_string(it - m.node_z.begin() - 1) +
               " at z = " + FormatLength(*(it - 1)) + " m";
  if (it != m.node_z.end()) {
    if (!nearest.empty()) nearest += " and ";
    nearest +=
        "node " + std::to_string(it - m.node_z.begin()) + " at z = " + FormatLength(*it) + " m";
  }
  throw InputError(where, key_path + ".at", "an axial position on a rotor node",
                   FormatLength(at) + " m",
                   "nearest nodes: " + nearest +
                       "; move the component or split a shaft section so that a node falls there");
}

}  // namespace

std::shared_ptr<const Model> AssembleModel(const ProblemSpec& spec) {
  auto m = std::make_shared<Model>();
  m->spec = spec;
  if (spec.rotor.shaft.empty())
    throw InputError(SourceLocation{spec.source_file}, "rotor.shaft", "at least one shaft section",
                     "none");
  BuildMesh(spec.rotor, m.get());

  double ip = 0;
  std::vector<InertiaPart> parts;
  AssembleShaft(spec.rotor, m.get(), &parts, &ip);

  // Disks.
  for (const DiskSpec& d : spec.rotor.disks) {
    const int node = RequireNode(*m, "rotor.disks." + d.name, d.at, d.where);
    m->attachments.push_back({d.name, "disk", d.at, node});
    const int i = Model::Dof(node, 0);
    m->M(i, i) += d.mass;
    m->M(i + 1, i + 1) += d.mass;
    m->M(i + 2, i + 2) += d.Id;
    m->M(i + 3, i + 3) += d.Id;
    m->G(i + 2, i + 3) += d.Ip;
    m->G(i + 3, i + 2) -= d.Ip;
    ip += d.Ip;
    parts.push_back({d.Id, d.mass, m->node_z[node]});
  }

  // Mass properties.
  double mass = 0, mz = 0;
  for (const InertiaPart& p : parts) {
    mass += p.mass;
    mz += p.mass * p.z;
  }
  m->rotor.mass = mass;
  m->rotor.Ip = ip;
  m->rotor.cg = mz / mass;
  m->rotor.length = m->node_z.back();
  for (const InertiaPart& p : parts)
    m->rotor.Id_cg += p.id_own + p.mass * (p.z - m->rotor.cg) * (p.z - m->rotor.cg);

  // Component attachments (node placement validated here).
  for (const SupportSpec& s : spec.supports)
    m->attachments.push_back(
        {s.name, "support", s.at, RequireNode(*m, "supports." + s.name, s.at, s.where)});
  for (const MagneticBearingSpec& a : spec.magnetic_bearings)
    m->attachments.push_back(
        {a.name, a.type == MagneticBearingSpec::Type::kRadial ? "amb_radial" : "amb_axial", a.at,
         RequireNode(*m, "magnetic_bearings." + a.name, a.at, a.where)});
  for (const BackupBearingSpec& b : spec.backup_bearings)
    m->attachments.push_back(
        {b.name, "bb", b.at, RequireNode(*m, "backup_bearings." + b.name, b.at, b.where)});
  for (const AxialBackupBearingSpec& b : spec.axial_backup_bearings)
    m->attachments.push_back(
        {b.name, "abb", b.at, RequireNode(*m, "axial_backup_bearings." + b.name, b.at, b.where)});
  for (const UnbalanceSpec& u : spec.loads.unbalance)
    m->attachments.push_back(
        {u.name, "unbalance", u.at, RequireNode(*m, "loads.unbalance." + u.name, u.at, u.where)});

  // Free-free modes (M is positive definite; K is singular with 4 rigid-body modes).
  Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> eig(m->K, m->M);
  TD_CHECK(eig.info() == Eigen::Success, "free-free eigenproblem failed");
  m->free_free.omega = eig.eigenvalues().cwiseMax(0.0).cwiseSqrt();
  m->free_free.shapes = eig.eigenvectors();
  m->free_free.rigid = 4;
  for (int k = 0; k < 4; ++k) m->free_free.omega(k) = 0.0;

  // Material damping.
  const DampingSpec& dmp = spec.rotor.damping;
  switch (dmp.kind) {
    case DampingSpec::Kind::kNone:
      m->C.setZero(m->n_dof, m->n_dof);
      break;
    case DampingSpec::Kind::kRayleigh:
      m->C = dmp.alpha * m->M + dmp.beta * m->K;
      break;
    case DampingSpec::Kind::kModal: {
      const int r = m->free_free.rigid;
      const Eigen::MatrixXd MPhi = m->M * m->free_free.shapes.rightCols(m->n_dof - r);
      const Eigen::VectorXd c = 2 * dmp.modal_ratio * m->free_free.omega.tail(m->n_dof - r);
      m->C = MPhi * c.asDiagonal() * MPhi.transpose();
      break;
    }
  }
  BuildReduction(m.get());
  return m;
}

void ExternalLinearMatrices(const Model& model, bool include_amb, Eigen::MatrixXd* K_ext,
                            Eigen::MatrixXd* C_ext) {
  K_ext->setZero(model.n_dof, model.n_dof);
  C_ext->setZero(model.n_dof, model.n_dof);
  auto add = [&](int node, double kxx, double kxy, double kyx, double kyy, double cxx, double cxy,
                 double cyx, double cyy) {
    const int i = Model::Dof(node, 0);
    (*K_ext)(i, i) += kxx;
    (*K_ext)(i, i + 1) += kxy;
    (*K_ext)(i + 1, i) += kyx;
    (*K_ext)(i + 1, i + 1) += kyy;
    (*C_ext)(i, i) += cxx;
    (*C_ext)(i, i + 1) += cxy;
    (*C_ext)(i + 1, i) += cyx;
    (*C_ext)(i + 1, i + 1) += cyy;
  };
  for (const SupportSpec& s : model.spec.supports)
    add(model.Find(s.name)->node, s.kxx, s.kxy, s.kyx, s.kyy, s.cxx, s.cxy, s.cyx, s.cyy);
  if (!include_amb) return;
  for (const MagneticBearingSpec& a : model.spec.magnetic_bearings) {
    if (a.type != MagneticBearingSpec::Type::kRadial) continue;
    double k = a.stiffness, c = a.damping;
    if (a.model == MagneticBearingSpec::Model::kCurrentStiffness) {
      k = a.ki * a.pid.kp + a.ks;
      c = a.ki * a.pid.kd;
    }
    add(model.Find(a.name)->node, k, 0, 0, k, c, 0, 0, c);
  }
}

void AxialLinearStiffness(const Model& model, double* k_axial, double* c_axial) {
  *k_axial = 0;
  *c_axial = 0;
  for (const MagneticBearingSpec& a : model.spec.magnetic_bearings) {
    if (a.type != MagneticBearingSpec::Type::kAxial) continue;
    if (a.model == MagneticBearingSpec::Model::kCurrentStiffness) {
      *k_axial += a.ki * a.pid.kp + a.ks;
      *c_axial += a.ki * a.pid.kd;
    } else {
      *k_axial += a.stiffness;
      *c_axial += a.damping;
    }
  }
}

}  // namespace touchdown::sim
