#pragma once
/// Linear statics of the rotor's lateral FE model: K q = f on point springs, under a uniform
/// lateral acceleration (gravity), optionally with chosen nodes' tilt held at zero. The holding
/// moment of such a tilt constraint is what a face contact (the ABB ring) must supply to keep
/// the shaft end straight; docs/study-seed.md uses it to place the seed ring's whip band.
/// Equations: (K + K_s) q = f + h, f = M r a + point forces (r the rigid translation scaled by
/// the acceleration a), theta_x = theta_y = 0 at each clamped node, h the clamps' moments there
/// (zero elsewhere).
#include <vector>

#include <Eigen/Core>

namespace touchdown::sim {

struct Rotor;

/// An isotropic lateral spring from a rotor node to ground.
struct StaticSpring {
  int node = -1;         ///< rotor node index
  double stiffness = 0;  ///< N/m, on x and y
};

/// A lateral point force on a rotor node.
struct StaticPointForce {
  int node = -1;
  Eigen::Vector2d force = Eigen::Vector2d::Zero();  ///< N (x, y)
};

struct RotorStaticsResult {
  Eigen::VectorXd q;                      ///< static deflection, m and rad (n_dof)
  std::vector<Eigen::Vector2d> reaction;  ///< per spring: its force on the rotor, N (x, y)
  std::vector<Eigen::Vector2d> holding;   ///< per clamped node: the moment that holds its tilt
                                          ///< at zero, on the rotor, N m (about x, y)
};

/// Static deflection of `rotor` on `springs` under the lateral acceleration `acceleration`
/// (m/s^2, x and y; gravity (0, -9.81)) and `point_forces`, with the tilt of `clamped_tilt_nodes`
/// held at zero. The springs (and clamps) must suppress the rigid-body modes; otherwise the system
/// is singular and this aborts (an internal-use function: callers choose the supports).
RotorStaticsResult SolveRotorStatics(const Rotor& rotor, const std::vector<StaticSpring>& springs,
                                     const std::vector<int>& clamped_tilt_nodes,
                                     const Eigen::Vector2d& acceleration,
                                     const std::vector<StaticPointForce>& point_forces = {});

}  // namespace touchdown::sim
