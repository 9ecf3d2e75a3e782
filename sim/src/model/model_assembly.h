#pragma once
// Private to touchdown_sim: assembly steps shared by model.cc, reduction.cc and
// modal_analysis.cc.
#include <Eigen/Core>

#include "touchdown/sim/model.h"

namespace touchdown::sim {

/// Builds rotor->reduced from rotor->spec.reduction for rotor->port_nodes (called by
/// AssembleRotor).
void BuildReduction(Rotor* rotor);

/// Linear external stiffness and damping on the lateral DOFs (n_dof x n_dof each): the linear
/// `supports` and, if `include_amb`, the radial magnetic bearings' equivalent stiffness/damping
/// (current-stiffness AMBs: k = ki*kp + ks, c = ki*kd). Used by the modal analysis.
void ExternalLinearMatrices(const Model& model, bool include_amb, Eigen::MatrixXd* K_ext,
                            Eigen::MatrixXd* C_ext);

/// Equivalent axial stiffness and damping of the axial magnetic bearings (N/m, N s/m).
void AxialLinearStiffness(const Model& model, double* k_axial, double* c_axial);

}  // namespace touchdown::sim
