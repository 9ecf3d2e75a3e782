#include "touchdown/sim/contact_parameters.h"

#include <boost/math/tools/toms748_solve.hpp>
#include <cmath>
#include <cstdint>
#include <numbers>
#include <string>

#include "touchdown/core/error.h"

namespace touchdown::sim {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kMaxZeta = 0.999;  // ClampedRestitution's domain is [0, 1); inverse up to here

void Require(bool ok, const std::string& what) {
  if (!ok) throw InputError("contact parameters: " + what);
}

double Compliance(const ElasticMaterial& m) {
  Require(m.youngs_modulus > 0 && std::isfinite(m.youngs_modulus),
          "Young's modulus must be positive and finite, found " + std::to_string(m.youngs_modulus));
  Require(m.poisson_ratio >= 0 && m.poisson_ratio < 0.5,
          "Poisson's ratio must lie in [0, 0.5), found " + std::to_string(m.poisson_ratio));
  return (1 - m.poisson_ratio * m.poisson_ratio) / m.youngs_modulus;
}

void CheckGeometry(const JournalInBore& c) {
  Require(c.journal_radius > 0 && c.length > 0,
          "journal radius and contact length must be positive");
  Require(c.bore_radius > c.journal_radius,
          "the bore radius must exceed the journal radius (positive radial clearance)");
}

// b, refusing a strip that is not small against the journal (Hertz's assumption).
double HalfWidthChecked(const JournalInBore& c, double force) {
  const double b = LineContactHalfWidth(c, force);
  Require(b <= 0.5 * c.journal_radius,
          "Hertz half-width " + std::to_string(b) + " m exceeds half the journal radius at " +
              std::to_string(force) + " N: the line-contact formula does not apply");
  return b;
}

// Boost TOMS 748 on [lo, hi] (f(lo) < 0 < f(hi)), stopping at a relative bracket of tol.
template <class F>
double Solve(F f, double lo, double hi, double tol) {
  std::uintmax_t iterations = 200;
  const auto [a, b] = boost::math::tools::toms748_solve(
      f, lo, hi, [tol](double x, double y) { return std::abs(x - y) <= tol * std::abs(y); },
      iterations);
  TD_CHECK(iterations < 200, "TOMS 748 did not converge in 200 iterations");
  return 0.5 * (a + b);
}

}  // namespace

double ContactModulus(const ElasticMaterial& a, const ElasticMaterial& b) {
  return 1 / (Compliance(a) + Compliance(b));
}

double RelativeRadius(const JournalInBore& c) {
  CheckGeometry(c);
  return c.journal_radius * c.bore_radius / (c.bore_radius - c.journal_radius);
}

double LineContactHalfWidth(const JournalInBore& c, double force) {
  Require(force > 0 && std::isfinite(force), "the force must be positive and finite");
  return std::sqrt(4 * force * RelativeRadius(c) /
                   (kPi * c.length * ContactModulus(c.journal, c.bore)));
}

double LineContactDeflection(const JournalInBore& c, double force) {
  if (force == 0) {
    CheckGeometry(c);
    return 0;
  }
  const double b = HalfWidthChecked(c, force);
  const double s = Compliance(c.journal) * (2 * std::log(4 * c.journal_radius / b) - 1) +
                   Compliance(c.bore) * (2 * std::log(4 * c.bore_radius / b) - 1);
  return force / (kPi * c.length) * s;
}

double LineContactForce(const JournalInBore& c, double deflection) {
  Require(deflection >= 0 && std::isfinite(deflection), "the deflection must be >= 0");
  if (deflection == 0) return 0;
  // Largest admissible force: b = R1/2, i.e. F = pi L E* R1^2 / (16 R').
  const double f_max = kPi * c.length * ContactModulus(c.journal, c.bore) * c.journal_radius *
                       c.journal_radius / (16 * RelativeRadius(c));
  const double d_max = LineContactDeflection(c, f_max);
  Require(deflection <= d_max, "deflection " + std::to_string(deflection) +
                                   " m lies beyond the line-contact range (" +
                                   std::to_string(d_max) + " m at half-width R1/2)");
  if (deflection == d_max) return f_max;
  // delta(F) is increasing on (0, f_max] (its slope is 1/tangent stiffness > 0 there).
  const double f_lo = 1e-30 * f_max, d_lo = LineContactDeflection(c, f_lo);
  if (deflection <= d_lo) return f_lo * deflection / d_lo;  // below 1e-30 of the range
  return Solve([&](double f) { return LineContactDeflection(c, f) - deflection; }, f_lo, f_max,
               1e-12);
}

double LineContactSecantStiffness(const JournalInBore& c, double force) {
  Require(force > 0, "the stiffness needs a positive force");
  return force / LineContactDeflection(c, force);
}

double LineContactTangentStiffness(const JournalInBore& c, double force) {
  Require(force > 0, "the stiffness needs a positive force");
  const double b = HalfWidthChecked(c, force);
  // d/dF of F (2 ln(4R/b) - 1) with b ~ sqrt(F): 2 ln(4R/b) - 1 - 1.
  const double s = Compliance(c.journal) * (2 * std::log(4 * c.journal_radius / b) - 2) +
                   Compliance(c.bore) * (2 * std::log(4 * c.bore_radius / b) - 2);
  return kPi * c.length / s;
}

double LayerStiffness(double youngs_modulus, double area, double thickness) {
  Require(youngs_modulus > 0 && area > 0 && thickness > 0,
          "modulus, area and thickness of a layer must be positive");
  return youngs_modulus * area / thickness;
}

double SeriesStiffness(std::initializer_list<double> stiffnesses) {
  Require(stiffnesses.size() > 0, "a series needs at least one spring");
  double compliance = 0;
  for (double k : stiffnesses) {
    Require(k > 0, "every stiffness in a series must be positive, found " + std::to_string(k));
    compliance += 1 / k;  // 1/inf = 0: a rigid link
  }
  return 1 / compliance;
}

double EffectiveMass(double m1, double m2) {
  Require(m1 > 0 && m2 > 0, "masses must be positive");
  if (std::isinf(m1)) return m2;
  if (std::isinf(m2)) return m1;
  return m1 * m2 / (m1 + m2);
}

double DampingRatioFromRestitution(double restitution) {
  Require(restitution > 0 && restitution <= 1, "the restitution must lie in (0, 1]");
  const double l = std::log(restitution);
  return -l / std::sqrt(kPi * kPi + l * l);
}

double ClampedRestitution(double damping_ratio) {
  const double z = damping_ratio;
  Require(z >= 0 && z < 1, "the clamped restitution needs a damping ratio in [0, 1)");
  const double q = std::sqrt(1 - z * z);
  // Separation k d + c d' = 0 with d = (v0/w_d) e^{-z w_n t} sin(w_d t):
  // (1 - 2 z^2) sin(w_d t) + 2 z q cos(w_d t) = 0, the root in (pi/2, pi].
  const double phase = kPi - std::atan2(2 * z * q, 1 - 2 * z * z);  // w_d t_s
  return std::exp(-z * phase / q) * std::abs(std::cos(phase) - z / q * std::sin(phase));
}

double DampingRatioFromClampedRestitution(double restitution) {
  const double e_min = ClampedRestitution(kMaxZeta);
  Require(restitution > e_min && restitution <= 1,
          "the clamped restitution must lie in (" + std::to_string(e_min) + ", 1]");
  if (restitution == 1) return 0;
  // e(zeta) decreases from 1 at zeta = 0.
  return Solve([&](double z) { return restitution - ClampedRestitution(z); }, 0.0, kMaxZeta, 1e-13);
}

double ContactDamping(double damping_ratio, double stiffness, double mass) {
  Require(damping_ratio >= 0 && stiffness > 0 && mass > 0,
          "damping ratio >= 0, stiffness > 0 and mass > 0 are required");
  return 2 * damping_ratio * std::sqrt(stiffness * mass);
}

}  // namespace touchdown::sim
