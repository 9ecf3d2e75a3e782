// SegmentStepper on Boost.Odeint's dense-output Dormand-Prince 5(4) (segment_stepper.h).
#include <algorithm>
#include <boost/numeric/odeint.hpp>
#include <cmath>

#include "dynamics/segment_stepper.h"

namespace touchdown::sim {
namespace {

namespace odeint = boost::numeric::odeint;
using State = std::vector<double>;

/// Error control with one absolute tolerance per state component (odeint's default checker has
/// a single one): err = max_i |e_i| / (atol_i + rtol (|x_i| + dt |x'_i|)).
class WeightedErrorChecker {
 public:
  using value_type = double;
  using algebra_type = odeint::range_algebra;
  using operations_type = odeint::default_operations;
  WeightedErrorChecker(std::vector<double> atol, double rtol)
      : atol_(std::move(atol)), rtol_(rtol) {}
  template <class S, class D, class E, class T>
  double error(const S& x, const D& dxdt, E& err, T dt) const {
    double m = 0;
    for (size_t i = 0; i < err.size(); ++i)
      m = std::max(m, std::abs(err[i]) /
                          (atol_[i] + rtol_ * (std::abs(x[i]) + std::abs(dt) * std::abs(dxdt[i]))));
    return m;
  }
  template <class S, class D, class E, class T>
  double error(algebra_type&, const S& x, const D& dxdt, E& err, T dt) const {
    return error(x, dxdt, err, dt);
  }

 private:
  std::vector<double> atol_;
  double rtol_;
};

class DopriStepper : public SegmentStepper {
 public:
  DopriStepper(SegmentRhs rhs, const StepperSettings& s, const State& x0, double t0)
      : rhs_(std::move(rhs)),
        stepper_(Controlled(WeightedErrorChecker(s.atol, s.rtol),
                            odeint::default_step_adjuster<double, double>(s.max_step), Dopri())) {
    stepper_.initialize(x0, t0, std::min(s.first_step, s.max_step));
  }
  void Step() override {
    stepper_.do_step([this](const State& x, State& dxdt, double t) {
      ++evaluations_;
      rhs_(x.data(), dxdt.data(), t);
    });
    ++accepted_;
  }
  double time() const override { return stepper_.current_time(); }
  double previous_time() const override { return stepper_.previous_time(); }
  // Every trial of the FSAL pair costs 6 evaluations (stages 2-7), plus 1 for the derivative at
  // the start; a step over max_step is cut before any evaluation and is not counted.
  long rejected_steps() const override {
    return evaluations_ > 0 ? (evaluations_ - 1) / kEvaluationsPerTrial - accepted_ : 0;
  }
  double step_size() const override { return stepper_.current_time_step(); }
  const State& state() const override { return stepper_.current_state(); }
  void StateAt(double t, State* x) override { stepper_.calc_state(t, *x); }

 private:
  using Dopri = odeint::runge_kutta_dopri5<State>;
  using Controlled = odeint::controlled_runge_kutta<Dopri, WeightedErrorChecker,
                                                    odeint::default_step_adjuster<double, double>>;
  static constexpr long kEvaluationsPerTrial = 6;
  SegmentRhs rhs_;
  odeint::dense_output_runge_kutta<Controlled> stepper_;
  long evaluations_ = 0, accepted_ = 0;
};

}  // namespace

std::unique_ptr<SegmentStepper> MakeDopriStepper(SegmentRhs rhs, const StepperSettings& settings,
                                                 const std::vector<double>& x0, double t0) {
  return std::make_unique<DopriStepper>(std::move(rhs), settings, x0, t0);
}

}  // namespace touchdown::sim
