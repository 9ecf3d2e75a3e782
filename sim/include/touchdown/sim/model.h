#pragma once
/// The assembled, immutable model (after MuJoCo's mjModel / Pinocchio's Model): built once from a
/// ProblemSpec by AssembleModel, validated there, then shared read-only by every simulation,
/// modal analysis and optimizer evaluation. Per-run state lives in the run (Simulate).
/// Two layers: the Rotor (FE matrices, modes, reduced basis; expensive) and the Model on it
/// (components, loads, drop, simulation settings; cheap), so that a parameter study reuses one
/// Rotor for many Models (AssembleModel(spec, rotor), RotorFits).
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

/// The assembled rotor structure (immutable, shared): FE mesh and matrices, mass properties,
/// free-free modes and the reduced basis. It depends only on the `rotor` section and on the
/// port nodes (the nodes of supports, radial magnetic bearings, radial and axial backup
/// bearings and unbalances, where the reduction adds static-correction shapes); everything
/// else in a problem is a cheap parameter of the Model built on it (see AssembleModel).
struct Rotor {
  RotorSpec spec;               ///< the rotor section it was built from (copy)
  std::vector<int> port_nodes;  ///< port nodes it was built for (sorted, unique)
  std::vector<double> node_z;   ///< node axial positions, m (n_nodes)
  int n_nodes = 0;
  int n_dof = 0;  ///< 4 * n_nodes
  int n_elements = 0;
  RotorMassProperties mass;  ///< shaft + disks
  Eigen::MatrixXd M;         ///< mass matrix, shaft + disks (n_dof x n_dof)
  Eigen::MatrixXd K;         ///< stiffness, free-free (n_dof x n_dof)
  Eigen::MatrixXd G;         ///< gyroscopic matrix, multiply by Omega (n_dof x n_dof, skew)
  Eigen::MatrixXd C;         ///< material damping (modal or Rayleigh) (n_dof x n_dof)
  FreeFreeModes free_free;   ///< used for modal damping and reduction
  ReducedModel reduced;      ///< basis for the time simulation
  /// Index of the node at axial position z (within 1e-6 m); -1 if none.
  int NodeAt(double z) const;
};

class DropDynamics;  // private: the compiled right-hand side (sim/src/dynamics/drop_dynamics.h)

/// A problem compiled on a Rotor: the spec, the attachments and the compiled right-hand side.
/// Built by AssembleModel, immutable, shared read-only by any number of concurrent Simulate
/// calls (each run keeps its own workspace). Not copyable: hold it by shared_ptr.
/// The rotor fields below are aliases into `*structure` (no copy of the matrices).
struct Model {
  explicit Model(std::shared_ptr<const Rotor> rotor_structure);
  Model(const Model&) = delete;
  Model& operator=(const Model&) = delete;
  ~Model();

  std::shared_ptr<const Rotor> structure;  ///< shared rotor structure (never null)
  ProblemSpec spec;                        ///< the validated problem (copy)
  const std::vector<double>& node_z;       ///< node axial positions, m (n_nodes)
  const int n_nodes = 0;
  const int n_dof = 0;  ///< 4 * n_nodes
  const int n_elements = 0;
  const RotorMassProperties& rotor;

  const Eigen::MatrixXd& M;  ///< rotor mass matrix, shaft + disks (n_dof x n_dof)
  const Eigen::MatrixXd& K;  ///< rotor stiffness, free-free (n_dof x n_dof)
  const Eigen::MatrixXd& G;  ///< rotor gyroscopic matrix, multiply by Omega (n_dof x n_dof)
  const Eigen::MatrixXd& C;  ///< rotor material damping (modal or Rayleigh) (n_dof x n_dof)

  const FreeFreeModes& free_free;  ///< used for modal damping and reduction

  std::vector<Attachment> attachments;  ///< every named component, in problem order
  const ReducedModel& reduced;          ///< basis for the time simulation
  const int reduced_modes = 0;          ///< flexible free-free modes kept in `reduced`
  const int reduced_dofs = 0;           ///< reduced coordinates (rigid + flexible + static)

  /// The compiled right-hand side of the drop (private type; set by AssembleModel).
  std::shared_ptr<const DropDynamics> dynamics;

  /// Conditions a user should know about that do not stop a run, one sentence each: the
  /// spec's plausibility warnings (ProblemWarnings) and the assembly's check of the levitated
  /// system (an AMB loop that is unstable before the drop). Simulate starts
  /// SimulationSummary::warnings with them.
  std::vector<std::string> warnings;

  /// Index of the node at axial position z (within 1e-6 m); -1 if none.
  int NodeAt(double z) const { return structure->NodeAt(z); }
  /// Attachment by component name; nullptr if absent.
  const Attachment* Find(const std::string& name) const;
  /// Lateral DOF index of (node, k), k = 0..3 (x, y, thx, thy).
  static int Dof(int node, int k) { return 4 * node + k; }
};

/// Builds the rotor structure of `spec`: mesh, FE matrices, free-free modes, reduction for the
/// spec's port nodes (the expensive part: a dense n_dof eigenproblem). Throws InputError for a
/// rotor that cannot be built (no shaft, a component `at` off the nodes, non-finite matrices or
/// a failed eigenproblem on the given values).
std::shared_ptr<const Rotor> AssembleRotor(const ProblemSpec& spec);

/// True when `rotor` is the structure `spec` would build: the same `rotor` section (every key:
/// material, shaft, disks, damping, reduction, shear_factor) and the same set of port nodes.
///
/// Cheap keys (a new value reuses the rotor): everything outside `rotor`, i.e. supports,
/// magnetic_bearings, backup_bearings, axial_backup_bearings, loads (gravity, axial force,
/// unbalance amount and phase), speed_rpm, drop, simulation, metrics, and component names;
/// also an `at` that moves a component to a node that already is a port, or an axial AMB's
/// `at`. Rebuilding keys: every `rotor.*` key, and an `at` (or a new or removed component)
/// that changes the set of port nodes.
bool RotorFits(const Rotor& rotor, const ProblemSpec& spec);

/// True when `a` and `b` build the same rotor structure (RotorFits of one's rotor for the
/// other); compares specs only, builds no matrices.
bool SameRotorStructure(const ProblemSpec& a, const ProblemSpec& b);

/// Builds and validates the model. Throws InputError for problems detectable only now (an `at`
/// that is not on a node: the message names the nearest nodes; unsupported rotor; dependent AMB
/// constraints; ...): every check that depends only on the spec happens here, so Simulate never
/// throws an input error.
std::shared_ptr<const Model> AssembleModel(const ProblemSpec& spec);

/// AssembleModel on a given rotor structure: reuses `rotor` when RotorFits(*rotor, spec) (the
/// cost is then that of the components and the static equilibrium, no eigenproblem), and builds
/// a new one otherwise (or when `rotor` is null). The result is bitwise the same as
/// AssembleModel(spec).
std::shared_ptr<const Model> AssembleModel(const ProblemSpec& spec,
                                           std::shared_ptr<const Rotor> rotor);

}  // namespace touchdown::sim
