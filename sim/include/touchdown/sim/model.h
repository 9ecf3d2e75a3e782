#pragma once
/// The assembled, immutable model (after MuJoCo's mjModel / Pinocchio's Model): built once from a
/// ProblemSpec by AssembleModel, validated there, then shared read-only by every simulation,
/// modal analysis and optimizer evaluation. Per-run state lives elsewhere (simulator.h).
///
/// Lateral DOFs: 4 per node, index 4*node + {0: x, 1: y, 2: thx, 3: thy} (m, m, rad, rad).
/// Axial motion is a single rigid DOF (rotor mass on the axial AMB / ABB); spin is a rigid DOF.
#include <Eigen/Core>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "touchdown/sim/problem_spec.h"

namespace touchdown::sim {

/// Mass properties of the whole rotor (shaft + disks).
struct RotorMassProperties {
  double mass = 0;    ///< kg
  double Ip = 0;      ///< polar moment of inertia about the spin axis, kg m^2
  double Id_cg = 0;   ///< diametral moment of inertia about the centre of gravity, kg m^2
  double cg = 0;      ///< axial position of the centre of gravity, m
  double length = 0;  ///< shaft length, m
};

/// Free-free undamped modes of the non-rotating rotor, mass-normalised (Phi^T M Phi = I),
/// ascending. The first `rigid` columns are the rigid-body modes (2 translations, 2 tilts).
struct FreeFreeModes {
  Eigen::VectorXd omega;   ///< natural frequencies, rad/s (n_modes)
  Eigen::MatrixXd shapes;  ///< mode shapes (n_dof x n_modes)
  int rigid = 4;           ///< number of rigid-body modes
};

/// A component's attachment to the rotor.
struct Attachment {
  std::string name;
  std::string kind;  ///< "disk", "support", "amb_radial", "amb_axial", "bb", "abb", "unbalance"
  double at = 0;     ///< m
  int node = 0;      ///< rotor node index
};

/// Reduced lateral model for the time simulation: q_full ~ basis * q, with the basis
/// M-orthonormal and K-diagonal: the free-free rigid-body modes, the kept flexible free-free
/// modes, then residual-flexibility (static correction) shapes at the force ports, Ritz-
/// orthogonalised. Per-step cost depends on `n` and the ports only, not on the FE mesh.
struct ReducedModel {
  int n = 0;              ///< reduced coordinates
  int rigid = 0;          ///< rigid-body coordinates (first in each plane, see plane_a)
  int flexible = 0;       ///< kept free-free flexible modes
  int static_shapes = 0;  ///< static-correction shapes
  /// > 0: the rotor's bending planes decouple, and coordinates [0, plane_a) move only plane A
  /// (x with its bending rotation), [plane_a, n) only plane B; G couples A with B only. Each
  /// plane is ordered rigid, flexible, static. 0: one block (rigid, flexible, static).
  int plane_a = 0;
  /// (first column, count) of each block of static-correction shapes; C is diagonal outside
  /// these blocks for modal or Rayleigh damping.
  std::vector<std::pair<int, int>> static_blocks;
  Eigen::MatrixXd basis;   ///< n_dof x n, basis^T M basis = I
  Eigen::VectorXd omega2;  ///< basis^T K basis (diagonal), rad^2/s^2 (n)
  Eigen::MatrixXd G;       ///< basis^T G basis, multiply by Omega (n x n)
  Eigen::MatrixXd C;       ///< basis^T C basis, material damping (n x n)
  /// basis^T M r for a unit rigid translation r in x (column 0) and y (column 1): the modal
  /// force per m/s^2 of a uniform lateral acceleration such as gravity, kg (n x 2).
  Eigen::MatrixXd translation_force;
  std::vector<int> port_nodes;  ///< nodes where forces act (static correction applied)
  /// Rows of `basis` for the 4 lateral DOFs of `node` (4 x n).
  Eigen::MatrixXd NodeRows(int node) const { return basis.middleRows(4 * node, 4); }
  double max_frequency_hz = 0;  ///< highest frequency in the basis, Hz
};

struct Model {
  ProblemSpec spec;            ///< the validated problem (copy)
  std::vector<double> node_z;  ///< node axial positions, m (n_nodes)
  int n_nodes = 0;
  int n_dof = 0;  ///< 4 * n_nodes
  int n_elements = 0;
  RotorMassProperties rotor;

  Eigen::MatrixXd M;  ///< rotor mass matrix, shaft + disks (n_dof x n_dof)
  Eigen::MatrixXd K;  ///< rotor stiffness, free-free (n_dof x n_dof)
  Eigen::MatrixXd G;  ///< rotor gyroscopic matrix, multiply by Omega (n_dof x n_dof, skew)
  Eigen::MatrixXd C;  ///< rotor material damping (modal or Rayleigh) (n_dof x n_dof)

  FreeFreeModes free_free;  ///< used for modal damping and reduction

  std::vector<Attachment> attachments;  ///< every named component, in problem order
  ReducedModel reduced;                 ///< basis for the time simulation
  int reduced_modes = 0;                ///< flexible free-free modes kept in `reduced`
  int reduced_dofs = 0;                 ///< reduced coordinates (rigid + flexible + static)

  /// Index of the node at axial position z (within 1e-6 m); -1 if none.
  int NodeAt(double z) const;
  /// Attachment by component name; nullptr if absent.
  const Attachment* Find(const std::string& name) const;
  /// Lateral DOF index of (node, k), k = 0..3 (x, y, thx, thy).
  static int Dof(int node, int k) { return 4 * node + k; }
};

/// Builds and validates the model. Throws InputError for problems detectable only now (an `at`
/// that is not on a node: the message names the nearest nodes; unsupported rotor; ...).
std::shared_ptr<const Model> AssembleModel(const ProblemSpec& spec);

/// Builds model->reduced from model->spec.rotor.reduction and the component nodes (called by
/// AssembleModel; exposed for convergence studies).
void BuildReduction(Model* model);

/// Linear external stiffness and damping on the lateral DOFs (n_dof x n_dof each): the linear
/// `supports` and, if `include_amb`, the radial magnetic bearings' equivalent stiffness/damping
/// (current-stiffness AMBs: k = ki*kp + ks, c = ki*kd). Used by the modal analysis.
void ExternalLinearMatrices(const Model& model, bool include_amb, Eigen::MatrixXd* K_ext,
                            Eigen::MatrixXd* C_ext);

/// Equivalent axial stiffness and damping of the axial magnetic bearings (N/m, N s/m).
void AxialLinearStiffness(const Model& model, double* k_axial, double* c_axial);

}  // namespace touchdown::sim
