#pragma once
/// Programmatic problem specs for known-answer tests (no YAML needed).
#include <string>

#include "touchdown/sim/problem_spec.h"

namespace touchdown::testing {

/// Steel of Friswell et al. (E 211 GPa, G 81.2 GPa, rho 7810 kg/m^3).
sim::MaterialSpec Steel();

/// A uniform shaft of one section, no components.
sim::ProblemSpec UniformShaft(double length, double od, int elements,
                              const sim::MaterialSpec& material = Steel(), double id = 0);

/// Adds an isotropic, undamped support at z.
void AddSupport(sim::ProblemSpec* p, const std::string& name, double at, double k, double c = 0);

/// Adds a disk by mass properties.
void AddDisk(sim::ProblemSpec* p, const std::string& name, double at, double mass, double Ip,
             double Id);

/// Friswell et al. (2010) Example 5.9.1: 1.5 m, 50 mm shaft in `elements` elements, steel disks
/// (od 0.28 and 0.35 m, width 70 mm, bore 50 mm) at 0.5 and 1.0 m, supports 1 MN/m at the ends.
sim::ProblemSpec FriswellTwoDisk(int elements);

}  // namespace touchdown::testing
