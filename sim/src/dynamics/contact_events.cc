#include "dynamics/contact_events.h"

#include <boost/math/tools/toms748_solve.hpp>
#include <cstdint>
#include <limits>
#include <utility>

namespace touchdown::sim {
namespace {

/// Root of f in [a, b] (f(a) > 0 >= f(b), or the reverse) by TOMS 748 to about 4 ulp of the
/// time; returns the end of the final bracket on f(b)'s side.
template <class F>
double Bracketed(F&& f, double a, double b, double fa, double fb) {
  if (fb == 0) return b;
  std::uintmax_t iterations = 100;
  const auto r = boost::math::tools::toms748_solve(
      f, a, b, fa, fb,
      boost::math::tools::eps_tolerance<double>(std::numeric_limits<double>::digits - 2),
      iterations);
  // The bracket keeps the sign change: return the end where f has the sign of f(b).
  const double fs = f(r.second);
  return (fs <= 0) == (fb <= 0) ? r.second : r.first;
}

}  // namespace

ContactEventLocator::ContactEventLocator(const DropDynamics& dyn)
    : dyn_(dyn),
      g0_(dyn.contacts()),
      r0_(dyn.contacts()),
      g1_(dyn.contacts()),
      r1_(dyn.contacts()),
      g_(dyn.contacts()),
      r_(dyn.contacts()),
      x_(dyn.size()) {}

void ContactEventLocator::Start(const double* x) { dyn_.ContactGaps(x, g0_.data(), r0_.data()); }

void ContactEventLocator::End(const SegmentStepper& st) {
  dyn_.ContactGaps(st.state().data(), g1_.data(), r1_.data());
}

void ContactEventLocator::GapsAt(SegmentStepper& st, double t) {
  st.StateAt(t, &x_);
  dyn_.ContactGaps(x_.data(), g_.data(), r_.data());
}

double ContactEventLocator::GapAt(SegmentStepper& st, int j, double t) {
  GapsAt(st, t);
  return g_[j];
}

std::optional<ContactCrossing> ContactEventLocator::FirstClosing(SegmentStepper& st,
                                                                 const unsigned char* watch) {
  const double t0 = st.previous_time(), t1 = st.time();
  std::optional<ContactCrossing> first;
  for (int j = 0; j < size(); ++j) {
    if (!watch[j] || !(g0_[j] > 0)) continue;
    double end = t1, g_end = g1_[j];
    if (g_end > 0) {
      // Both ends open: a graze closes the element only at a minimum inside the step.
      if (!(r0_[j] < 0 && r1_[j] > 0)) continue;
      auto rate = [&](double t) {
        GapsAt(st, t);
        return r_[j];
      };
      end = Bracketed(rate, t0, t1, r0_[j], r1_[j]);
      g_end = GapAt(st, j, end);
      if (g_end > 0) continue;
    }
    auto gap = [&](double t) { return GapAt(st, j, t); };
    const double tc = Bracketed(gap, t0, end, g0_[j], g_end);
    if (!first || tc < first->time) first = ContactCrossing{tc, j};
  }
  return first;
}

}  // namespace touchdown::sim
