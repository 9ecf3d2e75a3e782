#pragma once
/// Timoshenko beam element for a spinning shaft (Friswell et al., "Dynamics of Rotating
/// Machines", 2010, sec. 5.4): shear deformation, rotary inertia and gyroscopic matrix.
///
/// Element DOF order (8): [x1, y1, thx1, thy1, x2, y2, thx2, thy2]; x, y in m, thx/thy rotations
/// about the x/y axes in rad. With z along the shaft: dx/dz ~ thy and dy/dz ~ -thx.
/// Equation of motion: M q'' + (C + Omega G) q' + K q = f, Omega the spin speed in rad/s.
#include <Eigen/Core>

namespace touchdown::sim {

/// Geometry and material of one uniform element.
struct BeamSection {
  double length = 0;        ///< element length L, m
  double od = 0;            ///< outer diameter, m
  double id = 0;            ///< inner diameter, m
  double E = 0;             ///< Young's modulus, Pa
  double G = 0;             ///< shear modulus, Pa
  double rho = 0;           ///< density, kg/m^3
  double shear_factor = 0;  ///< kappa; 0 = Cowper's formula for a hollow circle
};

/// Cowper (1966) shear coefficient of a hollow circular section with Poisson ratio nu.
double CowperShearFactor(double od, double id, double nu);

/// Element matrices in one bending plane, DOFs [w1, psi1, w2, psi2] (4 x 4).
struct PlaneBeamMatrices {
  Eigen::Matrix4d K;   ///< bending + shear stiffness, N/m ...
  Eigen::Matrix4d Mt;  ///< translational inertia, kg ...
  Eigen::Matrix4d Mr;  ///< rotary inertia, kg m^2 ...
  double phi = 0;      ///< shear parameter 12 E I / (kappa G A L^2), -
};

/// Plane matrices of a Timoshenko element (Friswell eqs. 5.96-5.99).
PlaneBeamMatrices TimoshenkoPlaneMatrices(const BeamSection& s);

/// Full lateral element matrices (8 x 8) in the element DOF order above.
struct BeamElementMatrices {
  Eigen::Matrix<double, 8, 8> M;  ///< mass (translational + rotary)
  Eigen::Matrix<double, 8, 8> K;  ///< stiffness
  Eigen::Matrix<double, 8, 8> G;  ///< gyroscopic (skew), multiply by Omega
};

BeamElementMatrices TimoshenkoElementMatrices(const BeamSection& s);

}  // namespace touchdown::sim
