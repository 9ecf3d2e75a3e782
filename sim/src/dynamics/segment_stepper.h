#pragma once
// Private to touchdown_sim: the seam between the drop simulator and a time integrator. The
// simulator integrates each segment (before the drop, after it) with one SegmentStepper, takes
// its samples from StateAt (dense output) and applies its own failure checks between steps; a
// new integrator implements this interface and a Make...Stepper function, nothing else.
#include <functional>
#include <memory>
#include <vector>

namespace touchdown::sim {

/// dx/dt at time t (s) for a state x; both arrays have the state size.
using SegmentRhs = std::function<void(const double* x, double* dxdt, double t)>;

struct StepperSettings {
  std::vector<double> atol;  ///< absolute tolerance per state component (state units)
  double rtol = 1e-7;        ///< relative tolerance, -
  double max_step = 1e-4;    ///< largest step, s
  double first_step = 1e-6;  ///< size of the first trial step, s
};

class SegmentStepper {
 public:
  virtual ~SegmentStepper() = default;
  /// One accepted step from time(); throws std::exception when the integrator gives up.
  virtual void Step() = 0;
  virtual double time() const = 0;           ///< s, end of the last accepted step (t0 before any)
  virtual double previous_time() const = 0;  ///< s, start of the last accepted step
  virtual double step_size() const = 0;      ///< s, the step the integrator proposes next
  virtual const std::vector<double>& state() const = 0;  ///< state at time()
  /// Dense output: the state at t in [start of the last step, time()] (after one Step()).
  virtual void StateAt(double t, std::vector<double>* x) = 0;
  /// Trial steps the error control rejected so far (the accepted ones are the Step() calls).
  virtual long rejected_steps() const = 0;
};

/// Boost.Odeint dense-output Dormand-Prince 5(4) with per-component absolute tolerances
/// (docs/physics.md, Integration), starting from x0 at t0.
std::unique_ptr<SegmentStepper> MakeDopriStepper(SegmentRhs rhs, const StepperSettings& settings,
                                                 const std::vector<double>& x0, double t0);

}  // namespace touchdown::sim
