#include "model/timoshenko_element.h"

#include <cmath>
#include <numbers>

#include "touchdown/core/error.h"

namespace touchdown::sim {

double CowperShearFactor(double od, double id, double nu) {
  const double m = id / od;
  const double m2 = m * m;
  const double a = (1 + m2) * (1 + m2);
  return 6 * (1 + nu) * a / ((7 + 6 * nu) * a + (20 + 12 * nu) * m2);
}

PlaneBeamMatrices TimoshenkoPlaneMatrices(const BeamSection& s) {
  TD_CHECK(s.length > 0 && s.od > s.id && s.id >= 0 && s.E > 0 && s.G > 0 && s.rho > 0,
           "invalid beam section");
  constexpr double kPi = std::numbers::pi;
  const double L = s.length;
  const double A = kPi / 4 * (s.od * s.od - s.id * s.id);
  const double I = kPi / 64 * (std::pow(s.od, 4) - std::pow(s.id, 4));
  const double nu = s.E / (2 * s.G) - 1;
  const double kappa = s.shear_factor > 0 ? s.shear_factor : CowperShearFactor(s.od, s.id, nu);
  const double phi = 12 * s.E * I / (kappa * s.G * A * L * L);
  const double L2 = L * L;

  PlaneBeamMatrices p;
  p.phi = phi;
  // Stiffness.
  const double k0 = s.E * I / ((1 + phi) * L2 * L);
  p.K << 12, 6 * L, -12, 6 * L,                       //
      6 * L, (4 + phi) * L2, -6 * L, (2 - phi) * L2,  //
      -12, -6 * L, 12, -6 * L,                        //
      6 * L, (2 - phi) * L2, -6 * L, (4 + phi) * L2;
  p.K *= k0;
  // Translational inertia.
  const double m1 = 312 + 588 * phi + 280 * phi * phi;
  const double m2 = 44 + 77 * phi + 35 * phi * phi;
  const double m3 = 108 + 252 * phi + 140 * phi * phi;
  const double m4 = 26 + 63 * phi + 35 * phi * phi;
  const double m5 = 8 + 14 * phi + 7 * phi * phi;
  const double m6 = 6 + 14 * phi + 7 * phi * phi;
  p.Mt << m1, m2 * L, m3, -m4 * L,        //
      m2 * L, m5 * L2, m4 * L, -m6 * L2,  //
      m3, m4 * L, m1, -m2 * L,            //
      -m4 * L, -m6 * L2, -m2 * L, m5 * L2;
  p.Mt *= s.rho * A * L / (840 * (1 + phi) * (1 + phi));
  // Rotary inertia.
  const double m7 = 36;
  const double m8 = 3 - 15 * phi;
  const double m9 = 4 + 5 * phi + 10 * phi * phi;
  const double m10 = 1 + 5 * phi - 5 * phi * phi;
  p.Mr << m7, m8 * L, -m7, m8 * L,          //
      m8 * L, m9 * L2, -m8 * L, -m10 * L2,  //
      -m7, -m8 * L, m7, -m8 * L,            //
      m8 * L, -m10 * L2, -m8 * L, m9 * L2;
  p.Mr *= s.rho * I / (30 * (1 + phi) * (1 + phi) * L);
  return p;
}

BeamElementMatrices TimoshenkoElementMatrices(const BeamSection& s) {
  const PlaneBeamMatrices p = TimoshenkoPlaneMatrices(s);
  // Selection of the plane DOFs from the element DOFs.
  // x-z plane: [x1, thy1, x2, thy2];  y-z plane: [y1, -thx1, y2, -thx2].
  Eigen::Matrix<double, 4, 8> Sxz = Eigen::Matrix<double, 4, 8>::Zero();
  Eigen::Matrix<double, 4, 8> Syz = Eigen::Matrix<double, 4, 8>::Zero();
  Sxz(0, 0) = 1;
  Sxz(1, 3) = 1;
  Sxz(2, 4) = 1;
  Sxz(3, 7) = 1;
  Syz(0, 1) = 1;
  Syz(1, 2) = -1;
  Syz(2, 5) = 1;
  Syz(3, 6) = -1;
  const Eigen::Matrix4d Mp = p.Mt + p.Mr;
  BeamElementMatrices e;
  e.K = Sxz.transpose() * p.K * Sxz + Syz.transpose() * p.K * Syz;
  e.M = Sxz.transpose() * Mp * Sxz + Syz.transpose() * Mp * Syz;
  // Gyroscopic: polar inertia = 2 x diametral; thx = -psi_yz, thy = psi_xz, and the virtual power
  // of the gyroscopic moments is rho*J*Omega*(dthx*thy' - dthy*thx').
  e.G = 2.0 * (Sxz.transpose() * p.Mr * Syz - Syz.transpose() * p.Mr * Sxz);
  return e;
}

}  // namespace touchdown::sim
