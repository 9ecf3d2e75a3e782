#pragma once
/// Damped modal analysis of the spinning rotor on its linear supports and the magnetic bearings'
/// equivalent stiffness/damping (backup bearings out of contact), Campbell table and critical
/// speeds. Equations: M q'' + (C + C_ext + Omega G) q' + (K + K_ext) q = 0, solved as a
/// first-order eigenproblem (full model, or projected on the lowest undamped supported modes).
#include <string>
#include <vector>

#include "touchdown/sim/model.h"

namespace touchdown::sim {

enum class Whirl { kForward, kBackward, kMixed };
enum class ModeKind { kLateral, kAxial, kTorsional };
const char* ToString(Whirl w);     ///< "forward" | "backward" | "mixed"
const char* ToString(ModeKind k);  ///< "lateral" | "axial" | "torsional"

struct ModalOptions {
  int max_modes = 12;         ///< lateral modes reported per speed (lowest damped frequencies)
  int basis_modes = 0;        ///< 0: full model; n > 0: project on n undamped supported modes
  bool include_amb = true;    ///< add the AMBs' equivalent stiffness/damping
  bool include_axial = true;  ///< report the rigid axial mode on the axial AMBs
  double rigid_hz = 1e-3;     ///< modes below this natural frequency are rigid-body, left out
  /// Relative dominance for whirl classification: forward if the forward circular component
  /// exceeds the backward one at every significantly moving node by this factor, etc.
  double whirl_tolerance = 1e-6;
  bool IsValid(std::string* why) const;
};

struct Mode {
  double frequency_hz = 0;          ///< damped frequency, Hz
  double natural_frequency_hz = 0;  ///< |lambda| / 2 pi, Hz
  double log_dec = 0;               ///< logarithmic decrement, - (2 pi zeta / sqrt(1 - zeta^2))
  double damping_ratio = 0;         ///< zeta, -
  Whirl whirl = Whirl::kMixed;
  ModeKind kind = ModeKind::kLateral;
};

/// Precomputes the speed-independent part (undamped supported basis, projected matrices) once;
/// At() then solves only the first-order eigenproblem at each speed.
class ModalAnalyzer {
 public:
  ModalAnalyzer(const Model& model, const ModalOptions& options);
  /// Modes at one spin speed (rpm), ascending in damped frequency (lateral and axial merged).
  /// Without `classify_whirl` no eigenvectors are computed and every whirl is kMixed (faster).
  std::vector<Mode> At(double speed_rpm, bool classify_whirl = true) const;

 private:
  const Model& model_;
  ModalOptions options_;
  Eigen::MatrixXd basis_;  // n_dof x n
  Eigen::VectorXd scale_;  // n
  Eigen::MatrixXd Kq_, Cq_, Gq_;
};

/// Modes at one spin speed, ascending in damped frequency (lateral and axial merged).
std::vector<Mode> ComputeModes(const Model& model, double speed_rpm,
                               const ModalOptions& options = {});

struct CriticalSpeed {
  double speed_rpm = 0;  ///< where the 1x line crosses the mode
  Whirl whirl = Whirl::kMixed;
  int branch = 0;  ///< index of the lateral mode branch (ascending at each speed)
};

/// Critical speeds in (0, max_rpm]: crossings of the synchronous (1x) line with the lateral mode
/// branches, found by scanning `grid` speeds and bisecting each sign change of f_j(Omega) - Omega
/// to a 0.01 rpm bracket.
std::vector<CriticalSpeed> CriticalSpeeds(const Model& model, double max_rpm, int grid,
                                          const ModalOptions& options = {});

}  // namespace touchdown::sim
