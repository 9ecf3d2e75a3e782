// Equilibrium of the dropped rotor and its linear stability (dropped_stability.h).
#include "touchdown/sim/dropped_stability.h"

#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <sstream>

#include "dynamics/drop_dynamics.h"
#include "touchdown/core/error.h"
#include "touchdown/sim/model.h"

namespace touchdown::sim {

bool DroppedStabilityOptions::IsValid(std::string* why) const {
  auto fail = [&](const char* m) {
    if (why) *why = m;
    return false;
  };
  if (max_iterations < 1) return fail("max_iterations must be at least 1");
  if (!(first_pseudo_step > 0)) return fail("first_pseudo_step must be > 0");
  if (!(tolerance > 0)) return fail("tolerance must be > 0");
  return true;
}

std::string DroppedStabilitySummary::BriefReport() const {
  std::ostringstream o;
  o << "dropped stability: " << termination << " after " << iterations << " iterations";
  if (converged)
    o << "; least stable eigenvalue " << least_stable.real() << " "
      << (least_stable.imag() < 0 ? "-" : "+") << " " << std::abs(least_stable.imag()) << "i 1/s ("
      << (least_stable.real() > 0 ? "unstable" : "stable") << ")";
  return o.str();
}

DroppedStabilitySummary AnalyzeDroppedStability(const Model& model,
                                                const DroppedStabilityOptions& options) {
  std::string why;
  TD_CHECK(options.IsValid(&why), why.c_str());
  for (const UnbalanceSpec& u : model.spec.loads.unbalance)
    if (u.amount != 0)
      throw InputError("loads.unbalance." + u.name +
                       ": the dropped equilibrium needs no unbalance (its force turns with the "
                       "rotor, so the dropped state is periodic, not static); found amount " +
                       std::to_string(u.amount) + " kg m. Set it to 0 for this analysis");
  const DropDynamics& dyn = *model.dynamics;
  DropWorkspace ws = dyn.NewWorkspace();
  const std::vector<int> idx = dyn.DroppedFeedbackStates();
  const int m = static_cast<int>(idx.size());
  const int n = dyn.size();
  // Long after the drop: the failed AMBs' forces have decayed.
  const double t = model.spec.drop.time + 1.0 + 100 * model.spec.drop.decay;
  std::vector<double> x = dyn.InitialState(), f(n), fp(n), fm(n);
  if (!options.initial_state.empty()) {
    TD_CHECK(static_cast<int>(options.initial_state.size()) == n,
             "dropped stability: initial_state has the wrong size");
    for (int i : idx) x[i] = options.initial_state[i];
  }
  const std::vector<double> scale = dyn.AbsoluteTolerances(1e-6);  // state scales (m at ports)

  auto residual = [&](const std::vector<double>& s, Eigen::VectorXd* r) {
    dyn.Rhs(s.data(), f.data(), t, true, ws);
    r->resize(m);
    for (int i = 0; i < m; ++i) (*r)(i) = f[idx[i]];
  };
  auto jacobian = [&](std::vector<double>& s, Eigen::MatrixXd* J) {
    J->resize(m, m);
    for (int c = 0; c < m; ++c) {
      const int j = idx[c];
      const double x0 = s[j];
      const double h = 1e-7 * (std::abs(x0) + scale[j]);
      s[j] = x0 + h;
      dyn.Rhs(s.data(), fp.data(), t, true, ws);
      s[j] = x0 - h;
      dyn.Rhs(s.data(), fm.data(), t, true, ws);
      s[j] = x0;
      for (int r = 0; r < m; ++r) (*J)(r, c) = (fp[idx[r]] - fm[idx[r]]) / (2 * h);
    }
  };

  DroppedStabilitySummary out;
  Eigen::VectorXd r;
  Eigen::MatrixXd J;
  residual(x, &r);
  double h = options.first_pseudo_step, previous = r.norm();
  for (out.iterations = 1; out.iterations <= options.max_iterations; ++out.iterations) {
    jacobian(x, &J);
    // Pseudo-transient continuation: (I/h - J) dy = r, an implicit Euler step of length h
    // toward the steady state; h grows as the residual falls (switched evolution relaxation),
    // so the last steps are Newton steps.
    const Eigen::MatrixXd A = Eigen::MatrixXd::Identity(m, m) / h - J;
    const Eigen::VectorXd dy = A.partialPivLu().solve(r);
    if (!dy.allFinite()) {
      out.termination =
          "the linearised system is singular at iteration " + std::to_string(out.iterations);
      return out;
    }
    bool small = h > 1e3;
    for (int i = 0; i < m; ++i) {
      x[idx[i]] += dy(i);
      if (std::abs(dy(i)) > options.tolerance * (std::abs(x[idx[i]]) + scale[idx[i]]))
        small = false;
    }
    residual(x, &r);
    const double now = r.norm();
    if (!std::isfinite(now)) {
      out.termination = "the residual is not finite at iteration " + std::to_string(out.iterations);
      return out;
    }
    if (small) {
      out.converged = true;
      break;
    }
    h = std::min(h * std::clamp(previous / std::max(now, 1e-300), 0.5, 10.0), 1e12);
    previous = now;
  }
  if (!out.converged) {
    out.termination = "no equilibrium within " + std::to_string(options.max_iterations) +
                      " iterations (residual " + std::to_string(previous) + ")";
    return out;
  }
  out.termination = "converged";
  jacobian(x, &J);
  Eigen::EigenSolver<Eigen::MatrixXd> eig(J, false);
  if (eig.info() != Eigen::Success) {
    out.converged = false;
    out.termination = "the eigenvalue solver failed";
    return out;
  }
  const Eigen::VectorXcd& ev = eig.eigenvalues();
  out.least_stable = ev(0);
  for (Eigen::Index i = 0; i < ev.size(); ++i) {
    out.eigenvalues.push_back(ev(i));
    if (ev(i).real() > out.least_stable.real()) out.least_stable = ev(i);
  }
  DropOutputs o;
  dyn.Rhs(x.data(), f.data(), t, true, ws, &o);
  for (const BearingContact& b : o.bb) out.bb_force.push_back(b.force);
  out.abb_force = o.abb_force;
  out.abb_tilt = o.abb_tilt;
  out.state = x;
  return out;
}

}  // namespace touchdown::sim
