#pragma once
// Private to touchdown_sim: contact starts as integration events (simulation.contact_events,
// docs/physics.md "Contact events"). The gap of every contact element (DropDynamics::
// ContactGaps) is evaluated at the end of each accepted step; where an element that was open
// during the step closes within it, the first time its gap reaches 0 is found on the step's
// dense output by TOMS 748 (boost::math::tools::toms748_solve). The simulator then ends the
// segment there and restarts the integrator with the element closed.
#include <optional>
#include <vector>

#include "dynamics/drop_dynamics.h"
#include "dynamics/segment_stepper.h"

namespace touchdown::sim {

/// A contact start located within a step.
struct ContactCrossing {
  double time = 0;  ///< s, where the gap reaches 0 (its closed side: gap <= 0 there)
  int element = 0;  ///< contact element (DropDynamics::contacts())
};

class ContactEventLocator {
 public:
  explicit ContactEventLocator(const DropDynamics& dyn);
  int size() const { return static_cast<int>(g0_.size()); }

  /// Gaps at the start of the next step, from the state x (a segment start).
  void Start(const double* x);
  /// Gaps at the end of the step `st` has just accepted (from its state); the start ones are
  /// those of the previous End or Start.
  void End(const SegmentStepper& st);
  /// The end gaps become the start gaps of the next step.
  void Advance() {
    g0_.swap(g1_);
    r0_.swap(r1_);
  }

  /// The earliest contact start within the last step [st.previous_time(), st.time()] among the
  /// elements with watch[j] != 0 and a positive gap at the step start: an element whose gap is
  /// <= 0 at the end, or whose gap has a minimum inside the step (rate < 0 at the start, > 0 at
  /// the end) at which it is <= 0 (a graze). Located on the dense output of `st` to about 4 ulp
  /// of the time; nullopt if none.
  std::optional<ContactCrossing> FirstClosing(SegmentStepper& st, const unsigned char* watch);

  const std::vector<double>& start_gaps() const { return g0_; }  ///< m, at the step start
  const std::vector<double>& end_gaps() const { return g1_; }    ///< m, at the step end
  /// Gap of element j at time t within the last step (dense output of `st`), m.
  double GapAt(SegmentStepper& st, int j, double t);

 private:
  void GapsAt(SegmentStepper& st, double t);  // every gap and rate at t, into g_ and r_

  const DropDynamics& dyn_;
  std::vector<double> g0_, r0_, g1_, r1_;  // gaps (m) and rates (m/s) at the step start, end
  std::vector<double> g_, r_, x_;          // scratch: gaps, rates, dense-output state
};

}  // namespace touchdown::sim
